"""The virtual subjects' pitch: how each one imitates a reference glide.

Everything here is in octaves above the glide's lower end, ``y = log2(f0 / f_low)``,
on a control grid of ``step`` seconds measured from the trial's glide onset (the time
axis of ``truth.csv`` and of the analysis).

An ordinary glide (kind ``glide``) is built in layers:

1. the *latent* pitch ``f~0`` (paper, "Simulation results"): the reference's movement
   from the onset to the offset pitch, started ``tracking_lag`` late, lasting
   ``T x duration_scale``, with an irregular pace (a monotone time warp), rounded
   corners, start/end pitch errors and a small overshoot at the end;
2. modal locking near F1 (paper, "Simulation results", "Discussion"): while ``f~0``
   passes through ``(F~ - size, F~)``, ``f0`` sits at ``F~``; the jump between the two
   is a smooth accelerated movement over a few tens of ms, not a step;
3. slow drift ("zig-zag"), vibrato and jitter on top.

Other kinds (the paper's failure patterns, "Data analysis") replace layer 1: ``octave``
(the glide an octave away from the guide), ``static`` (a held pitch), ``undulating``
(up and down without following), ``narrow`` (a movement under a quarter of the
octave), and ``short`` (an ordinary glide whose range falls short of ``f_A`` or
``f_B``, so it is not full).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field

import numpy as np

from ..dr import critical_frequencies
from ..stimuli.sounds import GlideSpec

#: Kinds of glide production. ``glide`` and ``short`` are a passing subject's.
KINDS: tuple[str, ...] = ("glide", "short", "octave", "static", "undulating", "narrow")
FAILURE_KINDS: tuple[str, ...] = ("octave", "static", "undulating", "narrow")


@dataclass(frozen=True)
class VirtualSubject:
    """Parameters drawn once per virtual subject.

    Attributes
    ----------
    profile : str
        Behaviour profile (a key of ``config['synthetic']['profiles']``).
    formants_hz, bandwidths_hz : dict
        ``vowel -> list`` of formant frequencies / bandwidths (Hz), F1 first.
    open_quotient, speed_quotient : float
        Rosenberg glottal pulse shape.
    vibrato_hz, vibrato_cents : float
        Vibrato rate (Hz) and extent (cents, peak).
    warp_bias : float
        The subject's shift of the warp coefficient ``b_2`` (a subject effect on DR).
    """

    profile: str
    formants_hz: dict = field(default_factory=dict)
    bandwidths_hz: dict = field(default_factory=dict)
    open_quotient: float = 0.6
    speed_quotient: float = 2.0
    vibrato_hz: float = 5.5
    vibrato_cents: float = 10.0
    warp_bias: float = 0.0

    def to_dict(self) -> dict:
        return asdict(self)


@dataclass
class TrialPitch:
    """The pitch of one synthetic trial on the control grid.

    Attributes
    ----------
    time_s : numpy.ndarray
        Control grid (s from the glide onset), ``0, step, 2 step, ...``.
    f0_hz : numpy.ndarray
        True f0 (Hz), NaN where the virtual subject is silent.
    amplitude : numpy.ndarray
        Linear amplitude envelope (0 where silent).
    info : dict
        Latent parameters of the trial (kind, lags, locking) for ``truth_trials.csv``.
    """

    time_s: np.ndarray
    f0_hz: np.ndarray
    amplitude: np.ndarray
    info: dict


def _uniform(rng: np.random.Generator, bounds) -> float:
    lo, hi = float(bounds[0]), float(bounds[1])
    return float(rng.uniform(lo, hi)) if hi > lo else lo


def _clipped_normal(rng: np.random.Generator, spec) -> float:
    """Draw from ``[mean, sd, min, max]``: a normal clipped to ``[min, max]``."""
    mean, sd, lo, hi = (float(v) for v in spec)
    return float(np.clip(rng.normal(mean, sd), lo, hi))


def draw_subject(rng: np.random.Generator, profile: str, cfg: dict) -> VirtualSubject:
    """Draw a virtual subject's vocal tract, source and vibrato.

    Parameters
    ----------
    rng : numpy.random.Generator
    profile : str
        Behaviour profile; must be a key of ``cfg['profiles']``.
    cfg : dict
        ``config['synthetic']``.
    """
    if profile not in cfg["profiles"]:
        raise ValueError(
            f"unknown synthetic profile {profile!r}; known: {', '.join(cfg['profiles'])} "
            f"(column 'synthetic' of the subjects sheet, or add it under synthetic.profiles in the config)"
        )
    vt = cfg["vocal_tract"]
    formants, bandwidths = {}, {}
    for vowel in ("a", "i"):
        mean = np.asarray(vt["formants_hz"][vowel], dtype=float)
        sd = np.asarray(vt["formant_sd_hz"][vowel], dtype=float)
        if mean.shape != sd.shape or len(vt["bandwidths_hz"]) < len(mean):
            raise ValueError(
                f"synthetic.vocal_tract: formants_hz.{vowel}, formant_sd_hz.{vowel} and bandwidths_hz "
                f"must list the same number of formants"
            )
        f = mean + sd * rng.standard_normal(len(mean))
        f[0] = np.clip(f[0], *vt["f1_range_hz"][vowel])
        formants[vowel] = [float(v) for v in np.sort(f)]
        bandwidths[vowel] = [float(b) for b in vt["bandwidths_hz"][: len(mean)]]
    voice = cfg["voice"]
    return VirtualSubject(
        profile=profile,
        formants_hz=formants,
        bandwidths_hz=bandwidths,
        open_quotient=_uniform(rng, cfg["source"]["open_quotient"]),
        speed_quotient=_uniform(rng, cfg["source"]["speed_quotient"]),
        vibrato_hz=_uniform(rng, voice["vibrato_hz"]),
        vibrato_cents=_uniform(rng, voice["vibrato_cents"]),
        warp_bias=float(rng.normal(0.0, voice["warp_subject_sd"])),
    )


def draw_kind(rng: np.random.Generator, profile: str, cfg: dict) -> str:
    """The kind of one production of a subject with ``profile`` (see :data:`KINDS`)."""
    prof = cfg["profiles"][profile]
    if rng.random() < float(prof["failure_fraction"]) and prof["failures"]:
        names = list(prof["failures"])
        weights = np.asarray([float(prof["failures"][n]) for n in names])
        return names[int(rng.choice(len(names), p=weights / weights.sum()))]
    return "short" if rng.random() < float(cfg["not_full_probability"]) else "glide"


def smooth_noise(rng: np.random.Generator, n: int, step_s: float, cutoff_hz: float) -> np.ndarray:
    """Unit-SD Gaussian noise low-passed by a Gaussian kernel (-3 dB near ``cutoff_hz``)."""
    sigma = 0.1325 / (cutoff_hz * step_s)  # Gaussian kernel SD in frames: |H| = 1/sqrt(2) at cutoff
    half = int(np.ceil(4 * sigma))
    white = rng.standard_normal(n + 2 * half)
    kernel = np.exp(-0.5 * (np.arange(-half, half + 1) / sigma) ** 2)
    out = np.convolve(white, kernel / np.sqrt(np.sum(kernel**2)), mode="valid")
    return out[:n]


def _gaussian_smooth(x: np.ndarray, sigma_frames: float) -> np.ndarray:
    """Smooth ``x`` by a Gaussian (edges extended by their values)."""
    if sigma_frames <= 0:
        return x.copy()
    half = int(np.ceil(4 * sigma_frames))
    kernel = np.exp(-0.5 * (np.arange(-half, half + 1) / sigma_frames) ** 2)
    padded = np.concatenate([np.full(half, x[0]), x, np.full(half, x[-1])])
    return np.convolve(padded, kernel / kernel.sum(), mode="valid")


def soft_limit(y: np.ndarray, lo: float, hi: float, knee: float) -> np.ndarray:
    """Limit ``y`` smoothly to ``(lo, hi)``: unchanged inside ``[lo + knee, hi - knee]``,
    saturating (tanh) within ``knee`` of either limit, never beyond it."""
    out = np.array(y, dtype=float)
    if knee <= 0:
        return np.clip(out, lo, hi)
    top, bottom = hi - knee, lo + knee
    over, under = out > top, out < bottom
    out[over] = top + knee * np.tanh((out[over] - top) / knee)
    out[under] = bottom - knee * np.tanh((bottom - out[under]) / knee)
    return out


def time_warp(u: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Monotone warp of ``[0, 1]`` onto itself, ``W(u) = u + sum_k b_k sin(k pi u) / (k pi)``.

    ``W'(u) = 1 + sum_k b_k cos(k pi u) > 0`` when ``sum |b_k| < 1``.
    """
    k = np.arange(1, len(b) + 1)
    return u + np.sum(b[None, :] * np.sin(np.pi * np.outer(u, k)) / (np.pi * k), axis=1)


