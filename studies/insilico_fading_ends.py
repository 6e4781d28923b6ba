"""Where does a fading in-silico voice end, for the simulator and for Praat?

For every glide the analysis calls full in one gain's cohort: the last voiced frame of the
simulator's own f0 (``truth.csv``) and of Praat's f0, how much later Praat's ends, the
recording's level at each end (10 ms RMS, dB re the glide's loudest 10 ms), and the two
DRs. Run the in-silico experiment first (``snakemake --cores 2 insilico``), then::

    python studies/insilico_fading_ends.py [--results results] [--gain 0]
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import pandas as pd

from modallock.config import load_config
from modallock.insilico.accuracy import fading_ends
from modallock.insilico.labels import gain_label

if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--results", default="results", type=Path)
    parser.add_argument("--config", default="config/config.yaml", type=Path)
    parser.add_argument("--gain", type=float, default=0.0)
    args = parser.parse_args()
    folder = args.results / "insilico" / f"g{gain_label(args.gain)}"
    if not (folder / "glides" / "all.csv").is_file():
        sys.exit(f"{folder}/glides/all.csv is missing; run `snakemake --cores 2 insilico` first")
    ends = fading_ends(folder, load_config(args.config))
    pd.set_option("display.width", 200)
    print(ends.to_string(index=False, float_format=lambda v: f"{v:.3f}"))
    if len(ends):
        cols = ["praat_later_ms", "truth_end_db", "praat_end_db"]
        print("median " + "  ".join(f"{c}={ends[c].median():.1f}" for c in cols))
        print("range  " + "  ".join(f"{c}=[{ends[c].min():.1f}, {ends[c].max():.1f}]" for c in cols))
        print(
            f"analysis DR minus the simulator's: [{(ends['dr'] - ends['true_dr']).min():.3f}, "
            f"{(ends['dr'] - ends['true_dr']).max():.3f}] over {len(ends)} full glides"
        )
