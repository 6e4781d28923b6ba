"""Shared test helpers: the project's config, and real Snakemake runs in a temp copy."""

from __future__ import annotations

import copy
import fcntl
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import pytest
import yaml

PROJECT = Path(__file__).resolve().parents[1]

from modallock.reproduce import copy_workflow  # noqa: E402

#: The test being set up or run: a real Snakemake run is allowed only in a test marked
#: ``workflow``, so that ``-m "not workflow"`` leaves out every one of them.
_CURRENT: dict = {}


@pytest.hookimpl(tryfirst=True)
def pytest_runtest_setup(item):
    _CURRENT["item"] = item


#: the xdist group of the tests that share the tiny pipeline's run (``tiny_run``)
TINY_PIPELINE_GROUP = "tiny_pipeline"


@pytest.hookimpl(tryfirst=True)
def pytest_collection_modifyitems(items):
    """One xdist group per test file, unless the file names one of its own (``--dist loadgroup``
    in ``addopts``): a file's tests share its module fixtures in one worker, and the files that
    share a session fixture's run (``tiny_run``) name one group, so that the run is made once."""
    for item in items:
        if item.get_closest_marker("xdist_group") is None:
            item.add_marker(pytest.mark.xdist_group(item.nodeid.split("::")[0]))


#: the environment variable naming the session's numba cache of the compiled kernels (below)
KERNEL_CACHE_ENV = "MODALLOCK_TEST_KERNEL_CACHE"
#: numba's cache files, and the project's stamp of the kernel sources beside them
KERNEL_CACHE_FILES = ("*.nbi", "*.nbc", "kernels.sources")


def pytest_configure(config):
    """The controller (or the only process) names one folder for the session's kernel cache;
    the xdist workers it starts inherit the name."""
    if not hasattr(config, "workerinput") and KERNEL_CACHE_ENV not in os.environ:
        os.environ[KERNEL_CACHE_ENV] = tempfile.mkdtemp(prefix="modallock-kernels-")
        config._modallock_kernel_cache = os.environ[KERNEL_CACHE_ENV]


def pytest_unconfigure(config):
    folder = getattr(config, "_modallock_kernel_cache", None)
    if folder is not None:
        shutil.rmtree(folder, ignore_errors=True)
        os.environ.pop(KERNEL_CACHE_ENV, None)


