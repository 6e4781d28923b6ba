"""Where a subject's recordings are and which files the analysis of a subject reads.

Imported when the workflow is parsed (``workflow/rules/analysis.smk``): it stays light
(standard library only; no pandas, NumPy, Praat or numba), and it never raises for one
subject's malformed content -- that is the job's to report, so that one bad subject
never stops the others. Errors here are about names that would break the targets of
the whole run (a folder name that cannot be an id, a reserved id, ids that differ only
in case).

The recordings contract (docs/recordings.md): ``recordings/{subject}/trials.csv`` with
``session.wav`` or the WAVs named in its ``file`` column, or several sessions
``recordings/{subject}/ses-1/``, ``ses-2/``, ... each such a folder.
"""

from __future__ import annotations

import csv
import hashlib
import json
import os
from pathlib import Path, PurePosixPath, PureWindowsPath

from ..ids import RESERVED_IDS, SESSION_DIR, SUBJECT_ID  # noqa: F401 - part of this module's interface

TRIALS_FILE = "trials.csv"
SESSION_FILE = "session.wav"


class RecordingError(ValueError):
    """A recording or its trials.csv breaks the recordings contract (message: file and fix)."""


def session_folders(folder: str | Path) -> list[tuple[str, Path]]:
    """The recording folders of one subject: ``[("", folder)]`` or ``[("ses-1", ...), ...]``.

    Raises
    ------
    RecordingError
        Both a ``trials.csv`` and ``ses-*`` folders, or neither; a ``ses-*`` folder
        without its ``trials.csv`` (its recording would otherwise be left out unseen).
    """
    folder = Path(folder)
    sessions = (
        sorted((p.name, p) for p in folder.iterdir() if p.is_dir() and SESSION_DIR.match(p.name))
        if folder.is_dir()
        else []
    )
    for _name, ses in sessions:
        if not (ses / TRIALS_FILE).is_file():
            raise RecordingError(
                f"{ses} has no {TRIALS_FILE}: that session would be left out of {folder.name}'s analysis; put "
                f"the session's {TRIALS_FILE} there (or move the folder out of {folder})"
            )
    if (folder / TRIALS_FILE).is_file():
        if sessions:
            raise RecordingError(
                f"{folder} holds both a {TRIALS_FILE} and session folders ({', '.join(s for s, _ in sessions)}); "
                f"move the single session into its own ses-<label>/ folder"
            )
        return [("", folder)]
    if not sessions:
        raise RecordingError(f"{folder / TRIALS_FILE} does not exist; every recording folder needs a {TRIALS_FILE}")
    return sessions


def _is_subject_folder(folder: Path) -> bool:
    if (folder / TRIALS_FILE).is_file():
        return True
    return any(p.is_dir() and SESSION_DIR.match(p.name) and (p / TRIALS_FILE).is_file() for p in folder.iterdir())


def discover_subjects(recordings_dir: str | Path) -> list[str]:
    """Subject ids = the folders of ``recordings_dir`` that hold a ``trials.csv`` (or ``ses-*/trials.csv``).

    Parameters
    ----------
    recordings_dir : path
        ``config['recordings']['dir']``; a missing folder means no real subjects.

    Returns
    -------
    list of str
        Sorted folder names.

    Raises
    ------
    RecordingError
        A folder name that cannot be a subject id, a reserved id, or two ids that differ
        only in case (they are one folder on a case-insensitive file system).
    """
    root = Path(recordings_dir)
    if not root.is_dir():
        return []
    subjects = []
    seen: dict[str, str] = {}
    for folder in sorted(p for p in root.iterdir() if p.is_dir()):
        if not _is_subject_folder(folder):
            continue
        name = folder.name
        if not SUBJECT_ID.match(name):
            raise RecordingError(
                f"{folder}: folder name {name!r} is not a valid subject id; rename the folder "
                f"using letters, digits, '_' and '-' only (it names the result files)"
            )
        if name.lower() in RESERVED_IDS:
            raise RecordingError(
                f"{folder}: {name!r} cannot be a subject id (it names aggregate results: "
                f"{', '.join(RESERVED_IDS)}); rename the folder"
            )
        if name.lower() in seen:
            raise RecordingError(
                f"{folder} and {root / seen[name.lower()]}: subject ids that differ only in case collide on "
                f"case-insensitive file systems (macOS, Windows); rename one of the folders"
            )
        seen[name.lower()] = name
        subjects.append(name)
    return subjects


