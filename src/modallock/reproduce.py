"""Copies of the workflow, and do two runs of it give the same outputs? (byte for byte, bar
the creation time).

Used by the tests (temporary copies on tiny configs), by the cluster test and
``perf/slurm_overhead.py`` to compare a run under the Slurm profile with a local
``--cores 2`` run of the same workflow, and by ``studies/insilico_voicing_convention.py``.
"""

from __future__ import annotations

import json
import shutil
from pathlib import Path

#: What a copy of the workflow needs to run on its own (tests, benchmarks): the copy runs its
#: own package sources (``src`` on PYTHONPATH), as a checkout does, finds its workflow profile
#: (``profiles``) and the lock file that provenance compares with (``requirements``).
WORKFLOW_PARTS = ("Snakefile", "config", "workflow", "profiles", "src", "requirements")

#: Files whose content legitimately differs between runs, and the JSON keys that do:
#: ``results/provenance.json`` records when it was written.
VOLATILE_JSON_KEYS = {"provenance.json": ("created_utc",)}


def copy_workflow(project: str | Path, root: str | Path) -> Path:
    """Copy the workflow at ``project`` to ``root`` (created if missing) with empty data folders.

    Returns
    -------
    pathlib.Path
        ``root``; run Snakemake there with ``PYTHONPATH=root/src`` so that the copy runs its
        own package sources.
    """
    project, root = Path(project), Path(root)
    root.mkdir(parents=True, exist_ok=True)
    for part in WORKFLOW_PARTS:
        src = project / part
        if src.is_dir():
            shutil.copytree(src, root / part, ignore=shutil.ignore_patterns("__pycache__", "*.egg-info"))
        else:
            shutil.copy2(src, root / part)
    for folder in ("stimuli", "recordings", "results", "logs"):
        (root / folder).mkdir(exist_ok=True)
    return root


def comparable_bytes(path: Path) -> bytes:
    """The file's bytes; for a file of ``VOLATILE_JSON_KEYS``, its JSON without those keys."""
    keys = VOLATILE_JSON_KEYS.get(path.name)
    if keys is None:
        return path.read_bytes()
    record = json.loads(path.read_text())
    for key in keys:
        record.pop(key, None)
    return json.dumps(record, sort_keys=True).encode()


def output_files(folder: str | Path) -> list[str]:
    """Every file under ``folder`` as a sorted list of paths relative to it (POSIX form)."""
    folder = Path(folder)
    return sorted(p.relative_to(folder).as_posix() for p in folder.rglob("*") if p.is_file())


def differing_outputs(first: str | Path, second: str | Path) -> list[str]:
    """Differences between two output folders (e.g. two runs' ``results/``).

    Parameters
    ----------
    first, second : path
        The folders to compare, file by file.

    Returns
    -------
    list of str
        One line per difference: ``"only in <folder>: <file>"`` or ``"differs: <file>"``;
        empty when every file is present in both and byte-identical (``provenance.json``
        compared without its ``created_utc``).
    """
    first, second = Path(first), Path(second)
    files_first, files_second = set(output_files(first)), set(output_files(second))
    lines = [f"only in {first}: {f}" for f in sorted(files_first - files_second)]
    lines += [f"only in {second}: {f}" for f in sorted(files_second - files_first)]
    lines += [
        f"differs: {f}"
        for f in sorted(files_first & files_second)
        if comparable_bytes(first / f) != comparable_bytes(second / f)
    ]
    return lines
