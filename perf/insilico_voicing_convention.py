"""Does the in-silico DR accuracy depend on where a fading voice is taken to end?

At g = 0 the singers do not listen, so their recordings cannot depend on
``insilico.heard.min_amplitude_mm``, the half peak-to-peak opening below which they hear
nothing; but ``truth.csv`` marks the simulator's own f0 silent below the same amplitude.
For each amplitude given, a fresh copy of the workflow runs ``snakemake insilico`` with
``insilico.gains: [GAIN]`` and that amplitude; the script checks that every singer's
``session.wav`` is byte-identical to the first copy's (so only the reference moved) and
prints the accuracy figures of ``perf/insilico_accuracy.py`` for each.

    python perf/insilico_voicing_convention.py [--amplitudes 0.02 0.005 0.0005] [--gain 0]

About 2 min of wall time per amplitude on 2 cores (the simulation stage's calibration and
one gain of the in-silico stage). The copies go to a temporary folder (``--keep`` to keep).
"""

from __future__ import annotations

import argparse
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import pandas as pd
import yaml

PROJECT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(PROJECT / "src"))

from modallock.config import load_config  # noqa: E402
from modallock.insilico.accuracy import gain_accuracy  # noqa: E402
from modallock.insilico.labels import gain_label  # noqa: E402
from modallock.reproduce import copy_workflow  # noqa: E402
from modallock.simulator.model import deep_merge  # noqa: E402


def run_copy(root: Path, amplitude_mm: float, gain: float, cores: int) -> float:
    """Configure the copy at ``root`` and run its in-silico target; wall seconds."""
    path = root / "config" / "config.yaml"
    cfg = yaml.safe_load(path.read_text())
    cfg = deep_merge(cfg, {"insilico": {"gains": [gain], "heard": {"min_amplitude_mm": amplitude_mm}}})
    path.write_text(yaml.safe_dump(cfg, sort_keys=False))
    env = {**os.environ, "PYTHONPATH": str(root / "src")}
    start = time.perf_counter()
    with (root / "snakemake.out").open("w") as log:
        proc = subprocess.run([sys.executable, "-m", "snakemake", "--cores", str(cores), "insilico"], cwd=root,
                              env=env, stdout=log, stderr=subprocess.STDOUT)
    if proc.returncode != 0:
        sys.exit(f"snakemake insilico failed in {root} (exit {proc.returncode}); see {root / 'snakemake.out'}")
    return time.perf_counter() - start


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--amplitudes", type=float, nargs="+", default=[0.02, 0.005, 0.0005],
                        help="insilico.heard.min_amplitude_mm values (mm)")
    parser.add_argument("--gain", type=float, default=0.0, help="must be 0 for the recordings to stay the same")
    parser.add_argument("--cores", type=int, default=2)
    parser.add_argument("--keep", action="store_true", help="keep the copies")
    args = parser.parse_args()
    base = Path(tempfile.mkdtemp(prefix="modallock-voicing-"))
    rows, first_audio = [], None
    for amp in args.amplitudes:
        root = copy_workflow(PROJECT, base / f"amp{amp:g}")
        wall = run_copy(root, amp, args.gain, args.cores)
        folder = root / "results" / "insilico" / f"g{gain_label(args.gain)}"
        audio = {p.parent.name: p.read_bytes() for p in sorted((folder / "recordings").glob("*/session.wav"))}
        if first_audio is None:
            first_audio = audio
        same = audio == first_audio
        config = load_config(root / "config" / "config.yaml")
        rows.append({"min_amplitude_mm": amp, "recordings_identical": same, "wall_s": wall,
                     **gain_accuracy(folder, config)})
    pd.set_option("display.width", 250)
    cols = ["min_amplitude_mm", "recordings_identical", "full_glides", "dr_within_0.02_%", "median_dr_err",
            "median_f0_err_%", "p95_f0_err_%", "simulator_voiced_%", "wall_s"]
    print(pd.DataFrame(rows)[cols].to_string(index=False, float_format=lambda v: f"{v:.3f}",
                                             formatters={"min_amplitude_mm": lambda v: f"{v:g}"}))
    print(f"gain {args.gain:g}/s; requirement: DR within 0.02 for >= 95 % of full glides")
    if args.keep:
        print(f"copies kept in {base}")
    else:
        shutil.rmtree(base)


if __name__ == "__main__":
    main()
