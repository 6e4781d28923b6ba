"""A virtual singer: the simulator's folds and tract under the auditory pitch controller.

Voice (drawn per singer, seeded; ``config['insilico']['voice']``): the length of the [i]
and [ɑ] area functions scaled so that F1 falls at a value drawn uniformly from
``f1_range_hz`` (F1 ∝ 1/length; each vowel its own draw), the subglottal pressure drawn
uniformly from ``p_sub_range_pa``; every other value as in the configured simulator
variant (``insilico.source``).

Intention: the synthetic cohort's performance model (:func:`modallock.synthetic.voice.trial_pitch`,
kind ``glide``: onset lag, irregular pace, rounded corners, end errors, drift, vibrato,
jitter, the singer's range) with its modal-locking layer switched off (probability 0):
whatever jumps comes from the physics.

Control: :class:`~.controller.AuditoryController`, every ``control_interval_s``; the
heard f0 is the cycle-by-cycle frequency of the glottal opening over the last
``heard_window_s``. The singer's feed-forward map is the simulation stage's calibration
of f̃0(P) for her source (the one that drives that source's glides, e.g.
``results/simulation/twomass/calibration.csv``, at the variant's p_sub): she does not know
her own voice exactly, and the feedback corrects what that costs.

Each trial is simulated from its voice onset to its end (``trial_pitch``'s voiced
span) after a pre-roll of ``simulator.settle_s`` at the first intended pitch, not written
out; the lip pressure is faded in and out by the performance model's amplitude envelope,
band-limited and resampled to the recording rate (polyphase FIR), placed at the trial's
glide onset of the session schedule; cues and pauses are silence plus the noise floor.
"""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass
from fractions import Fraction
from pathlib import Path

import numpy as np
import pandas as pd

from ..simulator.controls import PitchSchedule
from ..simulator.model import VowelModel, deep_merge, load_vowel, variant_config
from ..simulator.status import SimulationUnstable
from .controller import AuditoryController

#: Mixed into every seed so that the singers' draws differ from the synthetic cohort's.
SEED_SALT = 0x51A6
#: ``truth.csv``: ``f0_hz`` is the simulator's own f0 where the voice is voiced by the
#: paper's criterion (:func:`voiced_by_level`); ``cycle_f0_hz`` the cycle-by-cycle f0
#: wherever the folds complete a cycle; ``lip_level_db`` the clean lip signal's level and
#: ``opening_amplitude_mm`` the folds' half peak-to-peak opening, from which any other
#: convention of a voice's end can be computed.
TRUTH_COLUMNS = (
    "trial",
    "time_s",
    "intention_hz",
    "f_tilde_hz",
    "f0_hz",
    "cycle_f0_hz",
    "lip_level_db",
    "opening_amplitude_mm",
)
VOWELS = ("i", "a")


@dataclass(frozen=True)
class SingerVoice:
    """The drawn voice of one virtual singer (every value in ``subject.json``)."""

    seed: int
    f1_target_hz: dict
    length_scale: dict
    f1_hz: dict
    p_sub_pa: float


def draw_voice(seed: int, sim: dict, voice_cfg: dict) -> SingerVoice:
    """Draw the singer's tract lengths (F1 per vowel) and p_sub (generator ``[SEED_SALT, seed, 0]``)."""
    from ..simulator.tract import assemble, resonances

    rng = np.random.default_rng([SEED_SALT, int(seed), 0])
    theta, n_el, c = float(sim["tract"]["lip_resistance_theta"]), int(sim["n_elements"]), float(sim["sound_speed_m_s"])

    def f1_of(area):
        return float(resonances(assemble(area, n_el, c), theta, 1)[0][0])

    targets, scales, f1 = {}, {}, {}
    for vowel in VOWELS:
        lo, hi = voice_cfg["f1_range_hz"][vowel]
        targets[vowel] = float(rng.uniform(lo, hi))
        area = load_vowel(sim, vowel)
        scales[vowel] = f1_of(area) / targets[vowel]
        f1[vowel] = f1_of(area.scaled(scales[vowel]))
    p_sub = float(rng.uniform(*voice_cfg["p_sub_range_pa"]))
    return SingerVoice(seed=int(seed), f1_target_hz=targets, length_scale=scales, f1_hz=f1, p_sub_pa=p_sub)


