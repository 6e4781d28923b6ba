"""Accuracy of the analysis stage on the in-silico singers' recordings.

Run the in-silico experiment first (``snakemake --cores 2 insilico``), then::

    python studies/insilico_accuracy.py [--results results] [--gain 0]

Prints, for each gain's cohort (or the one given), against each singer's ``truth.csv``
(the simulator's own cycle-by-cycle f0): the median and 95th percentile relative f0 error
of Praat's f0 on frames voiced in both; the share of full glides whose DR from the
extracted f0 is within 0.02 of the DR of the simulator's f0; as
``studies/analysis_accuracy.py`` does for the synthetic cohort (the same functions). Also the
voicing of the simulator itself: the share of the intended (voiced) frames on which the
folds oscillate (all, and per vowel), the median of its f0 over the intention per vowel,
the share of frames with the correction at its bound, the unstable trials, and per vowel
the glides full by the simulator's own f0, the median of each glide's highest own f0 over
the singer's F1, and the share of glides whose own f0 passes F1. One row per figure, one
column per gain.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import pandas as pd

from modallock.config import load_config
from modallock.insilico.accuracy import gain_accuracy
from modallock.insilico.labels import gain_label

if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--results", default="results", type=Path)
    parser.add_argument("--config", default="config/config.yaml", type=Path)
    parser.add_argument("--gain", type=float, action="append", help="a gain of insilico.gains (default: all)")
    args = parser.parse_args()
    config = load_config(args.config)
    gains = args.gain or config["insilico"]["gains"]
    rows = []
    for g in gains:
        folder = args.results / "insilico" / f"g{gain_label(g)}"
        if not (folder / "glides" / "all.csv").is_file():
            sys.exit(f"{folder}/glides/all.csv is missing; run `snakemake --cores 2 insilico` first")
        rows.append({"gain_per_s": float(g), **gain_accuracy(folder, config)})
    # one row per figure, one column per gain
    table = pd.DataFrame(rows).set_index("gain_per_s").T
    table.columns = [f"g={g:g}/s" for g in table.columns]
    print(table.to_string(float_format=lambda v: f"{v:.3f}"))
    print("requirements: median f0 error < 0.5 %; DR within 0.02 for >= 95 % of full glides")
