"""Every glide of the interactive (or another) variant with its physics checks, at the configured
point or with overrides merged into ``simulator.variants.<source>``.

Runs the 8 [ø:] glides and the experiment's 8 glides over [i] and [ɑ] through
:func:`modallock.simulator.checked.simulate_checked` (the glide, the 1e-9 perturbed
glide, the glide at dt/2) and prints one line per glide: the checked figures of
``physics.csv``, the voiced fraction, the jumps (from -> to, plateau over F1) and the
broken limits. ``--override`` takes YAML merged onto the interactive variant, e.g.

    python studies/simulator_interactive_glides.py --override '{folds: {h0_mm: 1.0}}'
    python studies/simulator_interactive_glides.py --source twomass --only fast-rise-i,oe_sub_rise

``--source twomass`` uses the twomass variant with its own f̃0 calibration (``--override``
then merges onto ``simulator.variants.twomass``; ``simulator.two_mass`` is overridden with
``--two-mass``, e.g. ``--two-mass '{rest_area_cm2: 0.014}'``).
"""

from __future__ import annotations

import argparse
import time

import numpy as np
import pandas as pd
import yaml

from modallock.config import load_config
from modallock.simulator.checked import simulate_checked
from modallock.simulator.glides import calibrate, every_glide
from modallock.simulator.model import VowelModel, deep_merge, variant_config


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--override", default="{}", help="YAML merged onto simulator.variants.interactive")
    ap.add_argument("--only", default="", help="comma-separated glide names (default: all)")
    ap.add_argument("--source", default="interactive", choices=("interactive", "twomass"))
    ap.add_argument("--two-mass", default="{}", help="YAML merged onto simulator.two_mass")
    ap.add_argument("--p-sub", type=float, default=None, help="Pa (default: the variant's)")
    args = ap.parse_args()
    cfg = load_config()
    sim_cfg = cfg["simulator"]
    over = yaml.safe_load(args.override) or {}
    if args.p_sub:
        over = deep_merge(over, {"flow": {"subglottal_pressure_pa": args.p_sub}})
    sim_cfg = dict(
        sim_cfg,
        variants=dict(sim_cfg["variants"], **{args.source: deep_merge(sim_cfg["variants"][args.source], over)}),
        two_mass=deep_merge(sim_cfg["two_mass"], yaml.safe_load(args.two_mass) or {}),
    )
    sim = variant_config(sim_cfg, args.source)
    # the interactive variant uses the paper variant's f̃0(P), twomass its own, as the workflow does
    cal = calibrate(sim if args.source == "twomass" else sim_cfg)
    specs = every_glide(sim, cfg["stimuli"])
    only = [s for s in args.only.split(",") if s]
    rows = []
    t0 = time.process_time()
    for name, spec in specs.items():
        if only and name not in only:
            continue
        model = VowelModel(sim, spec.vowel)
        try:
            _, _, traj, jumps, ph, _ = simulate_checked(sim, spec, cal, model)
        except Exception as exc:  # an unstable run is a finding too
            print(f"{name:16s} ERROR {type(exc).__name__}: {str(exc)[:160]}", flush=True)
            continue
        voiced = float(np.mean(np.isfinite(traj["f0_hz"].to_numpy(float))))
        lock = jumps["lock_f0_hz"] / jumps["f1_hz"] if jumps["n_jumps"] else np.nan
        print(
            f"{name:16s} F1 {model.f1_hz:5.0f} pr {ph['power_ratio']:.2f} pc {ph['pc_rms_over_psub_max']:.2f} "
            f"v {ph['velocity_over_bernoulli_max']:.2f} vd {ph['velocity_over_drive_max']:.2f} "
            f"ov {ph['fold_overlap_max_mm']:.3f} z {ph['damping_ratio_max']:.3f} "
            f"chaos {ph['chaos_f0_diff_hz']:.1f} flips {ph['chaos_voicing_flips']} step {ph['step_jump_diff_hz']:.1f} "
            f"step f0 {ph['step_f0_diff_hz']:.1f} mismatch {ph['step_voicing_mismatch']:.3f} voiced {voiced:.2f} "
            f"jumps {jumps['n_jumps']} {jumps['jump_from_hz']:.0f}->{jumps['jump_to_hz']:.0f} lock/F1 {lock:.3f} "
            f"| {ph['failed'] or 'PASS'}",
            flush=True,
        )
        rows.append(dict(ph, voiced=voiced))
    table = pd.DataFrame(rows)
    if len(table):
        print(f"passes {int(table['passes'].sum())}/{len(table)}; CPU {time.process_time() - t0:.1f} s")


if __name__ == "__main__":
    main()
