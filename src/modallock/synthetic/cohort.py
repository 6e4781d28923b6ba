"""A virtual subject's whole session, written in the recordings contract.

:func:`synthesize_subject` makes the session audio and its tables in memory;
:func:`write_subject` writes them into a folder:

``session.wav``
    Mono 16-bit PCM at ``config['synthetic']['sample_rate_hz']``: silence (a noise floor)
    during cues and pauses, the voice during each glide window.
``trials.csv``
    ``trial, vowel, direction, speed, glide_onset_s``: exactly
    :func:`modallock.stimuli.session.schedule` (the recordings contract).
``truth.csv``
    ``trial, time_s, f0_hz``: the true f0 (Hz) every ``truth_step_s`` from each trial's
    glide onset (s) to the reference glide's end + ``truth_extent_s``; empty where the
    virtual subject is silent.
``truth_trials.csv``
    One row per trial with the latent parameters: ``kind`` (see
    :data:`modallock.synthetic.voice.KINDS`), lags, and the modal-locking episode
    (``locked, F_tilde_hz, jump_size_hz, lock_start_s, lock_end_s, jump_s``).
``subject.json``
    The subject's drawn parameters (profile, formants, source, vibrato, seed).

Randomness: one generator for the subject (``[SEED_SALT, seed, 0]``), one per trial for
its pitch (``[SEED_SALT, seed, 1, trial]``) and one for its audio noise and phase
(``[SEED_SALT, seed, 3, trial]``), one for the session's noise floor
(``[SEED_SALT, seed, 2]``): a trial's production does not depend on the others, the
pitch does not depend on the audio settings, and two runs give byte-identical files.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd
import soundfile as sf
from scipy.signal import lfilter

from ..stimuli.session import schedule, schedule_samples
from ..stimuli.sounds import GlideSpec
from .source_filter import source_coefficients, synthesize_voice
from .voice import VirtualSubject, draw_kind, draw_subject, trial_pitch

#: Mixed into every seed so that the cohort's draws differ from the trial list's.
SEED_SALT = 0x5E7A
#: Lowest f0 the source coefficients are prepared for (Hz): below the octave failure's 100 Hz.
_LOWEST_F0_HZ = 50.0
#: Aspiration noise is white noise through ``1 - BREATH_PREEMPHASIS z^-1`` (a gentle high-pass).
BREATH_PREEMPHASIS = 0.9
#: Harmonics stay below this fraction of the sample rate (under Nyquist, whatever the config).
MAX_CUTOFF_FRACTION = 0.49
TRUTH_COLUMNS = ("trial", "time_s", "f0_hz")


@dataclass
class SyntheticSession:
    """A virtual subject's session in memory (see the module docstring for the tables)."""

    audio: np.ndarray  # int16
    sample_rate_hz: int
    trials: pd.DataFrame
    truth: pd.DataFrame
    truth_trials: pd.DataFrame
    subject: VirtualSubject
    seed: int


#: Keys of ``config['synthetic']`` holding ``[min, max]`` pairs and ``[mean, sd, min, max]`` draws.
_PAIRS = (
    "source.open_quotient",
    "source.speed_quotient",
    "voice.tail_s",
    "voice.end_error_cents",
    "voice.overshoot_cents",
    "voice.vibrato_hz",
    "voice.vibrato_cents",
    "locking.jump_s",
    "short_octaves",
    "failures.undulating_octaves",
    "failures.undulating_hz",
    "failures.narrow_octaves",
    "vocal_tract.f1_range_hz.a",
    "vocal_tract.f1_range_hz.i",
    "voice.range_limit_hz",
)
_QUADS = ("voice.onset_lag_s", "voice.tracking_lag_s", "locking.size_hz")


def check_config(cfg: dict) -> None:
    """Check what the schema cannot: ordered ranges, matching lists, the step in samples.

    Raises
    ------
    ValueError
        Naming the key of ``config['synthetic']`` and the fix.
    """

    def get(key):
        value = cfg
        for part in key.split("."):
            value = value[part]
        return value

    for key in _PAIRS:
        lo, hi = get(key)
        if lo > hi:
            raise ValueError(f"synthetic.{key} = [{lo}, {hi}] must be [min, max] with min <= max")
    for key in _QUADS:
        mean, sd, lo, hi = get(key)
        if not lo <= mean <= hi or sd < 0:
            raise ValueError(f"synthetic.{key} = {get(key)} must be [mean, sd, min, max] with min <= mean <= max")
    sd, lo, hi = cfg["voice"]["duration_scale"]
    if not lo <= 1.0 <= hi:
        raise ValueError(
            f"synthetic.voice.duration_scale = {cfg['voice']['duration_scale']} must be [sd, min, max] "
            f"with min <= 1 <= max"
        )
    if cfg["voice"]["tail_s"][1] >= cfg["truth_extent_s"]:
        raise ValueError("synthetic.voice.tail_s must end before synthetic.truth_extent_s; raise truth_extent_s")
    vt = cfg["vocal_tract"]
    for vowel in ("a", "i"):
        n = len(vt["formants_hz"][vowel])
        if len(vt["formant_sd_hz"][vowel]) != n or len(vt["bandwidths_hz"]) < n:
            raise ValueError(
                f"synthetic.vocal_tract: formants_hz.{vowel} lists {n} formants; formant_sd_hz.{vowel} "
                f"must list as many and bandwidths_hz at least as many"
            )
    _step_samples(cfg)


