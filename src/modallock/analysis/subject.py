"""One subject from recording to glide table (the rule ``analyse_subject``), and the
aggregates over subjects (the rule ``analysis_aggregate``)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from .exclusions import apply_exclusions
from .glides import GLIDE_COLUMNS, SUBJECT_COLUMNS, measure_glides, qualify, summarise
from .pitch import extract_f0
from .recordings import check_voiced_channel, load_recording
from .schedule import check_subject_schedule, schedule_flags
from .textgrid import glide_textgrid


def analyse_subject(
    subject: str,
    folder: str | Path,
    source: str,
    recordings_cfg: dict,
    stimuli_cfg: dict,
    analysis_cfg: dict,
    log=None,
    aligned_onsets: dict | None = None,
) -> dict:
    """Validate, extract f0, measure every glide and qualify one subject.

    Parameters
    ----------
    subject : str
    folder : path
        The subject's recording folder (recordings contract).
    source : str
        ``real`` or ``synthetic`` (reported in subjects.csv).
    recordings_cfg, stimuli_cfg, analysis_cfg : dict
        ``config['recordings']``, ``config['stimuli']``, ``config['analysis']``.

    Returns
    -------
    dict
        ``f0`` (trial, time_s, f0_hz, voiced), ``glides`` (one row per trial),
        ``diagnostics``, ``subject`` (one-row DataFrame), ``textgrid`` (str).
    """
    rec = load_recording(subject, folder, recordings_cfg, stimuli_cfg, analysis_cfg["window"], aligned_onsets)
    if log:
        log.info("%s: %d trials in %d file(s) validated", subject, len(rec.trials), len(rec.n_frames))
    clip = float(analysis_cfg["exclusion"]["clip_level"])
    # both tracks from one read of the audio: the analysis track and the wide-range one
    # on which the failure patterns are measured
    wide_cfg = {**analysis_cfg["pitch"], **analysis_cfg["qualification"]["pitch"]}
    check_cfg = analysis_cfg["schedule_check"]
    tracks, audio = extract_f0(
        rec,
        {"f0": analysis_cfg["pitch"], "wide": wide_cfg},
        clip,
        log=log,
        voice_cfg=check_cfg,
        voicing_cfg=analysis_cfg["voicing"],
    )
    f0, wide = tracks["f0"], tracks["wide"]
    glides, diagnostics = measure_glides(subject, rec.trials, f0, wide, audio, stimuli_cfg, analysis_cfg)
    # a channel without voice beside one with it: the wrong channel, not a subject who did not sing
    check_voiced_channel(
        rec,
        diagnostics.set_index("trial")["wide_n_voiced"] >= int(analysis_cfg["qualification"]["min_voiced_frames"]),
        float(analysis_cfg["voicing"]["floor_margin_db"]),
    )
    flags = schedule_flags(
        rec.trials, audio, diagnostics, stimuli_cfg, check_cfg, int(analysis_cfg["qualification"]["min_voiced_frames"])
    )
    for col in ("voice_onset_s", "voice_duration_s", "schedule_flag"):
        diagnostics[col] = flags[col].to_numpy()
    if log and (flags["schedule_flag"] != "").any():
        log.warning(
            "%s: trials that disagree with their schedule row:\n%s",
            subject,
            flags[flags["schedule_flag"] != ""].to_string(index=False),
        )
    check_subject_schedule(subject, rec.trials, flags, check_cfg, audio)
    glides, row = qualify(subject, source, glides, diagnostics, analysis_cfg["qualification"])
    clipped = clipped_share(rec.trials, audio)
    limit = float(analysis_cfg["exclusion"]["max_subject_clipped_fraction"])
    if clipped > limit:
        note = (
            f"clipped: {clipped:.1%} of the glide windows' samples at |x| >= {clip:g} (limit {limit:.0%}, "
            f"analysis.exclusion.max_subject_clipped_fraction); record with less gain"
        )
        row["reason"] = f"{row['reason']}; {note}"
        if log:
            log.warning("%s: %s", subject, note)
    if log:
        log.info(
            "%s: %d frames voiced of %d; %d full, %d excluded; %s",
            subject,
            int(f0["voiced"].sum()),
            len(f0),
            int(glides["full"].sum()),
            int(glides["excluded"].sum()),
            row["reason"],
        )
    lengths = {f: rec.n_frames[f] / rec.sample_rate_hz[f] for f in rec.n_frames}
    return {
        "f0": f0,
        "glides": glides,
        "diagnostics": diagnostics,
        "subject": pd.DataFrame([row], columns=list(SUBJECT_COLUMNS)),
        "textgrid": glide_textgrid(rec.trials, glides, lengths),
    }


def clipped_share(trials: pd.DataFrame, audio: pd.DataFrame) -> float:
    """Fraction of all the glide windows' samples that are clipped (windows weighted by their length)."""
    length = (trials["window_end_s"] - trials["window_start_s"]).to_numpy(float)
    share = audio.set_index("trial").loc[trials["trial"], "clipped_fraction"].to_numpy(float)
    return float(np.sum(length * share) / np.sum(length)) if np.sum(length) > 0 else 0.0


def write_f0(f0: pd.DataFrame, path: str | Path) -> None:
    """``results/f0/{subject}.csv``: unvoiced frames have ``voiced = False`` and an empty f0."""
    f0.to_csv(path, index=False, float_format="%.6f")


def write_table(table: pd.DataFrame, path: str | Path) -> None:
    table.to_csv(path, index=False, float_format="%.6f")


def aggregate(glide_paths: list, subject_paths: list, exclusions_path: str | Path | None = None) -> dict:
    """``all.csv``, ``subjects.csv`` and ``summary.csv`` from the per-subject files.

    The researcher's exclusions (``exclusions_path``, :mod:`~modallock.analysis.exclusions`)
    are applied here, not per subject: editing that sheet reruns only this step and the
    statistics.

    Returns
    -------
    dict
        ``glides``, ``subjects``, ``summary`` DataFrames.
    """
    glides = pd.concat(
        [pd.DataFrame(columns=list(GLIDE_COLUMNS))] + [pd.read_csv(p, keep_default_na=True) for p in glide_paths],
        ignore_index=True,
    )
    glides["exclusion_reason"] = glides["exclusion_reason"].fillna("")
    glides["session"] = glides["session"].fillna("")
    if exclusions_path is not None:
        glides = apply_exclusions(glides, exclusions_path)
    subjects = pd.concat(
        [pd.DataFrame(columns=list(SUBJECT_COLUMNS))] + [pd.read_csv(p) for p in subject_paths], ignore_index=True
    )
    return {"glides": glides, "subjects": subjects, "summary": summarise(glides)}
