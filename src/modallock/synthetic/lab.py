"""What a lab's recording carries besides the voice: a DC offset, mains hum with its
harmonics, a noise floor (docs/recordings.md, "Recordings as labs make them").

Pure functions that add one such contamination to a clean recording (a virtual subject's
``session.wav``), for the tests and ``studies/lab_recordings.py``: the analysis of the
contaminated copy is compared with that of the clean one. Deterministic: the noise comes
from the ``rng`` given.
"""

from __future__ import annotations

import numpy as np

#: Relative amplitudes of the hum's harmonics 1, 2, 3 (a rectifier's hum falls off with
#: the harmonic's number; the phases are arbitrary, fixed).
HUM_HARMONICS = ((1.0, 0.0), (0.5, 1.0), (1 / 3, 2.0))


def voice_rms(x: np.ndarray, sample_rate_hz: float, frame_s: float = 0.02, within_db: float = 30.0) -> float:
    """RMS of the voice: over the frames within ``within_db`` of the loudest (full scale 1)."""
    n = int(round(frame_s * sample_rate_hz))
    k = x.size // n
    power = np.mean(x[: k * n].reshape(k, n) ** 2, axis=1)
    loud = power >= power.max() * 10 ** (-within_db / 10)
    return float(np.sqrt(power[loud].mean()))


def with_dc(x: np.ndarray, dc: float) -> np.ndarray:
    """``x`` plus a constant ``dc`` (full scale 1)."""
    return x + float(dc)


def with_hum(x: np.ndarray, sample_rate_hz: float, mains_hz: float, amplitude: float) -> np.ndarray:
    """``x`` plus mains hum: ``amplitude`` (full scale 1) at ``mains_hz`` and :data:`HUM_HARMONICS`."""
    t = np.arange(x.size) / float(sample_rate_hz)
    hum = sum(a * np.sin(2 * np.pi * k * mains_hz * t + phase) for k, (a, phase) in enumerate(HUM_HARMONICS, 1))
    return x + float(amplitude) * hum


def with_noise(x: np.ndarray, rms: float, rng: np.random.Generator) -> np.ndarray:
    """``x`` plus white Gaussian noise of RMS ``rms`` (full scale 1)."""
    return x + float(rms) * rng.standard_normal(x.size)


def lab_cases(x: np.ndarray, sample_rate_hz: float, seed: int) -> dict[str, np.ndarray]:
    """The contaminated copies of a clean recording ``x`` that a lab's recordings resemble.

    ``dc_0.005``, ``dc_0.01`` (full scale), ``snr_30db``, ``snr_20db`` (white noise against
    :func:`voice_rms`), ``hum_50hz``, ``hum_60hz`` (0.05 full scale, with harmonics),
    ``floor_-40dbfs`` (white noise of RMS -40 dB re full scale).
    """
    rng = np.random.default_rng(seed)
    v = voice_rms(x, sample_rate_hz)
    return {
        "dc_0.005": with_dc(x, 0.005),
        "dc_0.01": with_dc(x, 0.01),
        "snr_30db": with_noise(x, v * 10 ** (-30 / 20), rng),
        "snr_20db": with_noise(x, v * 10 ** (-20 / 20), rng),
        "hum_50hz": with_hum(x, sample_rate_hz, 50.0, 0.05),
        "hum_60hz": with_hum(x, sample_rate_hz, 60.0, 0.05),
        "floor_-40dbfs": with_noise(x, 10 ** (-40 / 20), rng),
    }


def dr_agreement(clean, other, tolerance: float = 0.02) -> tuple[float, int]:
    """Fraction of the clean recording's full glides whose DR in ``other`` is within ``tolerance``.

    Parameters
    ----------
    clean, other : pandas.DataFrame
        Glide tables (``trial, full, dr``) of the two analyses.

    Returns
    -------
    (float, int)
        The fraction (a glide not full or without a DR in ``other`` disagrees) and the
        number of the clean recording's full glides with a DR.
    """
    m = clean[["trial", "full", "dr"]].merge(other[["trial", "dr"]], on="trial", suffixes=("", "_other"))
    m = m[m["full"] & np.isfinite(m["dr"])]
    ok = np.abs(m["dr"] - m["dr_other"]) <= tolerance
    return (float(ok.mean()) if len(m) else float("nan")), int(len(m))
