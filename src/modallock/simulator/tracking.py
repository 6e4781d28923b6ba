"""f0 of the simulated output and the amplitude of the glottal oscillation.

``track_f0`` runs Praat's autocorrelation pitch tracker (parselmouth) on the lip
pressure, as the analysis of the recordings does on the microphone signal; ``cycle_f0``
measures the oscillation frequency of the glottal opening cycle by cycle (upward
crossings of its running mean), used for the f̃0 calibration where the signal is a
clean single oscillation.
"""

from __future__ import annotations

import numpy as np


def track_f0(
    signal: np.ndarray,
    sample_rate_hz: float,
    time_step_s: float,
    floor_hz: float,
    ceiling_hz: float,
    voicing_threshold: float,
    octave_jump_cost: float,
) -> tuple[np.ndarray, np.ndarray]:
    """Praat autocorrelation f0 of ``signal``: frame times (s) and f0 (Hz, NaN unvoiced)."""
    import parselmouth

    x = np.asarray(signal, float)
    x = x - x.mean()
    peak = np.max(np.abs(x))
    snd = parselmouth.Sound(x / peak if peak > 0 else x, sampling_frequency=sample_rate_hz)
    pitch = snd.to_pitch_ac(
        time_step=time_step_s,
        pitch_floor=floor_hz,
        max_number_of_candidates=15,
        very_accurate=False,
        silence_threshold=0.03,
        voicing_threshold=voicing_threshold,
        octave_cost=0.01,
        octave_jump_cost=octave_jump_cost,
        voiced_unvoiced_cost=0.14,
        pitch_ceiling=ceiling_hz,
    )
    f0 = pitch.selected_array["frequency"].astype(float)
    f0[f0 <= 0] = np.nan
    return np.asarray(pitch.xs(), float), f0


def cycle_f0(opening: np.ndarray, dt: float, smooth_s: float = 0.01) -> tuple[np.ndarray, np.ndarray]:
    """Cycle-by-cycle frequency of the glottal opening: times (s) and 1/period (Hz).

    Upward crossings of the opening through its running mean (window ``smooth_s``),
    located by linear interpolation within the step.
    """
    d = np.asarray(opening, float)
    n = max(1, int(round(smooth_s / dt)))
    kernel = np.ones(n) / n
    mean = np.convolve(d, kernel, mode="same")
    y = d - mean
    idx = np.flatnonzero((y[:-1] < 0) & (y[1:] >= 0))
    if len(idx) < 2:
        return np.array([]), np.array([])
    tz = (idx + y[idx] / (y[idx] - y[idx + 1])) * dt
    return 0.5 * (tz[1:] + tz[:-1]), 1.0 / np.diff(tz)


def steady_f0(opening: np.ndarray, dt: float) -> float:
    """Median cycle frequency (Hz) of a steady oscillation of the opening (NaN if none)."""
    _, f = cycle_f0(opening, dt)
    return float(np.median(f)) if len(f) else float("nan")


def amplitude_windows(opening: np.ndarray, dt: float, window_s: float) -> np.ndarray:
    """Half peak-to-peak of the opening in consecutive windows of ``window_s`` (m)."""
    n = max(1, int(round(window_s / dt)))
    m = len(opening) // n
    d = np.asarray(opening[: m * n]).reshape(m, n)
    return 0.5 * (d.max(axis=1) - d.min(axis=1))
