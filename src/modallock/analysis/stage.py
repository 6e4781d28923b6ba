"""File-to-file steps of the analysis stage (called by ``workflow/scripts/*.py`` of its rules).

Each function reads its inputs, calls the pure functions of :mod:`modallock.analysis`
and writes its outputs; ``*_cfg`` are sections of ``config/config.yaml``, narrowed by each
rule to the keys it reads.
"""

from __future__ import annotations

import logging
from pathlib import Path

import pandas as pd

log = logging.getLogger(__name__)


def _mkdirs(*paths) -> None:
    for path in paths:
        Path(path).parent.mkdir(parents=True, exist_ok=True)


def _write_table(table: pd.DataFrame, path) -> None:
    try:
        table.to_csv(path, index=False, float_format="%.6f")
    except OSError as exc:
        raise OSError(
            exc.errno,
            f"cannot write {path}: {exc.strerror or exc} (is the disk full or the folder "
            f"read-only? free space or choose another results folder, then rerun)",
        ) from exc


def _write_text(text: str, path) -> None:
    try:
        Path(path).write_text(text)
    except OSError as exc:
        raise OSError(
            exc.errno,
            f"cannot write {path}: {exc.strerror or exc} (is the disk full or the folder "
            f"read-only? free space or choose another results folder, then rerun)",
        ) from exc


def run_analyse_subject(
    subject: str,
    folder,
    source: str,
    recordings_cfg: dict,
    stimuli_cfg: dict,
    analysis_cfg: dict,
    f0_csv,
    glides_csv,
    diagnostics_csv,
    subject_csv,
    textgrid,
    aligned_trials_csv=None,
    logger: logging.Logger = log,
) -> None:
    """Rule ``analyse_subject``: one subject's recording to its f0, glide, diagnostics and subject
    tables and its TextGrid (with ``aligned_trials_csv``: the onsets of the alignment)."""
    from .alignment import read_aligned_onsets
    from .subject import analyse_subject

    onsets = read_aligned_onsets(aligned_trials_csv) if aligned_trials_csv else None
    result = analyse_subject(
        subject, folder, source, recordings_cfg, stimuli_cfg, analysis_cfg, log=logger, aligned_onsets=onsets
    )
    _mkdirs(f0_csv, glides_csv, diagnostics_csv, subject_csv, textgrid)
    _write_table(result["f0"], f0_csv)
    _write_table(result["glides"], glides_csv)
    _write_table(result["diagnostics"], diagnostics_csv)
    _write_table(result["subject"], subject_csv)
    _write_text(result["textgrid"], textgrid)


def run_glide_figure(
    subject: str,
    f0_csv,
    glides_csv,
    stimuli_cfg: dict,
    analysis_cfg: dict,
    png,
    pages: dict | None = None,
    f1_csv=None,
    logger: logging.Logger = log,
) -> None:
    """Rule ``glide_figure``: each glide's f0 with reference, critical frequencies and DR intervals.

    ``png`` gets the overview of all glides; ``pages`` (``Condition.label`` -> PNG) one page
    per condition; ``f1_csv`` (``results/formants/glides/{subject}.csv``), if given, adds F1
    and its crossings to every glide.
    """
    from .figures import glide_figure, glide_pages

    f0 = pd.read_csv(f0_csv)
    glides = pd.read_csv(glides_csv, keep_default_na=True)
    glides["exclusion_reason"] = glides["exclusion_reason"].fillna("")
    if f1_csv is not None:
        f1 = pd.read_csv(f1_csv)[["trial", "f1_hz", "t_f1_cross_reference_s", "t_f1_cross_s"]]
        glides = glides.merge(f1, on="trial", how="left")
    glide_figure(subject, f0, glides, stimuli_cfg, analysis_cfg, png)
    drawn = glide_pages(subject, f0, glides, stimuli_cfg, analysis_cfg, pages or {})
    logger.info("%s: %d glides drawn; pages %s", subject, len(glides), drawn)


def run_aggregate(
    glide_csvs: list,
    subject_csvs: list,
    exclusions_tsv,
    all_csv,
    subjects_csv,
    summary_csv,
    logger: logging.Logger = log,
) -> None:
    """Rule ``analysis_aggregate``: all.csv (the researcher's exclusions applied), subjects.csv, summary.csv."""
    from .subject import aggregate

    tables = aggregate(list(glide_csvs), list(subject_csvs), exclusions_tsv)
    _mkdirs(all_csv, subjects_csv, summary_csv)
    _write_table(tables["glides"], all_csv)
    _write_table(tables["subjects"], subjects_csv)
    _write_table(tables["summary"], summary_csv)
    g = tables["glides"]
    logger.info(
        "%d subjects, %d glides (%d excluded by the exclusions sheet), %d qualified subjects, %d glides included",
        len(tables["subjects"]),
        len(g),
        int(g["exclusion_reason"].str.startswith("manual:").sum()),
        int(tables["subjects"]["qualified"].sum()),
        int(g["included"].sum()),
    )


def run_alignment(
    subject: str,
    folder,
    playback_wav,
    recordings_cfg: dict,
    stimuli_cfg: dict,
    analysis_cfg: dict,
    alignment_csv,
    aligned_trials_csv,
    logger: logging.Logger = log,
) -> None:
    """Rule ``align_recording``: offset and drift of each recording against the schedule."""
    from .alignment import align_subject

    estimates, trials = align_subject(subject, folder, playback_wav, recordings_cfg, stimuli_cfg, analysis_cfg)
    _mkdirs(alignment_csv, aligned_trials_csv)
    _write_table(estimates, alignment_csv)
    _write_table(trials, aligned_trials_csv)
    logger.info("%s alignment:\n%s", subject, estimates.to_string(index=False))
