"""How well the analysis stage recovers the in-silico singers' own f0 and DR.

The figures of ``studies/insilico_accuracy.py`` and ``studies/insilico_voicing_convention.py``: a
gain's cohort (``results/insilico/g{gain}/``) against each singer's ``truth.csv`` (the
simulator's own cycle-by-cycle f0), with the functions that ``studies/analysis_accuracy.py``
uses for the synthetic cohort.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pandas as pd

from ..analysis.accuracy import dr_errors, f0_errors
from ..dr import is_full


def truth_by_amplitude(truth: pd.DataFrame, min_amplitude_mm: float) -> pd.DataFrame:
    """``truth`` with ``f0_hz`` voiced by the folds' amplitude instead of the signal's level:
    the cycle-by-cycle f0 where the half peak-to-peak opening is at least ``min_amplitude_mm``
    (the convention of the controller's hearing, ``insilico.heard.min_amplitude_mm``)."""
    out = truth.copy()
    loud = out["opening_amplitude_mm"] >= float(min_amplitude_mm)
    out["f0_hz"] = out["cycle_f0_hz"].where(loud & out["intention_hz"].notna())
    return out


def gain_accuracy(folder: str | Path, config: dict, min_amplitude_mm: float | None = None) -> dict:
    """Accuracy figures of one gain's cohort.

    Parameters
    ----------
    folder : str or pathlib.Path
        ``results/insilico/g{gain}``: its ``glides/all.csv``, ``f0/``, ``recordings/``.
    config : dict
        The project config (``analysis.dr``, ``stimuli.glide.f_low_hz``, ``insilico``).
    min_amplitude_mm : float, optional
        Judge the truth's voice by the folds' amplitude (:func:`truth_by_amplitude`) instead
        of ``truth.csv``'s own criterion (the signal's level, docs/insilico.md).

    Returns
    -------
    dict
        ``frames``, ``median_f0_err_%``, ``p95_f0_err_%`` (relative f0 error of Praat's f0 on
        frames voiced in both), ``full_glides`` (full by the analysis), ``dr_within_0.02_%``,
        ``median_dr_err`` (on those), the fullness confusion table ``full_both``,
        ``full_analysis_only``, ``full_truth_only``, ``full_neither`` and
        ``dr_within_0.02_both_full_%`` (on the glides both call full), ``simulator_voiced_%`` (intended frames on which the
        folds oscillate), ``unstable_trials``, ``trials``, and per vowel ``voiced_{v}_%``,
        ``f0_over_intention_{v}``, ``c_at_bound_{v}_%`` (correction at its bound),
        ``sim_full_{v}`` (glides full by the simulator's own f0), ``max_f0_over_f1_{v}`` (the
        median over glides of the highest own f0 over the singer's F1 of the vowel) and
        ``above_f1_{v}_%`` (glides whose own f0 passes that F1).
    """
    folder = Path(folder)
    glides = pd.read_csv(folder / "glides" / "all.csv")
    dcfg = config["analysis"]["dr"]
    f_low = config["stimuli"]["glide"]["f_low_hz"]
    frames, drs, voiced, unstable, n_trials = [], [], [], 0, 0
    per_vowel = {"i": [], "a": []}
    glide_rows = []
    c_max = float(config["insilico"]["max_correction_cents"])
    for rec in sorted((folder / "recordings").iterdir()):
        singer = rec.name
        truth = pd.read_csv(rec / "truth.csv")
        if min_amplitude_mm is not None:
            truth = truth_by_amplitude(truth, min_amplitude_mm)
        meta = json.loads((rec / "subject.json").read_text())
        unstable += len(meta["unstable_trials"])
        n_trials += truth["trial"].nunique()
        intended = truth["intention_hz"].notna()
        voiced.append(truth.loc[intended, "f0_hz"].notna().to_numpy())
        vowel_of = pd.read_csv(rec / "trials.csv").set_index("trial")["vowel"]
        tv = truth[intended].assign(vowel=lambda d, vowel_of=vowel_of: d["trial"].map(vowel_of))
        for v in per_vowel:
            per_vowel[v].append(tv[tv["vowel"] == v])
        f1 = meta["voice"]["f1_hz"]
        for trial, g in truth.groupby("trial", sort=False):
            own = g["f0_hz"].to_numpy(float)
            top = np.nanmax(own) if np.isfinite(own).any() else np.nan
            glide_rows.append(
                {
                    "vowel": vowel_of[trial],
                    "full": is_full(own, f_low, dcfg["gamma"]),
                    "top_over_f1": top / f1[vowel_of[trial]],
                }
            )
        f0 = pd.read_csv(folder / "f0" / f"{singer}.csv")
        frames.append(f0_errors(f0, truth[["trial", "time_s", "f0_hz"]])["rel_error"])
        d = dr_errors(
            glides[glides["subject"] == singer],
            truth[["trial", "time_s", "f0_hz"]],
            f_low,
            dcfg["gamma"],
            dcfg["treatment"],
        )
        drs.append(d)
    frames = pd.concat(frames)
    d = pd.concat(drs)
    extra = {}
    by_glide = pd.DataFrame(glide_rows)
    for v, parts in per_vowel.items():
        tv = pd.concat(parts)
        extra[f"voiced_{v}_%"] = 100 * tv["f0_hz"].notna().mean()
        extra[f"f0_over_intention_{v}"] = (tv["f0_hz"] / tv["intention_hz"]).median()
        c = 1200 * np.log2(tv["f_tilde_hz"] / tv["intention_hz"])
        extra[f"c_at_bound_{v}_%"] = 100 * (c.abs() >= c_max - 1).mean()
        gv = by_glide[by_glide["vowel"] == v]
        extra[f"sim_full_{v}"] = int(gv["full"].sum())
        extra[f"max_f0_over_f1_{v}"] = gv["top_over_f1"].median()
        extra[f"above_f1_{v}_%"] = 100 * (gv["top_over_f1"] > 1.0).mean()
    full = d[d["full"]]
    both = d[d["full"] & d["true_full"]]
    return {
        "frames": len(frames),
        "median_f0_err_%": 100 * frames.median(),
        "p95_f0_err_%": 100 * frames.quantile(0.95),
        "full_glides": len(full),
        "dr_within_0.02_%": 100 * (full["abs_error"] <= 0.02).mean() if len(full) else np.nan,
        "median_dr_err": full["abs_error"].median() if len(full) else np.nan,
        # fullness: the analysis (rows) against the simulator's own f0 (columns)
        "full_both": len(both),
        "full_analysis_only": int((d["full"] & ~d["true_full"]).sum()),
        "full_truth_only": int((~d["full"] & d["true_full"]).sum()),
        "full_neither": int((~d["full"] & ~d["true_full"]).sum()),
        "dr_within_0.02_both_full_%": 100 * (both["abs_error"] <= 0.02).mean() if len(both) else np.nan,
        "simulator_voiced_%": 100 * np.concatenate(voiced).mean(),
        "unstable_trials": unstable,
        "trials": n_trials,
        **extra,
    }


def fading_ends(folder: str | Path, config: dict, window_s: float = 0.01) -> pd.DataFrame:
    """Where the voice ends for the simulator and for Praat, on every glide the analysis calls full.

    Parameters
    ----------
    folder : str or pathlib.Path
        ``results/insilico/g{gain}``.
    config : dict
        The project config.
    window_s : float
        RMS window (s) of the levels.

    Returns
    -------
    pandas.DataFrame
        ``subject, trial, vowel, direction, truth_end_s, praat_end_s, praat_later_ms``
        (the last voiced frame of ``truth.csv`` and of Praat's f0, s from the glide onset),
        ``truth_end_db, praat_end_db`` (the recording's AC level, its standard deviation over
        ``window_s`` around each end, dB re the glide's loudest window), ``dr, true_dr``.
    """
    import soundfile as sf

    folder = Path(folder)
    glides = pd.read_csv(folder / "glides" / "all.csv")
    dcfg = config["analysis"]["dr"]
    f_low = config["stimuli"]["glide"]["f_low_hz"]
    rows = []
    for singer, sg in glides[glides["full"]].groupby("subject", sort=True):
        rec = folder / "recordings" / singer
        truth = pd.read_csv(rec / "truth.csv")
        f0 = pd.read_csv(folder / "f0" / f"{singer}.csv")
        onset = pd.read_csv(rec / "trials.csv").set_index("trial")["glide_onset_s"]
        audio, fs = sf.read(rec / "session.wav", dtype="float64")
        n = max(1, int(round(window_s * fs)))
        errors = dr_errors(sg, truth[["trial", "time_s", "f0_hz"]], f_low, dcfg["gamma"], dcfg["treatment"])
        for g, err in zip(sg.itertuples(index=False), errors.itertuples(index=False)):
            tv = truth[(truth["trial"] == g.trial) & truth["f0_hz"].notna()]["time_s"]
            pv = f0[(f0["trial"] == g.trial) & f0["voiced"].astype(bool)]["time_s"]
            t0 = float(onset[g.trial])
            start, stop = int(t0 * fs), int((t0 + pv.max()) * fs) + n
            seg = audio[start:stop]
            box = np.ones(n) / n
            # AC levels: the lip pressure carries the mean flow's DC, which a voice level must not count
            loudest = np.sqrt(np.max(np.convolve(seg**2, box, "valid") - np.convolve(seg, box, "valid") ** 2))
            te, pe = (float(tv.max()) if len(tv) else np.nan), float(pv.max())
            rows.append(
                {
                    "subject": singer,
                    "trial": int(g.trial),
                    "vowel": g.vowel,
                    "direction": g.direction,
                    "truth_end_s": te,
                    "praat_end_s": pe,
                    "praat_later_ms": 1e3 * (pe - te),
                    "truth_end_db": _ac_level_db(audio, fs, t0 + te, n, loudest) if len(tv) else np.nan,
                    "praat_end_db": _ac_level_db(audio, fs, t0 + pe, n, loudest),
                    "dr": g.dr,
                    "true_dr": err.true_dr,
                }
            )
    return pd.DataFrame(rows)


def _ac_level_db(audio: np.ndarray, fs: float, time_s: float, n: int, reference: float) -> float:
    """Standard deviation of ``n`` samples centred at ``time_s`` (s), in dB re ``reference``."""
    i = int(round(time_s * fs))
    return 20.0 * np.log10(np.std(audio[max(0, i - n // 2) : i + n // 2]) / reference)
