"""Accuracy of the analysis stage on the in-silico singers' recordings.

Run the in-silico experiment first (``snakemake --cores 2 insilico``), then::

    python perf/insilico_accuracy.py [--results results] [--gain 0]

Prints, for each gain's cohort (or the one given), against each singer's ``truth.csv``
(the simulator's own cycle-by-cycle f0): the median and 95th percentile relative f0 error
of Praat's f0 on frames voiced in both; the share of full glides whose DR from the
extracted f0 is within 0.02 of the DR of the simulator's f0; as
``perf/analysis_accuracy.py`` does for the synthetic cohort (the same functions). Also the
voicing of the simulator itself: the share of the intended (voiced) frames on which the
folds oscillate (all, and per vowel), the median of its f0 over the intention per vowel,
the share of frames with the correction at its bound, and the unstable trials.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np
import pandas as pd

from modallock.analysis.accuracy import dr_errors, f0_errors
from modallock.config import load_config
from modallock.insilico.labels import gain_label


def gain_accuracy(folder: Path, config: dict) -> dict:
    glides = pd.read_csv(folder / "glides" / "all.csv")
    dcfg = config["analysis"]["dr"]
    f_low = config["stimuli"]["glide"]["f_low_hz"]
    frames, drs, voiced, unstable, n_trials = [], [], [], 0, 0
    per_vowel = {"i": [], "a": []}
    c_max = float(config["insilico"]["max_correction_cents"])
    for rec in sorted((folder / "recordings").iterdir()):
        singer = rec.name
        truth = pd.read_csv(rec / "truth.csv")
        meta = json.loads((rec / "subject.json").read_text())
        unstable += len(meta["unstable_trials"])
        n_trials += truth["trial"].nunique()
        intended = truth["intention_hz"].notna()
        voiced.append(truth.loc[intended, "f0_hz"].notna().to_numpy())
        vowel_of = pd.read_csv(rec / "trials.csv").set_index("trial")["vowel"]
        tv = truth[intended].assign(vowel=lambda d: d["trial"].map(vowel_of))
        for v in per_vowel:
            per_vowel[v].append(tv[tv["vowel"] == v])
        f0 = pd.read_csv(folder / "f0" / f"{singer}.csv")
        frames.append(f0_errors(f0, truth[["trial", "time_s", "f0_hz"]])["rel_error"])
        d = dr_errors(glides[glides["subject"] == singer], truth[["trial", "time_s", "f0_hz"]], f_low,
                      dcfg["gamma"], dcfg["treatment"])
        drs.append(d)
    frames = pd.concat(frames)
    d = pd.concat(drs)
    extra = {}
    for v, parts in per_vowel.items():
        tv = pd.concat(parts)
        extra[f"voiced_{v}_%"] = 100 * tv["f0_hz"].notna().mean()
        extra[f"f0_over_intention_{v}"] = (tv["f0_hz"] / tv["intention_hz"]).median()
        c = 1200 * np.log2(tv["f_tilde_hz"] / tv["intention_hz"])
        extra[f"c_at_bound_{v}_%"] = 100 * (c.abs() >= c_max - 1).mean()
    full = d[d["full"]]
    return {"frames": len(frames), "median_f0_err_%": 100 * frames.median(),
            "p95_f0_err_%": 100 * frames.quantile(0.95), "full_glides": len(full),
            "dr_within_0.02_%": 100 * (full["abs_error"] <= 0.02).mean() if len(full) else np.nan,
            "median_dr_err": full["abs_error"].median() if len(full) else np.nan,
            "simulator_voiced_%": 100 * np.concatenate(voiced).mean(), "unstable_trials": unstable,
            "trials": n_trials, **extra}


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
    pd.set_option("display.width", 200)
    print(pd.DataFrame(rows).to_string(index=False, float_format=lambda v: f"{v:.3f}"))
    print("requirements: median f0 error < 0.5 %; DR within 0.02 for >= 95 % of full glides")
