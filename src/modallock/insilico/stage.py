"""File-to-file steps of the in-silico stage (called by ``workflow/scripts/insilico_*.py``).

The singers' recordings (:func:`run_sing`) go through the analysis stage's and the
statistics stage's own rule functions (:mod:`modallock.analysis.stage`,
:mod:`modallock.stats.stage`); :func:`run_stats` wraps the latter so that a gain whose
cohort cannot be analysed statistically (too few qualified singers) writes empty tables
with the reason instead of stopping the other gains. :func:`run_compensation` collects
the gains into ``compensation.csv`` (:mod:`.compensation`) and its figure (:mod:`.figures`).
"""

from __future__ import annotations

import logging
from pathlib import Path

import numpy as np
import pandas as pd

from .labels import gain_label

log = logging.getLogger(__name__)


def run_sing(
    folder, trial_list, seed: int, gain: float, config: dict, calibration, logger: logging.Logger = log
) -> None:
    """Rule ``insilico_sing``: one singer's session at the feedback gain ``gain`` (1/s) into
    ``folder``, in the recordings contract, from her ``trial_list`` and the simulator's ``calibration``."""
    from .singer import write_singer

    paths = write_singer(folder, trial_list, seed, gain, config, calibration, logger)
    logger.info("wrote %s", ", ".join(str(p) for p in paths.values()))


def _empty(path, columns, reason) -> None:
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    pd.DataFrame(columns=list(columns) + ["note"]).to_csv(path, index=False)
    Path(path).with_suffix(".note.txt").write_text(reason + "\n")


def run_stats(
    glides, table1, table1_md, ttests, lme, selection, fit, stats: dict, logger: logging.Logger = log
) -> None:
    """Rule ``insilico_stats``: Table 1, t-tests, Table 2 and model selection of one gain's
    cohort (``glides``, its ``glides/all.csv``) by the statistics stage's functions; a cohort
    without enough qualified singers gets empty tables (header only) and a ``.note.txt``
    beside each with the reason."""
    from ..stats.data import StatsInputError
    from ..stats.descriptives import TABLE1_COLUMNS
    from ..stats.mixed import LME_COLUMNS, FitError
    from ..stats.stage import run_mixed, run_table1, run_ttests

    try:
        run_table1(glides, table1, table1_md, stats)
    except StatsInputError as exc:
        logger.warning("no Table 1 for %s: %s", glides, exc)
        _empty(table1, TABLE1_COLUMNS, str(exc))
        Path(table1_md).write_text(f"No Table 1: {exc}\n")
    try:
        run_ttests(glides, ttests, stats)
    except StatsInputError as exc:
        _empty(ttests, ("test",), str(exc))
    try:
        run_mixed(glides, lme, selection, fit, stats)
    except (StatsInputError, FitError, ValueError, np.linalg.LinAlgError) as exc:
        logger.warning("no mixed model for %s: %s", glides, exc)
        for path, columns in ((lme, LME_COLUMNS), (selection, ("term",)), (fit, ("term",))):
            _empty(path, columns, str(exc))


def run_compensation(
    gains: list,
    delay_s: float,
    glides: list,
    subjects: list,
    lme: list,
    truth: dict,
    trials: dict,
    jumps: dict,
    power: dict,
    paper_effect: float,
    paper_se: float,
    csv,
    png,
    logger: logging.Logger = log,
) -> pd.DataFrame:
    """Rule ``insilico_compensation``: ``compensation.csv`` (``csv``) and its figure (``png``) from
    every gain's ``glides/all.csv`` (``glides``), ``subjects.csv``, ``stats/lme.csv`` and the
    singers' ``truth.csv`` and ``trials.csv`` (``truth`` and ``trials``: gain label -> list of
    paths); ``jumps`` is ``simulator.jumps``, ``power`` the t-tests' power keys."""
    from .compensation import COMPENSATION_COLUMNS, compensation_row
    from .figures import plot_compensation

    rows = [
        compensation_row(g, delay_s, gc, sc, lc, truth[gain_label(g)], trials[gain_label(g)], jumps, power)
        for g, gc, sc, lc in zip(gains, glides, subjects, lme)
    ]
    table = pd.DataFrame(rows, columns=list(COMPENSATION_COLUMNS))
    Path(csv).parent.mkdir(parents=True, exist_ok=True)
    table.to_csv(csv, index=False, float_format="%.6f")
    plot_compensation(table, paper_effect, paper_se, png)
    logger.info("compensation:\n%s", table.drop(columns=["note"]).to_string(index=False))
    return table


def run_table1_vs_paper(table1: list, gains: list, table) -> pd.DataFrame:
    """Rule ``insilico_table1``: the paper's Table 1 beside each gain's in-silico Table 1
    (``table1``, one per gain of ``gains``) to ``table`` (:func:`.table1.table1_vs_paper`)."""
    from .table1 import table1_vs_paper

    out = table1_vs_paper([pd.read_csv(path) for path in table1], gains)
    Path(table).parent.mkdir(parents=True, exist_ok=True)
    out.to_csv(table, index=False)
    return out


def run_singer_figure(singer: str, f0, truth, trials, subject, png) -> None:
    """Rule ``insilico_singer_figure``: one singer's glides (:func:`.figures.plot_singer`)."""
    from .figures import plot_singer

    plot_singer(singer, f0, truth, trials, subject, png)