def kernel_cache() -> Path | None:
    """The package sources of a workflow copy whose numba kernels are compiled and cached, made
    once per test session (the first caller builds it, under a lock, the others wait for it).

    Every new workflow copy is seeded with its cache files, as a user's checkout keeps its cache
    after its first run: without them each copy compiles the simulator's loops and the DR
    kernels again (8.5 s of the simulator's and ~2 s of the DR's, measured on 22 Dec 2026). numba checks each cached function
    against a hash of its source file, and the project's stamp (``numba_cache``) against the
    kernel modules' sources, so a copy whose kernels a test edits still compiles its own.
    """
    folder = os.environ.get(KERNEL_CACHE_ENV)
    if folder is None:
        return None
    folder = Path(folder)
    src = folder / "wf" / "src"
    with open(folder / "lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        if not (folder / "ready").is_file():
            shutil.rmtree(folder / "wf", ignore_errors=True)
            copy_workflow(PROJECT, folder / "wf")
            env = {**os.environ, "PYTHONPATH": str(src), "OPENBLAS_NUM_THREADS": "1"}
            # the simulator's kernels, as the workflow compiles them (its simulation_kernels rule)
            cmd = [sys.executable, "-m", "snakemake", "--cores", "1", "results/simulation/kernels.txt"]
            subprocess.run(cmd, cwd=folder / "wf", env=env, capture_output=True, check=True, timeout=600)
            # the DR kernels, with the argument types of the analysis (float64 arrays)
            warm = (
                "import numpy as np; from modallock import dr; t = np.linspace(0, 1, 50); "
                "f = 300 * 2 ** t; dr.duration_ratio(t, f); dr.duration_ratio_batch(t, f[None, :])"
            )
            subprocess.run([sys.executable, "-c", warm], cwd=folder / "wf", env=env, capture_output=True, check=True)
            (folder / "ready").write_text("")
    return src


def seed_kernel_cache(src: Path) -> None:
    """Copy the session's cached kernels (``kernel_cache``) into the package sources ``src``."""
    cache = kernel_cache()
    if cache is None:
        return
    for pattern in KERNEL_CACHE_FILES:
        for file in cache.rglob(f"__pycache__/{pattern}"):
            dest = src / file.relative_to(cache)
            dest.parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(file, dest)


def require_workflow_marker() -> None:
    """Fail the current test if it runs Snakemake without the ``workflow`` marker."""
    item = _CURRENT.get("item")
    if item is not None and item.get_closest_marker("workflow") is None:
        pytest.fail(f"{item.nodeid} runs a real snakemake: mark it (or its module) with pytest.mark.workflow")


@pytest.fixture(scope="session")
def config():
    """The project's validated ``config/config.yaml``."""
    from modallock.config import load_config

    return load_config(PROJECT / "config" / "config.yaml")


def deep_update(base: dict, overrides: dict) -> dict:
    """Return a deep copy of ``base`` with ``overrides`` merged in, recursively (the tests may
    change the result in place without touching the session's ``config``)."""
    from modallock.config import deep_merge

    return deep_merge(copy.deepcopy(base), overrides)


class WorkflowCopy:
    """A temporary copy of the workflow that tests can configure and run."""

    def __init__(self, root: Path, source: WorkflowCopy | None = None):
        self.root = root
        # the environment of snakemake runs: the copy's own package first on the path
        self.env = {**os.environ, "PYTHONPATH": str(root / "src")}
        if source is None:
            copy_workflow(PROJECT, root)
            seed_kernel_cache(root / "src")
        else:
            # a copy of a copy: its outputs, Snakemake's records and their time stamps with it
            shutil.copytree(source.root, root, symlinks=True)

    def clone(self, root: Path) -> WorkflowCopy:
        """A copy of this copy at ``root``, what its runs made included (a run there has nothing to redo)."""
        return WorkflowCopy(root, source=self)

    @property
    def config_path(self) -> Path:
        return self.root / "config" / "config.yaml"

    def read_config(self) -> dict:
        return yaml.safe_load(self.config_path.read_text())

    def update_config(self, overrides: dict) -> None:
        """Merge ``overrides`` into the copy's config/config.yaml."""
        self.config_path.write_text(yaml.safe_dump(deep_update(self.read_config(), overrides), sort_keys=False))

    def write_subjects(self, rows: list[dict]) -> None:
        """Replace config/subjects.tsv by ``rows`` (dicts with the sheet's columns)."""
        cols = ["subject_id", "n_blocks", "seed", "synthetic", "notes"] + (
            ["channel"] if any("channel" in r for r in rows) else []
        )
        lines = ["\t".join(cols)] + ["\t".join(str(r.get(c, "")) for c in cols) for r in rows]
        (self.root / "config" / "subjects.tsv").write_text("\n".join(lines) + "\n")

    @property
    def package(self) -> Path:
        """The copy's own package sources (edit them freely: the project's are untouched)."""
        return self.root / "src" / "modallock"

    def run(self, *args: str, check: bool = True, cores: int = 2, timeout: float = 900) -> subprocess.CompletedProcess:
        """Run ``snakemake --cores N ARGS`` in the copy; fail the test (with output) if ``check``."""
        require_workflow_marker()
        cmd = [sys.executable, "-m", "snakemake", "--cores", str(cores), *args]
        proc = subprocess.run(cmd, cwd=self.root, capture_output=True, text=True, timeout=timeout, env=self.env)
        if check and proc.returncode != 0:
            pytest.fail(
                f"snakemake {' '.join(args)} failed ({proc.returncode}):\n--- stdout\n{proc.stdout[-6000:]}"
                f"\n--- stderr\n{proc.stderr[-6000:]}"
            )
        return proc

    def planned_jobs(self, *args: str) -> dict[str, int]:
        """Rule -> job count of a dry run (``snakemake -n``)."""
        proc = self.run("-n", *args)
        return parse_job_counts(proc.stdout + proc.stderr)


def parse_job_counts(text: str) -> dict[str, int]:
    """Parse the 'Job stats' table that ``snakemake -n`` prints into {rule: count}."""
    counts: dict[str, int] = {}
    lines = text.splitlines()
    for i, line in enumerate(lines):
        if line.strip().startswith("job") and "count" in line:
            for row in lines[i + 2 :]:
                parts = row.split()
                if len(parts) != 2 or not parts[1].isdigit():
                    break
                if parts[0] != "total":
                    counts[parts[0]] = int(parts[1])
            break
    return counts


@pytest.fixture(scope="session")
def tiny_run(tmp_path_factory) -> WorkflowCopy:
    """The tiny pipeline of tests/workflow/test_pipeline.py run once with ``--cores 2``.

    Shared by the pipeline's tests (which clone it before they change anything) and the Slurm
    tests (whose reference it is): never change it. Its users mark their module with
    ``pytest.mark.xdist_group(TINY_PIPELINE_GROUP)``, so that it is made once, in one worker.
    """
    from .workflow.test_pipeline import tiny_pipeline

    wf = WorkflowCopy(tmp_path_factory.mktemp("tiny") / "wf")
    tiny_pipeline(wf)
    wf.run()
    return wf


@pytest.fixture
def workflow_copy(tmp_path) -> WorkflowCopy:
    """A fresh temporary copy of the workflow (Snakefile, config/, workflow/)."""
    return WorkflowCopy(tmp_path / "wf")
