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
channel : int, optional
    The channel (0-based) of the subject's recording that holds the voice; empty = the
    config's ``recordings.channel``. A stereo lab recording and mono virtual subjects
    then run together.
"""

from __future__ import annotations

import re
from pathlib import Path

import pandas as pd

from .ids import RESERVED_IDS, SUBJECT_ID

REQUIRED_COLUMNS = ("subject_id", "n_blocks")
OPTIONAL_COLUMNS = ("seed", "synthetic", "notes", "channel")


class SheetError(ValueError):
    """A sheet (subjects.tsv, trials.csv) is malformed; the message names file, row and fix."""


def check_columns(
    path: Path, columns, required, optional, header: str, separator: str, error: type[ValueError] = SheetError
) -> None:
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
            f"{path}: missing column(s) {', '.join(missing)}; the header must be {header} (found: {', '.join(columns)})"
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
        raise SheetError(f"{path}, row {row} (line {row + 1}): column '{column}' must be >= {minimum}, got {number}")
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
        One row per subject, index ``subject_id``; ``n_blocks`` int, ``seed`` and
        ``channel`` nullable ``Int64``, ``synthetic`` and ``notes`` strings ('' where empty).

    Raises
    ------
    SheetError
        Missing or unknown columns, an invalid or duplicate ``subject_id``, a
        non-integer ``n_blocks`` or ``seed``: the message names the file and the row.
    """
    path = Path(path)
    if not path.is_file():
        raise SheetError(f"subjects sheet {path} does not exist; create it (see README, 'Subjects')")
    # pandas turns a row with one field too many into an index silently: count the fields first
    lines = path.read_text(encoding="utf-8", errors="replace").splitlines()
    width = len(lines[0].split("\t")) if lines else 0
    for n, line in enumerate(lines[1:], start=2):
        if line.strip() and len(line.split("\t")) > width:
            raise SheetError(
                f"{path}, line {n}: {len(line.split(chr(9)))} tab-separated fields, the header has {width}; a tab "
                f"inside a value (often in 'notes') splits it: replace that tab by a space"
            )
    try:
        raw = pd.read_csv(path, sep="\t", dtype=str, keep_default_na=False, comment=None)
    except pd.errors.ParserError as exc:
        # pandas: "Expected 5 fields in line 3, saw 6" -- most often a tab typed inside notes
        raise SheetError(
            f"{path}: a row has more fields than the header ({exc}); the sheet is tab-separated, so a tab "
            f"inside a value (often in 'notes') splits it: replace that tab by a space"
        ) from None
    except (pd.errors.EmptyDataError, UnicodeDecodeError) as exc:
        raise SheetError(
            f"{path} is not a readable tab-separated sheet ({exc}); write it as UTF-8 text with "
            f"the header subject_id, n_blocks, seed, synthetic, notes"
        ) from None
    raw.columns = [c.strip() for c in raw.columns]
    check_columns(
        path,
        list(raw.columns),
        REQUIRED_COLUMNS,
        OPTIONAL_COLUMNS,
        "tab-separated subject_id, n_blocks, seed, synthetic, notes",
        "tab",
    )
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
        if sid.lower() in RESERVED_IDS:
            raise SheetError(
                f"{path}, row {i} (line {i + 1}): subject_id {sid!r} is reserved (it names aggregate results "
                f"and targets: {', '.join(RESERVED_IDS)}); choose another id"
            )
        if sid.lower() in {k.lower() for k in seen} and sid not in seen:
            raise SheetError(
                f"{path}, row {i} (line {i + 1}): subject_id {sid!r} differs only in case from another row's; "
                f"the ids name folders, which collide on case-insensitive file systems: choose another id"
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
        channel_text = str(rec.get("channel", "")).strip()
        channel = _as_int(channel_text, path, i, "channel", 0) if channel_text else pd.NA
        records.append(
            {
                "subject_id": sid,
                "n_blocks": n_blocks,
                "seed": seed,
                "synthetic": str(rec.get("synthetic", "")).strip(),
                "notes": str(rec.get("notes", "")).strip(),
                "channel": channel,
            }
        )
    table = pd.DataFrame.from_records(records).set_index("subject_id")
    table["seed"] = table["seed"].astype("Int64")
    table["channel"] = table["channel"].astype("Int64")
    return table


def subject_channel(subjects: pd.DataFrame, subject: str, default: int) -> int:
    """The channel analysed for ``subject``: the sheet's ``channel`` if given, else ``default``
    (``recordings.channel``); a subject not in the sheet (a folder under recordings/) takes the default."""
    if subject in subjects.index and "channel" in subjects and not pd.isna(subjects.loc[subject, "channel"]):
        return int(subjects.loc[subject, "channel"])
    return int(default)
