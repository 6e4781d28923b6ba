"""What every Snakemake call pays before any job runs: parsing the workflow.

Run in a project folder whose default run is complete (``snakemake --cores 2`` done), so
that both commands have nothing to do and only the parse and the planning are timed:

1. ``snakemake -n`` (dry run);
2. ``snakemake --cores 2`` (a no-op run);
3. the package modules the rule files import at parse time, each imported alone (with all
   it imports) in a fresh interpreter.

Usage: ``python perf/parse_time.py [--repeats 5] [--project .]``. Prints one ``name=value``
line per figure (medians over the repeats).
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

PROJECT = Path(__file__).resolve().parents[1]

#: the package modules the rule files import when the workflow is parsed
PARSE_TIME_MODULES = (
    "modallock.analysis.recordings",
    "modallock.codeinputs",
    "modallock.sheets",
    "modallock.report.provenance",
    "modallock.provenance",
)


def wall(cmd, cwd, env) -> float:
    """Wall seconds of ``cmd``; stop with its output if it fails."""
    start = time.perf_counter()
    proc = subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True)
    elapsed = time.perf_counter() - start
    if proc.returncode != 0:
        sys.stderr.write(proc.stdout[-3000:] + proc.stderr[-3000:])
        raise SystemExit(f"failed: {' '.join(cmd)}")
    if "Nothing to be done" not in proc.stdout + proc.stderr:
        raise SystemExit(f"{' '.join(cmd)} has jobs to run in {cwd}: complete the default run first")
    return elapsed


def import_ms(module: str, env) -> float | None:
    """Wall milliseconds of ``import module`` (with everything it imports) in a fresh interpreter."""
    code = f"import time; t = time.perf_counter(); import {module}; print(time.perf_counter() - t)"
    proc = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True)
    return 1000 * float(proc.stdout) if proc.returncode == 0 else None


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--project", type=Path, default=PROJECT)
    args = parser.parse_args()
    project = args.project.resolve()
    env = {**os.environ, "PYTHONPATH": str(project / "src")}
    smk = [sys.executable, "-m", "snakemake"]
    dry = [wall([*smk, "-n"], project, env) for _ in range(args.repeats)]
    noop = [wall([*smk, "--cores", "2"], project, env) for _ in range(args.repeats)]
    print(f"dry_run_median_s={statistics.median(dry):.2f}")
    print(f"noop_run_median_s={statistics.median(noop):.2f}")
    for module in PARSE_TIME_MODULES:
        times = [import_ms(module, env) for _ in range(args.repeats)]
        if None not in times:
            print(f"import_{module}_median_ms={statistics.median(times):.0f}")


if __name__ == "__main__":
    main()
