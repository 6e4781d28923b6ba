"""The paper's numbers (data files) beside the project's."""

import pandas as pd
import pytest

from modallock.design import CONDITIONS
from modallock.report.paper import compare_montecarlo, compare_table1, compare_table2, paper_values


def test_paper_values_match_the_paper_text():
    t1 = paper_values("table1")
    assert len(t1) == 10 and t1["n"].iloc[:8].sum() == 856  # 864 glides - 8 not full
    fast_rise_i = t1[(t1.speed == "fast") & (t1.direction == "rise") & (t1.vowel == "i")].iloc[0]
    assert (fast_rise_i.mean_dr, fast_rise_i.sd_dr, fast_rise_i.n) == (0.312, 0.073, 108)
    assert list(paper_values("table2").term) == ["intercept", "vowel", "direction", "speed"]
    assert list(paper_values("montecarlo").mu_hz) == [250, 300, 350, 600]


def test_compare_table1_aligns_conditions_in_the_paper_order():
    rows = [
        {
            "condition": f"{c.speed} {c.direction} {c.vowel}",
            "speed": c.speed,
            "direction": c.direction,
            "vowel": c.vowel,
            "mean": 0.3 + 0.001 * k,
            "sd": 0.1,
            "n": 100 + k,
        }
        for k, c in enumerate(CONDITIONS)
    ] + [
        {"condition": "All [i]", "speed": "all", "direction": "all", "vowel": "i", "mean": 0.31, "sd": 0.1, "n": 400},
        {"condition": "All [ɑ]", "speed": "all", "direction": "all", "vowel": "a", "mean": 0.33, "sd": 0.1, "n": 400},
    ]
    out = compare_table1(pd.DataFrame(rows), 2.0)
    assert out["paper_mean"].iloc[0] == 0.341 and out["project_mean"].iloc[0] == 0.3
    assert out["diff_mean"].iloc[0] == pytest.approx(-0.041)
    assert list(out["project_n"].iloc[:8]) == list(range(100, 108))
    assert out["paper_n"].iloc[8] == 427 and out["project_mean"].iloc[8] == 0.31


def test_compare_table2_and_montecarlo():
    lme = pd.DataFrame(
        {
            "term": ["intercept", "vowel", "direction", "speed"],
            "estimate": [0.34, -0.02, 0.0, 0.0],
            "std_error": [0.01] * 4,
            "df": [845] * 4,
            "t_value": [34, -2, 0, 0],
            "p_value": [0, 0.02, 1, 1],
        }
    )
    t2 = compare_table2(lme, 2.0)
    assert t2.loc[1, "paper_estimate"] == -0.017 and t2.loc[1, "project_estimate"] == -0.02
    mc = pd.DataFrame(
        {
            "mu_hz": [250, 300, 350, 600],
            "sigma_hz": 50,
            "jump_hz": 100,
            "n": 10,
            "mean_dr": [0.35, 0.31, 0.24, 0.333],
            "sd_dr": [0.27, 0.325, 0.27, 0.002],
        }
    )
    out = compare_montecarlo(mc, 2.0)
    assert out["max_abs_diff"].tolist() == pytest.approx([0.004, 0.002, 0.0, 0.0])
