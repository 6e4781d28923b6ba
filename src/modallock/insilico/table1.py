"""The paper's Table 1 beside each gain's in-silico Table 1 (``table1_vs_paper.csv``)."""

from __future__ import annotations

import pandas as pd


def table1_vs_paper(tables: list[pd.DataFrame], gains: list) -> pd.DataFrame:
    """:func:`modallock.report.paper.compare_table1` of each gain's Table 1, one block of rows
    per gain (column ``gain_per_s``, 1/s) in the order of ``gains``.

    A gain whose Table 1 is empty (its cohort could not be analysed statistically; the note
    beside its ``table1.csv`` says why) has no rows; with none left the table has only the
    columns ``gain_per_s`` and ``condition``.
    """
    from ..report.paper import compare_table1

    parts = []
    for g, t in zip(gains, tables):
        if len(t) == 0:
            continue
        c = compare_table1(t.drop(columns=[k for k in ("note",) if k in t]))
        c.insert(0, "gain_per_s", float(g))
        parts.append(c)
    return pd.concat(parts, ignore_index=True) if parts else pd.DataFrame(columns=["gain_per_s", "condition"])
