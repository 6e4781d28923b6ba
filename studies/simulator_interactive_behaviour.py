"""What the interactive variant does on its glides: where it voices, f0 against f̃0 and F1,
its jumps, and the DR of the experiment's glides (no physics checks: see
studies/simulator_interactive_glides.py for those).

For every glide of the interactive variant (the 8 [ø:] glides, the experiment's 8 over
[i] and [ɑ]) it prints the voiced fraction of the frames, the f̃0 range over which the
output is voiced, the median f0/f̃0 and f0/F1 of the voiced frames, the jumps of
``jumps.csv`` and, for the experiment's glides, DR as the analysis computes it.

    python studies/simulator_interactive_behaviour.py
"""

from __future__ import annotations

import numpy as np

from modallock.config import load_config
from modallock.simulator.glides import calibrate, every_glide, predicted_dr_table, run_glide, trajectory
from modallock.simulator.jumps import analyse_glide
from modallock.simulator.model import VowelModel, variant_config


def main() -> None:
    cfg = load_config()
    sim = variant_config(cfg["simulator"], "interactive")
    cal = calibrate(cfg["simulator"])
    specs = every_glide(sim, cfg["stimuli"])
    predicted = []
    for name, spec in specs.items():
        model = VowelModel(sim, spec.vowel)
        res, f_tilde = run_glide(sim, spec, cal, model)
        traj = trajectory(sim, spec, res, f_tilde)
        f0, ft = traj["f0_hz"].to_numpy(float), traj["f_tilde_hz"].to_numpy(float)
        voiced = np.isfinite(f0)
        j = analyse_glide(traj, model.f1_hz, sim["jumps"])
        line = f"{name:14s} F1 {model.f1_hz:4.0f} voiced {voiced.mean():.2f}"
        if voiced.any():
            line += (
                f" over f̃0 {ft[voiced].min():.0f}-{ft[voiced].max():.0f} Hz, f0 {np.nanmin(f0):.0f}-"
                f"{np.nanmax(f0):.0f} Hz, median f0/f̃0 {np.median(f0[voiced] / ft[voiced]):.3f}, "
                f"f0/F1 {np.median(f0[voiced]) / model.f1_hz:.3f}"
            )
        line += f"; jumps {j['n_jumps']}"
        if j["n_jumps"]:
            line += (
                f" first {j['jump_from_hz']:.0f} -> {j['jump_to_hz']:.0f} Hz at f̃0 {j.get('jump_f_tilde_hz', np.nan):.0f},"
                f" lock {j['lock_f0_hz']:.0f} Hz ({j['lock_f0_hz'] / model.f1_hz:.3f} F1)"
            )
        print(line, flush=True)
        if "-" in name:
            predicted.append(traj.assign(f1_hz=model.f1_hz))
    if predicted:
        import pandas as pd

        table = predicted_dr_table(
            pd.concat(predicted), float(cfg["stimuli"]["glide"]["f_low_hz"]), cfg["analysis"]["dr"]
        )
        print(table.to_string(index=False))


if __name__ == "__main__":
    main()
