"""The coupled model: time-step convergence, instability errors, and the project's glide acceptance checks.

The acceptance tests run the paper's 2 s glides over the [ø:] stand-in with the project
config (a few seconds of CPU): with feedback the rising glide jumps and locks at F1,
the falling one locks at F1 and is released below it with φ_d > φ_u; without feedback
f0 follows f̃0 within 2 % and there is no jump; the oscillation stays sustained.
"""

from __future__ import annotations

import copy

import numpy as np
import pandas as pd
import pytest

from modallock.simulator.acceptance import (
    ACCEPTANCE_GLIDES,
    acceptance_checks,
    no_feedback_deviation,
    simulate_glides,
    sustain_ratio,
)
from modallock.simulator.glides import calibrate, experiment_glides
from modallock.simulator.jumps import analyse_glide
from modallock.simulator.model import SimulationUnstable, VowelModel
from modallock.simulator.tracking import steady_f0


def test_halving_the_time_step_changes_f0_by_under_half_a_percent(config):
    f0 = []
    for dt in (2e-5, 1e-5):
        model = VowelModel(config["simulator"], "oe", dt=dt)
        res = model.simulate(np.full(int(round(0.5 / dt)) + 1, 4.0), feedback=True)
        f0.append(steady_f0(res.opening_m[int(round(0.3 / dt)) :], dt))
    assert 300 < f0[0] < 450
    assert abs(f0[1] / f0[0] - 1) < 5e-3


def test_unstable_run_stops_with_an_error_naming_time_and_state(config):
    sim = copy.deepcopy(config["simulator"])
    sim["flow"]["subglottal_pressure_pa"] = 8000.0
    sim["damping_controller"].update(beta_initial_kg_s=1e-4, beta_min_kg_s=1e-4, beta_max_kg_s=1e-4)
    model = VowelModel(sim, "oe")
    with pytest.raises(SimulationUnstable, match=r"went unstable at t = 0\.\d+ s .*opening ΔW1 = .* mm.*fold state"):
        model.simulate(np.full(20001, 4.0), feedback=True)


@pytest.fixture(scope="module")
def glides(config):
    return simulate_glides(config["simulator"], ACCEPTANCE_GLIDES)


def test_calibration_reproduces_nominal_f0_and_is_monotonic(config):
    cal = calibrate(config["simulator"])
    for direction in ("rise", "fall"):
        part = cal[cal["direction"] == direction]
        assert np.all(np.diff(part["f_tilde_hz"]) > 0)
        assert part["f_tilde_hz"].min() < 187.0 and part["f_tilde_hz"].max() > 810.0
        # "nominal values yield f0 = 187 Hz" (P = 1): the folds' eigenfrequencies are
        # 183.5 and 189.5 Hz, and aerodynamic stiffening raises the reconstruction's
        # f̃0(P = 1) to about 227 Hz (21 % above the paper's value; see the README)
        f_at_1 = np.exp(np.interp(0.0, np.log(part["p"]), np.log(part["f_tilde_hz"])))
        assert 187.0 <= f_at_1 < 1.25 * 187.0


@pytest.mark.parametrize("name", ["oe_rise_nofb", "oe_fall_nofb"])
def test_without_feedback_f0_follows_f_tilde_and_does_not_jump(glides, name):
    _, traj, row = glides[name]
    dev, n_unvoiced = no_feedback_deviation(traj)
    assert n_unvoiced == 0
    assert dev < 0.02
    assert row["n_jumps"] == 0


def test_rising_glide_jumps_and_locks_at_f1(glides):
    row = glides["oe_rise"][2]
    assert row["n_jumps"] >= 1
    assert abs(row["lock_f0_hz"] / row["f1_hz"] - 1) < 0.05
    assert row["jump_from_hz"] < row["f1_hz"] * 0.9
    assert row["lock_duration_s"] > 0.1


def test_rising_jump_is_at_least_100_hz(glides):
    """The fast part of the jump alone (jump_from -> jump_to within jump_window_s) is >= 100 Hz."""
    row = glides["oe_rise"][2]
    assert row["jump_to_hz"] - row["jump_from_hz"] >= 100.0


