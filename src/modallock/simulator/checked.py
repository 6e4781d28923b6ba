"""A simulated glide with its physics checks (the rows of ``physics.csv`` and of the robustness
of ``jumps.csv``): the glide itself, the same glide from a perturbed initial state (the chaos
check) and at half the time step (the step check)."""

from __future__ import annotations

import pandas as pd

from .diagnostics import glide_physics
from .glides import GlideSpec, run_glide, trajectory
from .jumps import analyse_glide, jump_robustness
from .model import VowelModel


def simulate_checked(sim: dict, spec: GlideSpec, calibration: pd.DataFrame, model: VowelModel):
    """Run ``spec`` with its physics checks: ``(result, f̃0, trajectory, jumps row, physics row,
    robustness row)``.

    Besides the glide itself, the same glide from the initial state times
    ``1 + simulator.physics.perturbation`` (the chaos check) and at half the time step
    (the step check: its f0 track and jump figures) are run.
    """
    pcfg = sim["physics"]
    res, f_tilde = run_glide(sim, spec, calibration, model)
    traj = trajectory(sim, spec, res, f_tilde).assign(source=model.source)
    row = analyse_glide(traj, model.f1_hz, sim["jumps"])
    perturbed = VowelModel(sim, spec.vowel, area=model.area)
    perturbed.initial_scale = 1.0 + float(pcfg["perturbation"])
    res_p, f_p = run_glide(sim, spec, calibration, perturbed)
    traj_p = trajectory(sim, spec, res_p, f_p)
    half = VowelModel(sim, spec.vowel, dt=model.dt / 2, area=model.area)
    res_h, f_h = run_glide(sim, spec, calibration, half)
    traj_h = trajectory(sim, spec, res_h, f_h)
    row_h = analyse_glide(traj_h, half.f1_hz, sim["jumps"])
    physics = glide_physics(
        res,
        model,
        spec,
        *(t["f0_hz"].to_numpy(float) for t in (traj, traj_p, traj_h)),
        row,
        row_h,
        pcfg,
        float(sim["tracking"]["time_step_s"]),
    )
    robust = jump_robustness(
        row,
        row_h,
        analyse_glide(traj_p, model.f1_hz, sim["jumps"]),
        float(pcfg["limits"]["step_jump_diff_hz"]),
        model.source,
    )
    return res, f_tilde, traj, dict(row, source=model.source), physics, robust