def smoothstep(x: np.ndarray) -> np.ndarray:
    """``3x² - 2x³`` on ``[0, 1]`` (0 below, 1 above): a movement that accelerates then brakes."""
    x = np.clip(x, 0.0, 1.0)
    return x * x * (3.0 - 2.0 * x)


def modal_locking(
    t: np.ndarray, y: np.ndarray, rising: bool, y_lock: float, y_release: float, jump_s: float
) -> tuple[np.ndarray, float, float]:
    """Apply a modal-locking episode to a latent pitch ``y`` (octaves).

    While the latent pitch is between ``y_release`` (= ``F~ - size``) and ``y_lock``
    (= ``F~``), ``f0`` sits at ``F~``. Rising: ``f0`` follows ``f~0`` up to ``F~ - size``,
    then moves up to ``F~`` within ``jump_s`` (smoothstep), holds until ``f~0`` reaches
    ``F~``. Falling: follows down to ``F~``, holds while ``f~0`` falls to ``F~ - size``,
    then is released and moves down to ``f~0`` within ``jump_s``.

    Parameters
    ----------
    t : numpy.ndarray
        Control grid (s).
    y : numpy.ndarray
        Latent pitch (octaves), monotone where it passes the locking band.
    rising : bool
    y_lock, y_release : float
        ``log2(F~/f_low)`` and ``log2((F~ - size)/f_low)``, ``y_release < y_lock``.
    jump_s : float
        Duration of the fast movement (s).

    Returns
    -------
    (numpy.ndarray, float, float)
        The perturbed pitch, and the times (s) at which the latent pitch enters and
        leaves the locking band: rising, the jump starts at the first; falling, the
        release starts at the second (NaN, NaN if the latent pitch never passes the
        band: nothing changes).
    """
    out = y.copy()
    if rising:
        i1 = np.flatnonzero(y >= y_release)
        i2 = np.flatnonzero(y >= y_lock)
        if len(i1) == 0 or len(i2) == 0:
            return out, np.nan, np.nan
        a, b = i1[0], i2[0]  # a = 0: the latent pitch starts inside the band, locked from the start
        if b <= a:  # never inside the band
            return out, np.nan, np.nan
        seg = slice(a, b)
        out[seg] = y[seg] + (y_lock - y[seg]) * smoothstep((t[seg] - t[a]) / jump_s)
        return out, float(t[a]), float(t[b])
    i1 = np.flatnonzero(y <= y_lock)
    i2 = np.flatnonzero(y <= y_release)
    if len(i1) == 0 or len(i2) == 0:
        return out, np.nan, np.nan
    a, b = i1[0], i2[0]
    if b <= a:
        return out, np.nan, np.nan
    out[a:b] = y_lock
    rel = slice(b, len(y))
    out[rel] = y_lock + (y[rel] - y_lock) * smoothstep((t[rel] - t[b]) / jump_s)
    return out, float(t[a]), float(t[b])


