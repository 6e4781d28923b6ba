"""The Duration Ratio Monte Carlo (paper, "Quantification of the jumping pattern")."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from modallock.dr import duration_ratio
from modallock.stats.montecarlo import DRBands, dr_jump_table, jump_pattern_dr, jump_pattern_f0, simulate_dr
from modallock.stats.stage import run_montecarlo, run_sweep, sweep_mu

#: The paper's (E[DR], SD[DR]) for jump 100 Hz, sigma 50 Hz, one million tokens.
PAPER = {250.0: (0.354, 0.270), 300.0: (0.308, 0.325), 350.0: (0.240, 0.270), 600.0: (0.333, 0.002)}
BANDS = DRBands()
GLIDE = (25.0, 1600.0)


def test_reproduces_the_paper_within_0_005(config, tmp_path):
    mc = config["montecarlo"]
    assert mc["n_tokens"] == 1_000_000 and mc["jump_hz"] == 100 and mc["sigma_hz"] == 50
    table = run_montecarlo(tmp_path / "dr_jump.csv", mc).set_index("mu_hz")
    assert list(table.index) == sorted(PAPER)
    for mu, (mean, sd) in PAPER.items():
        assert table.loc[mu, "mean_dr"] == pytest.approx(mean, abs=0.005), mu
        assert table.loc[mu, "sd_dr"] == pytest.approx(sd, abs=0.005), mu
        assert table.loc[mu, "n"] == 1_000_000
    written = pd.read_csv(tmp_path / "dr_jump.csv")
    assert list(written.columns) == ["mu_hz", "sigma_hz", "jump_hz", "n", "mean_dr", "sd_dr"]


def test_other_patterns_do_not_reproduce_the_paper():
    """The plateau at the top of the jump is what matters: locking at the jump's foot misses."""
    rng = np.random.default_rng(1)
    f = rng.normal(300.0, 50.0, 200_000)
    top = jump_pattern_dr(f, 100.0, BANDS, GLIDE)  # the pattern: plateau at F_tilde, skipped (F-100, F)
    shifted = jump_pattern_dr(f + 100.0, 100.0, BANDS, GLIDE)  # plateau at F, skipped (F, F+100)
    assert np.mean(top) == pytest.approx(0.308, abs=0.005)
    assert abs(np.mean(shifted) - 0.308) > 0.01 or abs(np.std(shifted) - 0.325) > 0.05


def test_no_jump_in_the_dr_range_gives_one_third():
    dr = jump_pattern_dr(np.array([100.0, 129.0, 460.0, 900.0]), 100.0, BANDS, GLIDE)
    np.testing.assert_allclose(dr, 1 / 3, rtol=1e-12)


def test_jump_over_f_b_only_lowers_and_over_f_a_only_raises_dr():
    f_A, f_a, f_b, f_B = BANDS.f_hz
    over_b = jump_pattern_dr(np.array([f_b + 10.0]), 30.0, BANDS, GLIDE)[0]  # skips (f_b - 20, f_b + 10)
    over_a = jump_pattern_dr(np.array([f_a + 10.0]), 30.0, BANDS, GLIDE)[0]
    both = jump_pattern_dr(np.array([f_b + 5.0]), f_b - f_a + 10.0, BANDS, GLIDE)[0]
    assert over_b < 1 / 3 < over_a
    assert both == 0.0
    # exact value: the plateau at f_b + 10 shortens t_b to the jump time, u(f_b - 20)
    u = lambda f: np.log2(f / 200.0)  # noqa: E731
    assert over_b == pytest.approx((u(f_b - 20.0) - u(f_a)) / (u(f_B) - u(f_A)), rel=1e-12)


def test_jump_over_the_whole_range_is_undefined_and_not_counted():
    f_A, _, _, f_B = BANDS.f_hz
    assert np.isnan(jump_pattern_dr(np.array([f_B + 1.0]), f_B - f_A + 2.0, BANDS, GLIDE)[0])
    r = simulate_dr(300.0, 50.0, 200.0, 10_000, np.random.default_rng(0), BANDS, GLIDE)
    assert 0 < r["n"] < 10_000 and np.isfinite(r["mean_dr"])


