"""The agreement rule of the report (docs/report.md): z in units of the paper's own SE, verdicts."""

import math

import pandas as pd
import pytest

from modallock.design import CONDITIONS
from modallock.report import agreement as ag
from modallock.report.paper import compare_montecarlo, compare_table1, compare_table2, compare_ttests


def test_printed_unit_and_value_follow_the_digits_the_paper_prints():
    assert ag.printed_unit("0.270") == pytest.approx(0.001) and ag.printed_unit("845") == 1.0
    assert ag.printed_unit("-3.1") == pytest.approx(0.1) and ag.printed_value("−0.98") == -0.98
    assert ag.printed_value("|t| < 0.9") is None and ag.printed_value("< 0.01") is None
    with pytest.raises(ValueError, match="not a printed number"):
        ag.printed_unit("|t| < 0.9")


def test_paper_se_adds_the_rounding_only_where_it_matters():
    # Table 1, fast rise [i]: sd 0.073, n 108 -> 0.0070244; its rounding to 0.001 adds 0.08 %
    assert ag.paper_se(ag.se_of_mean(0.073, 108), "0.312") == pytest.approx(0.0070304, rel=1e-4)
    # the Monte Carlo: one million tokens, the printed 0.001 dominates: sqrt(0.00027² + 0.001²/12)
    assert ag.paper_se(ag.se_of_mean(0.270, 1_000_000), "0.354") == pytest.approx(3.951e-4, rel=1e-3)
    assert ag.se_of_t(107) == pytest.approx(math.sqrt(107 / 105))
    with pytest.raises(ValueError, match="df must exceed 2"):
        ag.se_of_t(2)


def _table1(means):
    rows = [
        {
            "condition": c.label,
            "speed": c.speed,
            "direction": c.direction,
            "vowel": c.vowel,
            "mean": means.get(c.label, 0.33),
            "sd": 0.1,
            "n": 100,
        }
        for c in CONDITIONS
    ]
    rows += [
        {"condition": "All [i]", "speed": "all", "direction": "all", "vowel": "i", "mean": 0.32, "sd": 0.1, "n": 400},
        {
            "condition": "All [ɑ]",
            "speed": "all",
            "direction": "all",
            "vowel": "a",
            "mean": float("nan"),
            "sd": 0.1,
            "n": 0,
        },
    ]
    return pd.DataFrame(rows)


def test_table1_verdicts_at_the_threshold():
    # fast rise [i]: paper 0.312, SE 0.0070304; 2.5 SE above is outside, 1.5 SE below within
    # fast fall [ɑ]: paper 0.341, sd 0.099, n 106 -> SE 0.0096200
    se, se_fa = 0.0070304, 0.0096200
    out = compare_table1(_table1({"fast-rise-i": 0.312 + 2.5 * se, "fast-fall-a": 0.341 - 1.5 * se_fa}), 2.0)
    row = out.set_index(["speed", "direction", "vowel"])
    assert row.loc[("fast", "rise", "i"), "z"] == pytest.approx(2.5, abs=0.01)
    assert row.loc[("fast", "rise", "i"), "verdict"] == ag.OUTSIDE
    assert row.loc[("fast", "fall", "a"), "z"] == pytest.approx(-1.5, abs=0.02)
    assert row.loc[("fast", "fall", "a"), "verdict"] == ag.WITHIN
    # a condition without a project value is not comparable, and says why
    assert row.loc[("all", "all", "a"), "verdict"] == ag.NOT_COMPARABLE
    assert "no value" in row.loc[("all", "all", "a"), "why"]
    # the threshold is the caller's: z = 2.5 is within at 3
    assert compare_table1(_table1({"fast-rise-i": 0.312 + 2.5 * se}), 3.0).loc[3, "verdict"] == ag.WITHIN


def test_ttests_a_number_and_a_bound():
    project = pd.DataFrame(
        {
            "test": ["H1 fast rise", "H1 pooled", "H2 fast rise [i]", "H2 pooled [i]", "H2 pooled [a]"],
            "statistic": [-1.8, -2.5, -0.19, -2.7, 0.5],
            "df": [210.0, 850.0, 107, 426, 428],
            "p_value": [0.04, 0.006, 0.42, 0.004, 0.6],
        }
    )
    out = compare_ttests(project, 2.0).set_index("test")
    # H2 fast rise [i]: (-0.19 - (-3.1)) / sqrt(107/105 + 0.1²/12) = 2.88
    assert out.loc["H2 fast rise [i]", "z"] == pytest.approx(2.88, abs=0.01)
    assert out.loc["H2 fast rise [i]", "verdict"] == ag.OUTSIDE
    assert out.loc["H1 fast rise", "z"] == 0 and out.loc["H1 fast rise", "verdict"] == ag.WITHIN
    assert out.loc["H2 pooled [a]", "verdict"] == ag.NOT_COMPARABLE
    assert "|t| = 0.50 meets it" in out.loc["H2 pooled [a]", "why"]
    project.loc[4, "statistic"] = -1.2
    assert "does not meet" in compare_ttests(project, 2.0).set_index("test").loc["H2 pooled [a]", "why"]


def test_table2_and_montecarlo_in_units_of_the_papers_se():
    lme = pd.DataFrame(
        {
            "term": ["intercept", "vowel", "direction", "speed"],
            "estimate": [0.338, -0.016, 0.005, -0.012],
            "std_error": [0.01] * 4,
            "df": [845] * 4,
            "t_value": [34, -2, 0, 0],
            "p_value": [0, 0.02, 1, 1],
        }
    )
    t2 = compare_table2(lme, 2.0).set_index("term")
    se = math.sqrt(0.007**2 + 0.001**2 / 12)
    assert t2.loc["vowel", "z"] == pytest.approx(0.001 / se, abs=0.01) and t2.loc["vowel", "verdict"] == ag.WITHIN
    assert t2.loc["speed", "z"] == pytest.approx(-0.016 / se, abs=0.01) and t2.loc["speed", "verdict"] == ag.OUTSIDE
    # -0.010 against +0.004 is 1.998 SE away: within, the verdict from z before its rounding
    lme.loc[3, "estimate"] = -0.010
    assert compare_table2(lme, 2.0).set_index("term").loc["speed", "verdict"] == ag.WITHIN
    mc = pd.DataFrame(
        {
            "mu_hz": [250, 300, 350, 600],
            "sigma_hz": 50,
            "jump_hz": 100,
            "n": 10,
            "mean_dr": [0.3545, 0.310, 0.240, 0.333],
            "sd_dr": [0.270, 0.325, 0.270, 0.002],
        }
    )
    out = compare_montecarlo(mc, 2.0)
    assert (
        out.loc[0, "mean_z"] == pytest.approx(0.0005 / 3.951e-4, abs=0.01) and out.loc[0, "mean_verdict"] == ag.WITHIN
    )
    assert out.loc[1, "mean_verdict"] == ag.OUTSIDE  # 0.002 off: five of the paper's SEs
    assert (out["sd_verdict"] == ag.WITHIN).all()
