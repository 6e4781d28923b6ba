"""Reading and checking ``results/glides/all.csv`` for the statistics stage.

The file (written by the analysis stage) has one row per glide and exactly the
columns :data:`GLIDE_COLUMNS`. The statistics use the rows with ``included`` true
(qualified subject, full glide, not excluded, DR defined; paper, "Data analysis").
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from modallock.design import LEVELS, VOWELS

GLIDE_COLUMNS = (
    "subject",
    "trial",
    "vowel",
    "direction",
    "speed",
    "full",
    "excluded",
    "exclusion_reason",
    "qualified",
    "included",
    "t_A",
    "t_B",
    "t_a",
    "t_b",
    "dr",
)
BOOLEAN_COLUMNS = ("full", "excluded", "qualified", "included")
_TRUE = {"true", "1", "yes"}
_FALSE = {"false", "0", "no"}


class StatsInputError(ValueError):
    """``all.csv`` cannot be analysed; the message says what is missing and how to fix it."""


def _as_bool(series: pd.Series, column: str, source: str) -> pd.Series:
    text = series.astype(str).str.strip().str.lower()
    bad = ~text.isin(_TRUE | _FALSE)
    if bad.any():
        row = int(np.flatnonzero(bad.to_numpy())[0])
        raise StatsInputError(
            f"{source}, data row {row + 1}: column '{column}' must be True or False, got {series.iloc[row]!r}"
        )
    return text.isin(_TRUE)


def check_glides(glides: pd.DataFrame, source: str = "all.csv") -> pd.DataFrame:
    """Validate a glide table and return it with typed columns.

    Parameters
    ----------
    glides : DataFrame
        Rows of ``all.csv`` (columns :data:`GLIDE_COLUMNS`; booleans as True/False
        or text).
    source : str
        Name used in error messages (the file path).

    Returns
    -------
    DataFrame
        A copy with boolean flags, ``subject`` as str and ``dr`` as float.

    Raises
    ------
    StatsInputError
        Missing columns, unknown factor levels, non-boolean flags.
    """
    missing = [c for c in GLIDE_COLUMNS if c not in glides.columns]
    if missing:
        raise StatsInputError(
            f"{source} lacks the column(s) {', '.join(missing)}; it must have the columns "
            f"{', '.join(GLIDE_COLUMNS)} (written by the analysis stage)"
        )
    out = glides.copy()
    out["subject"] = out["subject"].astype(str)
    for column in BOOLEAN_COLUMNS:
        out[column] = _as_bool(out[column], column, source)
    for factor, levels in LEVELS.items():
        bad = ~out[factor].isin(levels)
        if bad.any():
            row = int(np.flatnonzero(bad.to_numpy())[0])
            raise StatsInputError(
                f"{source}, data row {row + 1}: {factor} {out[factor].iloc[row]!r} is not one of {', '.join(levels)}"
            )
    out["dr"] = pd.to_numeric(out["dr"], errors="coerce")
    return out


def analysis_rows(glides: pd.DataFrame, source: str = "all.csv", min_subjects: int = 2) -> pd.DataFrame:
    """The glides the statistics use: ``included`` true, checked for what the tests need.

    Parameters
    ----------
    glides : DataFrame
        Output of :func:`check_glides`.
    source : str
        Name used in error messages.
    min_subjects : int
        Fewest subjects with included glides (a random subject effect needs >= 2).

    Returns
    -------
    DataFrame
        The included rows, with a fresh index.

    Raises
    ------
    StatsInputError
        No glides at all; no qualified subject; included rows that are not qualified/full or lack DR;
        a vowel without included glides; fewer than ``min_subjects`` subjects.
    """
    if glides.empty:
        raise StatsInputError(
            f"{source} has no glide rows (only a header); the analysis stage found no glides -- "
            "are there recordings or a synthetic cohort in config/subjects.tsv?"
        )
    if not glides["qualified"].any():
        n_subj = glides["subject"].nunique()
        raise StatsInputError(
            f"{source}: no qualified subject (column 'qualified' is False for all {n_subj} subject(s) "
            f"and {len(glides)} glide(s)); the statistics need glides of qualified subjects -- check the "
            "analysis stage's qualification step or the cohort"
        )
    rows = glides[glides["included"]].reset_index(drop=True)
    for flag in ("qualified", "full"):
        bad = ~rows[flag]
        if bad.any():
            r = rows[bad].iloc[0]
            raise StatsInputError(
                f"{source}: glide subject={r['subject']} trial={r['trial']} is included but not {flag}; "
                "'included' must imply qualified and full"
            )
    no_dr = ~np.isfinite(rows["dr"].to_numpy(dtype=float))
    if no_dr.any():
        r = rows[no_dr].iloc[0]
        raise StatsInputError(
            f"{source}: glide subject={r['subject']} trial={r['trial']} is included but has no DR value; "
            "an included glide must have a DR"
        )
    if rows.empty:
        raise StatsInputError(f"{source}: no included glide (column 'included' is False everywhere)")
    for vowel in VOWELS:
        if not (rows["vowel"] == vowel).any():
            raise StatsInputError(
                f"{source}: no included glide of vowel '{vowel}'; the vowel comparison (Hypothesis 1, "
                "Table 2) needs included glides of both vowels a and i"
            )
    subjects = sorted(rows["subject"].unique())
    if len(subjects) < min_subjects:
        raise StatsInputError(
            f"{source}: included glides come from {len(subjects)} subject(s) ({', '.join(subjects)}); "
            f"the mixed model with a random subject intercept needs at least {min_subjects} subjects"
        )
    return rows


def read_glides(path: str | Path, min_subjects: int = 2) -> pd.DataFrame:
    """Read ``all.csv`` and return its analysis rows (see :func:`analysis_rows`)."""
    path = Path(path)
    if not path.exists():
        raise StatsInputError(f"{path} does not exist; it is made by the analysis stage")
    glides = pd.read_csv(path, dtype={"subject": str, "exclusion_reason": str}, keep_default_na=True)
    return analysis_rows(check_glides(glides, str(path)), str(path), min_subjects)
