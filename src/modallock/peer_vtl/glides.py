"""A run of VocalTractLab: the commanded F0, the synthesis and Praat's f0 of the sound.

A *run* commands F0 (the glottis model's control parameter, its target frequency, the
analogue of the paper's ``f̃0``) from ``f_low_hz`` up to ``f_high_hz`` and back down,
linear in time over ``duration_s`` each way, after ``settle_s`` at ``f_low_hz``; the tract
shape and every other glottis parameter stay constant. The output is Praat's cc pitch
(:func:`modallock.analysis.pitch.pitch_track`) of the radiated sound; each direction is
one glide of :func:`modallock.simulator.jumps.analyse_glide` (:mod:`.jumps`), with the
commanded F0 as ``f̃0`` and F1 from VTL's own transfer function of the tract shape.

Frames where Praat's period spans several oscillation cycles (f0 below
``subharmonic_ratio`` times the command: VTL's folds pass through a period-doubled or
-tripled, irregular stretch when f0 leaves F1) are flagged ``subharmonic`` and left out
of ``f0_hz`` (kept as ``f0_praat_hz``): the jump analysis is about the oscillation's
frequency, not about its subharmonic period.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np
import pandas as pd

from modallock.analysis.pitch import pitch_track

from .session import VtlVoice, check_run, speaker_path

#: Columns of a VTL trajectory CSV (one row per Praat frame of one direction).
TRAJECTORY_COLUMNS = (
    "glide",
    "run",
    "vowel",
    "direction",
    "feedback",
    "time_s",
    "run_time_s",
    "f_tilde_hz",
    "f0_praat_hz",
    "subharmonic",
    "f0_hz",
    "f1_hz",
)


def glide_commands(
    f_low_hz: float, f_high_hz: float, duration_s: float, settle_s: float, frame_rate_hz: float
) -> pd.DataFrame:
    """Commanded F0 of a run, one row per VTL control frame.

    ``settle_s`` at ``f_low_hz``, then linear up to ``f_high_hz`` over ``duration_s`` and
    linear back down over ``duration_s``.

    Returns
    -------
    pandas.DataFrame
        ``time_s`` (s, frame times from 0), ``f_tilde_hz`` (commanded F0, Hz), ``phase``
        (``settle``, ``rise`` or ``fall``; the top frame belongs to the rise).
    """
    n_settle = int(round(settle_s * frame_rate_hz))
    n = int(round(duration_s * frame_rate_hz))
    if n < 2:
        raise ValueError(f"a glide of {duration_s} s has fewer than two VTL frames ({frame_rate_hz:.1f} Hz)")
    rise = np.linspace(f_low_hz, f_high_hz, n + 1)
    fall = np.linspace(f_high_hz, f_low_hz, n + 1)[1:]
    f = np.concatenate([np.full(n_settle, float(f_low_hz)), rise, fall])
    phase = np.array(["settle"] * n_settle + ["rise"] * (n + 1) + ["fall"] * n)
    return pd.DataFrame({"time_s": np.arange(len(f)) / frame_rate_hz, "f_tilde_hz": f, "phase": phase})


def glottis_frames(commands: pd.DataFrame, glottis_shape: np.ndarray, names: list[str]) -> np.ndarray:
    """Glottis parameters of every frame: the shape's values with F0 set to the command."""
    frames = np.tile(np.asarray(glottis_shape, float), (len(commands), 1))
    frames[:, names.index("F0")] = commands["f_tilde_hz"].to_numpy(float)
    return frames


def f0_trajectory(
    audio: np.ndarray,
    sample_rate_hz: float,
    commands: pd.DataFrame,
    run: str,
    vowel: str,
    f1_hz: float,
    pitch_cfg: dict,
    subharmonic_ratio: float,
) -> pd.DataFrame:
    """Praat cc f0 of a run's audio, split into its rising and falling glides.

    Parameters
    ----------
    audio : numpy.ndarray
        The run's sound (full scale 1), sample 0 at the first control frame.
    commands : pandas.DataFrame
        :func:`glide_commands` of the run.
    run, vowel : str
        Run name (glides are ``<run>_rise`` and ``<run>_fall``) and tract shape.
    f1_hz : float
        F1 of the tract shape (Hz).
    pitch_cfg : dict
        ``config['simulator']['vtl']['pitch']`` (the keys of ``config['analysis']['pitch']``).
    subharmonic_ratio : float
        Frames with Praat f0 below this fraction of the commanded F0 are ``subharmonic``.

    Returns
    -------
    pandas.DataFrame
        :data:`TRAJECTORY_COLUMNS`; ``time_s`` from the start of each glide, ``run_time_s``
        from the start of the run, ``f_tilde_hz`` the commanded F0 at the frame.
    """
    t, f0 = pitch_track(audio, sample_rate_hz, 0.0, pitch_cfg)
    tc = commands["time_s"].to_numpy(float)
    command = np.interp(t, tc, commands["f_tilde_hz"].to_numpy(float))
    phase_idx = np.clip(np.searchsorted(tc, t, side="right") - 1, 0, len(tc) - 1)
    phase = commands["phase"].to_numpy()[phase_idx]
    sub = np.isfinite(f0) & (f0 < subharmonic_ratio * command)
    parts = []
    for direction in ("rise", "fall"):
        keep = phase == direction
        start = tc[np.flatnonzero(commands["phase"].to_numpy() == direction)[0]]
        parts.append(
            pd.DataFrame(
                {
                    "glide": f"{run}_{direction}",
                    "run": run,
                    "vowel": vowel,
                    "direction": direction,
                    "feedback": True,
                    "time_s": t[keep] - start,
                    "run_time_s": t[keep],
                    "f_tilde_hz": command[keep],
                    "f0_praat_hz": f0[keep],
                    "subharmonic": sub[keep],
                    "f0_hz": np.where(sub[keep], np.nan, f0[keep]),
                    "f1_hz": f1_hz,
                }
            )
        )
    return pd.concat(parts, ignore_index=True)[list(TRAJECTORY_COLUMNS)]


