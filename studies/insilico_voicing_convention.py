"""Where does a fading voice end? The truth's voicing criterion against the analysis.

``truth.csv`` calls the simulator's own f0 voiced where the folds complete a cycle and the
clean recorded signal's 10 ms level lies within Praat's silence threshold (the paper's
0.03, −30.5 dB) of the glide's loudest 10 ms. Beside it every row of ``truth.csv`` carries
the folds' half peak-to-peak opening, so the earlier convention (voiced above an amplitude
of 0.02 mm) and any other can be judged on the same run. For one gain's cohort this prints
the accuracy figures of ``studies/insilico_accuracy.py`` under the level criterion and under
each amplitude given::

    snakemake --cores 2 insilico
    python studies/insilico_voicing_convention.py [--gain 0] [--amplitudes 0.02 0.005 0.0005]
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import pandas as pd

from modallock.config import load_config
from modallock.insilico.accuracy import gain_accuracy
from modallock.insilico.labels import gain_label


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--results", default="results", type=Path)
    parser.add_argument("--config", default="config/config.yaml", type=Path)
    parser.add_argument("--gain", type=float, default=0.0)
    parser.add_argument(
        "--amplitudes",
        type=float,
        nargs="+",
        default=[0.02, 0.005, 0.0005],
        help="half peak-to-peak openings (mm) to judge the truth's voice by instead",
    )
    args = parser.parse_args()
    config = load_config(args.config)
    folder = args.results / "insilico" / f"g{gain_label(args.gain)}"
    if not (folder / "glides" / "all.csv").is_file():
        sys.exit(f"{folder}/glides/all.csv is missing; run `snakemake --cores 2 insilico` first")
    rows = [{"truth voiced by": "level (truth.csv)", **gain_accuracy(folder, config)}]
    rows += [
        {"truth voiced by": f"amplitude >= {a:g} mm", **gain_accuracy(folder, config, min_amplitude_mm=a)}
        for a in args.amplitudes
    ]
    cols = [
        "truth voiced by",
        "full_glides",
        "dr_within_0.02_%",
        "median_dr_err",
        "median_f0_err_%",
        "p95_f0_err_%",
        "simulator_voiced_%",
        "sim_full_i",
        "sim_full_a",
    ]
    pd.set_option("display.width", 250)
    print(pd.DataFrame(rows)[cols].to_string(index=False, float_format=lambda v: f"{v:.3f}"))
    print(f"gain {args.gain:g}/s; requirement: DR within 0.02 for >= 95 % of full glides")


if __name__ == "__main__":
    main()