def layout_notes(recordings_dir: str | Path) -> list[str]:
    """What under ``recordings_dir`` looks like a recording but is not analysed, and why.

    Returns
    -------
    list of str
        One sentence per folder: a ``Trials.csv`` in the wrong case, a subject folder
        nested one level deeper (``recordings/batch1/NEW3/``), a folder without a
        ``trials.csv``.
    """
    root = Path(recordings_dir)
    if not root.is_dir():
        return []
    notes = []
    for folder in sorted(p for p in root.iterdir() if p.is_dir()):
        if _is_subject_folder(folder):
            continue
        names = {p.name: p for p in folder.iterdir()}
        wrong_case = [n for n in names if n.lower() == TRIALS_FILE and n != TRIALS_FILE]
        nested = sorted(p.parent for p in folder.glob(f"*/{TRIALS_FILE}") if not SESSION_DIR.match(p.parent.name))
        if wrong_case:
            notes.append(
                f"{folder} is not analysed: it has {wrong_case[0]!r} but the schedule must be named "
                f"{TRIALS_FILE!r} (lower case); rename it"
            )
        elif nested:
            notes.append(
                f"{folder} is not analysed: it holds subject folders one level down "
                f"({', '.join(str(p) for p in nested)}); move each to {root}/<subject>/"
            )
        elif names:
            notes.append(f"{folder} is not analysed: it has no {TRIALS_FILE}")
    return notes


def subject_problems(folder: str | Path) -> list[str]:
    """What will stop a subject's job, said when the workflow is parsed (so a dry run shows it).

    Returns
    -------
    list of str
        A session folder without its ``trials.csv``, both a ``trials.csv`` and session
        folders, a session without its ``session.wav`` (and no ``file`` column).
    """
    folder = Path(folder)
    try:
        sessions = session_folders(folder)
    except RecordingError as exc:
        return [f"{exc} (subject {folder.name} will stop)"]
    notes = []
    for _, ses in sessions:
        if _file_column(ses / TRIALS_FILE) is None and not (ses / SESSION_FILE).is_file():
            notes.append(
                f"{ses} has a {TRIALS_FILE} but no {SESSION_FILE} (and no 'file' column): subject "
                f"{folder.name} will stop; put the session's recording there as {SESSION_FILE}"
            )
    return notes


def merge_subjects(
    real: list[str], synthetic: list[str], recordings_dir: str | Path, synthetic_dir: str | Path
) -> list[str]:
    """Real + synthetic subject ids; an id in both (in any case) is an error naming both folders."""
    lower = {s.lower(): s for s in synthetic}
    both = sorted(s for s in real if s.lower() in lower)
    if both:
        clashes = "; ".join(f"{Path(recordings_dir, s)} and {Path(synthetic_dir, lower[s.lower()])}" for s in both)
        raise RecordingError(
            f"subject id(s) {', '.join(both)} exist both as real recordings and in the synthetic "
            f"cohort ({clashes}); rename the folder under {recordings_dir} or remove the virtual "
            f"subject from the subjects sheet"
        )
    return sorted(real) + [s for s in synthetic if s not in real]


def inside(folder: Path, name: str) -> Path | None:
    """``folder / name`` if ``name`` is a relative path that stays inside ``folder``, else None.

    A symbolic link in the folder may point anywhere (a lab keeps its recordings on a data
    drive): :func:`recording_inputs` then tracks the link's target too.
    """
    if not name or PurePosixPath(name).is_absolute() or PureWindowsPath(name).is_absolute() or "\\" in name:
        return None
    if ".." in PurePosixPath(name).parts:
        return None
    return folder / name