def singer_models(sim: dict, voice: SingerVoice) -> dict[str, VowelModel]:
    """The singer's model per vowel (her p_sub, her tract lengths)."""
    s = deep_merge(sim, {"flow": {"subglottal_pressure_pa": voice.p_sub_pa}})
    return {v: VowelModel(s, v, area=load_vowel(s, v).scaled(voice.length_scale[v])) for v in VOWELS}


def running_cycles(opening: np.ndarray, dt: float, smooth_s: float) -> tuple[np.ndarray, np.ndarray]:
    """Cycle times (s) and frequencies (Hz) of the glottal opening: upward crossings of its
    centred running mean over ``smooth_s``, located by linear interpolation (as
    :func:`modallock.simulator.tracking.cycle_f0`, with the mean by cumulative sums and
    taken only where the window is whole, so that it is cheap on short windows)."""
    d = np.asarray(opening, float)
    n = max(1, int(round(smooth_s / dt)))
    if len(d) < n + 2:
        return np.array([]), np.array([])
    c = np.concatenate([[0.0], np.cumsum(d)])
    mean = (c[n:] - c[:-n]) / n  # mean of d[i : i + n], centred at i + (n - 1)/2
    lo = (n - 1) // 2
    y = d[lo : lo + len(mean)] - mean
    idx = np.flatnonzero((y[:-1] < 0) & (y[1:] >= 0))
    if len(idx) < 2:
        return np.array([]), np.array([])
    tz = (lo + idx + y[idx] / (y[idx] - y[idx + 1])) * dt
    return 0.5 * (tz[1:] + tz[:-1]), 1.0 / np.diff(tz)


def heard_f0(opening: np.ndarray, dt: float, min_amplitude_m: float, smooth_s: float) -> float:
    """The f0 (Hz) she hears at the end of ``opening``: its latest cycle frequency; NaN
    when the folds do not oscillate (half peak-to-peak below ``min_amplitude_m``)."""
    if 0.5 * (opening.max() - opening.min()) < min_amplitude_m:
        return np.nan
    _, fc = running_cycles(opening, dt, smooth_s)
    return float(fc[-1]) if len(fc) else np.nan


def cycle_truth(opening: np.ndarray, dt: float, grid_s: np.ndarray, window_s: float) -> tuple[np.ndarray, np.ndarray]:
    """The simulator's own cycle-by-cycle f0 (Hz) at ``grid_s`` (s from the run's start) and
    the folds' half peak-to-peak opening (m) over ``window_s`` around each time.

    The f0 is interpolated between cycles, NaN where no cycle of the opening (about its
    running mean over ``window_s``) lies within two periods of the time; the amplitude is
    returned beside it and not judged here.
    """
    tc, fc = running_cycles(opening, dt, window_s)
    half = max(1, int(round(window_s / dt / 2)))
    idx = np.clip(np.round(grid_s / dt).astype(int), 0, len(opening) - 1)
    amp = (
        np.array([0.5 * np.ptp(opening[max(0, i - half) : i + half + 1]) for i in idx])
        if len(opening)
        else np.full(len(grid_s), np.nan)
    )
    out = np.full(len(grid_s), np.nan)
    if len(tc) < 2:
        return out, amp
    f = np.interp(grid_s, tc, fc)
    j = np.clip(np.searchsorted(tc, grid_s), 1, len(tc) - 1)
    gap = np.minimum(np.abs(grid_s - tc[j - 1]), np.abs(grid_s - tc[j]))
    ok = (gap <= 2.0 / np.maximum(f, 1.0)) & (grid_s >= tc[0]) & (grid_s <= tc[-1])
    out[ok] = f[ok]
    return out, amp


