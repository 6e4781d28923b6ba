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


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("old", type=Path)
    ap.add_argument("new", type=Path)
    ap.add_argument("--volatile", nargs="*", default=list(VOLATILE))
    args = ap.parse_args()
    old, new = digests(args.old), digests(args.new)
    both = sorted(set(old) & set(new))
    compared = [f for f in both if f not in args.volatile]
    same = [f for f in compared if old[f] == new[f]]
    print(f"files_old={len(old)}")
    print(f"files_new={len(new)}")
    print(f"files_compared={len(compared)}")
    print(f"files_identical={len(same)}")
    for f in compared:
        if old[f] != new[f]:
            print(f"differs={f}")
    for f in sorted(set(old) - set(new)):
        print(f"only_old={f}")
    for f in sorted(set(new) - set(old)):
        print(f"only_new={f}")
    for f in both:
        if f in args.volatile:
            print(f"volatile={f} ({'identical' if old[f] == new[f] else 'differs'})")


if __name__ == "__main__":
    main()
