"""How the twomass glides' jump and f0 track converge with the time step, per flow rule.

Each named glide (default: the four [ø:] glides with a jump) of the twomass variant at
dt = 20, 10, 5 µs (``--dts``), with ``simulator.two_mass.flow_step`` backward Euler and
trapezoidal (``--flow-steps``), each with the source's own f̃0 calibration at the variant's dt.
Per glide, rule and dt: the jump (command, from -> to), the change of the jump figures and
the largest 50 ms median |Δf0| against the run at half that dt (the two figures of
physics.csv's step check, ``step_jump_diff_hz`` and ``step_f0_diff_hz``), the same two
against the run at that dt from the initial state times 1 + simulator.physics.perturbation
(the chaos check), and the CPU time of the run. ``name=value`` lines after each line.

    python studies/simulator_twomass_step_convergence.py [--only oe_rise,oe_slow_fall] [--dts 20,10,5]
"""

from __future__ import annotations

import argparse
import time

from modallock.config import load_config
from modallock.simulator.diagnostics import track_difference
from modallock.simulator.glides import calibrate, every_glide, run_glide, trajectory
from modallock.simulator.jumps import analyse_glide, jump_difference
from modallock.simulator.model import VowelModel, deep_merge, variant_config


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--only", default="oe_rise,oe_fall,oe_slow_rise,oe_slow_fall")
    ap.add_argument("--dts", default="20,10,5", help="time steps (µs), each checked against half of it")
    ap.add_argument("--flow-steps", default="backward_euler,trapezoidal")
    args = ap.parse_args()
    cfg = load_config()
    specs = every_glide(variant_config(cfg["simulator"], "twomass"), cfg["stimuli"])
    dts = [float(d) / 1e6 for d in args.dts.split(",")]  # 20 / 1e6 is 2e-5 exactly, 20 * 1e-6 is not
    n_window = None
    for rule in args.flow_steps.split(","):
        sim = deep_merge(variant_config(cfg["simulator"], "twomass"), {"two_mass": {"flow_step": rule}})
        cal = calibrate(sim)
        step = float(sim["tracking"]["time_step_s"])
        n_window = int(round(sim["physics"]["window_s"] / step))
        for name in args.only.split(","):
            spec = specs[name]
            runs = {}
            for dt in sorted(set(dts) | {d / 2 for d in dts}, reverse=True):
                for scale in (1.0, 1.0 + float(sim["physics"]["perturbation"])) if dt in dts else (1.0,):
                    model = VowelModel(sim, spec.vowel, dt=dt)
                    model.initial_scale = scale
                    t0 = time.process_time()
                    res, f_tilde = run_glide(sim, spec, cal, model)
                    cpu = time.process_time() - t0
                    traj = trajectory(sim, spec, res, f_tilde)
                    runs[dt, scale > 1.0] = (
                        traj["f0_hz"].to_numpy(float),
                        analyse_glide(traj, model.f1_hz, sim["jumps"]),
                        cpu,
                    )
            for dt in dts:
                f0, row, cpu = runs[dt, False]
                where = (
                    f"{row['jump_f_tilde_hz']:.1f} Hz: {row['jump_from_hz']:.0f} -> {row['jump_to_hz']:.0f}"
                    if row["n_jumps"]
                    else "no jump"
                )
                figures = {}
                for label, other in (("step", runs[dt / 2, False]), ("perturbation", runs[dt, True])):
                    figures[f"{label}_jump_diff_hz"] = jump_difference(row, other[1])
                    figures[f"{label}_f0_diff_hz"] = track_difference(f0, other[0], n_window)[0]
                print(
                    f"{rule:15s} {name:13s} dt {dt * 1e6:4.1f} us  jump {where:28s} dt/2 moves the jump "
                    f"{figures['step_jump_diff_hz']:6.2f} Hz, f0 {figures['step_f0_diff_hz']:6.2f} Hz; 1e-9: "
                    f"{figures['perturbation_jump_diff_hz']:6.2f}, {figures['perturbation_f0_diff_hz']:6.2f} Hz  "
                    f"CPU {cpu:.2f} s",
                    flush=True,
                )
                key = f"{rule}_{name}_dt{dt * 1e6:g}us"
                for k, v in figures.items():
                    print(f"{key}_{k}={v:.3f}")
                print(f"{key}_cpu_s={cpu:.3f}")


if __name__ == "__main__":
    main()
