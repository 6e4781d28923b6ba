"""The researcher's own exclusions: ``config/exclusions.tsv`` (``exclusions_sheet``).

Tab-separated, one row per glide excluded after listening or inspection::

    subject<TAB>trial<TAB>reason
    P02<TAB>17<TAB>laughed during the glide

The glide keeps its row in ``results/glides/all.csv`` with ``excluded = True``,
``included = False`` and ``exclusion_reason = manual: <reason>`` (whatever the automatic
verdict was: the researcher's decision is the one reported). Lines starting with ``#``
are comments.
"""

from __future__ import annotations

import csv
from pathlib import Path

import pandas as pd

from ..sheets import SheetError, check_columns

COLUMNS = ("subject", "trial", "reason")


def read_exclusions(path: str | Path) -> pd.DataFrame:
    """Read and check the sheet (columns, whole trial numbers, a reason, no duplicates).

    Raises
    ------
    SheetError
        Naming the file, the row and the fix.
    """
    path = Path(path)
    if not path.is_file():
        raise SheetError(
            f"exclusions sheet {path} does not exist; create it with the header "
            f"'subject<TAB>trial<TAB>reason' (it may have no rows)"
        )
    with open(path, newline="", encoding="utf-8") as fh:
        lines = [(n, line) for n, line in enumerate(fh, start=1) if line.strip() and not line.startswith("#")]
    if not lines:
        raise SheetError(f"{path} has no header; its first line must be 'subject<TAB>trial<TAB>reason'")
    rows = list(csv.reader([line for _, line in lines], delimiter="\t"))
    header = [c.strip() for c in rows[0]]
    check_columns(path, header, COLUMNS, (), "tab-separated subject, trial, reason", "tab")
    out, seen = [], {}
    for (line, _), values in zip(lines[1:], rows[1:]):
        where = f"{path}, line {line}"
        if len(values) != len(header):
            raise SheetError(
                f"{where}: {len(values)} field(s), the header has {len(header)}; separate the "
                f"columns by single tabs (a tab inside the reason splits it)"
            )
        rec = dict(zip(header, (v.strip() for v in values)))
        if not rec["trial"].isdigit():
            raise SheetError(f"{where}: trial must be a whole number, got {rec['trial']!r}")
        if not rec["reason"]:
            raise SheetError(
                f"{where}: give a reason (free text) for excluding trial {rec['trial']} of {rec['subject']}"
            )
        key = (rec["subject"], int(rec["trial"]))
        if key in seen:
            raise SheetError(
                f"{where}: subject {key[0]} trial {key[1]} is already excluded on line {seen[key]}; "
                f"keep one row per glide"
            )
        seen[key] = line
        out.append({"subject": key[0], "trial": key[1], "reason": rec["reason"], "line": line})
    return pd.DataFrame(out, columns=list(COLUMNS) + ["line"])


def apply_exclusions(glides: pd.DataFrame, path: str | Path) -> pd.DataFrame:
    """Mark the sheet's glides excluded (``manual: <reason>``); unknown subjects or trials are errors.

    Raises
    ------
    SheetError
        A row naming a subject or a trial that is not among the analysed glides.
    """
    sheet = read_exclusions(path)
    out = glides.copy()
    if sheet.empty:
        return out
    subjects = set(out["subject"].astype(str))
    index = {(str(s), int(t)): i for i, (s, t) in enumerate(zip(out["subject"], out["trial"]))}
    for row in sheet.itertuples(index=False):
        if row.subject not in subjects:
            raise SheetError(
                f"{path}, line {row.line}: unknown subject {row.subject!r} (analysed: "
                f"{', '.join(sorted(subjects)) or 'none'}); correct the id or delete the row"
            )
        i = index.get((row.subject, row.trial))
        if i is None:
            raise SheetError(
                f"{path}, line {row.line}: subject {row.subject} has no trial {row.trial}; "
                f"correct the trial number (see results/glides/{row.subject}.csv) or delete the row"
            )
        out.iloc[i, out.columns.get_loc("excluded")] = True
        out.iloc[i, out.columns.get_loc("included")] = False
        out.iloc[i, out.columns.get_loc("exclusion_reason")] = f"manual: {row.reason}"
    return out
