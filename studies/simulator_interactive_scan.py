"""Where the interactive source self-oscillates: a scan of H0, the damping ratio ζ, k_H and p_sub.

Each cell is 0.5 s at constant P (2, 6, 12) with feedback over the [ø:] stand-in with its
measured areas (the interactive variant of config/config.yaml with the scanned values
merged in); after 0.3 s of settling it prints the cycle f0 of the opening, the half
peak-to-peak amplitude a (mm), the largest fold overlap (mm), the peak exit velocity over
the Bernoulli limit and the RMS counter pressure over p_sub. "none" means the opening's
amplitude is below 0.005 mm (the folds are at rest). The table of docs/simulator-physics.md
comes from this script; it searched for self-oscillation and overlap only, never for a jump.

    python studies/simulator_interactive_scan.py
"""

from __future__ import annotations

import itertools

import numpy as np

from modallock.config import load_config
from modallock.simulator import diagnostics
from modallock.simulator.model import VowelModel, deep_merge, variant_config
from modallock.simulator.tracking import steady_f0

H0_MM = (1.0, 2.0, 3.0, 6.0)
ZETA = (0.02, 0.05, 0.1)
K_HERTZ = (1e3, 3e4, 1e6)
P_SUB_PA = (610.0, 1000.0)
P_VALUES = (2.0, 6.0, 12.0)
SETTLE_S, RUN_S, REST_MM = 0.3, 0.5, 0.005


def main() -> None:
    sim = variant_config(load_config()["simulator"], "interactive")
    for h0, zeta, k_h, p_sub in itertools.product(H0_MM, ZETA, K_HERTZ, P_SUB_PA):
        s = deep_merge(
            sim,
            {
                "folds": {"h0_mm": h0, "hertz_n_m1_5": k_h},
                "flow": {"subglottal_pressure_pa": p_sub},
                "damping": {"mode": "damping_ratio", "damping_ratio": zeta},
            },
        )
        model = VowelModel(s, "oe")
        cells = []
        for p in P_VALUES:
            res = model.simulate(np.full(int(round(RUN_S / model.dt)) + 1, p), feedback=True)
            k = int(round(SETTLE_S / model.dt))
            op, flow, p_c = res.opening_m[k:], res.glottal_flow_m3_s[k:], res.counter_pressure_pa[k:]
            amp = 0.5 * (op.max() - op.min()) * 1e3
            if amp < REST_MM:
                cells.append("none")
                continue
            v = diagnostics.particle_velocity(flow, op, model.folds.width_m, 0.0).max()
            cells.append(
                f"f0 {steady_f0(op, model.dt):.0f} a {amp:.2f} ov {diagnostics.fold_overlap_max_mm(op):.2f} "
                f"v {v / diagnostics.bernoulli_limit(p_sub, model.rho):.2f} "
                f"pc {np.sqrt(np.mean(p_c**2)) / p_sub:.2f}"
            )
        print(f"H0={h0:g} zeta={zeta:g} k_H={k_h:g} p_sub={p_sub:g} | " + " | ".join(cells), flush=True)


if __name__ == "__main__":
    main()
