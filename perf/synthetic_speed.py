"""Benchmark of the synthetic cohort: synthesis speed, the cohort's DR statistics, Praat accuracy.

Run from the project root::

    python perf/synthetic_speed.py [--repeats 3] [--no-praat]

Prints
* the median wall time to synthesise a whole 5-block virtual subject (audio + truth),
  and to draw her pitch only;
* the Duration Ratio of the true f0 (``truth.csv``) of the default cohort's passing
  subjects on full glides, per condition in the row order of the paper's Table 1, per
  vowel, and the vowel effect of a mixed model (subjects random), beside the paper's;
* Praat "To Pitch (cc)" (200-400 Hz) against the truth on one 5-block subject.
"""

from __future__ import annotations

import argparse
import tempfile
import time
import warnings
from pathlib import Path

import numpy as np
import pandas as pd

from modallock.config import load_config
from modallock.design import CONDITIONS
from modallock.dr import duration_ratio, is_full
from modallock.sheets import read_subjects
from modallock.stimuli.trials import make_trial_list, subject_seed
from modallock.synthetic import subject_pitch, synthesize_subject, write_subject

PAPER_TABLE_1 = {  # paper, Table 1: mean, SD, N
    ("a", "fall", "fast"): (0.341, 0.099, 106),
    ("i", "fall", "fast"): (0.324, 0.108, 105),
    ("a", "rise", "fast"): (0.331, 0.084, 108),
    ("i", "rise", "fast"): (0.312, 0.073, 108),
    ("a", "fall", "slow"): (0.337, 0.106, 107),
    ("i", "fall", "slow"): (0.326, 0.104, 106),
    ("a", "rise", "slow"): (0.340, 0.102, 108),
    ("i", "rise", "slow"): (0.320, 0.105, 108),
}


def cohort_truth(config: dict) -> pd.DataFrame:
    """DR and fullness of every glide of the sheet's virtual subjects, from the true f0."""
    sheet = read_subjects(Path(config["subjects_sheet"]))
    rows = []
    for sid, rec in sheet[sheet["synthetic"] != ""].iterrows():
        seed = subject_seed(sid, config["seed"]) if pd.isna(rec["seed"]) else int(rec["seed"])
        trials = make_trial_list(int(rec["n_blocks"]), seed, **{k: config["trials"][k] for k in config["trials"]})
        _, pitches = subject_pitch(trials, rec["synthetic"], seed, config)
        for p in pitches:
            rows.append(
                {
                    "subject": sid,
                    "profile": rec["synthetic"],
                    **{k: p.info[k] for k in ("trial", "vowel", "direction", "speed", "kind", "locked")},
                    "full": bool(is_full(p.f0_hz)),
                    "dr": duration_ratio(p.time_s, p.f0_hz).dr,
                }
            )
    return pd.DataFrame(rows)


