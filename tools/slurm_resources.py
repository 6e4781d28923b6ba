"""The Slurm profile's resource requests, read from a run's ``benchmark:`` files.

Run from the project root after a run of the targets the cluster will run (e.g.
``snakemake --cores 2 all insilico``)::

    python tools/slurm_resources.py [--benchmarks benchmarks] [--profile profiles/slurm/config.yaml]
    python tools/slurm_resources.py --check    # exit 1 where a request is below the rule

Every rule with a ``benchmark:`` writes ``benchmarks/<rule>/<wildcards>.tsv`` (Snakemake's
columns: ``s`` wall seconds, ``max_rss`` MB, ``cpu_time`` s). Per rule this prints the peak
``max_rss`` and the longest ``s`` over its jobs, and the request that covers them (the rule in
``--memory-headroom`` and ``--runtime-headroom``, default 2x each, memory rounded up to 100 MB,
runtime to whole minutes and at least ``--min-runtime``): ``name=value`` lines, then the
``set-resources:`` block to paste into the profile, for the rules whose request exceeds the
profile's ``default-resources`` (the others run on the default). ``--check`` compares that with the
profile's requests (``set-resources`` of the rule, else ``default-resources``) and names every
rule whose request is below what the rule asks.
"""

from __future__ import annotations

import argparse
import csv
import math
import sys
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]


def peaks(benchmarks: Path) -> dict[str, tuple[float, float, int]]:
    """Per rule: (peak max_rss in MB, longest wall time in s, number of jobs)."""
    out: dict[str, tuple[float, float, int]] = {}
    files = [p for p in benchmarks.rglob("*.tsv") if p.is_file()]
    for path in sorted(files):
        rule = path.stem if path.parent == benchmarks else path.relative_to(benchmarks).parts[0]
        with path.open() as fh:
            rows = list(csv.DictReader(fh, delimiter="\t"))
        for row in rows:
            rss = float(row["max_rss"]) if row["max_rss"] not in ("", "NA", "-") else 0.0
            wall = float(row["s"])
            old = out.get(rule, (0.0, 0.0, 0))
            out[rule] = (max(old[0], rss), max(old[1], wall), old[2] + 1)
    return out


def request(rss_mb: float, wall_s: float, mem_headroom: float, run_headroom: float, min_runtime: int) -> dict:
    """A request that covers a rule's peak: memory and runtime (minutes) with headroom."""
    mem = int(math.ceil(rss_mb * mem_headroom / 100.0) * 100)
    runtime = max(min_runtime, int(math.ceil(wall_s * run_headroom / 60.0)))
    return {"mem_mb": mem, "runtime": runtime}


def profile_request(profile: dict, rule: str) -> dict:
    """What the profile asks for ``rule``: its set-resources over the default-resources."""
    asked = dict(profile.get("default-resources", {}))
    asked.update(profile.get("set-resources", {}).get(rule, {}))
    return asked


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--benchmarks", type=Path, default=ROOT / "benchmarks")
    ap.add_argument("--profile", type=Path, default=ROOT / "profiles" / "slurm" / "config.yaml")
    ap.add_argument("--memory-headroom", type=float, default=2.0)
    ap.add_argument("--runtime-headroom", type=float, default=2.0)
    ap.add_argument("--min-runtime", type=int, default=10, help="minutes")
    ap.add_argument("--check", action="store_true")
    args = ap.parse_args()
    found = peaks(args.benchmarks)
    if not found:
        sys.exit(f"no benchmark files under {args.benchmarks}: run the workflow first (snakemake --cores 2)")
    profile = yaml.safe_load(args.profile.read_text())
    short = []
    block = {}
    for rule, (rss, wall, n) in sorted(found.items()):
        need = request(rss, wall, args.memory_headroom, args.runtime_headroom, args.min_runtime)
        asked = profile_request(profile, rule)
        print(f"{rule}.jobs={n}")
        print(f"{rule}.peak_max_rss_mb={rss:.0f}")
        print(f"{rule}.longest_wall_s={wall:.1f}")
        print(f"{rule}.profile_mem_mb={asked.get('mem_mb')}")
        print(f"{rule}.profile_runtime_min={asked.get('runtime')}")
        if float(asked.get("mem_mb", 0)) < rss or float(asked.get("runtime", 0)) * 60 < wall:
            short.append(rule)
        block[rule] = need
    print(f"rules_below_their_peak={','.join(short) or 'none'}")
    if args.check:
        sys.exit(1 if short else 0)
    # a rule whose need the default request covers needs no line of its own
    default = profile.get("default-resources", {})
    above = {
        rule: {k: max(v, int(default.get(k, 0))) for k, v in need.items()}
        for rule, need in block.items()
        if any(v > float(default.get(k, 0)) for k, v in need.items())
    }
    print(f"# set-resources from {args.benchmarks}: the rules whose need exceeds default-resources")
    print(yaml.safe_dump({"set-resources": above}, sort_keys=True), end="")


if __name__ == "__main__":
    main()
