"""Stale Snakemake locks after an interrupted run (``kill -9``, a crash, a power loss).

Snakemake locks the working directory while it runs and removes the lock when it ends;
a run killed with ``kill -9`` leaves it behind, and the next ``snakemake`` stops with
"Directory cannot be locked" until the user runs ``--unlock``. When the workflow is
parsed, :func:`clear_stale_locks` removes those lock files if no other Snakemake process
(a run, or a job it left running) works in the same directory. It only decides where it
can see the processes (Linux ``/proc``); elsewhere Snakemake's own message stands.

Imported when the workflow is parsed: standard library only.
"""

from __future__ import annotations

import os
from pathlib import Path


def _ancestors() -> set[int]:
    pids, pid = set(), os.getpid()
    while pid > 1 and pid not in pids:
        pids.add(pid)
        try:
            fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
            pid = int(fields[1])
        except (OSError, IndexError, ValueError):
            break
    return pids


def other_snakemake_here(workdir: str | Path) -> bool | None:
    """True if another Snakemake process (or one of its jobs) has ``workdir`` as working
    directory; None where processes cannot be inspected."""
    proc = Path("/proc")
    if not (proc / "self" / "cwd").exists():
        return None
    here = os.path.realpath(workdir)
    mine = _ancestors()
    for entry in proc.iterdir():
        if not entry.name.isdigit() or int(entry.name) in mine:
            continue
        try:
            cmdline = (entry / "cmdline").read_bytes()
            cwd = os.readlink(entry / "cwd")
        except OSError:
            continue
        if b"snakemake" in cmdline and os.path.realpath(cwd) == here:
            return True
    return False


def clear_stale_locks(workdir: str | Path = ".") -> list[str]:
    """Remove ``.snakemake/locks/*`` if no other Snakemake works in ``workdir``; return the files removed."""
    locks = Path(workdir, ".snakemake", "locks")
    files = sorted(p for p in locks.glob("*.lock")) if locks.is_dir() else []
    if not files or other_snakemake_here(workdir) is not False:
        return []
    removed = []
    for path in files:
        try:
            path.unlink()
            removed.append(str(path))
        except OSError:
            pass
    return removed