def praat_accuracy(config: dict, folder: Path) -> dict:
    import parselmouth

    trials = make_trial_list(5, 101)
    paths = write_subject(folder, trials, "pass", 101, config)
    pitch = parselmouth.Sound(str(paths["session.wav"])).to_pitch_cc(pitch_floor=200.0, pitch_ceiling=400.0)
    times, f0 = pitch.xs(), pitch.selected_array["frequency"]
    schedule, truth = pd.read_csv(paths["trials.csv"]), pd.read_csv(paths["truth.csv"])
    errors, voiced = [], []
    for row in schedule.itertuples():
        tr = truth[truth.trial == row.trial]
        window = (times >= row.glide_onset_s) & (times <= row.glide_onset_s + tr.time_s.max())
        rel = times[window] - row.glide_onset_s
        true = np.interp(rel, tr.time_s, tr.f0_hz.fillna(0.0))
        true_voiced = np.interp(rel, tr.time_s, tr.f0_hz.notna().astype(float)) == 1.0
        both = true_voiced & (f0[window] > 0)
        errors.append(np.abs(f0[window][both] / true[both] - 1))
        voiced.append(both.sum() / max(true_voiced.sum(), 1))
    e = np.concatenate(errors)
    return {
        "median_error": float(np.median(e)),
        "within_1pct": float(np.mean(e < 0.01)),
        "voiced_share": float(np.median(voiced)),
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--no-praat", action="store_true")
    args = parser.parse_args()
    config = load_config()

    trials = make_trial_list(5, 101)
    audio_s, pitch_s = [], []
    for _ in range(args.repeats):
        t0 = time.perf_counter()
        session = synthesize_subject(trials, "pass", 101, config)
        audio_s.append(time.perf_counter() - t0)
        t0 = time.perf_counter()
        subject_pitch(trials, "pass", 101, config)
        pitch_s.append(time.perf_counter() - t0)
    length = len(session.audio) / session.sample_rate_hz
    print(
        f"5-block subject ({len(trials)} trials, {length / 60:.1f} min of audio at {session.sample_rate_hz} Hz): "
        f"synthesis median {np.median(audio_s):.2f} s (of {args.repeats}), pitch only {np.median(pitch_s):.2f} s"
    )

    g = cohort_truth(config)
    passing = g[g.profile == "pass"]
    full = passing[passing.full]
    print(
        f"\nPassing virtual subjects: {passing.subject.nunique()}, glides {len(passing)}, not full "
        f"{(~passing.full).sum()} (paper: 864 glides, 8 not full); [i] glides with a modal-locking episode "
        f"{passing[passing.vowel == 'i'].locked.mean():.0%}"
    )
    print("DR of the true f0 on full glides (paper's Table 1 beside it):")
    print(f"{'condition':<22}{'mean':>7}{'SD':>7}{'N':>5}   {'paper mean':>10}{'SD':>7}{'N':>5}")
    for c in CONDITIONS:
        cell = full[(full.vowel == c.vowel) & (full.direction == c.direction) & (full.speed == c.speed)].dr
        pm, ps, pn = PAPER_TABLE_1[(c.vowel, c.direction, c.speed)]
        name = f"{c.speed} {c.direction} [{'ɑ' if c.vowel == 'a' else 'i'}]"
        print(f"{name:<22}{cell.mean():>7.3f}{cell.std():>7.3f}{len(cell):>5}   {pm:>10.3f}{ps:>7.3f}{pn:>5}")
    for vowel, paper in (("a", "0.337 / 0.098"), ("i", "0.320 / 0.098")):
        v = full[full.vowel == vowel].dr
        print(f"all [{'ɑ' if vowel == 'a' else 'i'}]: {v.mean():.3f} / {v.std():.3f} (n = {len(v)}; paper {paper})")
    import statsmodels.formula.api as smf

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        fit = smf.mixedlm("dr ~ C(vowel, Treatment('a')) + direction + speed", full, groups=full["subject"]).fit()
    effects = ", ".join(f"{k} {v:+.4f}" for k, v in fit.params.iloc[1:4].items())
    print(
        f"mixed model (subjects random): {effects} (paper: vowel [i] -0.017, direction rise -0.007, speed slow +0.004)"
    )
    for profile, grp in g[g.profile != "pass"].groupby("profile"):
        print(f"profile {profile}: {len(grp)} glides, kinds {grp.kind.value_counts().to_dict()}, full {grp.full.sum()}")

    if not args.no_praat:
        with tempfile.TemporaryDirectory() as tmp:
            acc = praat_accuracy(config, Path(tmp) / "syn")
        print(
            f"\nPraat cc 200-400 Hz vs truth (one 5-block subject): median |error| {acc['median_error']:.4%}, "
            f"frames within 1 %: {acc['within_1pct']:.2%}, voiced share of true voicing (median over glides) "
            f"{acc['voiced_share']:.1%}"
        )


if __name__ == "__main__":
    main()
