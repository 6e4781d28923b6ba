"""File-to-file steps of the statistics stage (called by ``workflow/scripts/stats_*.py``).

Each function reads its inputs, calls the pure functions of the subpackage and writes
its outputs; ``stats_cfg`` / ``mc_cfg`` are the ``stats`` / ``montecarlo`` sections of
``config/config.yaml``, narrowed by each rule to the keys it reads.
"""

from __future__ import annotations

import logging
from pathlib import Path

import numpy as np
import pandas as pd

from modallock.stats.data import read_glides
from modallock.stats.descriptives import table1, table1_markdown
from modallock.stats.mixed import lme_fit_summary, lme_table, model_selection
from modallock.stats.montecarlo import DRBands, dr_jump_table, plot_dr_sweep
from modallock.stats.ttests import hypothesis_tests

log = logging.getLogger(__name__)


def _mkdirs(*paths) -> None:
    for path in paths:
        Path(path).parent.mkdir(parents=True, exist_ok=True)


def run_table1(glides_csv, table_csv, table_md, stats_cfg: dict) -> pd.DataFrame:
    """Table 1 from ``all.csv`` to ``table1.csv`` and ``table1.md``."""
    rows = read_glides(glides_csv, stats_cfg["min_subjects"])
    table = table1(rows)
    _mkdirs(table_csv, table_md)
    table.to_csv(table_csv, index=False)
    Path(table_md).write_text(table1_markdown(table, stats_cfg["table_digits"]))
    log.info("Table 1 from %d included glides of %d subjects", len(rows), rows["subject"].nunique())
    return table


def run_ttests(glides_csv, ttests_csv, stats_cfg: dict) -> pd.DataFrame:
    """The t-tests of Hypotheses 1 and 2 from ``all.csv`` to ``ttests.csv``."""
    rows = read_glides(glides_csv, stats_cfg["min_subjects"])
    t = stats_cfg["ttests"]
    table = hypothesis_tests(rows, stats_cfg["nominal_dr"], t["power_effect_dr"], t["power_alpha"], t["power_target"])
    _mkdirs(ttests_csv)
    table.to_csv(ttests_csv, index=False)
    log.info("t-tests:\n%s", table[["test", "statistic", "df", "p_value"]].to_string(index=False))
    return table


def run_mixed(glides_csv, lme_csv, selection_csv, fit_csv, stats_cfg: dict) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Table 2 (REML) and the ML model selection from ``all.csv``."""
    rows = read_glides(glides_csv, stats_cfg["min_subjects"])
    lme = stats_cfg["lme"]
    table, fit = lme_table(rows, lme["optimizers"], lme["loglik_tolerance"])
    selection = model_selection(rows, lme["optimizers"], lme["loglik_tolerance"], stats_cfg["model_selection"]["alpha"])
    _mkdirs(lme_csv, selection_csv, fit_csv)
    table.to_csv(lme_csv, index=False)
    selection.to_csv(selection_csv, index=False)
    lme_fit_summary(fit).to_csv(fit_csv, index=False)
    if not fit.converged:
        log.warning("REML fit NOT converged: %s", " | ".join(fit.messages))
    log.info("Table 2 (REML, %s, converged=%s):\n%s", fit.optimizer, fit.converged, table.to_string(index=False))
    log.info("model selection:\n%s", selection.drop(columns=["formula", "note"]).to_string(index=False))
    return table, selection


def _bands(mc_cfg: dict, jumps: list[float] | None = None) -> DRBands:
    """The DR bands of the config; warn if the glide starts too high for the largest jump."""
    bands = DRBands(f_low_hz=mc_cfg["f_low_hz"], gamma=mc_cfg["gamma"])
    f_A = bands.f_hz[0]
    largest = max(jumps or [mc_cfg["jump_hz"]])
    if mc_cfg["glide_hz"][0] > f_A - largest:
        log.warning(
            "montecarlo.glide_hz starts at %.1f Hz, above f_A - jump = %.1f Hz: jumps that would start below "
            "the glide start locked, and E[DR], SD[DR] depend on the glide range (the paper's values need a "
            "start below %.1f Hz)",
            mc_cfg["glide_hz"][0],
            f_A - largest,
            f_A - largest,
        )
    return bands


def run_montecarlo(out_csv, mc_cfg: dict) -> pd.DataFrame:
    """The paper's Monte Carlo (one row per mu) to ``dr_jump.csv``."""
    table = dr_jump_table(
        mc_cfg["mu_hz"],
        mc_cfg["sigma_hz"],
        mc_cfg["jump_hz"],
        mc_cfg["n_tokens"],
        mc_cfg["seed"],
        _bands(mc_cfg),
        tuple(mc_cfg["glide_hz"]),
    )
    _mkdirs(out_csv)
    table.to_csv(out_csv, index=False)
    log.info("Monte Carlo:\n%s", table.to_string(index=False))
    return table


def sweep_mu(mc_cfg: dict) -> np.ndarray:
    """The mu values of the figure (Hz), start to stop inclusive."""
    s = mc_cfg["sweep"]
    n = int(np.floor((s["mu_stop_hz"] - s["mu_start_hz"]) / s["mu_step_hz"] + 1e-9)) + 1
    return s["mu_start_hz"] + s["mu_step_hz"] * np.arange(n)


def run_sweep(main_csv, sweep_csv, figure_png, mc_cfg: dict) -> pd.DataFrame:
    """E[DR], SD[DR] over a range of mu and jump sizes to ``sweep_csv`` and a PNG figure."""
    s = mc_cfg["sweep"]
    bands = _bands(mc_cfg, s["jump_hz"])
    table = dr_jump_table(
        list(sweep_mu(mc_cfg)),
        mc_cfg["sigma_hz"],
        s["jump_hz"],
        s["n_tokens"],
        mc_cfg["seed"],
        bands,
        tuple(mc_cfg["glide_hz"]),
    )
    _mkdirs(sweep_csv, figure_png)
    table.to_csv(sweep_csv, index=False)
    u_A, u_a, u_b, u_B = bands.u
    nominal = (u_b - u_a) / (u_B - u_A)  # DR of the log-linear glide without a jump (1/3)
    plot_dr_sweep(table, figure_png, nominal_dr=nominal, paper=pd.read_csv(main_csv), bands=bands)
    log.info("sweep: %d rows, figure %s", len(table), figure_png)
    return table
