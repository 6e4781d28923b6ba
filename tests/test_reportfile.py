"""``snakemake --report`` on a full disk leaves no truncated report (``modallock.reportfile``).

The disk fills for real: Snakemake runs in a subprocess whose files may not grow past a
limit (``RLIMIT_FSIZE``; Python ignores ``SIGXFSZ``, so the write fails with ``EFBIG`` as it
fails with ``ENOSPC`` on a full disk). A small workflow puts a 2 MB file into its report,
builds a complete report, then builds it again under a limit of half its size: with the
atomic report the earlier report stays byte for byte and no partial file is left beside it;
without it (the control, Snakemake as it is) the report is truncated. The project's own
Snakefile installs the wrapper (``test_the_project_snakefile_installs_it``).
"""

from __future__ import annotations

import hashlib
import os
import resource
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

# minutes of their own: in the long set (README, Tests)
pytestmark = pytest.mark.long

ROOT = Path(__file__).resolve().parents[1]
BIG_BYTES = 2_000_000

SNAKEFILE = """
import sys
sys.path.insert(0, {src!r})
from modallock.reportfile import install_atomic_report

if {atomic!r}:
    install_atomic_report()


rule all:
    input:
        report("big.txt", category="data"),


rule big:
    output:
        "big.txt",
    run:
        import base64, random

        rng = random.Random(0)
        with open(output[0], "w") as fh:
            fh.write(base64.b64encode(rng.randbytes({n})).decode())
"""


@pytest.fixture(scope="module")
def atomic(tmp_path_factory):
    return workflow(tmp_path_factory.mktemp("report"), atomic=True)


@pytest.fixture(scope="module")
def plain(tmp_path_factory):
    return workflow(tmp_path_factory.mktemp("report"), atomic=False)


def workflow(tmp_path: Path, atomic: bool) -> Path:
    folder = tmp_path / ("atomic" if atomic else "plain")
    (folder / "results").mkdir(parents=True)
    (folder / "Snakefile").write_text(
        textwrap.dedent(SNAKEFILE.format(src=str(ROOT / "src"), atomic=atomic, n=BIG_BYTES * 3 // 4))
    )
    run(folder, ["--cores", "1"])
    return folder


def run(folder: Path, args: list[str], max_file_bytes: int | None = None) -> subprocess.CompletedProcess:
    def limit():
        if max_file_bytes is not None:
            resource.setrlimit(resource.RLIMIT_FSIZE, (max_file_bytes, max_file_bytes))

    env = {**os.environ, "PYTHONPATH": str(ROOT / "src")}
    proc = subprocess.run(
        [sys.executable, "-m", "snakemake", *args],
        cwd=folder,
        env=env,
        capture_output=True,
        text=True,
        preexec_fn=limit,
        timeout=300,
    )
    if max_file_bytes is None:
        assert proc.returncode == 0, proc.stderr[-3000:]
    return proc


def digest(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def fill_the_disk_during_a_report(folder: Path) -> tuple[int, str, subprocess.CompletedProcess]:
    """A complete report, then the same report under a file-size limit of half its size."""
    report = folder / "results" / "report.html"
    run(folder, ["--report", "results/report.html"])
    size, before = report.stat().st_size, digest(report)
    assert size > BIG_BYTES  # the 2 MB file is in it
    proc = run(folder, ["--report", "results/report.html"], max_file_bytes=size // 2)
    return size, before, proc


def test_a_full_disk_keeps_the_earlier_report_and_leaves_no_partial_file(atomic):
    folder = atomic
    report = folder / "results" / "report.html"
    size, before, proc = fill_the_disk_during_a_report(folder)
    assert proc.returncode != 0, "the report was written although the file-size limit should stop it"
    assert "File too large" in proc.stderr or "Errno 27" in proc.stderr, proc.stderr[-3000:]
    assert report.stat().st_size == size and digest(report) == before
    assert sorted(p.name for p in report.parent.iterdir()) == ["report.html"]


def test_a_report_that_fits_replaces_the_earlier_one(atomic):
    folder = atomic
    report = folder / "results" / "report.html"
    (folder / "results" / "report.html").write_text("an old report")
    run(folder, ["--report", "results/report.html"])
    assert report.stat().st_size > BIG_BYTES
    assert sorted(p.name for p in report.parent.iterdir()) == ["report.html"]


def test_without_it_snakemake_leaves_a_truncated_report(plain):
    """The control: Snakemake's reporter as it is truncates the earlier report on the same full disk."""
    folder = plain
    report = folder / "results" / "report.html"
    size, before, proc = fill_the_disk_during_a_report(folder)
    assert proc.returncode != 0
    assert report.stat().st_size <= size // 2 and digest(report) != before


def test_the_project_snakefile_installs_it():
    text = (ROOT / "Snakefile").read_text()
    assert "from modallock.reportfile import install_atomic_report" in text
    assert "\ninstall_atomic_report()\n" in text


def test_installing_twice_wraps_once():
    pytest.importorskip("snakemake.report.html_reporter")
    from snakemake.report.html_reporter import Reporter

    from modallock.reportfile import MARK, install_atomic_report

    original = Reporter.render
    try:
        assert install_atomic_report() and install_atomic_report()
        assert getattr(Reporter.render, MARK)
        assert not getattr(Reporter.render.__closure__[0].cell_contents, MARK, False)
    finally:
        Reporter.render = original