def trial_pitch(
    rng: np.random.Generator, subject: VirtualSubject, vowel: str, spec: GlideSpec, kind: str, cfg: dict
) -> TrialPitch:
    """The true f0 and amplitude of one production.

    Parameters
    ----------
    rng : numpy.random.Generator
        The trial's own generator.
    subject : VirtualSubject
    vowel : str
        ``a`` or ``i`` (F1 of the subject's vowel places the locking).
    spec : GlideSpec
        The reference glide.
    kind : str
        One of :data:`KINDS`.
    cfg : dict
        ``config['synthetic']``.

    Returns
    -------
    TrialPitch
    """
    if kind not in KINDS:
        raise ValueError(f"unknown kind of glide {kind!r}; expected one of {', '.join(KINDS)}")
    voice, lock_cfg, fail = cfg["voice"], cfg["locking"], cfg["failures"]
    step = float(cfg["truth_step_s"])
    n = int(round((spec.total_s + float(cfg["truth_extent_s"])) / step)) + 1
    t = np.arange(n) * step
    c, T = spec.constant_part_s, spec.duration_s
    octave = np.log2(spec.f_high_hz / spec.f_low_hz)
    rising = spec.direction == "rise"
    y_on, y_off = (0.0, octave) if rising else (octave, 0.0)
    sign = 1.0 if rising else -1.0

    onset = _clipped_normal(rng, voice["onset_lag_s"])
    tail = _uniform(rng, voice["tail_s"])
    t_end = spec.total_s + tail
    lag = _clipped_normal(rng, voice["tracking_lag_s"])
    sd_s, lo_s, hi_s = (float(v) for v in voice["duration_scale"])
    scale = float(np.clip(rng.normal(1.0, sd_s), lo_s, hi_s))
    # the movement ends at least one corner width before the voice does
    scale = min(scale, (t_end - 2 * float(voice["corner_s"]) - c - lag) / T)
    e_sd, e_max = (float(v) for v in voice["end_error_cents"])
    e0, e1 = np.clip(rng.normal(0.0, e_sd, 2), -e_max, e_max) / 1200.0
    overshoot = _uniform(rng, voice["overshoot_cents"]) / 1200.0
    b = rng.normal(0.0, voice["warp_sd"])
    if len(b) > 1:
        b[1] += subject.warp_bias
    total = np.sum(np.abs(b))
    if total > float(voice["max_warp"]):
        b *= float(voice["max_warp"]) / total
    drift = smooth_noise(rng, n, step, float(voice["drift_cutoff_hz"])) * float(voice["drift_cents"]) / 1200.0
    jitter = rng.standard_normal(n) * float(voice["jitter_cents"]) / 1200.0
    vib_phase = rng.uniform(0, 2 * np.pi)
    level_db = rng.normal(0.0, voice["level_sd_db"])
    shimmer_db = smooth_noise(rng, n, step, float(voice["drift_cutoff_hz"])) * float(voice["shimmer_db"])
    info = {
        "kind": kind,
        "onset_lag_s": onset,
        "voice_end_s": t_end,
        "tracking_lag_s": lag,
        "duration_scale": scale,
        "locked": False,
        "F_tilde_hz": np.nan,
        "jump_size_hz": np.nan,
        "lock_start_s": np.nan,
        "lock_end_s": np.nan,
        "jump_s": np.nan,
    }

    # layer 1: the latent movement
    start, stop = y_on + e0, y_off + e1
    # the singer's range (the config's range_limit_hz)
    low_limit, high_limit = (float(np.log2(v / spec.f_low_hz)) for v in voice["range_limit_hz"])
    if kind == "short":  # the range falls short of f_A (low end) or f_B (high end): not full
        crit = critical_frequencies(spec.f_low_hz)
        f_A, f_B = np.log2(crit[0] / spec.f_low_hz), np.log2(crit[3] / spec.f_low_hz)
        short = _uniform(rng, cfg["short_octaves"])
        if rng.random() < 0.5:  # either end, equally likely: the high end
            high_limit = f_B - short
            start, stop = (start, high_limit) if rising else (high_limit, stop)
        else:
            low_limit = f_A + short
            start, stop = (low_limit, stop) if rising else (start, low_limit)
        info["short_octaves"] = short
    if kind == "narrow":  # the pitch hardly moves: the range stays under a quarter octave
        stop = start + sign * _uniform(rng, fail["narrow_octaves"])
        margin = float(fail["narrow_margin_octaves"])
        low_limit, high_limit = min(start, stop) - margin, max(start, stop) + margin
    u = np.clip((t - c - lag) / (T * scale), 0.0, 1.0)
    progress = _gaussian_smooth(time_warp(u, b), float(voice["corner_s"]) / step)
    latent = start + (stop - start) * progress
    if kind in ("glide", "short", "octave", "narrow"):
        x = (t - (c + lag + T * scale)) / float(voice["overshoot_decay_s"])
        bump = np.where(x > 0, np.clip(x, 0, None) * np.exp(1.0 - np.clip(x, 0, None)), 0.0)
        latent = latent + np.sign(stop - start) * overshoot * _gaussian_smooth(bump, float(voice["corner_s"]) / step)
    elif kind == "static":
        # held near the onset pitch, on the inner side of it (inside the octave)
        inward = min(abs(rng.normal(0.0, fail["static_offset_cents"])) / 1200.0, octave)
        latent = np.full(n, y_on + sign * inward)
    elif kind == "undulating":
        extent = _uniform(rng, fail["undulating_octaves"])
        rate = _uniform(rng, fail["undulating_hz"])
        centre = octave / 2 + rng.normal(0.0, fail["undulating_centre_cents"]) / 1200.0
        latent = centre + extent * np.sin(2 * np.pi * rate * (t - onset) + rng.uniform(0, 2 * np.pi))

    # layer 2: modal locking near F1 (only where the latent pitch passes F~ - size .. F~)
    pitch = latent
    if kind in ("glide", "short") and rng.random() < float(lock_cfg["probability"]):
        f1 = subject.formants_hz[vowel][0]
        f_tilde = f1 * 2.0 ** (rng.normal(0.0, lock_cfg["position_sd_cents"]) / 1200.0)
        size = _clipped_normal(rng, lock_cfg["size_hz"])
        jump = _uniform(rng, lock_cfg["jump_s"])
        y_lock = np.log2(f_tilde / spec.f_low_hz)
        y_rel = np.log2(max(f_tilde - size, 1.0) / spec.f_low_hz)
        perturbed, t_enter, t_leave = modal_locking(t, latent, rising, y_lock, y_rel, jump)
        if np.isfinite(t_enter) and onset < t_enter and t_leave + jump < t_end:
            pitch = perturbed
            info.update(
                locked=True,
                F_tilde_hz=f_tilde,
                jump_size_hz=size,
                lock_start_s=t_enter,
                lock_end_s=t_leave,
                jump_s=jump,
            )
        else:
            info.update(F_tilde_hz=f_tilde, jump_size_hz=size)

    # layer 3: drift, vibrato, jitter; then the singer's range (approached smoothly)
    # and, for the octave failure, the shift
    vibrato = subject.vibrato_cents / 1200.0 * np.sin(2 * np.pi * subject.vibrato_hz * t + vib_phase)
    knee = min(float(voice["range_knee_cents"]) / 1200.0, (high_limit - low_limit) / 4)
    y = soft_limit(pitch + drift + vibrato + jitter, low_limit, high_limit, knee)
    if kind == "octave":
        y = y + float(fail["octave_shift"])
    voiced = (t >= onset) & (t <= t_end)
    f0 = np.where(voiced, spec.f_low_hz * 2.0**y, np.nan)
    ramp_on = np.clip((t - onset) / float(voice["onset_ramp_s"]), 0.0, 1.0)
    ramp_off = np.clip((t_end - t) / float(voice["offset_ramp_s"]), 0.0, 1.0)
    envelope = 0.5 - 0.5 * np.cos(np.pi * np.minimum(ramp_on, ramp_off))
    amplitude = np.where(voiced, envelope * 10.0 ** ((level_db + shimmer_db) / 20.0), 0.0)
    return TrialPitch(time_s=t, f0_hz=f0, amplitude=amplitude, info=info)
