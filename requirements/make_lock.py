"""Write ``requirements/lock.txt``: the exact versions the documented figures were measured with.

The documented figures (docs/*.md) were measured in the environment that runs this script.
The lock is made from a *fresh* virtual environment, so that it lists exactly what a new
user's ``pip install -e ".[test]"`` brings and nothing that merely happens to be installed
here: the fresh environment installs the project with its test extra, each distribution
held at the version installed in this environment (pip's ``--constraint``), and its
``pip freeze`` (the project itself left out) is the lock, headed by the Python version.

Usage: ``python requirements/make_lock.py [--out requirements/lock.txt]`` (a few minutes;
the packages come from the package index pip is configured with).
"""

from __future__ import annotations

import argparse
import platform
import subprocess
import sys
import tempfile
from datetime import datetime, timezone
from pathlib import Path

PROJECT = Path(__file__).resolve().parents[1]


def pins(python: str | Path) -> list[str]:
    """``name==version`` lines of ``pip freeze`` for the interpreter ``python``, the project left out."""
    proc = subprocess.run([str(python), "-m", "pip", "freeze", "--exclude-editable", "--all"], check=True,
                          capture_output=True, text=True)
    lines = [line.strip() for line in proc.stdout.splitlines()]
    return sorted((line for line in lines if "==" in line and not line.lower().startswith("modallock==")),
                  key=str.lower)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--out", type=Path, default=PROJECT / "requirements" / "lock.txt")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory(prefix="modallock-lock-") as tmp:
        tmp = Path(tmp)
        constraints = tmp / "measured.txt"
        constraints.write_text("\n".join(pins(sys.executable)) + "\n")
        subprocess.run([sys.executable, "-m", "venv", str(tmp / "venv")], check=True)
        python = tmp / "venv" / "bin" / "python"
        subprocess.run([str(python), "-m", "pip", "install", "--quiet", "--constraint", str(constraints),
                        "-e", f"{PROJECT}[test]"], check=True)
        locked = [p for p in pins(python) if p.split("==")[0].lower() not in ("pip", "setuptools", "wheel")]
        version = subprocess.run([str(python), "-c", "import platform; print(platform.python_version())"],
                                 check=True, capture_output=True, text=True).stdout.strip()
    header = [
        "# Exact versions the documented figures (docs/) were measured with: modallock's",
        "# dependencies with the test extra, as a fresh virtual environment installs them.",
        '# Install:  python3 -m pip install -c requirements/lock.txt -e ".[test]"',
        f"# Made by:  python requirements/make_lock.py  ({datetime.now(timezone.utc):%Y-%m-%d}, "
        f"{platform.system()} {platform.machine()})",
        "# results/provenance.json lists every installed version that differs from these.",
        f"# python_version == {version}",
    ]
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text("\n".join(header + locked) + "\n")
    print(f"lock_file={args.out}")
    print(f"locked_packages={len(locked)}")
    print(f"python_version={version}")


if __name__ == "__main__":
    main()
