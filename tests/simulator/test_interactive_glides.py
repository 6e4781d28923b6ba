"""The interactive source on the paper's [ø:] glides and the experiment's predicted [i], [ɑ]
glides: the verdict of every glide, and what the folds do where they oscillate.

Each glide runs three more times inside :func:`~modallock.simulator.checked.simulate_checked`
(perturbed initial state, half time step), so this module takes about a minute of CPU.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from modallock.simulator.checked import simulate_checked
from modallock.simulator.glides import calibrate, experiment_glides, paper_glides
from modallock.simulator.model import VowelModel, variant_config

# minutes of their own: in the long set (README, Tests)
pytestmark = pytest.mark.long

OE_GLIDES = ("oe_rise", "oe_fall", "oe_rise_nofb", "oe_sub_rise", "oe_sub_fall")
PREDICTED = tuple(
    f"{speed}-{direction}-{vowel}"
    for vowel in ("i", "a")
    for speed in ("fast", "slow")
    for direction in ("rise", "fall")
)


@pytest.fixture(scope="module")
def rows(config):
    sim = variant_config(config["simulator"], "interactive")
    cal = calibrate(config["simulator"])  # the same P(t) as the paper's variant
    specs = {name: paper_glides(sim)[name] for name in OE_GLIDES}
    for vowel in ("i", "a"):
        specs.update(experiment_glides(config["stimuli"], vowel))
    out = {}
    for name, spec in specs.items():
        _, _, traj, jumps, physics, _ = simulate_checked(sim, spec, cal, VowelModel(sim, spec.vowel))
        out[name] = (traj, jumps, physics)
    return out


#: The glides that break a check at the configured point, and the check
#: (docs/simulator-physics.md: at dt/2 the falling [i] glide's last 50 ms voice 10 Hz higher,
#: and the slow rising [ɑ] glide voices 65 ms that the run at dt does not).
BROKEN = {"fast-fall-i": "step_f0_diff_hz", "slow-rise-a": "step_voicing_mismatch"}


@pytest.mark.parametrize("name", OE_GLIDES + PREDICTED)
def test_interactive_glide_verdict(rows, name):
    physics = rows[name][2]
    assert physics["failed"] == BROKEN.get(name, "")
    assert physics["passes"] == (name not in BROKEN)


@pytest.mark.parametrize("name", OE_GLIDES + PREDICTED)
def test_the_damping_ratio_set_by_the_damping_law_is_reported_not_judged(config, rows, name):
    """β is set every 100 ms from P for ζ = 0.1: ζ along the glide stays within 10 % of it
    (P moves between updates), and is not one of the verdict's limits."""
    physics = rows[name][2]
    target = config["simulator"]["variants"]["interactive"]["damping"]["damping_ratio"]
    assert physics["damping_ratio_checked"] is False
    assert target * 0.9 <= physics["damping_ratio_min"] <= physics["damping_ratio_max"] <= target * 1.1


def _voiced(traj: pd.DataFrame) -> float:
    return float(np.isfinite(traj["f0_hz"].to_numpy()).mean())


PHONATING = ("fast-rise-i", "slow-rise-i", "fast-rise-a", "slow-rise-a")


def test_at_the_physiological_damping_the_folds_oscillate_on_i_and_rising_a_but_not_on_oe(rows):
    """The finding at ζ = 0.1 (docs/simulator-physics.md): the folds run only where the tract
    helps them most; on [ø:] they stay at rest, so there is no lock."""
    assert all(_voiced(rows[g][0]) == 0.0 for g in OE_GLIDES)
    assert _voiced(rows["fast-rise-i"][0]) > 0.4 and _voiced(rows["slow-rise-i"][0]) > 0.4
    assert all(_voiced(rows[g][0]) > 0.2 for g in ("fast-rise-a", "slow-rise-a"))
    # where they oscillate, they close and are loaded by the tract: the limits are not met
    # for want of motion
    assert rows["fast-rise-i"][2]["pc_rms_over_psub_max"] > 0.3
    assert rows["fast-rise-i"][2]["fold_overlap_max_mm"] > 0.01


@pytest.mark.parametrize("name", PHONATING)
def test_where_the_folds_oscillate_f0_follows_f_tilde_and_never_jumps(rows, name):
    """On the glides that phonate (20-53 % of their frames), f0 stays within 15 % of f̃0 on
    every voiced frame (a lock at F1 = 312 Hz of [i] would be 8-56 % above f̃0 = 200-290 Hz)
    and no jump is found: the interactive folds do not lock."""
    traj, jumps, _ = rows[name]
    voiced = np.isfinite(traj["f0_hz"].to_numpy(float))
    ratio = traj["f0_hz"].to_numpy(float)[voiced] / traj["f_tilde_hz"].to_numpy(float)[voiced]
    assert voiced.mean() > 0.2
    assert np.abs(ratio - 1).max() < 0.15
    assert jumps["n_jumps"] == 0
