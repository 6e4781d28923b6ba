"""The t-tests of Hypotheses 1 and 2 (paper, "Quantification of the jumping pattern", "Results").

* Hypothesis 1, E[DR([i])] < E[DR([ɑ])]: Welch two-sample one-sided t-test per
  speed x direction pair and pooled over all glides (paper: fast rise df = 209,
  t = -1.8, p = 0.04; pooled df = 853, t = -2.5, p < 0.01).
* Hypothesis 2, E[DR([i])] < 1/3: one-sample one-sided t-test per condition and on all
  [i] glides (paper: fast rise [i] df = 107, t = -3.1, p = 0.001; all [i] df = 426,
  t = -2.7); E[DR([ɑ])] = 1/3: two-sided one-sample test on all [ɑ] glides (df = 428,
  |t| < 0.9), with its power against a stated effect (the paper notes that the
  probability of a Type II error is large) and the sample size for the target power.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
from scipy import stats

from modallock.design import DIRECTIONS, SPEEDS

TTEST_COLUMNS = (
    "test",
    "hypothesis",
    "kind",
    "speed",
    "direction",
    "alternative",
    "group1",
    "n1",
    "mean1",
    "group2",
    "n2",
    "mean2",
    "null_value",
    "statistic",
    "df",
    "p_value",
    "effect_dr",
    "power",
    "n_for_target_power",
    "note",
)


def one_sample_power(n: int, sd: float, effect: float, alpha: float, alternative: str = "two-sided") -> float:
    """Power of the one-sample t-test against a mean shift ``effect`` (noncentral t).

    Parameters
    ----------
    n : int
        Sample size.
    sd : float
        Population SD assumed (here the sample SD of DR).
    effect : float
        True mean minus the null value, in DR units.
    alpha : float
        Significance level.
    alternative : {"two-sided", "less", "greater"}
        As the test.

    Returns
    -------
    float
        Probability of rejecting the null hypothesis.
    """
    if n < 2 or not sd > 0:
        return np.nan
    df = n - 1
    nc = effect * np.sqrt(n) / sd
    if alternative == "two-sided":
        crit = stats.t.ppf(1 - alpha / 2, df)
        return float(stats.nct.sf(crit, df, nc) + stats.nct.cdf(-crit, df, nc))
    if alternative == "less":
        return float(stats.nct.cdf(stats.t.ppf(alpha, df), df, nc))
    if alternative == "greater":
        return float(stats.nct.sf(stats.t.ppf(1 - alpha, df), df, nc))
    raise ValueError(f"alternative must be two-sided, less or greater, got {alternative!r}")


def n_for_power(
    sd: float, effect: float, alpha: float, target: float, alternative: str = "two-sided", n_max: int = 10_000_000
) -> int:
    """Smallest sample size whose :func:`one_sample_power` reaches ``target`` (bisection)."""
    if not sd > 0 or effect == 0:
        return -1
    lo, hi = 2, 4
    while one_sample_power(hi, sd, effect, alpha, alternative) < target:
        lo, hi = hi, hi * 2
        if hi > n_max:
            return -1
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if one_sample_power(mid, sd, effect, alpha, alternative) >= target:
            hi = mid
        else:
            lo = mid
    return hi if one_sample_power(lo, sd, effect, alpha, alternative) < target else lo


def _row(**kw) -> dict:
    row = dict.fromkeys(TTEST_COLUMNS, np.nan)
    row.update({"group2": "", "note": ""})
    row.update(kw)
    return row


def _welch(test: str, speed: str, direction: str, x_i: np.ndarray, x_a: np.ndarray) -> dict:
    row = _row(
        test=test,
        hypothesis=1,
        kind="welch",
        speed=speed,
        direction=direction,
        alternative="less",
        group1="i",
        n1=x_i.size,
        mean1=x_i.mean() if x_i.size else np.nan,
        group2="a",
        n2=x_a.size,
        mean2=x_a.mean() if x_a.size else np.nan,
        null_value=0.0,
    )
    if x_i.size < 2 or x_a.size < 2:
        row["note"] = "fewer than 2 glides in a group: not tested"
        return row
    res = stats.ttest_ind(x_i, x_a, equal_var=False, alternative="less")
    row.update(statistic=float(res.statistic), df=float(res.df), p_value=float(res.pvalue))
    return row


def _one_sample(
    test: str, hypothesis: int, speed: str, direction: str, vowel: str, x: np.ndarray, null: float, alternative: str
) -> dict:
    row = _row(
        test=test,
        hypothesis=hypothesis,
        kind="one-sample",
        speed=speed,
        direction=direction,
        alternative=alternative,
        group1=vowel,
        n1=x.size,
        mean1=x.mean() if x.size else np.nan,
        n2=0,
        null_value=null,
    )
    if x.size < 2:
        row["note"] = "fewer than 2 glides: not tested"
        return row
    res = stats.ttest_1samp(x, null, alternative=alternative)
    row.update(statistic=float(res.statistic), df=float(res.df), p_value=float(res.pvalue))
    return row


def hypothesis_tests(
    rows: pd.DataFrame, nominal_dr: float, power_effect_dr: float, power_alpha: float, power_target: float
) -> pd.DataFrame:
    """All t-tests of Hypotheses 1 and 2, one row each (columns :data:`TTEST_COLUMNS`).

    Parameters
    ----------
    rows : DataFrame
        Included glides (``vowel, direction, speed, dr``).
    nominal_dr : float
        DR of an unperturbed log-linear full glide, 1/3.
    power_effect_dr : float
        Shift of E[DR([ɑ])] from ``nominal_dr`` against which the power of the
        two-sided [ɑ] test is computed (DR units).
    power_alpha : float
        Level of that test for the power computation.
    power_target : float
        Power whose sample size is reported (e.g. 0.8).

    Returns
    -------
    DataFrame
        Rows: H1 per speed x direction and pooled; H2 [i] per condition and pooled;
        H2 [ɑ] pooled (two-sided, with ``effect_dr``, ``power``, ``n_for_target_power``).
        ``n_for_target_power`` is -1 if no sample size reaches the target.
    """
    out = []
    dr = rows["dr"].to_numpy(dtype=float)
    vowel = rows["vowel"].to_numpy()
    for speed in SPEEDS:
        for direction in DIRECTIONS:
            cell = (rows["speed"] == speed).to_numpy() & (rows["direction"] == direction).to_numpy()
            out.append(
                _welch(
                    f"H1 {speed} {direction}", speed, direction, dr[cell & (vowel == "i")], dr[cell & (vowel == "a")]
                )
            )
    out.append(_welch("H1 pooled", "all", "all", dr[vowel == "i"], dr[vowel == "a"]))
    for speed in SPEEDS:
        for direction in DIRECTIONS:
            cell = (rows["speed"] == speed).to_numpy() & (rows["direction"] == direction).to_numpy()
            out.append(
                _one_sample(
                    f"H2 {speed} {direction} [i]",
                    2,
                    speed,
                    direction,
                    "i",
                    dr[cell & (vowel == "i")],
                    nominal_dr,
                    "less",
                )
            )
    out.append(_one_sample("H2 pooled [i]", 2, "all", "all", "i", dr[vowel == "i"], nominal_dr, "less"))
    x_a = dr[vowel == "a"]
    row = _one_sample("H2 pooled [a]", 2, "all", "all", "a", x_a, nominal_dr, "two-sided")
    if x_a.size >= 2:
        sd = float(x_a.std(ddof=1))
        row.update(
            effect_dr=power_effect_dr,
            power=one_sample_power(x_a.size, sd, power_effect_dr, power_alpha, "two-sided"),
            n_for_target_power=n_for_power(sd, power_effect_dr, power_alpha, power_target, "two-sided"),
            note=f"power of the two-sided test at alpha {power_alpha:g} against "
            f"|E[DR] - {nominal_dr:.4f}| = {power_effect_dr:g} with SD = sample SD {sd:.4f}; "
            f"n_for_target_power reaches power {power_target:g}",
        )
    out.append(row)
    table = pd.DataFrame(out, columns=list(TTEST_COLUMNS))
    return table.astype({"n1": int, "n2": int, "n_for_target_power": "Int64"})
