"""t-tests of Hypotheses 1 and 2 against a direct scipy computation; Table 1; power."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from scipy import stats

from modallock.design import CONDITIONS
from modallock.stats.data import read_glides
from modallock.stats.descriptives import table1, table1_markdown
from modallock.stats.ttests import hypothesis_tests, n_for_power, one_sample_power

FIXTURE = Path(__file__).parent / "data" / "glides_fixture.csv"
THIRD = 1 / 3


@pytest.fixture(scope="module")
def rows():
    return read_glides(FIXTURE)


@pytest.fixture(scope="module")
def tests(rows):
    return hypothesis_tests(rows, THIRD, 0.01, 0.05, 0.8).set_index("test")


def _dr(rows, **where):
    mask = np.ones(len(rows), bool)
    for k, v in where.items():
        mask &= (rows[k] == v).to_numpy()
    return rows.loc[mask, "dr"].to_numpy()


def test_rows_and_order(tests):
    assert list(tests.index) == [
        "H1 fast fall",
        "H1 fast rise",
        "H1 slow fall",
        "H1 slow rise",
        "H1 pooled",
        "H2 fast fall [i]",
        "H2 fast rise [i]",
        "H2 slow fall [i]",
        "H2 slow rise [i]",
        "H2 pooled [i]",
        "H2 pooled [a]",
    ]


@pytest.mark.parametrize("speed,direction", [("fast", "fall"), ("fast", "rise"), ("slow", "fall"), ("slow", "rise")])
def test_welch_per_pair_agrees_with_scipy(rows, tests, speed, direction):
    x_i = _dr(rows, speed=speed, direction=direction, vowel="i")
    x_a = _dr(rows, speed=speed, direction=direction, vowel="a")
    ref = stats.ttest_ind(x_i, x_a, equal_var=False, alternative="less")
    r = tests.loc[f"H1 {speed} {direction}"]
    # Welch-Satterthwaite df, written out
    v_i, v_a = x_i.var(ddof=1) / x_i.size, x_a.var(ddof=1) / x_a.size
    df = (v_i + v_a) ** 2 / (v_i**2 / (x_i.size - 1) + v_a**2 / (x_a.size - 1))
    assert r["statistic"] == pytest.approx((x_i.mean() - x_a.mean()) / np.sqrt(v_i + v_a), rel=1e-12)
    assert r["statistic"] == pytest.approx(ref.statistic, rel=1e-12)
    assert r["df"] == pytest.approx(df, rel=1e-12)
    assert r["p_value"] == pytest.approx(ref.pvalue, rel=1e-12)
    assert r["p_value"] == pytest.approx(stats.t.cdf(r["statistic"], df), rel=1e-10)
    assert (r["n1"], r["n2"], r["alternative"]) == (x_i.size, x_a.size, "less")


def test_pooled_tests_agree_with_scipy(rows, tests):
    x_i, x_a = _dr(rows, vowel="i"), _dr(rows, vowel="a")
    welch = stats.ttest_ind(x_i, x_a, equal_var=False, alternative="less")
    assert tests.loc["H1 pooled", "statistic"] == pytest.approx(welch.statistic, rel=1e-12)
    assert tests.loc["H1 pooled", "p_value"] == pytest.approx(welch.pvalue, rel=1e-12)
    one_i = stats.ttest_1samp(x_i, THIRD, alternative="less")
    assert tests.loc["H2 pooled [i]", "statistic"] == pytest.approx(one_i.statistic, rel=1e-12)
    assert tests.loc["H2 pooled [i]", "df"] == x_i.size - 1
    assert tests.loc["H2 pooled [i]", "p_value"] == pytest.approx(one_i.pvalue, rel=1e-12)
    two_a = stats.ttest_1samp(x_a, THIRD)
    r = tests.loc["H2 pooled [a]"]
    assert r["alternative"] == "two-sided"
    assert r["statistic"] == pytest.approx(two_a.statistic, rel=1e-12)
    assert r["p_value"] == pytest.approx(two_a.pvalue, rel=1e-12)


def test_one_sample_per_condition_agrees_with_scipy(rows, tests):
    x = _dr(rows, speed="fast", direction="rise", vowel="i")
    ref = stats.ttest_1samp(x, THIRD, alternative="less")
    assert tests.loc["H2 fast rise [i]", "statistic"] == pytest.approx(ref.statistic, rel=1e-12)
    assert tests.loc["H2 fast rise [i]", "p_value"] == pytest.approx(ref.pvalue, rel=1e-12)


def test_power_agrees_with_statsmodels_and_sample_size_is_minimal(rows, tests):
    from statsmodels.stats.power import TTestPower

    x_a = _dr(rows, vowel="a")
    sd = x_a.std(ddof=1)
    r = tests.loc["H2 pooled [a]"]
    ref = TTestPower().power(effect_size=0.01 / sd, nobs=x_a.size, alpha=0.05, alternative="two-sided")
    assert r["power"] == pytest.approx(ref, rel=1e-6)
    assert r["power"] < 0.2  # 45 glides cannot see a 0.01 shift: a large Type II error risk
    n = int(r["n_for_target_power"])
    assert one_sample_power(n, sd, 0.01, 0.05) >= 0.8 > one_sample_power(n - 1, sd, 0.01, 0.05)
    ref_n = TTestPower().solve_power(effect_size=0.01 / sd, power=0.8, alpha=0.05, alternative="two-sided")
    assert n == int(np.ceil(ref_n))


def test_paper_scale_power():
    # paper: all [ɑ] glides SD 0.098, n = 429 -> the power against a 0.01 shift is far from 80 %
    power = one_sample_power(429, 0.098, 0.01, 0.05)
    assert 0.3 < power < 0.7
    assert n_for_power(0.098, 0.01, 0.05, 0.8) > 429


def test_small_cell_is_reported_not_tested(rows):
    few = rows[~((rows["speed"] == "fast") & (rows["direction"] == "fall") & (rows["vowel"] == "i"))]
    few = pd.concat(
        [few, rows[(rows["speed"] == "fast") & (rows["direction"] == "fall") & (rows["vowel"] == "i")].head(1)]
    )
    t = hypothesis_tests(few, THIRD, 0.01, 0.05, 0.8).set_index("test")
    assert np.isnan(t.loc["H1 fast fall", "p_value"]) and "fewer than 2" in t.loc["H1 fast fall", "note"]
    assert np.isfinite(t.loc["H1 fast rise", "p_value"])


def test_table1_matches_pandas(rows):
    table = table1(rows)
    assert len(table) == 10
    expected = [
        "Fast fall [ɑ]",
        "Fast fall [i]",
        "Fast rise [ɑ]",
        "Fast rise [i]",
        "Slow fall [ɑ]",
        "Slow fall [i]",
        "Slow rise [ɑ]",
        "Slow rise [i]",
        "All [i]",
        "All [ɑ]",
    ]
    assert list(table["condition"]) == expected
    for cond, r in zip(CONDITIONS, table.itertuples()):
        x = _dr(rows, speed=cond.speed, direction=cond.direction, vowel=cond.vowel)
        assert (r.mean, r.sd, r.n) == (pytest.approx(x.mean()), pytest.approx(x.std(ddof=1)), x.size)
    assert table["n"].iloc[:8].sum() == len(rows) == table["n"].iloc[8:].sum()
    md = table1_markdown(table)
    row = table.iloc[3]
    assert f"| Fast rise [i] | {row['mean']:.3f} | {row['sd']:.3f} | {row['n']} |" in md
