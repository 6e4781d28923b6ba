"""Reference glides and cue sounds (paper, "Glide imitation stimuli").

A reference glide is a frequency-modulated triangle wave ``s(2π ω(t))``: ``s`` is
2π-periodic with constant slope, and for the rise ``ω(t) = T·f_low/ln 2 · (2^{t/T} − 1)``,
so that the instantaneous frequency is ``f_low·2^{t/T}``; the fall is the mirror image
(``f_high·2^{−t/T}``). A constant-frequency part of ``constant_part_s`` comes before and
after; the phase is continuous at the joins; a raised-cosine ramp fades the very start
and end only.

A cue is a 0.5 s vowel sample followed by three countdown beeps (0.25 s triangle tone
at the glide's onset pitch, then 0.75 s of silence).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from ..design import DIRECTIONS, SPEEDS, VOWELS, check_label

MANIFEST_COLUMNS = ("file", "kind", "vowel", "direction", "speed", "duration_s", "onset_hz", "offset_hz")


@dataclass(frozen=True)
class GlideSpec:
    """Timing and pitch of one reference glide.

    Attributes
    ----------
    direction : str
        ``rise`` or ``fall``.
    duration_s : float
        Duration T of the gliding part (s).
    f_low_hz, f_high_hz : float
        Octave ends (Hz).
    constant_part_s : float
        Constant-frequency part before and after the glide (s).
    """

    direction: str
    duration_s: float
    f_low_hz: float = 200.0
    f_high_hz: float = 400.0
    constant_part_s: float = 0.25

    def __post_init__(self):
        check_label("direction", self.direction)
        if self.duration_s <= 0:
            raise ValueError(f"glide duration_s must be > 0, got {self.duration_s}")
        if not 0 < self.f_low_hz < self.f_high_hz:
            raise ValueError(f"need 0 < f_low_hz < f_high_hz, got {self.f_low_hz}, {self.f_high_hz}")

    @classmethod
    def from_config(cls, stimuli_cfg: dict, direction: str, speed: str) -> GlideSpec:
        """The glide of ``direction`` x ``speed`` as configured in ``config['stimuli']``."""
        g = stimuli_cfg["glide"]
        check_label("speed", speed)
        return cls(
            direction,
            float(g["duration_s"][speed]),
            float(g["f_low_hz"]),
            float(g["f_high_hz"]),
            float(g["constant_part_s"]),
        )

    @property
    def total_s(self) -> float:
        """Whole reference glide: constant part + glide + constant part (s)."""
        return 2 * self.constant_part_s + self.duration_s

    @property
    def onset_hz(self) -> float:
        return self.f_low_hz if self.direction == "rise" else self.f_high_hz

    @property
    def offset_hz(self) -> float:
        return self.f_high_hz if self.direction == "rise" else self.f_low_hz

    def f0_hz(self, time_s: np.ndarray) -> np.ndarray:
        """Instantaneous frequency (Hz) at ``time_s`` (s from the start of the first constant part).

        Outside ``[0, total_s]`` the constant onset/offset value is returned.
        """
        tau = np.clip((np.asarray(time_s, dtype=float) - self.constant_part_s) / self.duration_s, 0.0, 1.0)
        octaves = np.log2(self.f_high_hz / self.f_low_hz)
        if self.direction == "rise":
            return self.f_low_hz * 2.0 ** (octaves * tau)
        return self.f_high_hz * 2.0 ** (-octaves * tau)

    def phase_cycles(self, time_s: np.ndarray) -> np.ndarray:
        """ω(t): cycles elapsed since the start, the exact integral of :meth:`f0_hz` (phase-continuous)."""
        t = np.asarray(time_s, dtype=float)
        c, T = self.constant_part_s, self.duration_s
        octaves = np.log2(self.f_high_hz / self.f_low_hz)
        k = octaves * np.log(2.0) / T  # f(t) = f_on * exp(±k (t - c)) in the gliding part
        f_on, f_off = self.onset_hz, self.offset_hz
        sign = 1.0 if self.direction == "rise" else -1.0
        in_glide = f_on * np.expm1(sign * k * np.clip(t - c, 0.0, T)) / (sign * k)
        return f_on * np.minimum(t, c) + in_glide + f_off * np.clip(t - c - T, 0.0, None)


def triangle(phase_rad: np.ndarray) -> np.ndarray:
    """The 2π-periodic triangle wave with constant slope ±2/π, ``s(0) = 0``, peak 1 at π/2."""
    return 2.0 / np.pi * np.arcsin(np.sin(phase_rad))


def raised_cosine_fade(x: np.ndarray, ramp_samples: int) -> np.ndarray:
    """Apply a raised-cosine fade-in and fade-out of ``ramp_samples`` each (copy)."""
    y = np.array(x, dtype=float)
    n = min(int(ramp_samples), len(y) // 2)
    if n > 0:
        ramp = 0.5 - 0.5 * np.cos(np.pi * (np.arange(n) + 0.5) / n)
        y[:n] *= ramp
        y[-n:] *= ramp[::-1]
    return y


def zero_crossing_frequency(x: np.ndarray, sample_rate_hz: float) -> tuple[np.ndarray, np.ndarray]:
    """Instantaneous frequency of a periodic signal from its upward zero crossings.

    Crossing times are interpolated linearly between samples (exact for the triangle
    wave, which is linear through zero); each period's frequency is assigned to its
    midpoint.

    Returns
    -------
    time_s, frequency_hz : numpy.ndarray
    """
    x = np.asarray(x, dtype=float)
    i = np.flatnonzero((x[:-1] < 0) & (x[1:] >= 0))
    crossings = (i + x[i] / (x[i] - x[i + 1])) / sample_rate_hz
    return 0.5 * (crossings[1:] + crossings[:-1]), 1.0 / np.diff(crossings)


def n_samples(duration_s: float, sample_rate_hz: int) -> int:
    """Number of samples of a ``duration_s`` signal (rounded to the nearest sample)."""
    return int(round(duration_s * sample_rate_hz))


def reference_glide(spec: GlideSpec, sample_rate_hz: int, amplitude: float, ramp_s: float) -> np.ndarray:
    """Synthesise the reference glide's waveform (float, peak ``amplitude``).

    Parameters
    ----------
    spec : GlideSpec
    sample_rate_hz : int
    amplitude : float
        Peak amplitude, full scale = 1.
    ramp_s : float
        Raised-cosine fade at the very start and end (s).
    """
    t = np.arange(n_samples(spec.total_s, sample_rate_hz)) / sample_rate_hz
    wave = amplitude * triangle(2.0 * np.pi * spec.phase_cycles(t))
    return raised_cosine_fade(wave, n_samples(ramp_s, sample_rate_hz))


def beep(
    frequency_hz: float, beep_s: float, silence_s: float, sample_rate_hz: int, amplitude: float, ramp_s: float
) -> np.ndarray:
    """One countdown beep: a triangle tone of ``beep_s`` then ``silence_s`` of silence."""
    t = np.arange(n_samples(beep_s, sample_rate_hz)) / sample_rate_hz
    tone = raised_cosine_fade(amplitude * triangle(2.0 * np.pi * frequency_hz * t), n_samples(ramp_s, sample_rate_hz))
    return np.concatenate([tone, np.zeros(n_samples(silence_s, sample_rate_hz))])


def rosenberg_pulse_train(
    duration_s: float,
    f0_hz: float,
    sample_rate_hz: int,
    open_quotient: float,
    speed_quotient: float,
    vibrato_hz: float = 0.0,
    vibrato_cents: float = 0.0,
) -> np.ndarray:
    """Glottal flow of a Rosenberg (1971) pulse train, with optional sinusoidal vibrato.

    Each period: opening over a fraction ``open_quotient·sq/(1+sq)`` (half-cosine rise),
    closing over ``open_quotient/(1+sq)`` (quarter-cosine fall), closed for the rest.
    """
    n = n_samples(duration_s, sample_rate_hz)
    t = np.arange(n) / sample_rate_hz
    f = f0_hz * 2.0 ** (vibrato_cents / 1200.0 * np.sin(2.0 * np.pi * vibrato_hz * t))
    phase = np.cumsum(f) / sample_rate_hz % 1.0  # position within the period, 0..1
    t_open = open_quotient * speed_quotient / (1.0 + speed_quotient)
    t_close = open_quotient / (1.0 + speed_quotient)
    flow = np.zeros(n)
    rising = phase < t_open
    flow[rising] = 0.5 * (1.0 - np.cos(np.pi * phase[rising] / t_open))
    falling = (phase >= t_open) & (phase < t_open + t_close)
    flow[falling] = np.cos(0.5 * np.pi * (phase[falling] - t_open) / t_close)
    return flow


def formant_filter(source: np.ndarray, formants_hz, bandwidths_hz, sample_rate_hz: int) -> np.ndarray:
    """Cascade of second-order digital resonators (Klatt 1980), unity gain at 0 Hz."""
    from scipy import signal  # imported here: scipy.signal costs ~1 s, and most users of this module never filter

    y = np.asarray(source, dtype=float)
    for f, bw in zip(formants_hz, bandwidths_hz):
        r = np.exp(-np.pi * bw / sample_rate_hz)
        c2, c1 = -(r**2), 2.0 * r * np.cos(2.0 * np.pi * f / sample_rate_hz)
        y = signal.lfilter([1.0 - c1 - c2], [1.0, -c1, -c2], y)
    return y


def vowel_sample(
    vowel: str, cue_cfg: dict, sample_rate_hz: int, amplitude: float, project_dir: str | Path = "."
) -> np.ndarray:
    """The cue's vowel sample: the configured WAV, or a synthetic female vowel.

    A configured WAV (``cue.vowel_wav[vowel]``, relative to ``project_dir``) is mixed
    to mono, resampled to ``sample_rate_hz`` and cut (or zero-padded) to ``vowel_s``;
    otherwise a Rosenberg pulse train is filtered by the vowel's formants (config
    ``cue.vowel_synthesis``) and differentiated (lip radiation).
    """
    check_label("vowel", vowel)
    n = n_samples(float(cue_cfg["vowel_s"]), sample_rate_hz)
    wav = cue_cfg["vowel_wav"].get(vowel)
    if wav:
        from math import gcd

        import soundfile as sf
        from scipy import signal

        path = Path(project_dir) / wav
        try:
            data, rate = sf.read(path, always_2d=True)
        except Exception as exc:  # soundfile raises its own error types
            raise ValueError(
                f"cue vowel WAV {path} (config stimuli.cue.vowel_wav.{vowel}) cannot be read: {exc}"
            ) from exc
        x = data.mean(axis=1)
        if rate != sample_rate_hz:
            g = gcd(int(rate), int(sample_rate_hz))
            x = signal.resample_poly(x, sample_rate_hz // g, int(rate) // g)
        x = np.concatenate([x[:n], np.zeros(max(0, n - len(x)))])
    else:
        syn = cue_cfg["vowel_synthesis"]
        flow = rosenberg_pulse_train(
            n / sample_rate_hz,
            float(syn["f0_hz"]),
            sample_rate_hz,
            float(syn["open_quotient"]),
            float(syn["speed_quotient"]),
            float(syn["vibrato_hz"]),
            float(syn["vibrato_cents"]),
        )
        x = np.diff(formant_filter(flow, syn["formants_hz"][vowel], syn["bandwidths_hz"], sample_rate_hz), prepend=0.0)
    peak = np.max(np.abs(x))
    if peak == 0:
        raise ValueError(f"cue vowel [{vowel}] is silent; check stimuli.cue.vowel_wav.{vowel}")
    return raised_cosine_fade(amplitude * x / peak, n_samples(float(cue_cfg["ramp_s"]), sample_rate_hz))


def cue(vowel: str, direction: str, stimuli_cfg: dict, project_dir: str | Path = ".") -> np.ndarray:
    """The whole cue of a trial: vowel sample, then the countdown beeps at the glide's onset pitch."""
    fs, amp, c = int(stimuli_cfg["sample_rate_hz"]), float(stimuli_cfg["amplitude"]), stimuli_cfg["cue"]
    onset = GlideSpec.from_config(stimuli_cfg, direction, "fast").onset_hz
    one_beep = beep(onset, float(c["beep_s"]), float(c["beep_silence_s"]), fs, amp, float(c["ramp_s"]))
    return np.concatenate([vowel_sample(vowel, c, fs, amp, project_dir)] + [one_beep] * int(c["n_beeps"]))