def test_falling_glide_locks_at_f1_and_is_released_below_it(glides):
    fall, rise = glides["oe_fall"][2], glides["oe_rise"][2]
    assert abs(fall["lock_f0_hz"] / fall["f1_hz"] - 1) < 0.05
    assert fall["release_f_tilde_hz"] < 0.9 * fall["f1_hz"]
    assert fall["jump_to_hz"] < fall["jump_from_hz"]
    # the paper: φ_d > φ_u
    assert fall["phi_hz"] > rise["phi_hz"] > 0


@pytest.mark.parametrize("name", ["oe_rise", "oe_fall", "oe_rise_nofb", "oe_fall_nofb", "oe_sub_rise", "oe_sub_fall"])
def test_oscillation_stays_sustained(config, glides, name):
    sim = config["simulator"]
    assert sustain_ratio(glides[name][0], sim) >= sim["jumps"]["sustain_fraction"]


def test_feedback_is_what_makes_the_jump(glides):
    """Same folds, same P(t): the only difference between these runs is p_c."""
    assert glides["oe_rise"][2]["n_jumps"] >= 1 and glides["oe_rise_nofb"][2]["n_jumps"] == 0
    res_fb, res_nofb = glides["oe_rise"][0], glides["oe_rise_nofb"][0]
    np.testing.assert_array_equal(res_fb.p, res_nofb.p)
    assert np.abs(res_fb.counter_pressure_pa).max() > 100.0


def test_experiment_glides_follow_the_stimulus_design(config):
    specs = experiment_glides(config["stimuli"], "i")
    assert sorted(specs) == ["fast-fall-i", "fast-rise-i", "slow-fall-i", "slow-rise-i"]
    spec = specs["slow-rise-i"]
    assert spec.total_s == pytest.approx(3.5)
    t = np.array([0.0, 0.25, 1.75, 3.25, 3.5])
    np.testing.assert_allclose(spec.f_tilde(t), [200, 200, 200 * 2**0.5, 400, 400])


def test_a_one_frame_pitch_excursion_is_not_a_jump(config):
    """A single frame off the track (f0 returns at once) is no jump; a step of f0 is one."""
    jc = config["simulator"]["jumps"]
    t = np.arange(200) * 0.005
    f_tilde = np.linspace(300.0, 400.0, 200)
    f0 = f_tilde.copy()
    f0[60] += 150.0  # one-frame excursion
    traj = pd.DataFrame(
        {
            "glide": "g",
            "vowel": "oe",
            "direction": "rise",
            "feedback": True,
            "time_s": t,
            "f_tilde_hz": f_tilde,
            "f0_hz": f0,
        }
    )
    assert analyse_glide(traj, 647.0, jc)["n_jumps"] == 0
    f0[120:] += 150.0  # a real jump, held
    row = analyse_glide(traj.assign(f0_hz=f0), 647.0, jc)
    assert row["n_jumps"] == 1
    # 150 Hz plus the glide of f̃0 across the context windows
    assert row["jump_to_hz"] - row["jump_from_hz"] == pytest.approx(150.0, abs=10.0)


def test_every_acceptance_check_passes_with_its_margin(config, glides):
    """The same checks as a table (what studies/simulator_robustness.py reports)."""
    checks = acceptance_checks(glides, config["simulator"])
    failed = [f"{c.name}: {c.value:.4g} (limit {c.limit:.4g})" for c in checks if not c.passed]
    assert not failed, "\n".join(failed)
    assert len(checks) == 10 + 2 * 3 + len(ACCEPTANCE_GLIDES)


def test_acceptance_checks_flag_a_short_jump_and_a_weak_oscillation(config, glides):
    sim = config["simulator"]
    res, traj, row = glides["oe_rise"]
    short = dict(row, jump_to_hz=row["jump_from_hz"] + 90.0)
    weak = copy.copy(res)
    weak.opening_m = res.opening_m * 0.4  # every window now below half the target
    checks = {c.name: c for c in acceptance_checks(dict(glides, oe_rise=(weak, traj, short)), sim)}
    assert not checks["rise: jump_to - jump_from (Hz)"].passed
    assert checks["rise: jump_to - jump_from (Hz)"].margin == pytest.approx(-10.0)
    assert not checks["oe_rise: least amplitude / target"].passed
    assert checks["oe_fall: least amplitude / target"].passed
