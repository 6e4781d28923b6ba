"""Cluster overhead: the whole default target under the Slurm profile vs ``--cores 2`` locally.

On a machine with the local one-node Slurm of ``tests/cluster/setup_local_slurm.sh`` (run it
first, as root), for each repeat two fresh copies of the workflow (Snakefile, config, workflow,
profiles, src; each runs its own ``src``) are made and run back to back:

- ``snakemake --cores 2`` (the default profile), and
- ``snakemake --workflow-profile profiles/slurm`` (every non-local job is a Slurm job on the
  same machine, whose node has as many CPUs as the machine),

each under ``timeout -k``. Prints one ``name=value`` line per figure: exit codes, whether all
of ``results/`` is byte-identical between the two (``provenance.json`` without its
``created_utc``), wall times, their ratio, the CPU seconds of each run (local: Snakemake and
its jobs; Slurm: Snakemake + the jobs' TotalCPU from sacct), the number of Slurm jobs and the
load average before each run; then the medians over the repeats. On a machine shared with
other work the wall ratio depends on how its CPUs are shared; the CPU ratio says what the Slurm
run costs on top, whatever the load. The order alternates between repeats so
that a drift of the machine's load does not always favour the same run. Must hold: exit 0 for
both, identical outputs, ratio within 2.

Usage: ``python perf/slurm_overhead.py [--repeats 2] [--keep] [--timeout 1500] [--slurm-extra ARGS]``
"""

from __future__ import annotations

import argparse
import os
import re
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from modallock import reproduce
from modallock.reproduce import differing_outputs, output_files

PROJECT = Path(__file__).resolve().parents[1]

#: the project's bound: the Slurm run within this factor of the local run's wall time
MAX_RATIO = 2.0


def copy_workflow(root: Path) -> Path:
    """A fresh copy of the workflow at ``root`` (as tests/conftest.py's WorkflowCopy makes)."""
    if root.exists():
        raise FileExistsError(root)
    return reproduce.copy_workflow(PROJECT, root)


def run(copy: Path, args: list[str], timeout_s: int) -> tuple[int, float, float]:
    """Run snakemake ARGS in ``copy`` under ``timeout -k``.

    Returns
    -------
    exit code, wall seconds, CPU seconds (user + system) of Snakemake and every process it
    waited for (its local jobs; not the Slurm jobs, which are slurmd's)
    """
    # timeout -k: plain SIGTERM makes Snakemake wait for its running jobs
    cmd = ["timeout", "-k", "30", str(timeout_s), sys.executable, "-m", "snakemake", *args]
    env = {**os.environ, "PYTHONPATH": str(copy / "src")}
    log = (copy / "snakemake.out").open("w")
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    proc = subprocess.run(cmd, cwd=copy, env=env, stdout=log, stderr=subprocess.STDOUT)
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    log.close()
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return proc.returncode, wall, cpu


def slurm_cpu_seconds(copy: Path) -> float:
    """CPU seconds of the Slurm jobs of the run in ``copy`` (sacct TotalCPU; NaN without accounting)."""
    match = re.search(r"SLURM run ID: (\S+)", (copy / "snakemake.out").read_text())
    if not match or shutil.which("sacct") is None:
        return float("nan")
    # without -X: an allocation's line then sums its steps (with -X its TotalCPU is 0)
    proc = subprocess.run(
        ["sacct", "-n", "-P", "--name", match.group(1), "--format=JobID,TotalCPU"], capture_output=True, text=True
    )
    if proc.returncode != 0:
        return float("nan")
    total = 0.0
    for line in proc.stdout.split():
        job_id, value = line.split("|")
        if "." in job_id:
            continue  # a step, counted in its allocation's line
        # [DD-][HH:]MM:SS[.mmm]
        days, _, clock = value.rpartition("-")
        seconds = 0.0
        for part in clock.split(":"):
            seconds = seconds * 60 + float(part)
        total += seconds + 86400 * int(days or 0)
    return total


