"""File-to-file steps of the formants stage (called by ``workflow/scripts/formants_*.py``).

``run_formants_subject`` reads what the analysis stage already has: the subject's
recording (validated and chopped into glide windows exactly as by ``analyse_subject``),
her Praat f0 track ``results/f0/{subject}.csv`` and her TextGrid; it writes
``results/formants/{subject}.csv``, her crossings and locking measures per glide and the
TextGrid with an ``F1`` tier. ``run_formants_aggregate`` stacks the subjects' F1 tables,
``run_formants_locking`` joins their measures to the DR's glide table.
"""

from __future__ import annotations

import logging
from pathlib import Path

log = logging.getLogger(__name__)


def _write(table, path) -> None:
    """``table`` (a DataFrame, or the text of a file) to ``path``, with an error that says what to do."""
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    try:
        if isinstance(table, str):
            Path(path).write_text(table)
        else:
            table.to_csv(path, index=False, float_format="%.6f")
    except OSError as exc:
        raise OSError(
            exc.errno,
            f"cannot write {path}: {exc.strerror or exc} (is the disk full or the folder "
            f"read-only? free space or choose another results folder, then rerun)",
        ) from exc


def subject_glides(
    subject: str,
    folder,
    recordings_cfg: dict,
    stimuli_cfg: dict,
    window_cfg: dict,
    clip_level: float,
    f0_csv,
    aligned_trials_csv=None,
) -> list:
    """Every glide of a subject as :class:`~modallock.formants.subject.GlideAudio`.

    The glide windows are those of the analysis (:func:`~modallock.analysis.recordings.load_recording`
    with the same settings and, under ``recordings.align``, the same aligned onsets); the f0
    track's times (s from each glide's onset) are moved onto the file's axis.
    """
    return subject_recording(
        subject, folder, recordings_cfg, stimuli_cfg, window_cfg, clip_level, f0_csv, aligned_trials_csv
    )[1]


def subject_recording(
    subject: str,
    folder,
    recordings_cfg: dict,
    stimuli_cfg: dict,
    window_cfg: dict,
    clip_level: float,
    f0_csv,
    aligned_trials_csv=None,
) -> tuple:
    """``(recording, glides, f0)``: the validated :class:`~modallock.analysis.recordings.Recording`,
    :func:`subject_glides` and the f0 table as read."""
    import numpy as np
    import pandas as pd
    import soundfile as sf

    from ..analysis.alignment import read_aligned_onsets
    from ..analysis.recordings import load_recording
    from .subject import GlideAudio

    onsets = read_aligned_onsets(aligned_trials_csv) if aligned_trials_csv else None
    rec = load_recording(subject, folder, recordings_cfg, stimuli_cfg, window_cfg, onsets)
    f0 = pd.read_csv(f0_csv)
    missing = sorted(set(rec.trials["trial"]) - set(f0["trial"]))
    if missing:
        raise ValueError(
            f"{f0_csv} has no frames of trial(s) {missing[:5]} of {subject}'s schedule; rerun the "
            f"analysis of {subject} (snakemake --forcerun analyse_subject)"
        )
    tracks = {t: g for t, g in f0.groupby("trial")}
    glides = []
    for wav, rows in rec.trials.groupby("file", sort=False):
        with sf.SoundFile(str(wav)) as fh:
            fs = int(fh.samplerate)
            for row in rows.itertuples(index=False):
                i0 = int(round(row.window_start_s * fs))
                x = rec.read_span(fh, i0, int(round(row.window_end_s * fs)))
                track = tracks[row.trial]
                glides.append(
                    GlideAudio(
                        trial=int(row.trial),
                        vowel=str(row.vowel),
                        samples=x,
                        sample_rate_hz=fs,
                        start_s=i0 / fs,
                        track_t=track["time_s"].to_numpy(float) + float(row.glide_onset_s),
                        track_f0=track["f0_hz"].to_numpy(float),
                        clipped_fraction=float(np.mean(np.abs(x) >= clip_level)) if x.size else 0.0,
                    )
                )
    return rec, glides, f0


