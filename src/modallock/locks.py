"""Stale Snakemake locks after an interrupted run (``kill -9``, a crash, a power loss).

Snakemake locks the working directory while it runs and removes the lock when it ends;
a run killed with ``kill -9`` leaves it behind, and the next ``snakemake`` stops with
"Directory cannot be locked" until the user runs ``--unlock``. When the workflow is
parsed, :func:`clear_stale_locks` looks at the processes working in the same directory
(Linux ``/proc``; elsewhere Snakemake's own message stands):

* a Snakemake run (its main process): the lock is its own, left alone;
* no run, but jobs the killed run had started (a rule's script from
  ``.snakemake/scripts/``, or Snakemake in its job mode): they are still writing their
  outputs, so the lock stays and :class:`LockHeldError` names them and says to wait;
* neither: the lock is stale and removed.

A process that merely mentions Snakemake (``tail -f .snakemake/log/...snakemake.log``,
an editor) is neither a run nor a job.

Imported when the workflow is parsed: standard library only.
"""

from __future__ import annotations

import os
from pathlib import Path

#: Where Snakemake writes the scripts of ``script:`` rules that its jobs run.
SCRIPTS_DIR = os.path.join(".snakemake", "scripts")
#: Arguments with which Snakemake starts itself as one job of a run (not a run of its own).
JOB_MODE_ARGS = ("subprocess", "remote")


class LockHeldError(RuntimeError):
    """The lock of a killed run is held by the jobs it left running (message: which, and what to do)."""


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


def process_kind(argv: list[str]) -> str:
    """``'run'``, ``'job'`` or ``''`` for a command line (split into its arguments).

    ``run``: Snakemake itself (``snakemake ...``, ``python -m snakemake ...``,
    ``python .../bin/snakemake ...``) not in its job mode; ``job``: a rule's script run
    from ``.snakemake/scripts/``, or Snakemake in its job mode (``--mode subprocess``);
    ``''``: anything else, e.g. ``tail -f .snakemake/log/x.snakemake.log``.
    """
    if not argv:
        return ""
    names = [os.path.basename(a) for a in argv]
    program = names[0]
    rest = argv[1:]
    if program.startswith("python"):
        # skip the interpreter's own options; then a script, or -m a module
        i = 0
        while i < len(rest) and rest[i].startswith("-") and rest[i] != "-m":
            i += 1
        if i < len(rest) and rest[i] == "-m":
            is_snakemake = i + 1 < len(rest) and rest[i + 1] == "snakemake"
            rest = rest[i + 2 :]
        elif i < len(rest):
            script = rest[i]
            if SCRIPTS_DIR in os.path.normpath(script):
                return "job"
            is_snakemake = os.path.basename(script) == "snakemake"
            rest = rest[i + 1 :]
        else:
            return ""
    else:
        is_snakemake = program == "snakemake"
    if not is_snakemake:
        return ""
    for k, arg in enumerate(rest):
        value = (
            arg.split("=", 1)[1]
            if arg.startswith("--mode=")
            else (rest[k + 1] if arg == "--mode" and k + 1 < len(rest) else None)
        )
        if value in JOB_MODE_ARGS:
            return "job"
    return "run"


def snakemake_processes(workdir: str | Path) -> list[tuple[int, str, str]] | None:
    """Snakemake runs and jobs (other than this process and its ancestors) working in ``workdir``.

    Returns
    -------
    list of (pid, kind, command line) or None
        ``kind`` from :func:`process_kind`; None where processes cannot be inspected.
    """
    proc = Path("/proc")
    if not (proc / "self" / "cwd").exists():
        return None
    here = os.path.realpath(workdir)
    mine = _ancestors()
    found = []
    for entry in proc.iterdir():
        if not entry.name.isdigit() or int(entry.name) in mine:
            continue
        try:
            argv = [a.decode(errors="replace") for a in (entry / "cmdline").read_bytes().split(b"\0") if a]
            cwd = os.readlink(entry / "cwd")
        except OSError:
            continue
        if os.path.realpath(cwd) != here:
            continue
        kind = process_kind(argv)
        if kind:
            found.append((int(entry.name), kind, " ".join(argv)))
    return sorted(found)


def clear_stale_locks(workdir: str | Path = ".") -> list[str]:
    """Remove ``.snakemake/locks/*`` if no Snakemake run or job works in ``workdir``; return the files removed.

    Raises
    ------
    LockHeldError
        Locks are there, no run holds them, but jobs of the killed run still do: the
        message lists them (pid, command) and says to wait for them.
    """
    locks = Path(workdir, ".snakemake", "locks")
    files = sorted(p for p in locks.glob("*.lock")) if locks.is_dir() else []
    if not files:
        return []
    found = snakemake_processes(workdir)
    if found is None or any(kind == "run" for _, kind, _ in found):
        return []
    if found:
        listed = "; ".join(f"pid {pid}: {cmd}" for pid, _, cmd in found)
        raise LockHeldError(
            f"the run that locked {os.path.realpath(workdir)} was interrupted, but {len(found)} of its job "
            f"process(es) still write their outputs ({listed}). Wait for them to finish (or end them: kill "
            f"{' '.join(str(pid) for pid, _, _ in found)}), then run snakemake again: the lock is then removed "
            f"and their unfinished jobs are run again"
        )
    removed = []
    for path in files:
        try:
            path.unlink()
            removed.append(str(path))
        except OSError:
            pass
    return removed
