"""VocalTractLab's glides against the reference measurement (docs/simulator-peer.md).

Reads results/simulation/vtl/ (``snakemake --cores 2 simulation_vtl``) and prints, per run,
the measured value beside each figure of the reference measurement of VTL: f0 on the rise at
commanded 410-435 Hz (reference: 322-328 Hz), frames in 333-370 Hz (reference: none), the ends
of the branches and the hysteresis (reference: rise to ~435 Hz, fall to ~405 Hz, ~40 Hz), the
jumps (reference: about +115 Hz to ~440 Hz, about -80 Hz to ~319 Hz), the largest change of
f0 within 50 ms, and for shape "a" the largest relative departure from the command.

    python studies/vtl_peer_checks.py
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

OUT = Path("results/simulation/vtl")


def main() -> None:
    if not (OUT / "summary.csv").is_file():
        raise SystemExit("no VTL results: run `snakemake --cores 2 simulation_vtl` first")
    summary = pd.read_csv(OUT / "summary.csv", dtype={"vowel": str}).set_index("run")
    jumps = pd.read_csv(OUT / "jumps.csv", dtype={"vowel": str}).set_index("glide")
    for run, s in summary.iterrows():
        t = pd.read_csv(OUT / "glides" / f"{run}.csv", dtype={"vowel": str})
        print(f"{run} (shape {s['vowel']}, F1 = {s['f1_hz']:.1f} Hz, {s['duration_s']:g} s each way):")
        rise = t[t["direction"] == "rise"]
        held = rise[(rise["f_tilde_hz"] >= 410) & (rise["f_tilde_hz"] <= 435)]["f0_hz"]
        if len(held):
            print(f"  rise, f0 at commanded 410-435 Hz: {held.min():.1f}-{held.max():.1f} Hz")
        top = rise.iloc[-5:]
        print(
            f"  top of the command ({top['f_tilde_hz'].iloc[-1]:.1f} Hz = {top['f_tilde_hz'].iloc[-1] / s['f1_hz']:.3f} "
            f"F1): f0 {top['f0_hz'].median():.1f} Hz = {top['f0_hz'].median() / s['f1_hz']:.3f} F1 (last 25 ms)"
        )
        for direction, g in t.groupby("direction", sort=False):
            band = g[(g["f0_hz"] > 333) & (g["f0_hz"] < 370)]
            where = (
                f" (commanded {band['f_tilde_hz'].min():.1f}-{band['f_tilde_hz'].max():.1f} Hz)" if len(band) else ""
            )
            f, c = g["f0_hz"].to_numpy(), g["f_tilde_hz"].to_numpy()
            step = 10  # 50 ms of 5 ms frames
            d = np.abs(f[step:] - f[:-step])
            k = int(np.nanargmax(d))
            j = jumps.loc[f"{run}_{direction}"]
            jump = f"{j['jump_from_hz']:.1f} -> {j['jump_to_hz']:.1f} Hz" if j["n_jumps"] else "none"
            print(
                f"  {direction}: {len(band)} frames in 333-370 Hz{where}; largest change in 50 ms "
                f"{f[k]:.1f} -> {f[k + step]:.1f} Hz at commanded {c[k]:.1f} Hz; jumps: {jump}; "
                f"largest |f0/command - 1| {np.nanmax(np.abs(f / c - 1)):.3f}"
            )
        print(
            f"  end of the lower branch at commanded {s['rise_switch_f_tilde_hz']:.1f} Hz, of the upper "
            f"{s['fall_switch_f_tilde_hz']:.1f} Hz: hysteresis {s['hysteresis_hz']:.1f} Hz; plateau "
            f"{s['plateau_f0_min_hz']:.1f}-{s['plateau_f0_max_hz']:.1f} Hz (median/F1 "
            f"{s['plateau_f0_over_f1']:.3f}) for commanded {s['plateau_f_tilde_low_hz']:.1f}-"
            f"{s['plateau_f_tilde_high_hz']:.1f} Hz; phi_u {s['phi_u_hz']:.1f} Hz, phi_d {s['phi_d_hz']:.1f} Hz; "
            f"rise gap {s['rise_gap_low_hz']:.1f}-{s['rise_gap_high_hz']:.1f} Hz; subharmonic "
            f"{s['subharmonic_s']:.3f} s"
        )


if __name__ == "__main__":
    main()