def run_formants_subject(
    subject: str,
    folder,
    recordings_cfg: dict,
    stimuli_cfg: dict,
    window_cfg: dict,
    clip_level: float,
    formants_cfg: dict,
    seed: int,
    f0_csv,
    formants_csv,
    levels_csv=None,
    aligned_trials_csv=None,
    glides_csv=None,
    textgrid_in=None,
    textgrid_out=None,
    logger: logging.Logger = log,
) -> None:
    """Rule ``formants_subject``: one subject's F1 per glide and pooled per vowel, sweep and Burg.

    With ``levels_csv`` also the pooled harmonics' levels for the figure (every n-th row, at
    most ``formants.figure.max_points`` per vowel); with ``glides_csv`` her crossings and
    locking measures per glide (:func:`~modallock.formants.locking.subject_locking`, at her
    pooled sweep F1); with ``textgrid_in`` and ``textgrid_out`` her TextGrid with a point tier
    ``F1`` more (:func:`f1_points`).
    """
    import pandas as pd

    from ..analysis.textgrid import with_point_tier
    from .locking import pooled_f1, subject_locking
    from .subject import LEVEL_COLUMNS, subject_formants

    rec, glides, f0 = subject_recording(
        subject, folder, recordings_cfg, stimuli_cfg, window_cfg, clip_level, f0_csv, aligned_trials_csv
    )
    levels: list = []
    table = subject_formants(subject, glides, formants_cfg, seed, levels=levels)
    _write(table, formants_csv)
    if levels_csv is not None:
        n_max = int(formants_cfg["figure"]["max_points"])
        parts = [lv.iloc[:: max(1, -(-len(lv) // n_max))] for lv in levels]
        _write(pd.concat([pd.DataFrame(columns=list(LEVEL_COLUMNS))] + parts, ignore_index=True), levels_csv)
    if glides_csv is not None:
        locks = subject_locking(subject, rec.trials, f0, pooled_f1(table), stimuli_cfg, formants_cfg["locking"])
        _write(locks, glides_csv)
        if textgrid_out is not None:
            _write(with_point_tier(Path(textgrid_in).read_text(), "F1", f1_points(rec, locks)), textgrid_out)
    pooled = table[table["trial"].isna()]
    for r in pooled.itertuples(index=False):
        logger.info(
            "%s [%s] %s: F1 %.1f Hz [%.1f, %.1f], %d frames %s",
            subject,
            r.vowel,
            r.method,
            r.f1_hz,
            r.f1_ci_low_hz,
            r.f1_ci_high_hz,
            r.n_frames,
            r.reason,
        )
    bad = table[(table["reason"].fillna("") != "") & table["trial"].notna() & (table["method"] == "sweep")]
    if len(bad):
        logger.warning(
            "%s: %d glide(s) without an estimate:\n%s",
            subject,
            len(bad),
            bad[["trial", "vowel", "reason"]].to_string(index=False),
        )


def f1_points(rec, locks) -> list[tuple[float, str]]:
    """The ``F1`` tier's points: where each glide's reference and produced f0 first cross the
    subject's F1 of its vowel, on the TextGrid's axis (the recording's files end to end)."""
    import numpy as np

    from ..analysis.textgrid import grid_onsets

    onsets = grid_onsets(rec.trials, {f: rec.n_frames[f] / rec.sample_rate_hz[f] for f in rec.n_frames})
    points = []
    for r in locks.itertuples(index=False):
        for t, who in ((r.t_f1_cross_reference_s, "reference"), (r.t_f1_cross_s, "f0")):
            if np.isfinite(t):
                points.append((onsets[int(r.trial)] + float(t), f"#{r.trial} {who} crosses F1 ({r.f1_hz:.0f} Hz)"))
    return points


def run_formants_figure(
    subject: str, levels_csv, formants_csv, figure_cfg: dict, png, logger: logging.Logger = log
) -> None:
    """Rule ``formants_figure``: the subject's pooled harmonic levels, the fit, F1 and Praat's F1."""
    import pandas as pd

    from .figures import formants_figure

    table = pd.read_csv(formants_csv, dtype={"trial": "Int64"})
    formants_figure(subject, pd.read_csv(levels_csv), table, figure_cfg, png)
    logger.info("%s: %s", subject, png)


def run_formants_aggregate(subject_csvs: list, all_csv, logger: logging.Logger = log) -> None:
    """Rule ``formants_aggregate``: ``results/formants/all.csv`` from the subjects' tables."""
    import pandas as pd

    from .subject import FORMANT_COLUMNS

    tables = [pd.read_csv(p, dtype={"trial": "Int64"}, keep_default_na=True) for p in subject_csvs]
    table = pd.concat([pd.DataFrame(columns=list(FORMANT_COLUMNS))] + tables, ignore_index=True)
    table["trial"] = table["trial"].astype("Int64")
    _write(table, all_csv)
    logger.info("%d subjects, %d rows", len(tables), len(table))


def run_formants_locking(
    dr_csv,
    subject_csvs: list,
    stats_cfg: dict,
    glides_out,
    locks_out,
    table1_out,
    lme_out,
    logger: logging.Logger = log,
) -> None:
    """Rule ``formants_locking``: ``results/glides/all.csv`` (the DR's table with the F1 columns), every
    glide's crossings and locking at F1 with its ``included``, their Table 1 and mixed model."""
    import pandas as pd

    from .locking import join_glides, locking_statistics

    dr = pd.read_csv(dr_csv, keep_default_na=False, na_values=[""])
    glides, locks = join_glides(dr, [pd.read_csv(p) for p in subject_csvs])
    _write(glides, glides_out)
    _write(locks, locks_out)
    lme_cfg = stats_cfg["lme"]
    table1, lme, note = locking_statistics(
        locks, lme_cfg["optimizers"], lme_cfg["loglik_tolerance"], stats_cfg["min_subjects"]
    )
    _write(table1, table1_out)
    _write(lme, lme_out)
    if note:
        logger.warning("%s", note)
    logger.info(
        "lock at F1 of [i] (s) by condition:\n%s\nmixed model:\n%s",
        table1.to_string(index=False),
        lme.to_string(index=False),
    )