def link_target(path: Path) -> Path | None:
    """The file a symbolic link (or a path through a linked folder) resolves to, if it differs; else None."""
    try:
        target = path.resolve(strict=True)
    except (OSError, RuntimeError):
        return None
    return target if target != path.absolute() else None


def _file_column(trials_csv: Path) -> list[str] | None:
    """The ``file`` values of a trials.csv (None: no such column, or unreadable)."""
    try:
        with open(trials_csv, newline="", encoding="utf-8") as fh:
            rows = list(csv.reader(fh, skipinitialspace=True))
    except (OSError, UnicodeDecodeError, csv.Error):
        return None
    if not rows:
        return None
    header = [c.strip() for c in rows[0]]
    if "file" not in header:
        return None
    k = header.index("file")
    return [r[k].strip() for r in rows[1:] if len(r) > k and r[k].strip()]


def recording_inputs(folder: str | Path) -> list[str]:
    """Every file the analysis of a subject reads: each session's trials.csv and its WAVs.

    Only existing files are listed (a missing WAV is reported by the job, naming the row,
    instead of stopping the whole run while the jobs are planned); a ``file`` path that
    leaves the folder is left out here and refused by the job. A WAV that is a symbolic
    link is listed with its target (the file actually read): replacing the target, or
    pointing the link elsewhere, reruns the subject.
    """
    folder = Path(folder)
    try:
        sessions = session_folders(folder)
    except RecordingError:
        return [str(folder / TRIALS_FILE)] if (folder / TRIALS_FILE).is_file() else []
    files: list[str] = []
    for _, ses in sessions:
        trials = ses / TRIALS_FILE
        files.append(str(trials))
        if link_target(trials) is not None:
            files.append(str(link_target(trials)))
        names = _file_column(trials)
        wavs = [SESSION_FILE] if names is None else names
        for name in dict.fromkeys(wavs):
            path = inside(ses, name)
            if path is not None and path.is_file():
                files.append(str(path))
                target = link_target(path)
                if target is not None:
                    files.append(str(target))
    return list(dict.fromkeys(files))


def content_digest(paths: list[str], cache_path: str | Path | None = None) -> dict[str, str]:
    """SHA-256 of each file's content: a rule ``params`` value, so that a recording replaced
    by another file (even one with an older time stamp) reruns its subject.

    Parameters
    ----------
    paths : list of str
    cache_path : path, optional
        A JSON file remembering digests by (size, mtime, ctime, inode): a file is read
        again only when one of them changed (``cp -p`` keeps the mtime but not the ctime
        or the inode). Unwritable: digests are computed every time.

    Returns
    -------
    dict
        path -> hex digest.
    """
    cache: dict = {}
    if cache_path is not None:
        try:
            cache = json.loads(Path(cache_path).read_text())
        except (OSError, ValueError):
            cache = {}
    out, changed = {}, False
    for path in paths:
        try:
            st = os.stat(path)
        except OSError:
            continue  # a missing input: Snakemake names it
        key = f"{st.st_size}:{st.st_mtime_ns}:{st.st_ctime_ns}:{st.st_ino}"
        hit = cache.get(path)
        if hit and hit[0] == key:
            out[path] = hit[1]
            continue
        h = hashlib.sha256()
        with open(path, "rb") as fh:
            for block in iter(lambda: fh.read(1 << 22), b""):
                h.update(block)
        out[path] = h.hexdigest()
        cache[path] = [key, out[path]]
        changed = True
    if changed and cache_path is not None:
        try:
            Path(cache_path).parent.mkdir(parents=True, exist_ok=True)
            tmp = Path(f"{cache_path}.tmp{os.getpid()}")
            tmp.write_text(json.dumps(cache))
            tmp.replace(cache_path)
        except OSError:
            pass
    return out
