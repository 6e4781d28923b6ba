"""Phonation threshold pressure: the least subglottal pressure at which the folds, kicked from
rest, still oscillate (Titze 1992, J. Acoust. Soc. Am. 91:2926, for the measured figure).

The folds start from the model's initial state (``simulator.initial``, the kick), run
``run_s`` at constant tension; they oscillate if the half peak-to-peak opening after
``settle_s`` is at least ``min_amplitude_mm`` (the project's audible amplitude,
``insilico.heard.min_amplitude_mm``). The threshold is the lowest pressure of a grid that
does; the grid's step bounds its error.
"""

from __future__ import annotations

import numpy as np

from .diagnostics import self_oscillation
from .model import VowelModel, deep_merge

#: Titze (1992): the habitual female F0 of his threshold formula (Hz).
TITZE_F0N_FEMALE_HZ = 190.0


def titze_threshold_pa(f0_hz: float, f0_mean_hz: float = TITZE_F0N_FEMALE_HZ) -> float:
    """Titze's (1992) empirical phonation threshold ``0.14 + 0.06 (F0/F0_N)² kPa`` (Pa)."""
    return 1e3 * (0.14 + 0.06 * (np.asarray(f0_hz, float) / f0_mean_hz) ** 2)


def threshold_pa(
    sim: dict,
    vowel: str,
    p: float,
    grid_pa: np.ndarray,
    min_amplitude_mm: float,
    run_s: float,
    settle_s: float,
    feedback: bool,
) -> tuple[float, float]:
    """Lowest pressure (Pa) of ``grid_pa`` at which the folds oscillate at tension ``p``, and
    their f0 (Hz) there; ``(nan, nan)`` if none does."""
    for p_sub in np.asarray(grid_pa, float):
        model = VowelModel(deep_merge(sim, {"flow": {"subglottal_pressure_pa": float(p_sub)}}), vowel)
        amplitude, f0 = self_oscillation(model, p, run_s, settle_s, feedback)
        if amplitude >= min_amplitude_mm:
            return float(p_sub), f0
    return float("nan"), float("nan")
