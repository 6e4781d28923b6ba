"""Provenance of a run: code version, configuration hash, software versions and the lock.

``requirements/lock.txt`` holds the exact versions the documented figures were measured
with (made by ``requirements/make_lock.py``); :func:`lock_differences` lists every package
whose installed version is not the locked one, so a result made with another Praat (whose
pitch changes f0) or another numpy says so in ``results/provenance.json``.

Standard library only at import time: the workflow imports this module when it is parsed.
"""

from __future__ import annotations

import hashlib
import json
import platform
import re
import subprocess
from datetime import UTC, datetime
from importlib import metadata
from pathlib import Path

PACKAGES = (
    "numpy",
    "scipy",
    "pandas",
    "statsmodels",
    "numba",
    "snakemake",
    "praat-parselmouth",
    "soundfile",
    "matplotlib",
)


def config_hash(config: dict) -> str:
    """SHA-256 of the configuration, independent of key order."""
    return hashlib.sha256(json.dumps(config, sort_keys=True, default=str).encode()).hexdigest()


def git_state(directory: str | Path = ".") -> dict:
    """``{"commit": sha or None, "dirty": bool or None}`` of the git work tree at ``directory``."""

    def git(*args):
        return subprocess.run(["git", *args], cwd=directory, capture_output=True, text=True, timeout=20)

    try:
        head = git("rev-parse", "HEAD")
        if head.returncode != 0:
            return {"commit": None, "dirty": None}
        status = git("status", "--porcelain", "--untracked-files=no")
        return {"commit": head.stdout.strip(), "dirty": bool(status.stdout.strip())}
    except (OSError, subprocess.TimeoutExpired):
        return {"commit": None, "dirty": None}


def _canonical(name: str) -> str:
    """A distribution name as pip compares them (PEP 503): ``Praat_Parselmouth`` -> ``praat-parselmouth``."""
    return re.sub(r"[-_.]+", "-", name).lower()


def read_lock(path: str | Path) -> tuple[str | None, dict[str, str]]:
    """The Python version and the ``name==version`` pins of a lock file.

    Parameters
    ----------
    path : path
        ``requirements/lock.txt``: ``name==version`` lines, ``#`` comments, and one comment
        ``# python_version == X.Y.Z``.

    Returns
    -------
    python : str or None
        The locked Python version (None if the file does not say).
    pins : dict
        Canonical distribution name -> version.

    Raises
    ------
    ValueError
        A line that is neither a comment nor an exact pin, naming the file and the line.
    """
    path = Path(path)
    python, pins = None, {}
    for number, raw in enumerate(path.read_text(encoding="utf-8").splitlines(), start=1):
        line = raw.strip()
        found = re.fullmatch(r"#\s*python_version\s*==\s*(\S+)", line)
        if found:
            python = found.group(1)
            continue
        if not line or line.startswith("#"):
            continue
        pin = re.fullmatch(r"([A-Za-z0-9][A-Za-z0-9._-]*)(\[[^]]*\])?\s*==\s*([^\s;#]+)\s*(;.*)?", line)
        if pin is None:
            raise ValueError(
                f"{path}, line {number}: {line!r} is not an exact pin name==version; "
                f"regenerate the lock with python requirements/make_lock.py"
            )
        pins[_canonical(pin.group(1))] = pin.group(3)
    return python, pins


def lock_differences(lock_path: str | Path) -> dict:
    """Which installed versions differ from the lock.

    Returns
    -------
    dict
        ``{"lock": path, "python": {"locked", "installed"} or None, "packages": {name:
        {"locked", "installed"}}}``: ``python`` is None when it matches, ``packages`` holds
        only the packages that differ (``installed`` None: not installed); empty when the run
        used exactly the locked versions.
    """
    python, pins = read_lock(lock_path)
    installed_python = platform.python_version()
    packages = {}
    for name, locked in sorted(pins.items()):
        try:
            installed = metadata.version(name)
        except metadata.PackageNotFoundError:
            installed = None
        if installed != locked:
            packages[name] = {"locked": locked, "installed": installed}
    return {
        "lock": str(lock_path),
        "python": None if python in (None, installed_python) else {"locked": python, "installed": installed_python},
        "packages": packages,
    }


def collect(config: dict, directory: str | Path = ".", lock_path: str | Path | None = None) -> dict:
    """Everything ``results/provenance.json`` records about a run (``lock`` only with ``lock_path``)."""
    import parselmouth

    versions = {"python": platform.python_version(), "praat": parselmouth.PRAAT_VERSION}
    for name in PACKAGES:
        try:
            versions[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            versions[name] = None
    record = {
        "created_utc": datetime.now(UTC).isoformat(timespec="seconds"),
        "git": git_state(directory),
        "config_sha256": config_hash(config),
        "versions": versions,
        "platform": platform.platform(),
    }
    if lock_path is not None:
        record["differs_from_lock"] = lock_differences(lock_path)
    return record