@dataclass
class VtlRun:
    """Everything a run of VTL produced."""

    commands: pd.DataFrame
    audio: np.ndarray
    sample_rate_hz: int
    f1_hz: float
    trajectory: pd.DataFrame
    synthesis_cpu_s: float

    @property
    def real_time_factor(self) -> float:
        """Seconds of sound per CPU second of VTL's synthesis (Praat excluded)."""
        return self.audio.size / self.sample_rate_hz / self.synthesis_cpu_s


def run_vtl(run: str, run_cfg: dict, vtl_cfg: dict) -> VtlRun:
    """Synthesise one run with VTL and track its f0.

    Parameters
    ----------
    run : str
        Name of the run (``config['simulator']['vtl']['runs']`` key).
    run_cfg : dict
        That run: ``tract_shape``, ``f_low_hz``, ``f_high_hz``, ``duration_s`` (each way).
    vtl_cfg : dict
        ``config['simulator']['vtl']``.
    """
    check_run(run, run_cfg, vtl_cfg, speaker_path(vtl_cfg["speaker"]).read_text())
    with VtlVoice(vtl_cfg["speaker"], vtl_cfg["glottis_model"]) as voice:
        commands = glide_commands(
            run_cfg["f_low_hz"], run_cfg["f_high_hz"], run_cfg["duration_s"], vtl_cfg["settle_s"], voice.frame_rate_hz
        )
        tract = voice.tract(str(run_cfg["tract_shape"]))
        f1 = voice.f1_hz(tract, vtl_cfg["transfer_function_samples"], tuple(vtl_cfg["f1_search_hz"]))
        glottis = glottis_frames(commands, voice.glottis(vtl_cfg["glottis_shape"]), voice.glottis_param_names())
        c0 = time.process_time()
        audio = voice.synthesize(np.tile(tract, (len(commands), 1)), glottis)
        cpu = time.process_time() - c0
        fs = voice.sample_rate_hz
    traj = f0_trajectory(
        audio, fs, commands, run, str(run_cfg["tract_shape"]), f1, vtl_cfg["pitch"], vtl_cfg["subharmonic_ratio"]
    )
    return VtlRun(commands, audio, fs, f1, traj, cpu)


def real_time_factor(
    vtl_cfg: dict, tract_shape: str, f_low_hz: float, f_high_hz: float, duration_s: float, repeats: int = 3
) -> dict:
    """VTL's real-time factor on one rising glide of the commanded F0 (synthesis only, one core).

    Returns
    -------
    dict
        ``wall``, ``cpu``: seconds of sound per median wall / CPU second over ``repeats``
        syntheses; ``walls_s``, ``cpus_s``: the individual times (s); ``sound_s``: the
        length of the sound (s).
    """
    with VtlVoice(vtl_cfg["speaker"], vtl_cfg["glottis_model"]) as voice:
        commands = glide_commands(f_low_hz, f_high_hz, duration_s, 0.0, voice.frame_rate_hz)
        commands = commands[commands["phase"] == "rise"]
        tract = np.tile(voice.tract(tract_shape), (len(commands), 1))
        glottis = glottis_frames(commands, voice.glottis(vtl_cfg["glottis_shape"]), voice.glottis_param_names())
        walls, cpus = [], []
        for _ in range(repeats):
            w0, c0 = time.perf_counter(), time.process_time()
            audio = voice.synthesize(tract, glottis)
            walls.append(time.perf_counter() - w0)
            cpus.append(time.process_time() - c0)
        sound_s = audio.size / voice.sample_rate_hz
    return {
        "wall": sound_s / float(np.median(walls)),
        "cpu": sound_s / float(np.median(cpus)),
        "walls_s": walls,
        "cpus_s": cpus,
        "sound_s": sound_s,
    }
