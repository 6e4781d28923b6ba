"""The twomass source: Ishizaka & Flanagan's values, its thresholds against Titze (1992), the
physics limits of its glides (docs/simulator-physics.md, "The two-mass source")."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from modallock.simulator.glides import calibrate, schedule_from
from modallock.simulator.model import VowelModel, deep_merge, variant_config
from modallock.simulator.sources.twomass import channel, flow_rate_of_change, mass_pressures, momentum_solve
from modallock.simulator.threshold import threshold_pa, titze_threshold_pa


@pytest.fixture(scope="module")
def sim(config):
    return variant_config(config["simulator"], "twomass")


@pytest.fixture(scope="module")
def calibration(sim):
    return calibrate(sim)


def test_female_folds_keep_ishizaka_flanagans_frequencies_and_damping(sim):
    fp = VowelModel(sim, "oe").folds
    # per unit length 14 -> 10 mm: m1 = 0.125 g x 10/14, the same eigenfrequencies (IF 1972)
    assert fp.masses_kg[0] == pytest.approx(0.125e-3 * 10 / 14)
    assert fp.rest_area_m2 == pytest.approx(0.05e-4 * 10 / 14)
    np.testing.assert_allclose(fp.eigenfrequencies_hz(1.0), [120.42, 200.53], atol=0.01)
    np.testing.assert_allclose(fp.eigenfrequencies_hz(3.0), 3 * fp.eigenfrequencies_hz(1.0))
    # the larger modal damping ratio of ζ = (0.1, 0.6): 0.215, above physics.csv's limit 0.2 (a finding)
    assert fp.modal_damping_ratios().max() == pytest.approx(0.2151, abs=1e-4)


def test_pressures_on_the_masses_follow_the_separated_jet():
    cst = np.zeros(23)
    cst[5], cst[6], cst[18], cst[19], cst[20] = 2.5e-3, 0.5e-3, 0.01, 1.2, 0.0  # inviscid
    u, p_c, p_sub = 1e-4, 50.0, 800.0
    # convergent (a2 < a1): the jet leaves the upper mass; Bernoulli from a2 up to a1 on the lower one
    p1, p2 = mass_pressures(4e-6, 2e-6, u, p_c, p_sub, cst)
    assert p2 == p_c and p1 == pytest.approx(p_c + 0.6 * u * u * (1 / 4e-12 - 1 / 16e-12))
    # divergent (a1 < a2): separated after the lower mass; the upper one in the jet
    assert mass_pressures(2e-6, 4e-6, u, p_c, p_sub, cst) == (p_c, p_c)
    # closed: upstream of the closure p_sub, downstream p_c
    assert mass_pressures(-1e-7, 4e-6, 0.0, p_c, p_sub, cst) == (p_sub, p_c)
    assert mass_pressures(4e-6, -1e-7, 0.0, p_c, p_sub, cst) == (p_sub, p_sub)


def test_the_flow_steps_solve_their_own_equations(sim):
    """Backward Euler: I U − Φ_old = h f(U); trapezoidal: I U − Φ_old = h/2 (f_old + f(U)), f the right-hand
    side p_sub − p_c − (R + R_tract) U − K |U| U, at two open convergent/divergent glottises."""
    fp = VowelModel(sim, "oe").folds
    h, phi_old, f_old, drive, extra = 2e-5, 3e-4, 150.0, 900.0, 40.0
    for a1, a2 in ((3e-6, 2e-6), (2e-6, 5e-6)):
        for rule, weight in (("backward_euler", 1.0), ("trapezoidal", 0.5)):
            cst = fp.constants(1.14, 1.85e-5, 0.37, 1000.0, rule)
            inertance, resistance, kinetic = channel(a1, a2, cst)
            u, phi = momentum_solve(phi_old, f_old, a1, a2, drive, extra, 1.0 / h, cst)
            f_new = drive - (resistance + extra) * u - kinetic * abs(u) * u
            rhs = h * f_new if rule == "backward_euler" else h * weight * (f_old + f_new)
            assert phi == pytest.approx(inertance * u) and phi - phi_old == pytest.approx(rhs, rel=1e-10)
    # the right-hand side at the step's start, and 0 while a section is closed
    cst = fp.constants(1.14, 1.85e-5, 0.37, 1000.0)
    inertance, resistance, kinetic = channel(3e-6, 2e-6, cst)
    assert flow_rate_of_change(1e-4, 3e-6, 2e-6, 1000.0, 50.0, cst) == pytest.approx(
        950.0 - resistance * 1e-4 - kinetic * 1e-8
    )
    assert flow_rate_of_change(1e-4, -1e-7, 2e-6, 1000.0, 50.0, cst) == 0.0
    with pytest.raises(ValueError, match="flow_step"):
        fp.constants(1.14, 1.85e-5, 0.37, 1000.0, "euler")


def test_the_paper_rise_jump_holds_at_half_the_step(config, sim, calibration):
    """The trapezoidal flow at dt = 20 µs: the [ø:] rise's jump figures move by 4.3 Hz and its f0 track by
    1.0 Hz at dt/2 (step check limits 5 Hz each; backward Euler: 9.3 and 3.4 Hz,
    studies/simulator_twomass_step_convergence.py)."""
    from modallock.simulator.diagnostics import track_difference
    from modallock.simulator.glides import paper_glides, run_glide, trajectory
    from modallock.simulator.jumps import analyse_glide, jump_difference

    assert sim["two_mass"]["flow_step"] == "trapezoidal" and sim["dt_s"] == 2e-5
    spec = paper_glides(sim)["oe_rise"]
    rows, tracks = [], []
    for dt in (sim["dt_s"], sim["dt_s"] / 2):
        model = VowelModel(sim, "oe", dt=dt)
        traj = trajectory(sim, spec, *run_glide(sim, spec, calibration, model))
        rows.append(analyse_glide(traj, model.f1_hz, sim["jumps"]))
        tracks.append(traj["f0_hz"].to_numpy(float))
    limits = sim["physics"]["limits"]
    assert rows[0]["n_jumps"] == 1 and 760.0 < rows[0]["jump_f_tilde_hz"] < 790.0
    assert jump_difference(*rows) <= limits["step_jump_diff_hz"]
    n_window = int(round(sim["physics"]["window_s"] / sim["tracking"]["time_step_s"]))
    assert track_difference(*tracks, n_window)[0] <= limits["step_f0_diff_hz"]


def test_calibration_covers_the_glides_and_is_nearly_proportional_to_q(calibration):
    rise = calibration[calibration["direction"] == "rise"]
    assert rise["f_tilde_hz"].min() < 187.0 and rise["f_tilde_hz"].max() > 810.0
    ratio = rise["f_tilde_hz"] / rise["p"]
    assert (
        ratio.min() > 125.0 and ratio.max() < 170.0
    )  # measured 130-164 Hz per unit Q: the flow stiffens the folds most at low Q


@pytest.mark.parametrize("f_tilde", [200.0, 300.0, 400.0, 550.0, 700.0])
def test_threshold_from_rest_at_pc0_is_within_half_and_twice_titze(config, sim, calibration, f_tilde):
    """Titze (1992), female: 0.14 + 0.06 (F0/190)² kPa; a grid from 0.5x to 2x of it, 9 points (19 % apart):
    the lowest point must not oscillate, a later one must (measured 1.19-1.48x,
    studies/simulator_twomass_threshold.py)."""
    q = float(schedule_from(calibration, "rise").p_of(f_tilde))
    titze = float(titze_threshold_pa(f_tilde))
    grid = titze * np.geomspace(0.5, 2.0, 9)
    assert grid[1] / grid[0] < 1.2
    found, f0 = threshold_pa(
        sim, "oe", q, grid, float(config["insilico"]["heard"]["min_amplitude_mm"]), 0.6, 0.4, feedback=False
    )
    assert grid[0] < found <= grid[-1]
    # f̃0 is calibrated at the variant's 1000 Pa; nearer the threshold the flow stiffens the folds less
    assert 0.8 * f_tilde < f0 < 1.05 * f_tilde


@pytest.mark.parametrize("f_tilde", [200.0, 300.0])
def test_the_i_tract_lowers_the_threshold_below_f1(config, sim, calibration, f_tilde):
    assert f_tilde < VowelModel(sim, "i").f1_hz
    q = float(schedule_from(calibration, "rise").p_of(f_tilde))
    grid = np.geomspace(100.0, 3000.0, 20)  # 19.6 % apart
    amp = float(config["insilico"]["heard"]["min_amplitude_mm"])
    alone, _ = threshold_pa(sim, "oe", q, grid, amp, 0.6, 0.4, feedback=False)
    with_i, _ = threshold_pa(sim, "i", q, grid, amp, 0.6, 0.4, feedback=True)
    assert with_i < alone


@pytest.mark.parametrize("p_sub", [500.0, 1000.0])
def test_glides_meet_the_physics_limits_but_damping_and_overlap_at_high_pressure(config, sim, calibration, p_sub):
    """A rising [i] glide of the experiment (fast) and the paper's rising [ø:] glide at 500 and 1000 Pa:
    power, counter pressure, exit velocity and chaos within physics.csv's limits, the overlap too at 500 Pa;
    the damping ratio 0.215 of Ishizaka & Flanagan's ζ breaks its 0.2, and at 1000 Pa their soft collision
    (h = 3k) lets the folds overlap by 0.3 mm on [i] (the limit: 0.1; documented findings; a rest area of
    0.01 cm² does not change it, docs/simulator-physics.md)."""
    from modallock.simulator.checked import simulate_checked
    from modallock.simulator.glides import experiment_glides, paper_glides

    s = deep_merge(sim, {"flow": {"subglottal_pressure_pa": p_sub}})
    limits = s["physics"]["limits"]
    for spec in (experiment_glides(config["stimuli"], "i")["fast-rise-i"], paper_glides(s)["oe_rise"]):
        ph = simulate_checked(s, spec, calibration, VowelModel(s, spec.vowel))[4]
        assert ph["power_ratio"] <= limits["power_ratio_max"]
        assert ph["pc_rms_over_psub_max"] <= limits["pc_rms_over_psub_max"]
        assert ph["velocity_over_bernoulli_max"] <= limits["velocity_over_bernoulli_max"]
        if p_sub <= 500.0 or spec.vowel == "oe":
            assert ph["fold_overlap_max_mm"] <= limits["fold_overlap_max_mm"]
        else:  # measured 0.302 mm: Ishizaka & Flanagan's collision at Q 1.3 against 1000 Pa (not the rest area)
            assert 0.25 < ph["fold_overlap_max_mm"] <= 0.35
        assert ph["chaos_f0_diff_hz"] <= limits["chaos_f0_diff_hz"]
        assert ph["damping_ratio_max"] == pytest.approx(0.2151, abs=1e-4)


def test_locking_figures_and_robustness_of_a_constructed_glide_pair(config):
    """A rise that follows the command into the band 0.9 F1 (585 Hz), holds f0 at 0.95 F1 from 600 to 700 Hz,
    then jumps to 780 Hz at 700, and a fall that returns at 650: plateau over 585-700 Hz of command, landing
    1.2 F1, hysteresis 50 Hz; a 6 Hz move of the jump is irregular."""
    from modallock.simulator.jumps import jump_robustness
    from modallock.simulator.locking import locking_figures

    f1 = 650.0
    t = np.arange(0.0, 2.0, 0.005)
    ft = 400.0 + 200.0 * t  # 400 -> 800 Hz
    up = np.where(ft < 600.0, ft, np.where(ft < 700.0, 0.95 * f1, ft + 80.0))
    down_ft = ft[::-1]
    down = np.where(down_ft > 650.0, down_ft, np.minimum(down_ft, 0.93 * f1))
    rise = pd.DataFrame(
        {"glide": "r", "vowel": "oe", "direction": "rise", "feedback": True, "time_s": t, "f_tilde_hz": ft, "f0_hz": up}
    )
    fall = pd.DataFrame(
        {
            "glide": "f",
            "vowel": "oe",
            "direction": "fall",
            "feedback": True,
            "time_s": t,
            "f_tilde_hz": down_ft,
            "f0_hz": down,
        }
    )
    row = locking_figures(rise, fall, f1, config["simulator"]["jumps"])
    assert row["plateau_from_hz"] == pytest.approx(585.0, abs=1.0) and row["plateau_to_hz"] == pytest.approx(700, abs=5)
    assert row["jump_command_hz"] == pytest.approx(700.0, abs=5.0)  # the detection window starts it a frame early
    assert row["jump_hz"] == pytest.approx(780.0 - 0.95 * f1, abs=5.0)
    assert row["landing_over_f1"] > 1.15
    assert row["hysteresis_hz"] == pytest.approx(50.0, abs=8.0)  # each jump found up to 4 Hz of command early
    from modallock.simulator.jumps import analyse_glide

    a = analyse_glide(rise, f1, config["simulator"]["jumps"])
    moved = dict(a, jump_f_tilde_hz=a["jump_f_tilde_hz"] + 6.0)
    assert jump_robustness(a, a, a, 5.0, "twomass")["irregular"] is False
    assert jump_robustness(a, moved, a, 5.0, "twomass")["irregular"] is True


def test_the_overlap_is_not_from_the_rest_area(config, sim):
    """The reference prototype's rest area, 0.01 cm² at 10 mm (0.014 cm² at IF's 14 mm), with its own f̃0
    calibration: the fast rising [i] glide at 1000 Pa still overlaps by more than 0.25 mm (measured 0.31 mm;
    0.30 mm at Ishizaka & Flanagan's 0.05 cm², docs/simulator-physics.md, "The overlap and the rest area")."""
    from modallock.simulator.diagnostics import fold_overlap_max_mm
    from modallock.simulator.glides import experiment_glides, run_glide

    small = deep_merge(sim, {"two_mass": {"rest_area_cm2": 0.014}})
    model = VowelModel(small, "i")
    assert model.folds.rest_area_m2 == pytest.approx(0.01e-4)
    res, _ = run_glide(small, experiment_glides(config["stimuli"], "i")["fast-rise-i"], calibrate(small), model)
    assert fold_overlap_max_mm(res.opening_m) > 0.25 > sim["physics"]["limits"]["fold_overlap_max_mm"]