def glide_file(direction: str, speed: str) -> str:
    """File name of a reference glide, relative to ``stimuli/``."""
    return f"glides/glide_{direction}_{speed}.wav"


def cue_file(vowel: str, direction: str) -> str:
    """File name of a cue, relative to ``stimuli/``."""
    return f"cues/cue_{vowel}_{direction}.wav"


def write_stimulus_set(stimuli_cfg: dict, stimuli_dir: str | Path, project_dir: str | Path = ".") -> pd.DataFrame:
    """Write every reference glide and cue under ``stimuli_dir``; return the manifest.

    Returns
    -------
    pandas.DataFrame
        The manifest, columns :data:`MANIFEST_COLUMNS` (one row per file; ``vowel``,
        ``direction``, ``speed``, ``offset_hz`` empty where they do not apply).
    """
    stimuli_dir = Path(stimuli_dir)
    fs = int(stimuli_cfg["sample_rate_hz"])
    rows = []
    for direction in DIRECTIONS:
        for speed in SPEEDS:
            spec = GlideSpec.from_config(stimuli_cfg, direction, speed)
            wave = reference_glide(spec, fs, float(stimuli_cfg["amplitude"]), float(stimuli_cfg["glide"]["ramp_s"]))
            rows.append(
                _write(
                    stimuli_dir,
                    glide_file(direction, speed),
                    wave,
                    fs,
                    "glide",
                    None,
                    direction,
                    speed,
                    spec.onset_hz,
                    spec.offset_hz,
                )
            )
    for vowel in VOWELS:
        for direction in DIRECTIONS:
            wave = cue(vowel, direction, stimuli_cfg, project_dir)
            onset = GlideSpec.from_config(stimuli_cfg, direction, "fast").onset_hz
            rows.append(
                _write(stimuli_dir, cue_file(vowel, direction), wave, fs, "cue", vowel, direction, None, onset, None)
            )
    return pd.DataFrame(rows, columns=list(MANIFEST_COLUMNS))


