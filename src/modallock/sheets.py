"""The subjects sheet ``config/subjects.tsv``: reading and validation.

Columns
-------
subject_id : str
    Letters, digits, ``_`` and ``-``; it names folders and files.
n_blocks : int
    Number of blocks of 24 trials (paper, "Experimental setup").
seed : int, optional
    Seed of the subject's trial list; empty derives it from ``subject_id`` and the
    config's ``seed``, so a list does not depend on which other subjects exist.
synthetic : str, optional
    Empty for a real subject (trial list and session playback are made, the recording
    goes to ``recordings/{subject_id}/``); a behaviour profile of the synthetic cohort
    (e.g. ``pass``, ``octave``, ``static``, ``narrow``) for a virtual subject.
notes : str, optional
    Free text.
"""

from __future__ import annotations

import re
from pathlib import Path

import pandas as pd

REQUIRED_COLUMNS = ("subject_id", "n_blocks")
OPTIONAL_COLUMNS = ("seed", "synthetic", "notes")
SUBJECT_ID = re.compile(r"^[A-Za-z0-9][A-Za-z0-9_-]*$")


class SheetError(ValueError):
    """A sheet (subjects.tsv, trials.csv) is malformed; the message names file, row and fix."""


def check_columns(path: Path, columns, required, optional, header: str, separator: str,
                  error: type[ValueError] = SheetError) -> None:
    """Stop with ``error`` naming ``path`` if a required column is missing or an unknown one is present.

    Parameters
    ----------
    path : Path
        The sheet, for the message.
    columns : sequence of str
        The header found.
    required, optional : sequence of str
        The columns the sheet must and may have.
    header : str
        The header to suggest in the message.
    separator : str
        ``tab`` or ``comma``: an unknown column is often a file with the wrong separator.
    """
    missing = [c for c in required if c not in columns]
    if missing:
        raise error(
            f"{path}: missing column(s) {', '.join(missing)}; the header must be {header} "
            f"(found: {', '.join(columns)})"
        )
    unknown = [c for c in columns if c not in tuple(required) + tuple(optional)]
    if unknown:
        raise error(
            f"{path}: unknown column(s) {', '.join(unknown)}; allowed: "
            f"{', '.join(tuple(required) + tuple(optional))} (is the file {separator}-separated?)"
        )


def _as_int(value: str, path: Path, row: int, column: str, minimum: int) -> int:
    text = str(value).strip()
    if not re.fullmatch(r"[+-]?\d+", text):
        raise SheetError(
            f"{path}, row {row} (line {row + 1}): column '{column}' must be an integer, got {text!r}; "
            f"write a whole number >= {minimum}"
        )
    number = int(text)
    if number < minimum:
        raise SheetError(
            f"{path}, row {row} (line {row + 1}): column '{column}' must be >= {minimum}, got {number}"
        )
    return number


def read_subjects(path: str | Path) -> pd.DataFrame:
    """Read and validate the subjects sheet.

    Parameters
    ----------
    path : path
        Tab-separated file with the columns described in the module docstring.

    Returns
    -------
    pandas.DataFrame
        One row per subject, index ``subject_id``; ``n_blocks`` int, ``seed`` nullable
        ``Int64``, ``synthetic`` and ``notes`` strings ('' where empty).

    Raises
    ------
    SheetError
        Missing or unknown columns, an invalid or duplicate ``subject_id``, a
        non-integer ``n_blocks`` or ``seed``: the message names the file and the row.
    """
    path = Path(path)
    if not path.is_file():
        raise SheetError(f"subjects sheet {path} does not exist; create it (see README, 'Subjects')")
    raw = pd.read_csv(path, sep="\t", dtype=str, keep_default_na=False, comment=None)
    raw.columns = [c.strip() for c in raw.columns]
    check_columns(path, list(raw.columns), REQUIRED_COLUMNS, OPTIONAL_COLUMNS,
                  "tab-separated subject_id, n_blocks, seed, synthetic, notes", "tab")
    if raw.empty:
        raise SheetError(f"{path}: no subjects listed; add at least one row")
    records = []
    seen: dict[str, int] = {}
    for i, rec in enumerate(raw.to_dict("records"), start=1):
        sid = rec["subject_id"].strip()
        if not SUBJECT_ID.match(sid):
            raise SheetError(
                f"{path}, row {i} (line {i + 1}): subject_id {sid!r} is not valid; use letters, "
                f"digits, '_' and '-' only (it names folders)"
            )
        if sid in seen:
            raise SheetError(
                f"{path}, row {i} (line {i + 1}): duplicate subject_id {sid!r} (first in row "
                f"{seen[sid]}); give every subject a unique id"
            )
        seen[sid] = i
        n_blocks = _as_int(rec["n_blocks"], path, i, "n_blocks", 1)
        seed_text = str(rec.get("seed", "")).strip()
        seed = _as_int(seed_text, path, i, "seed", 0) if seed_text else pd.NA
        records.append(
            {
                "subject_id": sid,
                "n_blocks": n_blocks,
                "seed": seed,
                "synthetic": str(rec.get("synthetic", "")).strip(),
                "notes": str(rec.get("notes", "")).strip(),
            }
        )
    table = pd.DataFrame.from_records(records).set_index("subject_id")
    table["seed"] = table["seed"].astype("Int64")
    return table