def lip_level_db(lip: np.ndarray, dt: float, grid_s: np.ndarray, window_s: float) -> np.ndarray:
    """AC level (dB) of the lip signal over ``window_s`` centred at each ``grid_s`` (s from
    the run's start), re its loudest such window over the whole run.

    AC: the standard deviation in the window, because the lip pressure also carries the
    mean flow's slow part, which is not voice (Praat's silence test likewise takes each
    frame's peak about its local mean). ``-inf`` where the window is silent.
    """
    x = np.asarray(lip, float)
    n = max(2, int(round(window_s / dt)))
    if len(x) < n:
        return np.full(len(grid_s), -np.inf)
    c1 = np.concatenate([[0.0], np.cumsum(x)])
    c2 = np.concatenate([[0.0], np.cumsum(x * x)])
    mean = (c1[n:] - c1[:-n]) / n
    var = np.maximum((c2[n:] - c2[:-n]) / n - mean * mean, 0.0)  # window x[i : i + n]
    loudest = float(var.max())
    start = np.clip(np.round(grid_s / dt).astype(int) - n // 2, 0, len(var) - 1)
    with np.errstate(divide="ignore"):
        return 10.0 * np.log10(var[start] / loudest) if loudest > 0 else np.full(len(grid_s), -np.inf)


def voiced_by_level(level_db: np.ndarray, silence_threshold: float) -> np.ndarray:
    """The paper's criterion of a voiced frame on the clean signal: its level no more than
    ``20 log10(silence_threshold)`` dB below the loudest (Praat's silence threshold, the
    paper's setting 0.03: −30.5 dB)."""
    return np.asarray(level_db, float) >= 20.0 * np.log10(float(silence_threshold))


@dataclass
class TrialRun:
    """One simulated trial: the lip pressure from its voice onset and its truth on the 5 ms grid."""

    start_s: float  # voice onset, s from the glide onset
    lip_pressure_pa: np.ndarray
    sample_rate_hz: float
    truth: pd.DataFrame
    unstable: str = ""


def perform_trial(
    model: VowelModel,
    sim: dict,
    ctrl: AuditoryController,
    pitch,
    trial: int,
    heard_cfg: dict,
    truth_cfg: dict,
    counter_pressure: bool = True,
) -> TrialRun:
    """Simulate one trial of ``pitch`` (a :class:`~modallock.synthetic.voice.TrialPitch`)
    under ``ctrl``; see the module docstring.

    ``heard_cfg`` (``insilico.heard``) is what she hears (unread at g = 0, where she does
    not listen); ``truth_cfg`` (``cycle_window_s``, ``level_window_s``, ``silence_threshold``)
    where the truth's voice is voiced: a cycle of the folds and the recorded signal's level
    within the paper's silence threshold of its loudest.

    The run goes in control intervals, the state carried from one to the next
    (:meth:`VowelModel.start`, advanced one interval at a time). A run that leaves the simulator's physical range
    (:class:`SimulationUnstable`) leaves the rest of the trial silent; ``unstable`` says why.
    """
    dt = model.dt
    n_c = int(round(ctrl.interval_s / dt))
    if abs(n_c * dt - ctrl.interval_s) > 1e-9 * ctrl.interval_s:
        raise ValueError(
            f"insilico.control_interval_s = {ctrl.interval_s} s is not a whole number of simulator.dt_s = {dt} s"
        )
    voiced = np.flatnonzero(np.isfinite(pitch.f0_hz))
    ja, jb = int(voiced[0]), int(voiced[-1])
    t0, t1 = float(pitch.time_s[ja]), float(pitch.time_s[jb])
    n_int = int(np.ceil((t1 - t0) / ctrl.interval_s - 1e-9))
    n_steps = n_int * n_c
    t_steps = t0 + dt * np.arange(n_steps + 1)
    log_int = np.interp(t_steps, pitch.time_s[ja : jb + 1], np.log(pitch.f0_hz[ja : jb + 1]))
    intention = np.exp(log_int)
    ctrl.reset()
    # pre-roll at the first intended pitch (feed-forward), discarded
    n_settle = int(round(float(sim["settle_s"]) / dt))
    p_first = float(ctrl.p_of(intention[0]))
    opening = np.zeros(n_steps)
    lip = np.zeros(n_steps)
    p_applied = np.zeros(n_steps)
    unstable = ""
    # at g = 0 she does not listen (the correction stays 0 whatever she hears)
    listening = ctrl.gain_per_s > 0
    if listening:
        hw = max(2, int(round(float(heard_cfg["window_s"]) / dt)))
        min_amp = float(heard_cfg["min_amplitude_mm"]) * 1e-3
        smooth = float(heard_cfg["smooth_s"])
    run = model.start(feedback=counter_pressure)
    try:
        opening_tail = run.advance(np.full(n_settle + 1, p_first))[:, 0]
        p_prev = p_first
        for k in range(n_int):
            sl = slice(k * n_c, (k + 1) * n_c)
            p_seg = ctrl.p_of(intention[k * n_c + 1 : (k + 1) * n_c + 1])
            out = run.advance(np.concatenate([[p_prev], p_seg]))
            opening[sl], lip[sl], p_applied[sl] = out[:, 0], out[:, 2], p_seg
            p_prev = float(p_seg[-1])
            if not listening:
                ctrl.update(intention[(k + 1) * n_c], np.nan)
                continue
            start = max(0, (k + 1) * n_c - hw)
            heard = opening[start : (k + 1) * n_c]
            if len(heard) < hw:  # the first intervals: the pre-roll's end is heard too
                heard = np.concatenate([opening_tail[len(heard) - hw :], heard])
            ctrl.update(intention[(k + 1) * n_c], heard_f0(heard, dt, min_amp, smooth))
    except SimulationUnstable as exc:  # the rest of the trial is silent; said in subject.json and the log
        unstable = str(exc)
    # truth on the 5 ms grid from the glide onset
    grid = pitch.time_s
    rel = grid - t0
    inside = (rel >= 0) & (rel <= n_steps * dt) & np.isfinite(pitch.f0_hz)
    f_tilde = np.full(len(grid), np.nan)
    f0 = np.full(len(grid), np.nan)
    sched: PitchSchedule = ctrl.schedule
    idx = np.clip(np.round(rel[inside] / dt).astype(int) - 1, 0, n_steps - 1)
    f_tilde[inside] = sched.f_tilde_of(np.where(p_applied[idx] > 0, p_applied[idx], p_first))
    cycle_f0 = np.full(len(grid), np.nan)
    amplitude = np.full(len(grid), np.nan)
    level = np.full(len(grid), np.nan)
    cycle_f0[inside], amplitude_m = cycle_truth(opening, dt, rel[inside], float(truth_cfg["cycle_window_s"]))
    amplitude[inside] = 1e3 * amplitude_m
    if unstable:
        bad = p_applied[idx] == 0
        f_tilde[np.flatnonzero(inside)[bad]] = np.nan
    # the performance model's envelope fades the sound in and out: the recorded signal
    env = np.interp(t_steps[1:], grid, pitch.amplitude)
    sound = lip * env
    level[inside] = lip_level_db(sound, dt, rel[inside], float(truth_cfg["level_window_s"]))
    voiced = inside & np.isfinite(cycle_f0) & voiced_by_level(level, float(truth_cfg["silence_threshold"]))
    f0[voiced] = cycle_f0[voiced]
    truth = pd.DataFrame(
        {
            "trial": int(trial),
            "time_s": np.round(grid, 9),
            "intention_hz": pitch.f0_hz,
            "f_tilde_hz": f_tilde,
            "f0_hz": f0,
            "cycle_f0_hz": cycle_f0,
            "lip_level_db": np.where(np.isneginf(level), -999.0, level),
            "opening_amplitude_mm": amplitude,
        },
        columns=list(TRUTH_COLUMNS),
    )
    return TrialRun(start_s=t0, lip_pressure_pa=sound, sample_rate_hz=1.0 / dt, truth=truth, unstable=unstable)


def resample(x: np.ndarray, fs_in: float, fs_out: int) -> np.ndarray:
    """Band-limit and resample (polyphase FIR, scipy's Kaiser anti-alias filter)."""
    from scipy.signal import resample_poly

    ratio = Fraction(int(fs_out), int(round(fs_in))).limit_denominator(1000)
    return resample_poly(x, ratio.numerator, ratio.denominator)


def intention_config(synthetic_cfg: dict) -> dict:
    """The synthetic cohort's performance model without its jump model (locking probability 0)."""
    return deep_merge(synthetic_cfg, {"locking": {"probability": 0.0}})


def sing_session(
    trial_list: pd.DataFrame, seed: int, gain_per_s: float, config: dict, calibration: pd.DataFrame, log=None
) -> dict:
    """One virtual singer's whole session at feedback gain ``gain_per_s`` (in memory).

    Parameters
    ----------
    trial_list : pandas.DataFrame
        ``trial, block, vowel, direction, speed``.
    seed : int
        The singer's seed: her voice and her intentions do not depend on the gain.
    gain_per_s : float
        g (1/s).
    config : dict
        The project config (``stimuli``, ``session``, ``synthetic``, ``simulator``, ``insilico``).
    calibration : pandas.DataFrame
        The simulation stage's f̃0(P) calibration (``direction, p, f_tilde_hz``).

    Returns
    -------
    dict
        ``audio`` (int16), ``sample_rate_hz``, ``trials`` (the schedule), ``truth``, ``subject`` (dict).
    """
    from ..simulator.glides import schedule_from
    from ..stimuli.session import schedule, schedule_samples
    from ..stimuli.sounds import GlideSpec
    from ..synthetic.cohort import check_config as check_synthetic
    from ..synthetic.cohort import finish_session_audio
    from ..synthetic.voice import draw_subject, trial_pitch

    ins = config["insilico"]
    truth_cfg = {**ins["truth"], "silence_threshold": config["analysis"]["pitch"]["silence_threshold"]}
    if gain_per_s > 0 and "heard" not in ins:
        raise KeyError(f"insilico.heard is missing: a singer at g = {gain_per_s:g}/s listens; add it to the config")
    sim = variant_config(config["simulator"], ins["source"])
    syn = intention_config(config["synthetic"])
    check_synthetic(syn)
    voice = draw_voice(seed, sim, ins["voice"])
    performer = draw_subject(np.random.default_rng([SEED_SALT, int(seed), 1]), "pass", syn)
    models = singer_models(sim, voice)
    rec = ins["recording"]
    fs = int(rec["sample_rate_hz"])
    trials = schedule(trial_list, config["stimuli"], config["session"])
    stim_fs = int(config["stimuli"]["sample_rate_hz"])
    n_total = int(
        round(schedule_samples(trial_list, config["stimuli"], config["session"]).attrs["n_samples"] * fs / stim_fs)
    )
    audio = np.zeros(n_total)
    truths, unstable = [], []
    for row in trials.itertuples(index=False):
        rng = np.random.default_rng([SEED_SALT, int(seed), 2, int(row.trial)])
        spec = GlideSpec.from_config(config["stimuli"], row.direction, row.speed)
        pitch = trial_pitch(rng, performer, row.vowel, spec, "glide", syn)
        ctrl = AuditoryController(
            schedule_from(calibration, row.direction),
            float(gain_per_s),
            float(ins["delay_s"]),
            float(ins["control_interval_s"]),
            float(ins["max_correction_cents"]),
        )
        run = perform_trial(
            models[row.vowel],
            sim,
            ctrl,
            pitch,
            int(row.trial),
            ins.get("heard"),
            truth_cfg,
            bool(ins["counter_pressure"]),
        )
        if run.unstable:
            unstable.append({"trial": int(row.trial), "message": run.unstable})
            if log:
                log.warning("trial %d: %s (the rest of the trial is silent)", row.trial, run.unstable)
        x = resample(run.lip_pressure_pa, run.sample_rate_hz, fs)
        start = int(round((float(row.glide_onset_s) + run.start_s) * fs))
        if start < 0 or start + len(x) > n_total:
            raise ValueError(
                f"trial {row.trial}: the voice runs outside the session; lengthen "
                f"session.inter_trial_pause_s or shorten synthetic.voice.tail_s"
            )
        audio[start : start + len(x)] += x
        truths.append(run.truth)
    pcm = finish_session_audio(
        audio, rec["peak_amplitude"], rec["noise_floor_dbfs"], np.random.default_rng([SEED_SALT, int(seed), 3])
    )
    subject = {
        "seed": int(seed),
        "gain_per_s": float(gain_per_s),
        "delay_s": float(ins["delay_s"]),
        "control_interval_s": float(ins["control_interval_s"]),
        "source": ins["source"],
        "counter_pressure": bool(ins["counter_pressure"]),
        "sample_rate_hz": fs,
        "voice": asdict(voice),
        "performance": performer.to_dict(),
        "unstable_trials": unstable,
    }
    return {
        "audio": pcm,
        "sample_rate_hz": fs,
        "trials": trials,
        "truth": pd.concat(truths, ignore_index=True),
        "subject": subject,
    }


def write_singer(
    folder, trial_list_csv, seed: int, gain_per_s: float, config: dict, calibration_csv, log=None
) -> dict[str, Path]:
    """Sing a session and write ``session.wav``, ``trials.csv``, ``truth.csv``, ``subject.json`` into ``folder``."""
    import soundfile as sf

    session = sing_session(pd.read_csv(trial_list_csv), seed, gain_per_s, config, pd.read_csv(calibration_csv), log)
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    paths = {n: folder / n for n in ("session.wav", "trials.csv", "truth.csv", "subject.json")}
    sf.write(paths["session.wav"], session["audio"], session["sample_rate_hz"], subtype="PCM_16", format="WAV")
    session["trials"].to_csv(paths["trials.csv"], index=False)
    session["truth"].to_csv(paths["truth.csv"], index=False, float_format="%.6f", na_rep="")
    paths["subject.json"].write_text(json.dumps(session["subject"], indent=2, sort_keys=True) + "\n")
    return paths
