"""Source-filter synthesis of a voiced trial, harmonic by harmonic (vectorised NumPy).

The source is the derivative of a Rosenberg (1971) glottal flow pulse (the flow
derivative includes lip radiation), whose Fourier coefficients ``c_k`` are computed
once per subject. The vocal tract is a cascade of second-order formant resonances,
``H(f) = prod_n |p_n|^2 / ((j2πf - p_n)(j2πf - p_n*))`` with ``p_n = -πB_n + j2πF_n``
(unity gain at 0 Hz). The voice is

    x(t) = a(t) Re sum_k c_k H(k f0(t)) taper(k f0(t)) exp(j k Φ(t)),   Φ(t) = 2π ∫ f0,

band-limited by construction (no harmonic above ``harmonic_cutoff_hz``), with the
harmonic amplitudes evaluated on the control grid and interpolated linearly between
its points, and ``f0`` linear between grid points, so the true f0 of ``truth.csv`` is
exactly the instantaneous frequency of the fundamental.
"""

from __future__ import annotations

import numpy as np

#: Points per period of the pulse used to compute its Fourier coefficients.
_PULSE_POINTS = 4096
#: Harmonics fade out (raised cosine) over this top fraction of the cutoff frequency.
HARMONIC_FADE = 0.15


def rosenberg_flow(phase: np.ndarray, open_quotient: float, speed_quotient: float) -> np.ndarray:
    """Rosenberg (1971) glottal flow over one period (phase in ``[0, 1)``), peak 1.

    Opening ``0.5 (1 - cos(π θ / T_p))`` for ``θ < T_p``, closing ``cos(π (θ - T_p) / (2 T_n))``
    for ``T_p <= θ < T_p + T_n``, closed after; ``T_p + T_n = open_quotient`` and
    ``T_p / T_n = speed_quotient``.
    """
    tn = open_quotient / (1.0 + speed_quotient)
    tp = open_quotient - tn
    th = np.mod(phase, 1.0)
    return np.where(
        th < tp,
        0.5 * (1.0 - np.cos(np.pi * th / tp)),
        np.where(th < tp + tn, np.cos(np.pi * (th - tp) / (2.0 * tn)), 0.0),
    )


def source_coefficients(n_harmonics: int, open_quotient: float, speed_quotient: float) -> np.ndarray:
    """Complex Fourier coefficients ``c_1..c_K`` of the Rosenberg flow derivative.

    Normalised so that ``|c_1| = 1``.
    """
    theta = np.arange(_PULSE_POINTS) / _PULSE_POINTS
    spectrum = np.fft.rfft(rosenberg_flow(theta, open_quotient, speed_quotient)) / _PULSE_POINTS
    k = np.arange(1, n_harmonics + 1)
    if n_harmonics >= len(spectrum):
        raise ValueError(f"too many harmonics ({n_harmonics}) for the pulse resolution")
    deriv = 1j * k * spectrum[k]  # d/dθ: lip radiation (+6 dB/octave)
    return deriv / np.abs(deriv[0])


def formant_response(f_hz: np.ndarray, formants_hz, bandwidths_hz) -> np.ndarray:
    """Complex response of a cascade of formant resonances at ``f_hz`` (unity at 0 Hz)."""
    s = 2j * np.pi * np.asarray(f_hz, dtype=float)
    h = np.ones(s.shape, dtype=complex)
    for F, B in zip(formants_hz, bandwidths_hz):
        p = -np.pi * B + 2j * np.pi * F
        h *= (p * np.conj(p)).real / ((s - p) * (s - np.conj(p)))
    return h


def harmonic_amplitudes(
    f0_hz: np.ndarray, amplitude: np.ndarray, coeffs: np.ndarray, formants_hz, bandwidths_hz, cutoff_hz: float
) -> np.ndarray:
    """Complex amplitude of every harmonic at every control point, shape ``(n, K)``.

    Harmonics fade out (raised cosine) between ``(1 - HARMONIC_FADE) x cutoff_hz`` and
    ``cutoff_hz``.
    """
    k = np.arange(1, len(coeffs) + 1)
    f = np.outer(np.nan_to_num(f0_hz, nan=0.0), k)
    fade = np.clip((cutoff_hz - f) / (HARMONIC_FADE * cutoff_hz), 0.0, 1.0)
    taper = 0.5 - 0.5 * np.cos(np.pi * fade)
    return amplitude[:, None] * coeffs[None, :] * formant_response(f, formants_hz, bandwidths_hz) * taper


def synthesize_voice(
    f0_hz: np.ndarray,
    amplitude: np.ndarray,
    step_samples: int,
    offset_samples: float,
    sample_rate_hz: int,
    coeffs: np.ndarray,
    formants_hz,
    bandwidths_hz,
    cutoff_hz: float,
    phase0: float = 0.0,
    chunk: int = 200,
) -> np.ndarray:
    """Synthesise the voice between the first and last control points of a trial.

    Parameters
    ----------
    f0_hz, amplitude : numpy.ndarray, shape (n,)
        f0 (Hz) and linear amplitude on the control grid; every ``f0_hz`` finite.
    step_samples : int
        Control step in samples (``L``).
    offset_samples : float
        Position of the first output sample after control point 0, in samples, in
        ``[0, 1)`` (the output sample ``m`` lies at control time ``(m + offset) / L``).
    sample_rate_hz : int
    coeffs : numpy.ndarray
        Source coefficients (:func:`source_coefficients`); their number bounds K.
    formants_hz, bandwidths_hz : sequence of float
    cutoff_hz : float
        No harmonic above this.
    phase0 : float
        Initial phase of the fundamental (rad).
    chunk : int
        Control steps per vectorised block (memory bound).

    Returns
    -------
    numpy.ndarray
        ``(n - 1) x L`` samples (float64).
    """
    n = len(f0_hz)
    if n < 2 or not np.all(np.isfinite(f0_hz)):
        raise ValueError("synthesize_voice needs >= 2 control points with finite f0")
    L = int(step_samples)
    w = (np.arange(L) + offset_samples) / L  # interpolation weight of each sample in its step
    # per-sample f0 (linear between control points) and phase
    f0_samples = (f0_hz[:-1, None] * (1.0 - w) + f0_hz[1:, None] * w).ravel()
    phase = phase0 + 2.0 * np.pi * np.cumsum(f0_samples) / sample_rate_hz
    k_max = max(1, int(cutoff_hz // np.min(f0_hz)))
    amps = harmonic_amplitudes(f0_hz, amplitude, coeffs[:k_max], formants_hz, bandwidths_hz, cutoff_hz)
    out = np.empty((n - 1) * L)
    k = np.arange(1, k_max + 1, dtype=np.float32)
    # y = Re sum_k (a0_k + w (a1_k - a0_k)) exp(j k Φ) = C·[Re a0, Re Δ] - S·[Im a0, Im Δ],
    # two real matrix products per block (float32: ample for 16-bit output)
    delta = amps[1:] - amps[:-1]
    for s0 in range(0, n - 1, chunk):
        s1 = min(n - 1, s0 + chunk)
        ph = np.mod(phase[s0 * L : s1 * L], 2.0 * np.pi).astype(np.float32).reshape(s1 - s0, L, 1) * k
        a, d = amps[s0:s1], delta[s0:s1]
        re = np.stack([a.real, d.real], axis=-1).astype(np.float32)
        im = np.stack([a.imag, d.imag], axis=-1).astype(np.float32)
        r = np.matmul(np.cos(ph), re) - np.matmul(np.sin(ph), im)
        out[s0 * L : s1 * L] = (r[..., 0] + w * r[..., 1]).ravel()
    return out
