"""Phonation threshold of the twomass source against Titze (1992), with p_c = 0 and over [i].

For each f̃0 of 200, 300, 400, 550, 700 Hz (Q from the source's own f̃0(Q) calibration) the
lowest pressure of a geometric grid (``--low`` to ``--high`` Pa, ``--points`` values; 20
points from 100 to 3000 Pa are 19.6 % apart) at which the folds, kicked from rest, still
oscillate after ``--settle`` s (half peak-to-peak opening ≥ insilico.heard.min_amplitude_mm),
first with p_c = 0 (the tract only listens), then with the [i] tract's pressure on the folds;
Titze's female figure 0.14 + 0.06 (F0/190)² kPa and the ratio beside them. One line per f̃0
and ``name=value`` lines at the end.

    python studies/simulator_twomass_threshold.py [--points 20]
"""

from __future__ import annotations

import argparse

import numpy as np

from modallock.config import load_config
from modallock.simulator.glides import calibrate, schedule_from
from modallock.simulator.model import VowelModel, variant_config
from modallock.simulator.threshold import threshold_pa, titze_threshold_pa

F_TILDE_HZ = (200.0, 300.0, 400.0, 550.0, 700.0)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--low", type=float, default=100.0)
    ap.add_argument("--high", type=float, default=3000.0)
    ap.add_argument("--points", type=int, default=20)
    ap.add_argument("--run", type=float, default=0.6)
    ap.add_argument("--settle", type=float, default=0.4)
    args = ap.parse_args()
    config = load_config()
    sim = variant_config(config["simulator"], "twomass")
    sched = schedule_from(calibrate(sim), "rise")
    grid = np.geomspace(args.low, args.high, args.points)
    min_amp = float(config["insilico"]["heard"]["min_amplitude_mm"])
    f1_i = VowelModel(sim, "i").f1_hz
    print(
        f"grid {args.low:g}-{args.high:g} Pa, {args.points} points ({100 * (grid[1] / grid[0] - 1):.1f} % apart); "
        f"F1 of [i] {f1_i:.0f} Hz; amplitude >= {min_amp} mm after {args.settle} s of {args.run} s"
    )
    print("f_tilde_hz     Q  pc0_threshold_pa  f0_hz  titze_pa  ratio  i_threshold_pa  i_f0_hz  i_ratio")
    for f_tilde in F_TILDE_HZ:
        q = float(sched.p_of(f_tilde))
        lo, f0 = threshold_pa(sim, "oe", q, grid, min_amp, args.run, args.settle, feedback=False)
        lo_i, f0_i = threshold_pa(sim, "i", q, grid, min_amp, args.run, args.settle, feedback=True)
        titze = float(titze_threshold_pa(f_tilde))
        print(
            f"{f_tilde:10.0f} {q:5.2f} {lo:17.0f} {f0:6.0f} {titze:9.0f} {lo / titze:6.2f} {lo_i:15.0f} "
            f"{f0_i:8.0f} {lo_i / titze:8.2f}",
            flush=True,
        )
        print(f"threshold_pc0_{f_tilde:.0f}hz_pa={lo:.0f}")
        print(f"threshold_over_titze_{f_tilde:.0f}hz={lo / titze:.2f}")
        print(f"threshold_i_{f_tilde:.0f}hz_pa={lo_i:.0f}")


if __name__ == "__main__":
    main()
