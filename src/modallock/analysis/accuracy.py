"""Accuracy of the analysis against a synthetic subject's ``truth.csv`` (the synthetic
cohort's acceptance measures): f0 error on voiced frames and DR error on full glides."""

from __future__ import annotations

import numpy as np
import pandas as pd

from .. import dr as drmod


def f0_errors(f0: pd.DataFrame, truth: pd.DataFrame, f_min_hz: float = 0.0, f_max_hz: float = np.inf) -> pd.DataFrame:
    """Relative f0 error of every frame voiced in both the analysis and the truth.

    Parameters
    ----------
    f0 : pandas.DataFrame
        ``results/f0/{subject}.csv`` (``trial, time_s, f0_hz, voiced``).
    truth : pandas.DataFrame
        ``truth.csv`` (``trial, time_s, f0_hz``; NaN where silent), same time axis.
    f_min_hz, f_max_hz : float
        Only frames whose true f0 is in this range (e.g. the pitch analysis range).

    Returns
    -------
    pandas.DataFrame
        ``trial, time_s, f0_hz, true_f0_hz, rel_error`` (``|f0 / true - 1|``).
    """
    parts = []
    truth_by_trial = {t: g for t, g in truth.groupby("trial", sort=False)}
    for trial, frames in f0[f0["voiced"].astype(bool)].groupby("trial", sort=False):
        g = truth_by_trial.get(trial)
        if g is None:
            continue
        tt = g["time_s"].to_numpy(float)
        tf = g["f0_hz"].to_numpy(float)
        t = frames["time_s"].to_numpy(float)
        # interpolate the truth in log f; a frame next to a silent truth sample is skipped
        true = np.exp2(np.interp(t, tt, np.log2(tf), left=np.nan, right=np.nan))
        ok = np.isfinite(true) & (true >= f_min_hz) & (true <= f_max_hz)
        parts.append(
            pd.DataFrame(
                {"trial": trial, "time_s": t[ok], "f0_hz": frames["f0_hz"].to_numpy(float)[ok], "true_f0_hz": true[ok]}
            )
        )
    out = (
        pd.concat(parts, ignore_index=True)
        if parts
        else pd.DataFrame(columns=["trial", "time_s", "f0_hz", "true_f0_hz"])
    )
    out["rel_error"] = np.abs(out["f0_hz"] / out["true_f0_hz"] - 1.0)
    return out


def dr_errors(
    glides: pd.DataFrame, truth: pd.DataFrame, f_low_hz: float, gamma: float, treatment: dict
) -> pd.DataFrame:
    """DR from the analysis against the DR of the true trajectory, per glide.

    Returns
    -------
    pandas.DataFrame
        ``trial, full, dr, true_dr, true_full, abs_error``.
    """
    rows = []
    truth_by_trial = {t: g for t, g in truth.groupby("trial", sort=False)}
    for g in glides.itertuples(index=False):
        tr = truth_by_trial.get(g.trial)
        if tr is None or tr["f0_hz"].notna().sum() < 2:
            true = drmod.DurationRatio(*(np.nan,) * 5)
            true_full = False
        else:
            true = drmod.duration_ratio(
                tr["time_s"].to_numpy(float), tr["f0_hz"].to_numpy(float), f_low_hz, gamma, **treatment
            )
            true_full = drmod.is_full(tr["f0_hz"].to_numpy(float), f_low_hz, gamma)
        rows.append(
            {
                "trial": g.trial,
                "full": bool(g.full),
                "dr": g.dr,
                "true_dr": true.dr,
                "true_full": bool(true_full),
                "abs_error": abs(g.dr - true.dr),
            }
        )
    return pd.DataFrame(rows)
