"""The acceptance checks of the simulated glides, as named numbers with their limits.

Paper, "f0–F1 crossover" and "Glides near subharmonics of F1"; the checks are those of
the simulator's acceptance (tests/simulator/test_simulation.py asserts each one, and
``studies/simulator_robustness.py`` runs them around the configured parameters):

* with feedback the rising glide jumps by at least 100 Hz (``jump_to − jump_from``, the
  fast part of the jump only) from below 0.9 F1 and locks within 5 % of F1 for more
  than 0.1 s;
* the falling glide locks within 5 % of F1, jumps down and is released below 0.9 F1,
  with φ_d > φ_u > 0 (the paper's observation);
* without feedback f0 follows f̃0 within 2 % (no missing frame) and does not jump;
* every glide stays sustained: no window of ``sustain_window_s`` in which the opening's
  half peak-to-peak falls below ``sustain_fraction`` of the controller's target.

Each check is a :class:`Check` with its value, its limit and a margin in the direction
of passing (``margin >= 0`` passes, as "at least" reads), so that a parameter scan
can say not only whether a set passes but by how much.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

#: The glides the checks need (``simulator.glides`` names).
ACCEPTANCE_GLIDES = ("oe_rise", "oe_fall", "oe_rise_nofb", "oe_fall_nofb", "oe_sub_rise", "oe_sub_fall")

#: The acceptance limits of the paper-variant reconstruction (fixed targets, not model parameters).
MIN_RISING_JUMP_HZ = 100.0
LOCK_TOLERANCE = 0.05
BELOW_F1 = 0.9
MIN_LOCK_S = 0.1
NO_FEEDBACK_TOLERANCE = 0.02
#: Frames skipped at each end of a trajectory in the no-feedback comparison: Praat's
#: analysis window reaches past the start and end of the signal there.
EDGE_FRAMES = 2


@dataclass(frozen=True)
class Check:
    """One acceptance check: ``name``, measured ``value``, ``limit`` and signed ``margin``."""

    name: str
    value: float
    limit: float
    margin: float

    @property
    def passed(self) -> bool:
        """True if the margin is finite and not negative (a NaN value fails)."""
        return bool(np.isfinite(self.margin) and self.margin >= 0)


def simulate_glides(
    sim_cfg: dict, names: tuple[str, ...] = ACCEPTANCE_GLIDES, calibration: pd.DataFrame | None = None
) -> dict:
    """Run the named glides: ``name -> (SimulationResult, trajectory, jumps row)``.

    ``calibration`` is the f̃0(P) table of :func:`~.glides.calibrate` (computed if None).
    """
    from .glides import calibrate, paper_glides, run_glide, trajectory
    from .jumps import analyse_glide
    from .model import VowelModel

    cal = calibrate(sim_cfg) if calibration is None else calibration
    specs = paper_glides(sim_cfg)
    out = {}
    for name in names:
        spec = specs[name]
        model = VowelModel(sim_cfg, spec.vowel)
        res, f_tilde = run_glide(sim_cfg, spec, cal, model)
        traj = trajectory(sim_cfg, spec, res, f_tilde)
        out[name] = (res, traj, analyse_glide(traj, model.f1_hz, sim_cfg["jumps"]))
    return out


def sustain_ratio(res, sim_cfg: dict) -> float:
    """Least opening amplitude over windows of ``sustain_window_s``, relative to the target."""
    from .tracking import amplitude_windows

    jc = sim_cfg["jumps"]
    target = sim_cfg["damping_controller"]["target_amplitude_mm"] * 1e-3
    return float(amplitude_windows(res.opening_m, res.dt, jc["sustain_window_s"]).min() / target)


def no_feedback_deviation(traj) -> tuple[float, int]:
    """Largest ``|f0/f̃0 − 1|`` and the number of unvoiced frames (``EDGE_FRAMES`` skipped at each end)."""
    inner = traj.iloc[EDGE_FRAMES:-EDGE_FRAMES]
    return (float(np.nanmax(np.abs(inner["f0_hz"] / inner["f_tilde_hz"] - 1))), int(inner["f0_hz"].isna().sum()))


def acceptance_checks(glides: dict, sim_cfg: dict) -> list[Check]:
    """Every acceptance check of :func:`simulate_glides`' output, in the module docstring's order.

    Raises
    ------
    KeyError
        If a glide of ``ACCEPTANCE_GLIDES`` is missing from ``glides``.
    """
    missing = [name for name in ACCEPTANCE_GLIDES if name not in glides]
    if missing:
        raise KeyError(f"acceptance checks need the glides {', '.join(missing)} (simulator.glides)")
    rise, fall = glides["oe_rise"][2], glides["oe_fall"][2]
    checks = []

    def at_least(name, value, limit):
        checks.append(Check(name, float(value), float(limit), float(value) - float(limit)))

    def at_most(name, value, limit):
        checks.append(Check(name, float(value), float(limit), float(limit) - float(value)))

    # a missing number (no jump, no lock) is NaN, and so is its margin: the check fails
    f1 = rise["f1_hz"]
    at_least("rise: n_jumps", rise["n_jumps"], 1)
    at_least("rise: jump_to - jump_from (Hz)", rise["jump_to_hz"] - rise["jump_from_hz"], MIN_RISING_JUMP_HZ)
    at_most("rise: jump_from (Hz)", rise["jump_from_hz"], BELOW_F1 * f1)
    at_most("rise: |lock/F1 - 1|", abs(rise["lock_f0_hz"] / f1 - 1), LOCK_TOLERANCE)
    at_least("rise: lock_duration (s)", rise["lock_duration_s"], MIN_LOCK_S)
    f1 = fall["f1_hz"]
    at_most("fall: |lock/F1 - 1|", abs(fall["lock_f0_hz"] / f1 - 1), LOCK_TOLERANCE)
    at_most("fall: release f_tilde (Hz)", fall["release_f_tilde_hz"], BELOW_F1 * f1)
    at_least("fall: jump_from - jump_to (Hz)", fall["jump_from_hz"] - fall["jump_to_hz"], 0.0)
    at_least("phi_u (Hz)", rise["phi_hz"], 0.0)
    at_least("phi_d - phi_u (Hz)", fall["phi_hz"] - rise["phi_hz"], 0.0)
    for name in ("oe_rise_nofb", "oe_fall_nofb"):
        dev, n_unvoiced = no_feedback_deviation(glides[name][1])
        at_most(f"{name}: max |f0/f_tilde - 1|", dev, NO_FEEDBACK_TOLERANCE)
        at_most(f"{name}: unvoiced frames", n_unvoiced, 0)
        at_most(f"{name}: n_jumps", glides[name][2]["n_jumps"], 0)
    fraction = sim_cfg["jumps"]["sustain_fraction"]
    for name, (res, _, _) in glides.items():
        at_least(f"{name}: least amplitude / target", sustain_ratio(res, sim_cfg), fraction)
    return checks
