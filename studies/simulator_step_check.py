"""Where the time-step check of a glide finds its largest difference (physics.csv's
``step_f0_diff_hz`` and ``step_voicing_mismatch``).

Runs each named glide of a variant at ``dt`` and at ``dt/2`` (as
:func:`modallock.simulator.checked.simulate_checked` does), and prints per glide the figures
of the check, the 50 ms window with the largest median ``|f0_dt − f0_dt/2|`` (its time, the
two tracks' medians there, its voiced frames), and the frames voiced in one run only
(their times and which run voices them)::

    python studies/simulator_step_check.py --source interactive --only fast-fall-i,slow-rise-a
"""

from __future__ import annotations

import argparse

import numpy as np

from modallock.config import load_config
from modallock.simulator.diagnostics import track_difference
from modallock.simulator.glides import calibrate, every_glide, run_glide, trajectory
from modallock.simulator.model import VowelModel, variant_config


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--source", default="interactive")
    ap.add_argument("--only", required=True, help="comma-separated glide names")
    args = ap.parse_args()
    cfg = load_config()
    sim = variant_config(cfg["simulator"], args.source)
    # the paper variant's f̃0(P) for the interactive variant, twomass its own, as the workflow uses
    cal = calibrate(sim if args.source == "twomass" else cfg["simulator"])
    specs = every_glide(sim, cfg["stimuli"])
    step = float(sim["tracking"]["time_step_s"])
    n_window = int(round(sim["physics"]["window_s"] / step))
    for name in args.only.split(","):
        spec = specs[name]
        model = VowelModel(sim, spec.vowel)
        tracks = []
        for m in (model, VowelModel(sim, spec.vowel, dt=model.dt / 2, area=model.area)):
            res, f_tilde = run_glide(sim, spec, cal, m)
            tracks.append(trajectory(sim, spec, res, f_tilde))
        t = tracks[0]["time_s"].to_numpy(float)
        a, b = (tr["f0_hz"].to_numpy(float) for tr in tracks)
        diff, mismatch = track_difference(a, b, n_window)
        print(
            f"{name}: step_f0_diff_hz={diff:.2f} step_voicing_mismatch={mismatch:.4f} "
            f"voiced_dt={int(np.isfinite(a).sum())} voiced_half={int(np.isfinite(b).sum())} frames={a.size}"
        )
        worst, where = -1.0, None
        for start in range(0, a.size, n_window):
            w = slice(start, start + n_window)
            both = np.isfinite(a[w]) & np.isfinite(b[w])
            if both.any():
                med = float(np.median(np.abs(a[w][both] - b[w][both])))
                if med > worst:
                    worst, where = med, (w, both)
        if where is not None:
            w, both = where
            print(
                f"  worst window {t[w][0]:.3f}-{t[w][-1]:.3f} s: median |diff| {worst:.2f} Hz over {int(both.sum())} "
                f"frames; f0 at dt {np.median(a[w][both]):.1f} Hz, at dt/2 {np.median(b[w][both]):.1f} Hz; "
                f"f̃0 {np.median(tracks[0]['f_tilde_hz'].to_numpy(float)[w]):.1f} Hz"
            )
        one = np.isfinite(a) != np.isfinite(b)
        if one.any():
            only_dt = np.flatnonzero(one & np.isfinite(a))
            only_half = np.flatnonzero(one & np.isfinite(b))
            fmt = lambda idx, t=t: ", ".join(f"{t[i]:.3f}" for i in idx)  # noqa: E731
            print(f"  voiced at dt only ({only_dt.size}): {fmt(only_dt)}")
            print(f"  voiced at dt/2 only ({only_half.size}): {fmt(only_half)}")


if __name__ == "__main__":
    main()
