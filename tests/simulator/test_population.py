"""Predicted population: seeded draws, the vowel effect and its interval."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from modallock.simulator.population import draws, effect_table, vowel_effects

POP = {
    "n_draws": 20,
    "seed": 7,
    "f1_i_range_hz": [270.0, 350.0],
    "p_sub_range_pa": [500.0, 1000.0],
    "n_bootstrap": 2000,
}


def test_draws_are_seeded_and_put_f1_in_range():
    a, b = draws(POP, 312.0), draws(POP, 312.0)
    pd.testing.assert_frame_equal(a, b)
    f1 = 312.0 / a["length_scale"]  # F1 ∝ 1/length
    assert f1.between(270.0, 350.0).all() and a["p_sub_pa"].between(500.0, 1000.0).all()
    np.testing.assert_allclose(f1, a["f1_i_hz"])


def test_vowel_effect_of_a_known_population():
    rows = []
    for d in range(10):
        for vowel, dr in (("i", 0.30 + 0.01 * d), ("a", 0.32)):
            for _ in range(4):
                rows.append({"draw": d, "vowel": vowel, "dr": dr})
    pop = pd.DataFrame(rows)
    eff = vowel_effects(pop)
    np.testing.assert_allclose(eff, 0.30 + 0.01 * np.arange(10) - 0.32)
    table = effect_table(pop, "interactive", 1, 2000).iloc[0]
    assert table["vowel_effect"] == pytest.approx(0.025)
    assert table["ci_low"] < 0.025 < table["ci_high"] and table["n_draws"] == 10
    # the interval of a mean of 10 values with SD 0.0303: about ±1.96·0.0303/√10 = ±0.019
    assert table["ci_high"] - table["ci_low"] == pytest.approx(2 * 1.96 * np.std(eff) / np.sqrt(10), rel=0.2)


def test_no_voiced_draw_gives_an_empty_effect():
    pop = pd.DataFrame({"draw": [0, 0], "vowel": ["i", "a"], "dr": [np.nan, np.nan]})
    row = effect_table(pop, "interactive", 1, 200).iloc[0]
    assert row["n_draws"] == 0 and np.isnan(row["vowel_effect"])
