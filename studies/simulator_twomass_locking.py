"""How the twomass source's f0 meets F1: plateau, jump, landing, return and hysteresis, with VTL's.

Rising and falling glides through F1 of [ø:] and [i] at the paper's ratios to F1 (350 <-> 810
Hz over F1 = 647 Hz, scaled to each F1) at the paper's speed (2 s) and half of it (4 s), at the
variant's p_sub; each pair again at dt/2 and from the initial state times 1 + 1e-9, and the
largest change of the jump command, the jump size and the hysteresis (``irregular`` when
above simulator.physics.limits.step_jump_diff_hz). [ɑ] (F1 far above the glides): the
experiment's fast glides, where a hysteretic jump would be a jump on both. Figures are
simulator/locking.py's; VocalTractLab's are the project's (docs/simulator-peer.md).

    python studies/simulator_twomass_locking.py [--p-sub 1000]
"""

from __future__ import annotations

import argparse

import pandas as pd

from modallock.config import load_config
from modallock.simulator.glides import calibrate, experiment_glides, run_glide, trajectory
from modallock.simulator.jumps import analyse_glide
from modallock.simulator.locking import LOCKING_COLUMNS, locking_figures, through_f1
from modallock.simulator.model import VowelModel, deep_merge, variant_config

#: VocalTractLab 2.4, JD3 shape "2" (docs/simulator-peer.md): f0 held at 322-329 Hz up to a command
#: of about 437 Hz, jump +117 Hz, 32 Hz of hysteresis at both speeds; shape "a": no jump.
VTL = {
    "f1_hz": 318.0,
    "plateau_f0_min_hz": 322.0,
    "plateau_f0_max_hz": 329.0,
    "jump_command_hz": 437.0,
    "jump_hz": 117.0,
    "hysteresis_hz": 32.0,
}
FIGURES = ("jump_command_hz", "jump_hz", "hysteresis_hz")


def figures_for(sim, cal, vowel, duration_s, dt=None, scale=1.0):
    """Locking figures of one rise/fall pair (the model at ``dt``, its initial state times ``scale``)."""
    model = VowelModel(sim, vowel, dt=dt)
    model.initial_scale = scale
    rise, fall = through_f1(sim, vowel, model.f1_hz, duration_s)
    trajs = [trajectory(sim, spec, *run_glide(sim, spec, cal, model)) for spec in (rise, fall)]
    return locking_figures(*trajs, model.f1_hz, sim["jumps"])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--p-sub", type=float, default=None, help="Pa (default: the variant's)")
    args = ap.parse_args()
    config = load_config()
    sim = variant_config(config["simulator"], "twomass")
    if args.p_sub:
        sim = deep_merge(sim, {"flow": {"subglottal_pressure_pa": args.p_sub}})
    cal = calibrate(sim)
    limit = float(sim["physics"]["limits"]["step_jump_diff_hz"])
    rows = []
    for vowel in ("oe", "i"):
        for duration in (2.0, 4.0):
            row = figures_for(sim, cal, vowel, duration)
            half = figures_for(sim, cal, vowel, duration, dt=sim["dt_s"] / 2)
            pert = figures_for(sim, cal, vowel, duration, scale=1.0 + float(sim["physics"]["perturbation"]))
            moved = max(abs(row[k] - other[k]) for other in (half, pert) for k in FIGURES)
            rows.append(
                {
                    "source": "twomass",
                    "vowel": vowel,
                    "duration_s": duration,
                    **row,
                    "robustness_moved_hz": moved,
                    "irregular": not moved <= limit,
                }
            )
            print(pd.DataFrame([rows[-1]]).round(3).to_string(index=False), flush=True)
    rows.append({"source": "vtl", "vowel": "shape 2", "duration_s": 2.5, **VTL})
    table = pd.DataFrame(
        rows, columns=["source", "vowel", "duration_s", *LOCKING_COLUMNS, "robustness_moved_hz", "irregular"]
    )
    print(table.round(3).to_string(index=False))
    for r in rows[:-1]:
        key = f"{r['vowel']}_{r['duration_s']:g}s"
        for k in ("plateau_hz", "jump_hz", "landing_over_f1", "hysteresis_hz", "robustness_moved_hz"):
            print(f"{key}_{k}={r[k]:.3f}")
    model_a = VowelModel(sim, "a")
    for label, spec in experiment_glides(config["stimuli"], "a").items():
        if label.startswith("fast"):
            row = analyse_glide(trajectory(sim, spec, *run_glide(sim, spec, cal, model_a)), model_a.f1_hz, sim["jumps"])
            print(f"a_{label}_n_jumps={row['n_jumps']}")


if __name__ == "__main__":
    main()
