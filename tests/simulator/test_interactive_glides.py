"""The interactive source on the paper's [ø:] glides: the physics limits on every glide.

Each glide runs three more times inside :func:`~modallock.simulator.stage.simulate_checked`
(perturbed initial state, half time step), so this module takes a minute of CPU.
"""

from __future__ import annotations

import pandas as pd
import pytest

from modallock.simulator.glides import calibrate, paper_glides
from modallock.simulator.model import VowelModel, variant_config
from modallock.simulator.stage import simulate_checked

GLIDES = ("oe_rise", "oe_fall", "oe_rise_nofb", "oe_sub_rise", "oe_sub_fall")
#: Limits every interactive [ø:] glide meets (the exit velocity and, near the subharmonics,
#: chaos are the exceptions, below: they are measured failures, not loosened limits).
HELD = ("power_ratio", "pc_rms_over_psub_max", "fold_overlap_max_mm", "damping_ratio_max")


@pytest.fixture(scope="module")
def rows(config):
    sim = variant_config(config["simulator"], "interactive")
    cal = calibrate(config["simulator"])  # the same P(t) as the paper's variant
    out = {}
    for name in GLIDES:
        spec = paper_glides(sim)[name]
        _, _, traj, jumps, physics = simulate_checked(sim, spec, cal, VowelModel(sim, spec.vowel))
        out[name] = (traj, jumps, physics)
    return out


@pytest.mark.parametrize("name", GLIDES)
def test_interactive_glide_meets_the_energy_pressure_contact_damping_and_chaos_limits(config, rows, name):
    limits = config["simulator"]["physics"]["limits"]
    physics = rows[name][2]
    failed = set(physics["failed"].split(";")) - {""}
    assert not failed & set(HELD), f"{name}: breaks {failed & set(HELD)}"
    assert physics["power_ratio"] <= limits["power_ratio_max"]
    assert physics["damping_ratio_max"] <= limits["damping_ratio_max"]
    assert physics["beta_limit_fraction"] == 0.0


@pytest.mark.parametrize("name", ("oe_rise", "oe_fall", "oe_rise_nofb"))
def test_interactive_crossover_glides_are_not_chaotic(config, rows, name):
    assert rows[name][2]["chaos_f0_diff_hz"] <= config["simulator"]["physics"]["limits"]["chaos_f0_diff_hz"]


@pytest.mark.xfail(strict=True, reason="measured: near the subharmonics of F1 the interactive glides are chaotic "
                   "(a 1e-9 change of the initial state moves f0 by 38-430 Hz)")
@pytest.mark.parametrize("name", ("oe_sub_rise", "oe_sub_fall"))
def test_interactive_subharmonic_glides_are_not_chaotic(config, rows, name):
    assert rows[name][2]["chaos_f0_diff_hz"] <= config["simulator"]["physics"]["limits"]["chaos_f0_diff_hz"]


@pytest.mark.xfail(strict=True, reason="measured: the exit velocity reaches 1.5-1.8 x sqrt(2 p_sub/rho) near "
                   "closure, where the flow inertia keeps U while the gap closes and a negative p_c adds to the "
                   "drive (docs/simulator-physics.md)")
@pytest.mark.parametrize("name", ("oe_rise", "oe_fall"))
def test_interactive_exit_velocity_within_the_bernoulli_limit(config, rows, name):
    limit = config["simulator"]["physics"]["limits"]["velocity_over_bernoulli_max"]
    assert rows[name][2]["velocity_over_bernoulli_max"] <= limit


def test_interactive_source_does_not_lock_the_rising_glide_at_f1(rows):
    """The finding: at this operating point f0 does not jump to F1 = 647 Hz on the way up."""
    traj, jumps, _ = rows["oe_rise"]
    assert jumps["n_jumps"] == 0 or abs(jumps["lock_f0_hz"] / jumps["f1_hz"] - 1) > 0.05
    assert isinstance(traj, pd.DataFrame)