def _step_samples(cfg: dict) -> int:
    fs = int(cfg["sample_rate_hz"])
    step = float(cfg["truth_step_s"])
    L = int(round(step * fs))
    if L < 1 or abs(L - step * fs) > 1e-9 * fs:
        raise ValueError(
            f"synthetic.truth_step_s = {step} s is not a whole number of samples at "
            f"synthetic.sample_rate_hz = {fs}; choose e.g. {max(L, 1) / fs:g} s"
        )
    return L


def subject_pitch(trial_list: pd.DataFrame, profile: str, seed: int, config: dict):
    """The virtual subject and the true pitch of every trial, without audio (fast).

    Parameters
    ----------
    trial_list, profile, seed, config
        As for :func:`synthesize_subject`.

    Returns
    -------
    (VirtualSubject, list of TrialPitch)
        One :class:`~modallock.synthetic.voice.TrialPitch` per row of ``trial_list``;
        ``info`` of each also holds ``trial, vowel, direction, speed``.
    """
    cfg = config["synthetic"]
    check_config(cfg)
    subject = draw_subject(np.random.default_rng([SEED_SALT, int(seed), 0]), profile, cfg)
    pitches = []
    for row in trial_list.itertuples(index=False):
        rng = np.random.default_rng([SEED_SALT, int(seed), 1, int(row.trial)])
        spec = GlideSpec.from_config(config["stimuli"], row.direction, row.speed)
        kind = draw_kind(rng, profile, cfg)
        pitch = trial_pitch(rng, subject, row.vowel, spec, kind, cfg)
        pitch.info = {
            "trial": int(row.trial),
            "vowel": row.vowel,
            "direction": row.direction,
            "speed": row.speed,
            **pitch.info,
        }
        pitches.append(pitch)
    return subject, pitches


def truth_table(pitches) -> pd.DataFrame:
    """``truth.csv`` of a list of :class:`~modallock.synthetic.voice.TrialPitch`."""
    return pd.concat(
        [pd.DataFrame({"trial": p.info["trial"], "time_s": np.round(p.time_s, 9), "f0_hz": p.f0_hz}) for p in pitches],
        ignore_index=True,
    )