def slurm_ready() -> str | None:
    """None if the local Slurm's node is up, else why not."""
    if shutil.which("sinfo") is None:
        return "no sinfo: run `sudo tests/cluster/setup_local_slurm.sh` first"
    proc = subprocess.run(["sinfo", "-h", "-o", "%T"], capture_output=True, text=True)
    states = proc.stdout.split()
    if proc.returncode != 0 or not any(s in ("idle", "mixed", "allocated") for s in states):
        return f"Slurm node not up ({proc.stderr.strip() or states}): run `sudo tests/cluster/setup_local_slurm.sh`"
    return None


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--repeats", type=int, default=2)
    parser.add_argument("--timeout", type=int, default=1500, help="seconds per snakemake run")
    parser.add_argument("--keep", action="store_true", help="keep the copies (path printed)")
    parser.add_argument(
        "--slurm-extra",
        default="",
        help="more snakemake arguments for the Slurm run, e.g. '--slurm-init-seconds-before-status-checks 5'",
    )
    args = parser.parse_args()

    problem = slurm_ready()
    if problem:
        print(problem, file=sys.stderr)
        return 2

    root = Path(tempfile.mkdtemp(prefix="modallock-slurm-overhead-"))
    print(f"workdir={root}")
    print(f"cpus={os.cpu_count()}")
    runs = {"local": ["--cores", "2"], "slurm": ["--workflow-profile", "profiles/slurm", *args.slurm_extra.split()]}
    walls: dict[str, list[float]] = {"local": [], "slurm": []}
    cpus: dict[str, list[float]] = {"local": [], "slurm": []}
    ok = True
    for repeat in range(args.repeats):
        order = ["local", "slurm"] if repeat % 2 == 0 else ["slurm", "local"]
        copies = {}
        for kind in order:
            copies[kind] = copy_workflow(root / f"{repeat}" / kind)
            print(f"repeat{repeat}_{kind}_load1_before={os.getloadavg()[0]:.2f}")
            rc, wall, cpu = run(copies[kind], runs[kind], args.timeout)
            if kind == "slurm":
                cpu += slurm_cpu_seconds(copies[kind])
            walls[kind].append(wall)
            cpus[kind].append(cpu)
            print(f"repeat{repeat}_{kind}_exit={rc}")
            print(f"repeat{repeat}_{kind}_wall_s={wall:.1f}")
            print(f"repeat{repeat}_{kind}_cpu_s={cpu:.1f}")
            ok &= rc == 0
        diffs = differing_outputs(copies["local"] / "results", copies["slurm"] / "results")
        n_files = len(output_files(copies["local"] / "results"))
        slurm_logs = copies["slurm"] / "logs" / "slurm"
        n_jobs = len(list(slurm_logs.rglob("*.log"))) if slurm_logs.is_dir() else 0
        ratio = walls["slurm"][-1] / walls["local"][-1]
        print(f"repeat{repeat}_results_files={n_files}")
        print(f"repeat{repeat}_results_identical={not diffs}")
        for line in diffs[:20]:
            print(f"repeat{repeat}_difference={line}")
        print(f"repeat{repeat}_slurm_jobs={n_jobs}")
        print(f"repeat{repeat}_ratio={ratio:.2f}")
        ok &= not diffs and n_files > 0
    ratio = statistics.median(walls["slurm"]) / statistics.median(walls["local"])
    print(f"local_wall_median_s={statistics.median(walls['local']):.1f}")
    print(f"slurm_wall_median_s={statistics.median(walls['slurm']):.1f}")
    print(f"ratio_of_medians={ratio:.2f}")
    print(f"local_cpu_median_s={statistics.median(cpus['local']):.1f}")
    print(f"slurm_cpu_median_s={statistics.median(cpus['slurm']):.1f}")
    print(f"cpu_ratio_of_medians={statistics.median(cpus['slurm']) / statistics.median(cpus['local']):.2f}")
    # the bound counts only for runs that both finished with identical outputs
    print(f"within_{MAX_RATIO:g}x={ok and ratio <= MAX_RATIO}")
    print(f"load1_after={os.getloadavg()[0]:.2f}")
    if not args.keep:
        shutil.rmtree(root)
    return 0 if ok and ratio <= MAX_RATIO else 1


if __name__ == "__main__":
    sys.exit(main())
