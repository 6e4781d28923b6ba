"""Session playback and its schedule (paper, "Experimental setup").

A session is, for each trial of the subject's list: the cue (vowel sample, three
countdown beeps), the reference glide, then an inter-trial pause. The schedule is the
``trials.csv`` of the recordings contract: ``trial, vowel, direction, speed,
glide_onset_s``, where ``glide_onset_s`` is the time (s from the start of the session)
at which the reference glide's first constant part starts.

All times are computed in whole samples of the playback rate, so the schedule and the
playback WAV agree to the sample.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from .sounds import GlideSpec, n_samples

SCHEDULE_COLUMNS = ("trial", "vowel", "direction", "speed", "glide_onset_s")


def cue_duration_s(cue_cfg: dict) -> float:
    """Length of a cue: vowel sample + ``n_beeps`` x (beep + silence) (s)."""
    return float(cue_cfg["vowel_s"]) + int(cue_cfg["n_beeps"]) * (
        float(cue_cfg["beep_s"]) + float(cue_cfg["beep_silence_s"])
    )


def schedule_samples(trial_list: pd.DataFrame, stimuli_cfg: dict, session_cfg: dict) -> pd.DataFrame:
    """Sample positions of every trial's cue and glide in the session.

    Parameters
    ----------
    trial_list : pandas.DataFrame
        The subject's trial list (``trial, block, vowel, direction, speed``).
    stimuli_cfg, session_cfg : dict
        ``config['stimuli']`` and ``config['session']``.

    Returns
    -------
    pandas.DataFrame
        Columns ``trial, vowel, direction, speed, cue_start, glide_start, glide_end``
        (sample indices at ``stimuli_cfg['sample_rate_hz']``) and ``total`` in the
        attribute ``attrs['n_samples']``.
    """
    fs = int(stimuli_cfg["sample_rate_hz"])
    cue_n = n_samples(cue_duration_s(stimuli_cfg["cue"]), fs)
    pause_n = n_samples(float(session_cfg["inter_trial_pause_s"]), fs)
    position = n_samples(float(session_cfg["lead_in_s"]), fs)
    rows = []
    for trial in trial_list.itertuples(index=False):
        glide_n = n_samples(GlideSpec.from_config(stimuli_cfg, trial.direction, trial.speed).total_s, fs)
        cue_start, glide_start = position, position + cue_n
        glide_end = glide_start + glide_n
        rows.append((trial.trial, trial.vowel, trial.direction, trial.speed, cue_start, glide_start, glide_end))
        position = glide_end + pause_n
    table = pd.DataFrame(
        rows, columns=["trial", "vowel", "direction", "speed", "cue_start", "glide_start", "glide_end"]
    )
    table.attrs["n_samples"] = position
    return table


def schedule(trial_list: pd.DataFrame, stimuli_cfg: dict, session_cfg: dict) -> pd.DataFrame:
    """The session's schedule in the ``trials.csv`` format of the recordings contract.

    Returns
    -------
    pandas.DataFrame
        Columns ``trial, vowel, direction, speed, glide_onset_s`` (s from session start).
    """
    samples = schedule_samples(trial_list, stimuli_cfg, session_cfg)
    out = samples[["trial", "vowel", "direction", "speed"]].copy()
    out["glide_onset_s"] = samples["glide_start"] / float(stimuli_cfg["sample_rate_hz"])
    return out


def session_playback(
    trial_list: pd.DataFrame,
    cues: dict[tuple[str, str], np.ndarray],
    glides: dict[tuple[str, str], np.ndarray],
    stimuli_cfg: dict,
    session_cfg: dict,
) -> np.ndarray:
    """Assemble the whole session as played in the earphones.

    Parameters
    ----------
    trial_list : pandas.DataFrame
        The subject's trial list.
    cues : dict
        ``(vowel, direction) -> waveform`` of each cue (the beeps' pitch is the glide onset).
    glides : dict
        ``(direction, speed) -> waveform`` of each reference glide.
    stimuli_cfg, session_cfg : dict
        ``config['stimuli']``, ``config['session']``.

    Returns
    -------
    numpy.ndarray
        Mono float32 signal at ``stimuli_cfg['sample_rate_hz']``.
    """
    plan = schedule_samples(trial_list, stimuli_cfg, session_cfg)
    out = np.zeros(plan.attrs["n_samples"], dtype=np.float32)
    for row in plan.itertuples(index=False):
        cue = cues[(row.vowel, row.direction)]
        glide = glides[(row.direction, row.speed)]
        if len(cue) > row.glide_start - row.cue_start or len(glide) != row.glide_end - row.glide_start:
            raise ValueError(
                f"trial {row.trial}: stimulus lengths ({len(cue)}, {len(glide)} samples) do not match the "
                f"configured timing; regenerate the stimuli (snakemake --forcerun stimuli)"
            )
        out[row.cue_start : row.cue_start + len(cue)] = cue
        out[row.glide_start : row.glide_end] = glide
    return out