def synthesize_subject(trial_list: pd.DataFrame, profile: str, seed: int, config: dict) -> SyntheticSession:
    """Synthesise one virtual subject's session.

    Parameters
    ----------
    trial_list : pandas.DataFrame
        The subject's trial list (``trial, block, vowel, direction, speed``).
    profile : str
        Behaviour profile (``pass``, ``octave``, ``static``, ``undulating``, ``narrow``
        or any other key of ``config['synthetic']['profiles']``).
    seed : int
        The subject's seed (``subject_seed_of`` in the workflow).
    config : dict
        The project config (uses ``stimuli``, ``session`` and ``synthetic``).

    Returns
    -------
    SyntheticSession
    """
    cfg = config["synthetic"]
    subject, pitches = subject_pitch(trial_list, profile, seed, config)
    fs = int(cfg["sample_rate_hz"])
    L = _step_samples(cfg)
    step = float(cfg["truth_step_s"])
    trials = schedule(trial_list, config["stimuli"], config["session"])
    stim_fs = int(config["stimuli"]["sample_rate_hz"])
    n_total = int(
        round(schedule_samples(trial_list, config["stimuli"], config["session"]).attrs["n_samples"] * fs / stim_fs)
    )
    cutoff = min(float(cfg["source"]["harmonic_cutoff_hz"]), MAX_CUTOFF_FRACTION * fs)
    coeffs = source_coefficients(int(cutoff // _LOWEST_F0_HZ) + 1, subject.open_quotient, subject.speed_quotient)
    breath_gain = 10.0 ** (float(cfg["aspiration_db"]) / 20.0)
    audio = np.zeros(n_total)
    for row, pitch in zip(trials.itertuples(index=False), pitches):
        rng = np.random.default_rng([SEED_SALT, int(seed), 3, int(row.trial)])  # audio-only draws
        voiced = np.flatnonzero(np.isfinite(pitch.f0_hz))
        ja, jb = int(voiced[0]), int(voiced[-1])
        x0 = (float(row.glide_onset_s) + ja * step) * fs  # position of the first voiced control point
        n_first = int(np.ceil(x0 - 1e-6))
        offset = min(max(n_first - x0, 0.0), 1.0 - 1e-9)
        voice = synthesize_voice(
            pitch.f0_hz[ja : jb + 1],
            pitch.amplitude[ja : jb + 1],
            L,
            offset,
            fs,
            coeffs,
            subject.formants_hz[row.vowel],
            subject.bandwidths_hz[row.vowel],
            cutoff,
            phase0=float(rng.uniform(0, 2 * np.pi)),
        )
        if n_first < 0 or n_first + len(voice) > n_total:
            raise ValueError(
                f"trial {row.trial}: the voice ({n_first / fs:.3f}-{(n_first + len(voice)) / fs:.3f} s) runs "
                f"outside the session; lengthen session.inter_trial_pause_s or shorten synthetic.voice.tail_s"
            )
        # aspiration: high-passed noise following the voice's envelope, breath_gain below its level
        envelope = np.repeat(pitch.amplitude[ja:jb], L)
        breath = lfilter([1.0, -BREATH_PREEMPHASIS], [1.0], rng.standard_normal(len(voice)))
        level = np.sqrt(np.mean(voice**2) / max(np.mean(envelope**2), 1e-24))
        audio[n_first : n_first + len(voice)] += voice + breath_gain * level * envelope * breath / np.std(breath)
    pcm = finish_session_audio(
        audio, cfg["peak_amplitude"], cfg["noise_floor_dbfs"], np.random.default_rng([SEED_SALT, int(seed), 2])
    )
    return SyntheticSession(
        audio=pcm,
        sample_rate_hz=fs,
        trials=trials,
        truth=truth_table(pitches),
        truth_trials=pd.DataFrame([p.info for p in pitches]),
        subject=subject,
        seed=int(seed),
    )


def finish_session_audio(
    audio: np.ndarray, peak_amplitude: float, noise_floor_dbfs: float, floor_rng: np.random.Generator
) -> np.ndarray:
    """A session's voices as 16-bit PCM: scaled to ``peak_amplitude`` (full scale = 1), plus a
    white noise floor at ``noise_floor_dbfs`` (dB re full scale) from ``floor_rng``.

    ``audio`` (float, full scale = 1) is scaled in place. Shared by the synthetic cohort and the
    in-silico singers, so that both recordings reach the analysis alike.
    """
    peak = np.max(np.abs(audio))
    if peak > 0:
        audio *= float(peak_amplitude) / peak
    audio += 10.0 ** (float(noise_floor_dbfs) / 20.0) * floor_rng.standard_normal(len(audio))
    return np.clip(np.round(audio * 32767.0), -32768, 32767).astype(np.int16)


def write_session(folder: str | Path, session: SyntheticSession) -> dict[str, Path]:
    """Write a :class:`SyntheticSession` into ``folder`` (created); return the paths by name."""
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    paths = {
        name: folder / name for name in ("session.wav", "trials.csv", "truth.csv", "truth_trials.csv", "subject.json")
    }
    sf.write(paths["session.wav"], session.audio, session.sample_rate_hz, subtype="PCM_16", format="WAV")
    session.trials.to_csv(paths["trials.csv"], index=False)
    session.truth.to_csv(paths["truth.csv"], index=False, float_format="%.6f", na_rep="")
    session.truth_trials.to_csv(paths["truth_trials.csv"], index=False, float_format="%.6f", na_rep="")
    meta = {"seed": session.seed, "sample_rate_hz": session.sample_rate_hz, **session.subject.to_dict()}
    paths["subject.json"].write_text(json.dumps(meta, indent=2, sort_keys=True) + "\n")
    return paths


def write_subject(
    folder: str | Path, trial_list: pd.DataFrame | str | Path, profile: str, seed: int, config: dict
) -> dict[str, Path]:
    """Synthesise a virtual subject and write it into ``folder`` (recordings contract + truth).

    Parameters
    ----------
    folder : path
        Output folder (created), e.g. ``results/synthetic/recordings/syn01``.
    trial_list : pandas.DataFrame or path
        The subject's trial list (``trial, block, vowel, direction, speed``) or its CSV.
    profile : str
        Behaviour profile (a key of ``config['synthetic']['profiles']``).
    seed : int
        The subject's seed.
    config : dict
        The project config.

    Returns
    -------
    dict
        ``file name -> path`` of ``session.wav``, ``trials.csv``, ``truth.csv``,
        ``truth_trials.csv``, ``subject.json``.
    """
    if not isinstance(trial_list, pd.DataFrame):
        trial_list = pd.read_csv(trial_list)
    return write_session(folder, synthesize_subject(trial_list, profile, seed, config))