def _write(root, name, wave, fs, kind, vowel, direction, speed, onset, offset):
    import soundfile as sf

    path = Path(root) / name
    path.parent.mkdir(parents=True, exist_ok=True)
    sf.write(path, wave, fs, subtype="PCM_16")
    return (name, kind, vowel, direction, speed, len(wave) / fs, onset, offset)


def read_stimulus_set(manifest_path: str | Path) -> tuple[dict, dict, int]:
    """Read the stimuli listed in a manifest.

    Returns
    -------
    cues : dict
        ``(vowel, direction) -> waveform``.
    glides : dict
        ``(direction, speed) -> waveform``.
    sample_rate_hz : int
    """
    import soundfile as sf

    manifest_path = Path(manifest_path)
    manifest = pd.read_csv(manifest_path, keep_default_na=False)
    cues, glides, rates = {}, {}, set()
    for row in manifest.itertuples(index=False):
        wave, fs = sf.read(manifest_path.parent / row.file, dtype="float32")
        rates.add(fs)
        if row.kind == "cue":
            cues[(row.vowel, row.direction)] = wave
        else:
            glides[(row.direction, row.speed)] = wave
    if len(rates) != 1:
        raise ValueError(f"stimuli in {manifest_path} have mixed sample rates {sorted(rates)}; regenerate them")
    return cues, glides, rates.pop()
