"""Rule-facing wrapper: the paper-vs-project tables of the report, file to file."""

from __future__ import annotations

from pathlib import Path

import pandas as pd

from .paper import compare_montecarlo, compare_table1, compare_table2, compare_ttests


def write_paper_comparison(table1_csv, lme_csv, ttests_csv, montecarlo_csv, out: dict[str, str | Path]) -> None:
    """Write ``table1``, ``table2``, ``ttests`` and ``montecarlo`` comparisons to the paths in ``out``."""
    tables = {
        "table1": compare_table1(pd.read_csv(table1_csv)),
        "table2": compare_table2(pd.read_csv(lme_csv)),
        "ttests": compare_ttests(pd.read_csv(ttests_csv)),
        "montecarlo": compare_montecarlo(pd.read_csv(montecarlo_csv)),
    }
    for name, table in tables.items():
        Path(out[name]).parent.mkdir(parents=True, exist_ok=True)
        table.to_csv(out[name], index=False)
