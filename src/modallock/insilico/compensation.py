"""One row of ``results/insilico/compensation.csv`` per feedback gain.

The mixed model's vowel effect of the gain's cohort (Table 2's fixed effect, [i] − [ɑ])
with its 95 % interval, how many singers qualify, the jumps of the simulator's own f0,
and how many subjects the paper's design would need to detect that effect
(:func:`subjects_for_power`).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

COMPENSATION_COLUMNS = (
    "gain_per_s",
    "delay_s",
    "n_singers",
    "n_qualified",
    "n_included",
    "mean_dr_i",
    "mean_dr_a",
    "vowel_effect",
    "vowel_effect_se",
    "vowel_effect_ci_low",
    "vowel_effect_ci_high",
    "vowel_effect_p",
    "n_for_80pct_power",
    "jumps_per_glide_i",
    "jumps_per_glide_a",
    "note",
)


def jumps_per_glide(truth: pd.DataFrame, trials: pd.DataFrame, jumps_cfg: dict) -> dict[str, float]:
    """Mean number of jumps of the simulator's own f0 per glide, by vowel
    (:func:`modallock.simulator.jumps.find_jumps` with ``simulator.jumps``'s thresholds)."""
    from ..simulator.jumps import find_jumps

    vowel_of = trials.set_index("trial")["vowel"]
    counts: dict[str, list[int]] = {"i": [], "a": []}
    for trial, g in truth.groupby("trial"):
        n = len(
            find_jumps(
                g["time_s"].to_numpy(float),
                g["f0_hz"].to_numpy(float),
                float(jumps_cfg["jump_min_hz"]),
                float(jumps_cfg["jump_window_s"]),
            )
        )
        counts[vowel_of[trial]].append(n)
    return {v: (float(np.mean(c)) if c else np.nan) for v, c in counts.items()}


def effect_interval(estimate: float, std_error: float, df: float, level: float = 0.95) -> tuple[float, float]:
    """``estimate ± t_{(1+level)/2, df} · std_error`` (nlme's ``intervals()`` for a fixed
    effect); NaNs when any input is missing."""
    from scipy import stats

    if not (np.isfinite(estimate) and np.isfinite(std_error) and np.isfinite(df) and df > 0):
        return np.nan, np.nan
    half = float(stats.t.ppf(0.5 + 0.5 * level, df)) * std_error
    return estimate - half, estimate + half


def subjects_for_power(included: pd.DataFrame, effect: float, alpha: float, target: float) -> int:
    """Subjects the paper's design needs to detect a vowel effect ``effect`` (DR units).

    Each subject of the design sings both vowels; her own effect is her mean DR of [i] less
    her mean DR of [ɑ] (included glides). The effect is detected when the two-sided
    one-sample t-test of those per-subject effects rejects 0 at ``alpha``: the sample size
    at which its power (:func:`modallock.stats.ttests.n_for_power`, noncentral t, the
    project's power analysis of Hypothesis 2) reaches ``target``, with the SD of the
    per-subject effects of this cohort. -1 when fewer than two subjects have both vowels or
    no size reaches the target.

    Parameters
    ----------
    included : pandas.DataFrame
        Included glides: ``subject, vowel, dr``.
    effect : float
        The vowel effect to detect (the mixed model's estimate), DR units.
    alpha, target : float
        Level of the test and the power asked for (``stats.ttests.power_alpha``,
        ``power_target``).
    """
    from ..stats.ttests import n_for_power

    if not np.isfinite(effect) or len(included) == 0:
        return -1
    means = included.pivot_table(index="subject", columns="vowel", values="dr", aggfunc="mean")
    if not {"i", "a"} <= set(means.columns):
        return -1
    diff = (means["i"] - means["a"]).dropna()
    if len(diff) < 2:
        return -1
    return int(n_for_power(float(diff.std(ddof=1)), float(effect), float(alpha), float(target), "two-sided"))


def compensation_row(
    gain: float,
    delay_s: float,
    glides_csv,
    subjects_csv,
    lme_csv,
    truth_csvs,
    trials_csvs,
    jumps_cfg: dict,
    power_cfg: dict,
) -> dict:
    """One row of ``compensation.csv`` (see :data:`COMPENSATION_COLUMNS`); ``power_cfg``:
    ``power_alpha``, ``power_target`` (``stats.ttests``)."""
    glides = pd.read_csv(glides_csv)
    inc = glides[glides["included"].astype(bool)]
    subjects = pd.read_csv(subjects_csv)
    lme = pd.read_csv(lme_csv)
    vowel = lme[lme["term"] == "vowel"] if "term" in lme else lme.iloc[0:0]
    note_path = Path(lme_csv).with_suffix(".note.txt")
    jumps = {"i": [], "a": []}
    for truth_csv, trials_csv in zip(truth_csvs, trials_csvs):
        j = jumps_per_glide(pd.read_csv(truth_csv), pd.read_csv(trials_csv), jumps_cfg)
        for v in jumps:
            jumps[v].append(j[v])
    est = float(vowel["estimate"].iloc[0]) if len(vowel) else np.nan
    se = float(vowel["std_error"].iloc[0]) if len(vowel) else np.nan
    df = float(vowel["df"].iloc[0]) if len(vowel) else np.nan
    low, high = effect_interval(est, se, df)
    return {
        "gain_per_s": float(gain),
        "delay_s": float(delay_s),
        "n_singers": int(glides["subject"].nunique()),
        "n_qualified": int(subjects["qualified"].astype(bool).sum()) if len(subjects) else 0,
        "n_included": int(len(inc)),
        "mean_dr_i": float(inc.loc[inc["vowel"] == "i", "dr"].mean()) if len(inc) else np.nan,
        "mean_dr_a": float(inc.loc[inc["vowel"] == "a", "dr"].mean()) if len(inc) else np.nan,
        "vowel_effect": est,
        "vowel_effect_se": se,
        "vowel_effect_ci_low": low,
        "vowel_effect_ci_high": high,
        "vowel_effect_p": float(vowel["p_value"].iloc[0]) if len(vowel) else np.nan,
        "n_for_80pct_power": subjects_for_power(inc, est, power_cfg["power_alpha"], power_cfg["power_target"]),
        "jumps_per_glide_i": float(np.nanmean(jumps["i"])) if jumps["i"] else np.nan,
        "jumps_per_glide_a": float(np.nanmean(jumps["a"])) if jumps["a"] else np.nan,
        "note": note_path.read_text().strip() if note_path.exists() else "",
    }
