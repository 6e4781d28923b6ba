"""Phonation threshold pressure of a simulator variant against f̃0, per vowel.

For each vowel and each f̃0 of the experiment's octave (the calibration's P for it, held
constant), the subglottal pressures of a log grid (``--low`` to ``--high`` Pa, ``--points``
values) at which the folds, kicked from rest by the model's own initial displacement,
still oscillate after ``--settle`` s (half peak-to-peak opening ≥
``insilico.heard.min_amplitude_mm``, the amplitude the virtual singers hear): the lowest
(the threshold) and the highest (above it the flow holds the folds apart), the f0 at the
threshold, and Titze's (1992, JASA 91:2926) empirical threshold for a female voice,
``P_th = 0.14 + 0.06 (F0/F0_N)² kPa`` with F0_N = 190 Hz, for scale. "none": no grid
pressure gives an oscillation.
With ``--no-feedback`` the tract only listens (p_c = 0 in the source): the difference is
the help the tract's load gives the folds.

    python studies/simulator_phonation_threshold.py [--source interactive] [--no-feedback]
"""

from __future__ import annotations

import argparse

import numpy as np

from modallock.config import load_config
from modallock.simulator import diagnostics
from modallock.simulator.glides import calibrate, schedule_from
from modallock.simulator.model import VowelModel, deep_merge, variant_config

TITZE_F0N_HZ = 190.0  # Titze (1992): habitual female F0 of his threshold formula
VOWELS = ("i", "a")


def titze_threshold_pa(f0_hz: float) -> float:
    """Titze's (1992) empirical phonation threshold pressure (Pa) at ``f0_hz``."""
    return 1e3 * (0.14 + 0.06 * (f0_hz / TITZE_F0N_HZ) ** 2)


def oscillation(
    sim: dict, vowel: str, p: float, p_sub: float, run_s: float, settle_s: float, feedback: bool
) -> tuple[float, float]:
    """Half peak-to-peak opening (mm) after ``settle_s`` and its f0 (Hz) at ``p_sub`` (Pa)."""
    model = VowelModel(deep_merge(sim, {"flow": {"subglottal_pressure_pa": p_sub}}), vowel)
    return diagnostics.self_oscillation(model, p, run_s, settle_s, feedback)


def oscillating_range(sim, vowel, p, grid_pa, min_amp_mm, run_s, settle_s, feedback):
    """Lowest and highest pressure of ``grid_pa`` (Pa) that oscillates and the f0 (Hz) at the
    lowest; NaNs when none does."""
    hits = [
        (p_sub, f)
        for p_sub in grid_pa
        for a, f in [oscillation(sim, vowel, p, p_sub, run_s, settle_s, feedback)]
        if a >= min_amp_mm
    ]
    if not hits:
        return np.nan, np.nan, np.nan
    return hits[0][0], hits[-1][0], hits[0][1]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--source", default="interactive")
    parser.add_argument("--no-feedback", action="store_true")
    parser.add_argument("--low", type=float, default=100.0)
    parser.add_argument("--high", type=float, default=4000.0)
    parser.add_argument("--run", type=float, default=0.6, help="s at constant P")
    parser.add_argument("--settle", type=float, default=0.4, help="s before the amplitude is read")
    parser.add_argument("--points", type=int, default=25, help="grid pressures (25: 12 %% apart)")
    args = parser.parse_args()
    config = load_config()
    sim = variant_config(config["simulator"], args.source)
    # the singers' feed-forward map: the nominal (paper variant's) calibration
    schedule = schedule_from(calibrate(variant_config(config["simulator"], "paper")), "rise")
    min_amp = float(config["insilico"]["heard"]["min_amplitude_mm"])
    f_low = float(config["stimuli"]["glide"]["f_low_hz"])
    print(f"source={args.source} feedback={not args.no_feedback} damping={sim['damping']} min_amplitude_mm={min_amp}")
    grid = np.geomspace(args.low, args.high, args.points)
    print("vowel  f_tilde_hz      P  threshold_pa  highest_pa  f0_at_threshold_hz  titze_1992_pa")
    for vowel in VOWELS:
        for f_tilde in f_low * 2.0 ** np.linspace(0.0, 1.0, 9):
            p = float(schedule.p_of(f_tilde))
            lo, hi, f0 = oscillating_range(sim, vowel, p, grid, min_amp, args.run, args.settle, not args.no_feedback)
            lo_s, hi_s = ("none", "none") if np.isnan(lo) else (f"{lo:.0f}", f"{hi:.0f}")
            print(
                f"{vowel:>5}  {f_tilde:10.1f}  {p:5.2f}  {lo_s:>12}  {hi_s:>10}  {f0:18.1f}  "
                f"{titze_threshold_pa(f_tilde):13.0f}",
                flush=True,
            )


if __name__ == "__main__":
    main()