@pytest.mark.parametrize("direction", ["rise", "fall"])
def test_vectorised_dr_agrees_with_modallock_dr_on_sampled_tokens(direction):
    """The closed form against ``modallock.dr.duration_ratio`` on 150 tokens per direction.

    Tokens are sampled every 0.05 ms on a 3 s glide from 25 Hz to 1600 Hz (1e-4 octave
    per sample); the sampled DR differs by < 1e-3 (7e-4 at most, where a jump skips a
    whole band between two samples), by ~1e-15 elsewhere.
    """
    rng = np.random.default_rng(7)
    duration = 3.0
    t = np.linspace(0.0, duration, 60_001)
    f_tilde = rng.uniform(150.0, 520.0, 150)
    jumps = rng.choice([25.0, 50.0, 100.0, 150.0], 150)
    compared = 0
    for f, j in zip(f_tilde, jumps):
        exact = jump_pattern_dr(np.array([f]), j, BANDS, GLIDE)[0]
        if not np.isfinite(exact):
            continue
        f0 = jump_pattern_f0(t, f, j, duration, GLIDE, direction)
        sampled = duration_ratio(t, f0, f_low_hz=200.0, gamma=2**0.2).dr
        assert sampled == pytest.approx(exact, abs=1e-3), (f, j)
        compared += 1
    assert compared > 140


def test_the_rendered_token_is_the_documented_pattern():
    t = np.linspace(0, 1.0, 10_001)
    f0 = jump_pattern_f0(t, 300.0, 100.0, 1.0, (100.0, 800.0), "rise")
    jump = int(np.argmax(np.diff(f0)))
    assert f0[jump] == pytest.approx(200.0, rel=1e-3) and f0[jump + 1] == 300.0  # from F - 100 up to F
    assert np.all(f0[jump + 1 :] >= 300.0 - 1e-9) and np.all(np.diff(f0) >= 0)
    fall = jump_pattern_f0(t, 300.0, 100.0, 1.0, (100.0, 800.0), "fall")
    np.testing.assert_allclose(fall, f0[::-1], rtol=1e-9)  # the fall is the rise time-reversed


def test_seeded_and_independent_of_the_mu_list():
    a = dr_jump_table([300.0, 350.0], 50.0, 100.0, 20_000, seed=5)
    b = dr_jump_table([350.0], 50.0, 100.0, 20_000, seed=5)
    c = dr_jump_table([350.0], 50.0, 100.0, 20_000, seed=6)
    assert a.iloc[1]["mean_dr"] == b.iloc[0]["mean_dr"]
    assert c.iloc[0]["mean_dr"] != b.iloc[0]["mean_dr"]


def test_chunking_does_not_change_the_result():
    one = simulate_dr(300.0, 50.0, 100.0, 30_000, np.random.default_rng(3), chunk=30_000)
    many = simulate_dr(300.0, 50.0, 100.0, 30_000, np.random.default_rng(3), chunk=7_000)
    assert one["mean_dr"] == pytest.approx(many["mean_dr"], abs=1e-12)
    assert one["sd_dr"] == pytest.approx(many["sd_dr"], abs=1e-9)


def test_glide_must_be_full():
    with pytest.raises(ValueError, match="must start below f_A"):
        jump_pattern_dr(np.array([300.0]), 100.0, BANDS, (240.0, 1600.0))


def test_sweep_table_and_figure(config, tmp_path):
    mc = {**config["montecarlo"], "sweep": {**config["montecarlo"]["sweep"], "n_tokens": 2000, "mu_step_hz": 100.0}}
    main = run_montecarlo(tmp_path / "main.csv", {**mc, "n_tokens": 2000})
    sweep = run_sweep(tmp_path / "main.csv", tmp_path / "sweep.csv", tmp_path / "sweep.png", mc)
    mus = sweep_mu(mc)
    assert mus[0] == mc["sweep"]["mu_start_hz"] and mus[-1] <= mc["sweep"]["mu_stop_hz"]
    assert len(sweep) == len(mus) * len(mc["sweep"]["jump_hz"])
    assert (tmp_path / "sweep.png").stat().st_size > 10_000
    assert len(main) == 4


def test_glide_clipped_to_the_octave_misses_the_paper_and_warns(config, tmp_path, caplog):
    """Why glide_hz starts far below 200 Hz: the paper's values need every jump inside the glide."""
    mc = {**config["montecarlo"], "glide_hz": [200.0, 400.0], "mu_hz": [250.0], "n_tokens": 200_000}
    with caplog.at_level("WARNING"):
        table = run_montecarlo(tmp_path / "clipped.csv", mc)
    assert "depend on the glide range" in caplog.text
    assert table["mean_dr"].iloc[0] == pytest.approx(0.368, abs=0.003)  # paper: 0.354
    assert table["sd_dr"].iloc[0] == pytest.approx(0.242, abs=0.003)  # paper: 0.270
