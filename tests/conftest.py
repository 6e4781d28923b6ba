"""Shared test helpers: the project's config, and real Snakemake runs in a temp copy."""

from __future__ import annotations

import copy
import os
import shutil
import subprocess
import sys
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
