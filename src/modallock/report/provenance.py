"""Provenance of a run: code version, configuration hash, software versions."""

from __future__ import annotations

import hashlib
import json
import platform
import subprocess
from datetime import datetime, timezone
from importlib import metadata
from pathlib import Path

PACKAGES = ("numpy", "scipy", "pandas", "statsmodels", "numba", "snakemake", "praat-parselmouth", "soundfile", "matplotlib")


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


def collect(config: dict, directory: str | Path = ".") -> dict:
    """Everything ``results/provenance.json`` records about a run."""
    import parselmouth

    versions = {"python": platform.python_version(), "praat": parselmouth.PRAAT_VERSION}
    for name in PACKAGES:
        try:
            versions[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            versions[name] = None
    return {
        "created_utc": datetime.now(timezone.utc).isoformat(timespec="seconds"),
        "git": git_state(directory),
        "config_sha256": config_hash(config),
        "versions": versions,
        "platform": platform.platform(),
    }
