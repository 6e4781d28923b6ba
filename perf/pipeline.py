"""Whole-pipeline speed on the default cohort: full reproduction, no-op rerun, one new subject.

Measures, in a fresh clone of the current commit (its own package on PYTHONPATH):

1. the full reproduction ``snakemake --cores 2`` from a clean checkout: wall time and the peak
   resident memory of the largest process (GNU time's "Maximum resident set size");
2. a no-op rerun (median of ``--repeats``);
3. the incremental run after adding one subject (a copy of a synthetic subject's recording
   dropped into ``recordings/``), including the statistics and ``snakemake --report``.

Usage: ``python perf/pipeline.py [--repeats 3] [--keep]``. Prints one ``name=value`` line
per figure; goals: full < 300 s, no-op < 10 s, new subject < 60 s.
"""

from __future__ import annotations

import argparse
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

PROJECT = Path(__file__).resolve().parents[1]


def timed(cmd, cwd, env):
    """Run ``cmd`` under GNU time; return (wall seconds, peak RSS MiB of the largest process)."""
    start = time.perf_counter()
    proc = subprocess.run(["/usr/bin/time", "-v", *cmd], cwd=cwd, env=env, capture_output=True, text=True)
    wall = time.perf_counter() - start
    if proc.returncode != 0:
        sys.stderr.write(proc.stdout[-3000:] + proc.stderr[-6000:])
        raise SystemExit(f"failed: {' '.join(cmd)}")
    rss = re.search(r"Maximum resident set size \(kbytes\): (\d+)", proc.stderr)
    return wall, (int(rss.group(1)) / 1024 if rss else float("nan"))


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--keep", action="store_true", help="keep the clone (path printed)")
    args = parser.parse_args()

    root = Path(tempfile.mkdtemp(prefix="modallock-bench-"))
    clone = root / "clone"
    subprocess.run(["git", "clone", "--quiet", str(PROJECT), str(clone)], check=True)
    env = {**os.environ, "PYTHONPATH": str(clone / "src")}
    smk = [sys.executable, "-m", "snakemake", "--cores", "2"]
    print(f"clone={clone}")

    wall, rss = timed(smk, clone, env)
    print(f"full_reproduction_s={wall:.1f}")
    print(f"full_reproduction_peak_rss_mib={rss:.0f}")

    noop = [timed(smk, clone, env)[0] for _ in range(args.repeats)]
    print(f"noop_rerun_median_s={statistics.median(noop):.2f}")

    # one new subject: a virtual subject's recording, dropped into recordings/ as a real one would be
    synthetic = sorted((clone / "results/synthetic/recordings").iterdir())[0]
    new = clone / "recordings" / "bench01"
    shutil.copytree(synthetic, new, ignore=shutil.ignore_patterns("truth.csv"))
    wall_run, _ = timed(smk, clone, env)
    wall_report, _ = timed([sys.executable, "-m", "snakemake", "--report", "results/report.html"], clone, env)
    print(f"new_subject_run_s={wall_run:.1f}")
    print(f"new_subject_report_s={wall_report:.1f}")
    print(f"new_subject_total_s={wall_run + wall_report:.1f}")
    if not args.keep:
        shutil.rmtree(root)


if __name__ == "__main__":
    main()
