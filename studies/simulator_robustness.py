"""Robustness of the simulator's acceptance: every check at the configured parameters and
at each reconstructed parameter moved one step down and up.

The reconstruction's parameters (config ``simulator``) are not the paper's (those are in
works not available here); they were chosen so that the glides over the [ø:] stand-in
show the paper's locking figures. This script shows that they do not merely sit on a knife
edge: for each parameter of ``STEPS`` it reruns the acceptance glides
(:mod:`modallock.simulator.acceptance`) with the parameter one step lower and higher,
and prints per run the rising jump, the least sustain ratio, the largest deviation
without feedback, φ_u, φ_d, the falling glide's release and the failed checks; the last
line is ``all_pass=<passing runs>/<runs>``. Each run takes a few seconds (calibration
and six 2 s glides); ``--jobs`` runs them in parallel.

    python studies/simulator_robustness.py [--jobs 2] [--config config/config.yaml]
"""

from __future__ import annotations

import argparse
import copy
from concurrent.futures import ProcessPoolExecutor

from modallock.config import load_config

#: Parameter (path under ``simulator``) and its step: about the spread over which a
#: reconstruction could claim the value (a few per cent; 0.005 of θ is ±6 % of B1).
#: H1 is moved alone (C_g kept), so its runs change the glottal flow a little too, not
#: only the counter-pressure moment.
STEPS = {
    "tract.lip_resistance_theta": 0.005,
    "folds.h1_mm": 0.01,
    "flow.subglottal_pressure_pa": 10.0,
    "damping_controller.target_amplitude_mm": 0.005,
    "damping_controller.beta_scale_kg_s": 0.0003,
    "flow.inertia_coefficient_kg_m4": 30.0,
    "folds.rest_opening_mm": 0.005,
}


def _set(sim: dict, path: str, value: float) -> None:
    node = sim
    *parents, leaf = path.split(".")
    for key in parents:
        node = node[key]
    node[leaf] = value


def _get(sim: dict, path: str) -> float:
    node = sim
    for key in path.split("."):
        node = node[key]
    return float(node)


def evaluate(args: tuple[dict, str]) -> str:
    """One run: a line with the key figures and the failed checks."""
    from modallock.simulator.acceptance import acceptance_checks, simulate_glides

    sim, label = args
    try:
        glides = simulate_glides(sim)
        checks = acceptance_checks(glides, sim)
    except Exception as exc:  # a parameter set the model cannot run is a failed run, not a crash
        return f"{label:<48} FAIL  {type(exc).__name__}: {str(exc).splitlines()[0][:80]}"
    by_name = {c.name: c for c in checks}
    rise, fall = glides["oe_rise"][2], glides["oe_fall"][2]
    sustain = min(c.value for c in checks if c.name.endswith("least amplitude / target"))
    dev = max(c.value for c in checks if c.name.endswith("max |f0/f_tilde - 1|"))
    failed = [c.name for c in checks if not c.passed]
    return (
        f"{label:<48} {'pass' if not failed else 'FAIL'}  "
        f"jump_hz={by_name['rise: jump_to - jump_from (Hz)'].value:.1f}  sustain={sustain:.3f}  "
        f"nofb_dev={dev:.4f}  phi_u_hz={rise['phi_hz']:.1f}  phi_d_hz={fall['phi_hz']:.1f}  "
        f"release_hz={fall['release_f_tilde_hz']:.1f}" + (f"  failed: {'; '.join(failed)}" if failed else "")
    )


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--config", default="config/config.yaml")
    ap.add_argument("--jobs", type=int, default=2)
    args = ap.parse_args()
    base = load_config(args.config)["simulator"]
    runs = [(base, "configured")]
    for path, step in STEPS.items():
        value = _get(base, path)
        for sign in (-1, 1):
            sim = copy.deepcopy(base)
            moved = round(value + sign * step, 10)
            _set(sim, path, moved)
            runs.append((sim, f"{path} = {moved:g}"))
    with ProcessPoolExecutor(args.jobs) as pool:
        lines = list(pool.map(evaluate, runs))
    for line in lines:
        print(line, flush=True)
    n_pass = sum(" pass " in line for line in lines)
    print(f"all_pass={n_pass}/{len(lines)}")


if __name__ == "__main__":
    main()
