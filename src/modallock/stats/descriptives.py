"""Table 1 of the paper: mean, SD and N of DR per condition, plus the pooled vowels.

Paper, "Results": Table 1 (eight conditions, fast/slow x fall/rise x [ɑ]/[i]) and the
pooled values in the text (all [i]: 0.320, 0.098, n = 427; all [ɑ]: 0.337, 0.098,
n = 429). SD is the sample standard deviation (ddof = 1), as R's ``sd``.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from modallock.design import CONDITIONS, IPA

TABLE1_COLUMNS = ("condition", "speed", "direction", "vowel", "mean", "sd", "n")


def condition_name(speed: str | None, direction: str | None, vowel: str) -> str:
    """The paper's row label, e.g. ``Fast fall [ɑ]``; ``All [i]`` for a pooled vowel."""
    if speed is None:
        return f"All [{IPA[vowel]}]"
    return f"{speed.capitalize()} {direction} [{IPA[vowel]}]"


def _summary(dr: pd.Series) -> tuple[float, float, int]:
    values = dr.to_numpy(dtype=float)
    n = values.size
    mean = float(values.mean()) if n else np.nan
    sd = float(values.std(ddof=1)) if n > 1 else np.nan
    return mean, sd, n


def table1(rows: pd.DataFrame) -> pd.DataFrame:
    """Mean, SD and N of DR per condition (paper's row order), then all [i], all [ɑ].

    Parameters
    ----------
    rows : DataFrame
        Included glides (columns ``vowel, direction, speed, dr``).

    Returns
    -------
    DataFrame
        Columns :data:`TABLE1_COLUMNS`; ``speed`` and ``direction`` are ``all`` on the
        pooled rows; ``mean``/``sd`` NaN where a cell has too few glides.
    """
    out = []
    for cond in CONDITIONS:
        cell = rows[
            (rows["vowel"] == cond.vowel) & (rows["direction"] == cond.direction) & (rows["speed"] == cond.speed)
        ]
        mean, sd, n = _summary(cell["dr"])
        out.append(
            (
                condition_name(cond.speed, cond.direction, cond.vowel),
                cond.speed,
                cond.direction,
                cond.vowel,
                mean,
                sd,
                n,
            )
        )
    for vowel in ("i", "a"):
        mean, sd, n = _summary(rows.loc[rows["vowel"] == vowel, "dr"])
        out.append((condition_name(None, None, vowel), "all", "all", vowel, mean, sd, n))
    return pd.DataFrame(out, columns=list(TABLE1_COLUMNS))


def table1_markdown(table: pd.DataFrame, digits: int = 3) -> str:
    """Markdown rendering of :func:`table1` (the paper's layout: Condition, Mean, SD, N)."""

    def fmt(x: float) -> str:
        return "–" if not np.isfinite(x) else f"{x:.{digits}f}"

    lines = [
        "Table 1: Duration Ratio (DR) per factor combination (included glides).",
        "",
        "| Condition | Mean | SD | N |",
        "|---|---:|---:|---:|",
    ]
    for i, r in table.iterrows():
        if r["speed"] == "all" and (i == 0 or table.loc[i - 1, "speed"] != "all"):
            lines.append("| | | | |")
        lines.append(f"| {r['condition']} | {fmt(r['mean'])} | {fmt(r['sd'])} | {int(r['n'])} |")
    return "\n".join(lines) + "\n"
