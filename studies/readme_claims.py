"""The README's figures of the simulator, recomputed from the default config and asserted.

README.md ("What the simulator says, in short") states, for the paper variant's rising [ø:]
glide ``oe_rise`` (the glide that reproduces the paper's jump): tract power up to 17× the
lungs' (``power_ratio``, largest 50 ms window), p_c RMS 20× p_sub (``pc_rms_over_psub_max``)
and an exit speed 4.7× the limit (``velocity_over_bernoulli_max``); and for the interactive
variant's predicted population a vowel effect of −0.10 with the 95 % interval [−0.21, +0.00].
This script computes them with the functions the workflow's rules call
(:func:`~modallock.simulator.stage.run_calibration`,
:func:`~modallock.simulator.checked.simulate_checked`,
:func:`~modallock.simulator.stage.run_population`), prints ``name=value`` lines and exits
with an error naming every figure that no longer rounds to the README's (tolerance: half a
unit of the README's last digit), so that a change that moves them shows::

    python studies/readme_claims.py [--out /tmp/modallock_claims]

About 2 min of CPU (the calibration, oe_rise with its chaos and step runs, 160 population glides).
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import pandas as pd

from modallock.config import load_config
from modallock.simulator.checked import simulate_checked
from modallock.simulator.glides import paper_glides
from modallock.simulator.model import VowelModel, variant_config
from modallock.simulator.stage import run_calibration, run_population

#: name: (the README's figure, tolerance, table, column)
CLAIMS = {
    "paper_oe_rise_power_ratio": (17.0, 0.5, "physics", "power_ratio"),
    "paper_oe_rise_pc_rms_over_psub": (20.0, 0.5, "physics", "pc_rms_over_psub_max"),
    "paper_oe_rise_velocity_over_bernoulli": (4.7, 0.05, "physics", "velocity_over_bernoulli_max"),
    "interactive_vowel_effect": (-0.10, 0.005, "effect", "vowel_effect"),
    "interactive_vowel_effect_ci_low": (-0.21, 0.005, "effect", "ci_low"),
    "interactive_vowel_effect_ci_high": (0.00, 0.005, "effect", "ci_high"),
}


def measure(out: Path) -> dict[str, float]:
    """The figures of :data:`CLAIMS` from the default config (scratch files under ``out``)."""
    cfg = load_config()
    sim_cfg = cfg["simulator"]
    out.mkdir(parents=True, exist_ok=True)
    calibration = run_calibration(out / "calibration.csv", sim_cfg, "paper")
    sim = variant_config(sim_cfg, "paper")
    spec = paper_glides(sim)["oe_rise"]
    physics = simulate_checked(sim, spec, calibration, VowelModel(sim, spec.vowel))[4]
    run_population(
        out / "calibration.csv",
        out / "predicted_population.csv",
        out / "predicted_effect.csv",
        out / "predicted_effect.png",
        sim_cfg,
        cfg["stimuli"],
        cfg["analysis"]["dr"],
        "interactive",
    )
    tables = {"physics": physics, "effect": pd.read_csv(out / "predicted_effect.csv").iloc[0]}
    return {name: float(tables[table][column]) for name, (_, _, table, column) in CLAIMS.items()}


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", default="/tmp/modallock_claims")
    args = ap.parse_args()
    t0 = time.process_time()
    values = measure(Path(args.out))
    broken = []
    for name, (claim, tol, table, column) in CLAIMS.items():
        print(f"{name}={values[name]:.4f}")
        if not abs(values[name] - claim) <= tol:
            broken.append(f"{name} = {values[name]:.4f} ({table} {column}), README: {claim:g} ± {tol:g}")
    print(f"cpu_s={time.process_time() - t0:.1f}")
    if broken:
        sys.exit("the README's figures moved:\n  " + "\n  ".join(broken))
    print("claims=held")


if __name__ == "__main__":
    main()
