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
    folder, trial_list_csv, seed: int, gain_per_s: float, config: dict, calibration_csv, logger: logging.Logger = log
) -> None:
    """Rule ``insilico_sing``: one singer's session at one gain, in the recordings contract."""
    from .singer import write_singer

    paths = write_singer(folder, trial_list_csv, seed, gain_per_s, config, calibration_csv, logger)
    logger.info("wrote %s", ", ".join(str(p) for p in paths.values()))


def _empty(path, columns, reason) -> None:
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    pd.DataFrame(columns=list(columns) + ["note"]).to_csv(path, index=False)
    Path(path).with_suffix(".note.txt").write_text(reason + "\n")


def run_stats(glides_csv, out: dict, stats_cfg: dict, logger: logging.Logger = log) -> None:
    """Rule ``insilico_stats``: Table 1, t-tests, Table 2 and model selection of one gain's
    cohort by the statistics stage's functions; a cohort without enough qualified singers
    gets empty tables (header only) and a ``.note.txt`` beside each with the reason."""
    from ..stats.data import StatsInputError
    from ..stats.descriptives import TABLE1_COLUMNS
    from ..stats.mixed import LME_COLUMNS, FitError
    from ..stats.stage import run_mixed, run_table1, run_ttests

    try:
        run_table1(glides_csv, out["table1"], out["table1_md"], stats_cfg)
    except StatsInputError as exc:
        logger.warning("no Table 1 for %s: %s", glides_csv, exc)
        _empty(out["table1"], TABLE1_COLUMNS, str(exc))
        Path(out["table1_md"]).write_text(f"No Table 1: {exc}\n")
    try:
        run_ttests(glides_csv, out["ttests"], stats_cfg)
    except StatsInputError as exc:
        _empty(out["ttests"], ("test",), str(exc))
    try:
        run_mixed(glides_csv, out["lme"], out["selection"], out["fit"], stats_cfg)
    except (StatsInputError, FitError, ValueError, np.linalg.LinAlgError) as exc:
        logger.warning("no mixed model for %s: %s", glides_csv, exc)
        for key in ("lme", "selection", "fit"):
            _empty(out[key], LME_COLUMNS if key == "lme" else ("term",), str(exc))


def run_compensation(
    gains: list,
    delay_s: float,
    glides_csvs: list,
    subjects_csvs: list,
    lme_csvs: list,
    truth_csvs: dict,
    trials_csvs: dict,
    jumps_cfg: dict,
    power_cfg: dict,
    paper_effect: float,
    paper_se: float,
    out_csv,
    out_png,
    logger: logging.Logger = log,
) -> pd.DataFrame:
    """Rule ``insilico_compensation``: ``compensation.csv`` and its figure from every gain's
    ``glides/all.csv``, ``subjects.csv``, ``stats/lme.csv`` and the singers' ``truth.csv``
    (``truth_csvs`` and ``trials_csvs``: gain label -> list of paths)."""
    from .compensation import COMPENSATION_COLUMNS, compensation_row
    from .figures import plot_compensation

    rows = [
        compensation_row(
            g, delay_s, gc, sc, lc, truth_csvs[gain_label(g)], trials_csvs[gain_label(g)], jumps_cfg, power_cfg
        )
        for g, gc, sc, lc in zip(gains, glides_csvs, subjects_csvs, lme_csvs)
    ]
    table = pd.DataFrame(rows, columns=list(COMPENSATION_COLUMNS))
    Path(out_csv).parent.mkdir(parents=True, exist_ok=True)
    table.to_csv(out_csv, index=False, float_format="%.6f")
    plot_compensation(table, paper_effect, paper_se, out_png)
    logger.info("compensation:\n%s", table.drop(columns=["note"]).to_string(index=False))
    return table


def run_table1_vs_paper(table1_csvs: list, gains: list, out_csv) -> pd.DataFrame:
    """Rule ``insilico_table1``: the paper's Table 1 beside each gain's in-silico Table 1
    (:func:`modallock.report.paper.compare_table1`, one block of rows per gain)."""
    from ..report.paper import compare_table1

    parts = []
    for g, path in zip(gains, table1_csvs):
        t = pd.read_csv(path)
        if len(t) == 0:
            continue
        c = compare_table1(t.drop(columns=[k for k in ("note",) if k in t]))
        c.insert(0, "gain_per_s", float(g))
        parts.append(c)
    out = pd.concat(parts, ignore_index=True) if parts else pd.DataFrame(columns=["gain_per_s", "condition"])
    Path(out_csv).parent.mkdir(parents=True, exist_ok=True)
    out.to_csv(out_csv, index=False)
    return out


def run_singer_figure(singer: str, f0, truth, trials, subject, png) -> None:
    """Rule ``insilico_singer_figure``: one singer's glides (:func:`.figures.plot_singer`)."""
    from .figures import plot_singer

    plot_singer(singer, f0, truth, trials, subject, png)
