"""File-to-file steps of the report (called by ``workflow/scripts/{paper_comparison,
report_figures,provenance}.py``, one per rule).

Each imports what its rule needs inside the function, so that an edit to the figure code
does not rerun the comparison tables (see :mod:`modallock.codeinputs`).
"""

from __future__ import annotations

import json
import logging
from pathlib import Path

log = logging.getLogger(__name__)


def run_paper_comparison(table1_csv, lme_csv, ttests_csv, montecarlo_csv, out: dict[str, str | Path]) -> None:
    """Write ``table1``, ``table2``, ``ttests`` and ``montecarlo`` comparisons to the paths in ``out``."""
    import pandas as pd

    from .paper import compare_montecarlo, compare_table1, compare_table2, compare_ttests

    tables = {
        "table1": compare_table1(pd.read_csv(table1_csv)),
        "table2": compare_table2(pd.read_csv(lme_csv)),
        "ttests": compare_ttests(pd.read_csv(ttests_csv)),
        "montecarlo": compare_montecarlo(pd.read_csv(montecarlo_csv)),
    }
    for name, table in tables.items():
        Path(out[name]).parent.mkdir(parents=True, exist_ok=True)
        table.to_csv(out[name], index=False)
    log.info("wrote %s", [str(out[name]) for name in tables])


def run_report_figures(glides_csv, table1_csv, predicted_csv, sketch_rise_csv, sketch_fall_csv, jumps_csv,
                       dr_by_condition_png, predicted_vs_observed_png, locking_sketch_png) -> None:
    """DR per subject and condition; predicted vs observed DR; the locking sketch (three PNGs)."""
    from .figures import plot_dr_by_condition, plot_locking_sketch, plot_predicted_vs_observed

    per_subject = plot_dr_by_condition(glides_csv, dr_by_condition_png)
    log.info("DR by condition: %d subject x condition cells", len(per_subject))
    table = plot_predicted_vs_observed(predicted_csv, table1_csv, predicted_vs_observed_png)
    log.info("predicted vs observed:\n%s", table.to_string())
    plot_locking_sketch(sketch_rise_csv, sketch_fall_csv, jumps_csv, locking_sketch_png)


def run_provenance(config: dict, project_dir, lock_txt, provenance_json) -> dict:
    """``results/provenance.json``: git state, config hash, versions and their difference from the lock."""
    from .provenance import collect

    record = collect(config, directory=project_dir, lock_path=lock_txt)
    with open(provenance_json, "w") as fh:
        json.dump(record, fh, indent=2)
    log.info("provenance: %s", record["git"])
    return record
