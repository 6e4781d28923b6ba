"""Accuracy of the analysis stage on the full synthetic cohort, and its speed.

Run the workflow first (``snakemake --cores 2 stage_analysis``), then::

    python studies/analysis_accuracy.py [--results results]

Prints, against each virtual subject's ``truth.csv``: the median (and 95th percentile)
relative f0 error on frames voiced in both, per profile; the share of full glides whose
DR from the extracted f0 is within 0.02 of the DR of the true trajectory; the subjects'
qualification against their profiles; the glide counts that reach the statistics; and
the median time of one Duration Ratio (single call and batch).
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd

from modallock.analysis.accuracy import dr_errors, f0_errors
from modallock.config import load_config
from modallock.dr import duration_ratio, duration_ratio_batch


def accuracy(results: Path, config: dict) -> None:
    glides_all = results / "glides" / "all.csv"
    if not glides_all.is_file():
        sys.exit(f"{glides_all} is missing; run `snakemake --cores 2 stage_analysis` first")
    glides = pd.read_csv(glides_all)
    subjects = pd.read_csv(results / "subjects.csv").set_index("subject")
    syn_dir = Path(config["analysis"]["synthetic_recordings_dir"])
    syn_dir = syn_dir if syn_dir.is_absolute() else results.parent / syn_dir
    dcfg = config["analysis"]["dr"]
    pitch = config["analysis"]["pitch"]
    f_low = config["stimuli"]["glide"]["f_low_hz"]
    rows, dr_rows = [], []
    for subject in subjects.index:
        folder = syn_dir / subject
        if not (folder / "truth.csv").is_file():
            continue
        profile = json.loads((folder / "subject.json").read_text()).get("profile", "?")
        truth = pd.read_csv(folder / "truth.csv")
        f0 = pd.read_csv(results / "f0" / f"{subject}.csv")
        e = f0_errors(f0, truth)
        e_in = f0_errors(f0, truth, pitch["pitch_floor_hz"], pitch["pitch_ceiling_hz"])
        d = dr_errors(glides[glides["subject"] == subject], truth, f_low, dcfg["gamma"], dcfg["treatment"])
        d["subject"], d["profile"] = subject, profile
        dr_rows.append(d)
        full = d[d["full"]]
        rows.append(
            {
                "subject": subject,
                "profile": profile,
                "qualified": bool(subjects.loc[subject, "qualified"]),
                "frames": len(e),
                "median_f0_err_%": 100 * e["rel_error"].median(),
                "p95_f0_err_%": 100 * e["rel_error"].quantile(0.95),
                "median_f0_err_in_range_%": 100 * e_in["rel_error"].median(),
                "full": len(full),
                "dr_within_0.02_%": 100 * (full["abs_error"] <= 0.02).mean(),
                "median_dr_err": full["abs_error"].median(),
            }
        )
    if not rows:
        sys.exit(f"no synthetic subjects with truth.csv under {syn_dir}")
    table = pd.DataFrame(rows)
    pd.set_option("display.width", 200)
    print("Per virtual subject (f0 errors on frames voiced in analysis and truth):")
    print(table.to_string(index=False, float_format=lambda v: f"{v:.3f}"))
    dr_all = pd.concat(dr_rows)
    passing = table["profile"] == "pass"
    pass_subjects = set(table.loc[passing, "subject"])
    frames = []
    for subject in pass_subjects:
        truth = pd.read_csv(syn_dir / subject / "truth.csv")
        frames.append(f0_errors(pd.read_csv(results / "f0" / f"{subject}.csv"), truth)["rel_error"])
    frames = pd.concat(frames)
    full = dr_all[dr_all["full"] & dr_all["subject"].isin(pass_subjects)]
    print()
    print(
        f"passing profile: median |f0 error| = {100 * frames.median():.3f} % over {len(frames)} voiced frames "
        f"(requirement < 1 %)"
    )
    print(
        f"passing profile: DR within 0.02 of the true DR for {100 * (full['abs_error'] <= 0.02).mean():.1f} % "
        f"of {len(full)} full glides (requirement >= 95 %); median |DR error| {full['abs_error'].median():.4f}, "
        f"95th percentile {full['abs_error'].quantile(0.95):.4f}"
    )
    fullness_agree = (dr_all["full"] == dr_all["true_full"]).mean()
    print(
        f"fullness from extracted f0 agrees with fullness of the true f0 for {100 * fullness_agree:.1f} % "
        f"of {len(dr_all)} glides"
    )
    wrong = table[(table["profile"] == "pass") != table["qualified"]]
    print(
        f"qualification: {int(table['qualified'].sum())} qualified, {int((~table['qualified']).sum())} "
        f"disqualified; disagreeing with the profile: {', '.join(wrong['subject']) or 'none'}"
    )
    for subject in table.loc[~table["qualified"], "subject"]:
        print(f"  {subject}: {subjects.loc[subject, 'reason']}")
    summary = pd.read_csv(results / "glides" / "summary.csv")
    q = summary[(summary["subject"] == "qualified") & (summary["vowel"] == "all")].iloc[0]
    print(
        f"glides of qualified subjects: {q['recorded']} recorded, {q['full']} full, {q['excluded']} excluded, "
        f"{q['included']} reach the statistics"
    )


def speed() -> None:
    rng = np.random.default_rng(1)
    t = np.arange(0.0, 2.25, 0.00125)  # Praat's cc frames of a fast glide window
    f = 200.0 * 2.0 ** np.clip((t - 0.4) / 1.5, 0, 1) * 2 ** (rng.normal(0, 0.005, (2000, t.size)))
    duration_ratio(t, f[0])
    duration_ratio_batch(t, f[:2])
    single = []
    for row in f[:500]:
        t0 = time.perf_counter()
        duration_ratio(t, row)
        single.append(time.perf_counter() - t0)
    batch = []
    for _ in range(5):
        t0 = time.perf_counter()
        duration_ratio_batch(t, f)
        batch.append((time.perf_counter() - t0) / len(f))
    print(
        f"duration_ratio on {t.size} frames: median {1e6 * np.median(single):.1f} us per call; "
        f"duration_ratio_batch: median {1e6 * np.median(batch):.1f} us per glide"
    )


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--results", default="results", type=Path)
    parser.add_argument("--config", default="config/config.yaml", type=Path)
    args = parser.parse_args()
    accuracy(args.results.resolve(), load_config(args.config))
    speed()
