"""Are two commits' outputs byte-identical? A full run of each, then their ``results/`` compared.

Run from the project root::

    python tools/byte_identity.py BEFORE [AFTER] [--targets all insilico] [--keep DIR]
    python tools/byte_identity.py --runs OLD_PROJECT NEW_PROJECT   # two runs already made

Each commit (``AFTER`` defaults to ``HEAD``) is checked out with ``git worktree add --detach``
in a temporary folder (or under ``--keep``), and ``snakemake --cores 2 TARGETS`` runs there with
that checkout's own package (``PYTHONPATH=<checkout>/src``), so the package installed here plays
no part. Then every file under each ``results/`` is hashed (:mod:`compare_results`): the
``name=value`` lines say how many files each run made, how many are identical, and each one that
differs or exists in one run only. Files that record when or where a run happened
(``results/provenance.json``, the report's HTML) are listed apart. Exits 1 when any file
differs. A refactor that must not change what the workflow makes is checked with it: a default
and an in-silico run take about 15 minutes per commit on 2 cores.
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
from pathlib import Path

from compare_results import compare

ROOT = Path(__file__).resolve().parents[1]


def checkout(ref: str, where: Path) -> Path:
    """A detached worktree of ``ref`` at ``where`` (the repository's own objects, no clone)."""
    subprocess.run(["git", "-C", str(ROOT), "worktree", "add", "--detach", str(where), ref], check=True)
    return where


def run(project: Path, targets: list[str]) -> None:
    """``snakemake --cores 2 TARGETS`` in ``project``, with that checkout's package."""
    env = {**os.environ, "PYTHONPATH": str(project / "src")}
    subprocess.run(["snakemake", "--cores", "2", *targets], cwd=project, env=env, check=True)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("refs", nargs="*", help="BEFORE [AFTER]: commits to run and compare")
    ap.add_argument("--runs", nargs=2, type=Path, metavar=("OLD", "NEW"), help="compare two runs already made")
    ap.add_argument("--targets", nargs="+", default=["all", "insilico"])
    ap.add_argument("--keep", type=Path, default=None, help="make the checkouts here and keep them")
    args = ap.parse_args()
    if args.runs:
        sys.exit(1 if compare(*args.runs) else 0)
    if not 1 <= len(args.refs) <= 2:
        ap.error("give BEFORE [AFTER] commits, or --runs OLD NEW")
    before, after = args.refs[0], args.refs[1] if len(args.refs) == 2 else "HEAD"
    base = args.keep or Path(tempfile.mkdtemp(prefix="byte_identity_"))
    base.mkdir(parents=True, exist_ok=True)
    projects = []
    for name, ref in (("before", before), ("after", after)):
        project = checkout(ref, base / name)
        run(project, args.targets)
        projects.append(project)
    bad = compare(*projects)
    if args.keep is None:
        for project in projects:
            subprocess.run(["git", "-C", str(ROOT), "worktree", "remove", "--force", str(project)], check=True)
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()
