"""Byte-for-byte comparison of two runs' ``results/`` folders (e.g. main and a branch).

Run::

    python tools/compare_results.py OLD_PROJECT NEW_PROJECT

Hashes (SHA-256) every file under each project's ``results/`` and prints ``name=value``
lines: the files in both, how many are identical, and each file that differs or is in
one run only. Files that record when or where a run happened, not what it made, are
listed apart (``--volatile``, default: ``results/provenance.json``, the report's HTML).
"""

from __future__ import annotations

import argparse
import hashlib
from pathlib import Path

VOLATILE = ("results/provenance.json", "results/report.html")


def digests(root: Path) -> dict[str, str]:
    out = {}
    for path in sorted((root / "results").rglob("*")):
        if path.is_file():
            out[str(path.relative_to(root))] = hashlib.sha256(path.read_bytes()).hexdigest()
    return out


def compare(old_root: Path, new_root: Path, volatile=VOLATILE) -> int:
    """Print the comparison's ``name=value`` lines; return how many files differ or are in one run only."""
    old, new = digests(old_root), digests(new_root)
    both = sorted(set(old) & set(new))
    compared = [f for f in both if f not in volatile]
    same = [f for f in compared if old[f] == new[f]]
    print(f"files_old={len(old)}")
    print(f"files_new={len(new)}")
    print(f"files_compared={len(compared)}")
    print(f"files_identical={len(same)}")
    for f in compared:
        if old[f] != new[f]:
            print(f"differs={f}")
    only_old, only_new = sorted(set(old) - set(new)), sorted(set(new) - set(old))
    for f in only_old:
        print(f"only_old={f}")
    for f in only_new:
        print(f"only_new={f}")
    for f in both:
        if f in volatile:
            print(f"volatile={f} ({'identical' if old[f] == new[f] else 'differs'})")
    return len(compared) - len(same) + len(only_old) + len(only_new)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("old", type=Path)
    ap.add_argument("new", type=Path)
    ap.add_argument("--volatile", nargs="*", default=list(VOLATILE))
    args = ap.parse_args()
    compare(args.old, args.new, args.volatile)


if __name__ == "__main__":
    main()
