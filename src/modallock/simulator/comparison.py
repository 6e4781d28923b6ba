"""The simulator's variants side by side (``comparison.csv`` and ``comparison.md``).

Any table with the ``jumps.csv`` columns and ``source`` takes part: the stage's own
``jumps.csv`` (one row per glide and variant) and a peer synthesiser's, e.g. VocalTractLab's
``vtl/jumps.csv`` (:mod:`modallock.peer_vtl`), which has no physics rows.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

#: Columns of the side-by-side comparison of the variants (and of any peer's jumps.csv).
COMPARISON_COLUMNS = (
    "source",
    "glide",
    "direction",
    "f1_hz",
    "n_jumps",
    "jump_from_hz",
    "jump_to_hz",
    "jump_hz",
    "lock_f0_hz",
    "lock_over_f1",
    "phi_hz",
    "lock_duration_s",
    "physics_passes",
    "physics_failed",
    "operating_point",
)


def comparison_table(jumps_tables: list[pd.DataFrame], physics: pd.DataFrame | None = None) -> pd.DataFrame:
    """The variants side by side: jumps, plateau relative to F1, φ, and the physics verdict.

    Parameters
    ----------
    jumps_tables : list of pandas.DataFrame
        Tables with the ``jumps.csv`` columns and ``source`` (this stage's, a peer
        synthesiser's), in the order of the rows wanted.
    physics : pandas.DataFrame, optional
        ``physics.csv``: adds the verdict where a (glide, source) has a physics row (a peer
        without one gets NaN); without it every verdict is NaN.
    """
    jumps = pd.concat(jumps_tables, ignore_index=True)
    out = jumps.assign(
        jump_hz=jumps["jump_to_hz"] - jumps["jump_from_hz"], lock_over_f1=jumps["lock_f0_hz"] / jumps["f1_hz"]
    )
    if physics is not None:
        ph = physics[["glide", "source", "passes", "failed", "operating_point"]]
        out = out.merge(
            ph.rename(columns={"passes": "physics_passes", "failed": "physics_failed"}),
            on=["glide", "source"],
            how="left",
        )
    else:
        out = out.assign(physics_passes=np.nan, physics_failed=np.nan, operating_point=np.nan)
    return out[list(COMPARISON_COLUMNS)]


def markdown_table(table: pd.DataFrame) -> str:
    """A plain Markdown table of ``table`` (numbers to 3 significant digits, NaN as –)."""

    def cell(x) -> str:
        if isinstance(x, (float, np.floating)):
            return "–" if not np.isfinite(x) else f"{x:.3g}"
        return "–" if x is None or (isinstance(x, float) and np.isnan(x)) else str(x)

    lines = ["| " + " | ".join(map(str, table.columns)) + " |", "|" + "---|" * len(table.columns)]
    lines += ["| " + " | ".join(cell(x) for x in row) + " |" for row in table.itertuples(index=False)]
    return "\n".join(lines) + "\n"
