"""Level-robust voicing: where the voice is, in a recording made in a lab.

A lab's recording carries what a synthetic one does not: a DC offset from the
preamplifier, mains hum at 50 or 60 Hz with its harmonics, a noise floor tens of dB
above digital silence. Judged on raw frame power against the loudest frame, each of them
can make the silence before a glide look like voice, and every trial's voice then seems
to start a second early. Here the level of each frame is measured on a high-passed copy
of the audio (zero-phase, below the pitch range: DC and the hum's fundamental go, the
voice stays; the recording itself is never changed), and a frame counts as voice when it
is within ``level_db`` of the loudest frame *and* ``floor_margin_db`` above the
recording's own noise floor (a low percentile of its frame levels), so a stationary hum
harmonic or a noise floor above the peak-relative limit is not taken for voice
(``config['analysis']['voicing']``, project choices, docs/recordings.md).

The same measures name the contamination when a subject's schedule check fails
(:func:`contamination`): the DC offset, the hum's level and frequency, the noise floor.

Pure functions (NumPy, SciPy); nothing here reads or writes files.
"""

from __future__ import annotations

import numpy as np
from scipy import signal

#: Floor of frame levels (dB re full scale) where a frame is digital silence.
SILENCE_DB = -200.0
#: Mains frequencies (Hz) whose hum is looked for.
MAINS_HZ = (50.0, 60.0)


def highpass_sos(sample_rate_hz: float, voicing_cfg: dict) -> np.ndarray:
    """Second-order sections of the Butterworth high-pass ``highpass_hz`` of order ``highpass_order``."""
    return signal.butter(
        int(voicing_cfg["highpass_order"]),
        float(voicing_cfg["highpass_hz"]),
        btype="highpass",
        fs=float(sample_rate_hz),
        output="sos",
    )


def remove_hum(x: np.ndarray, sample_rate_hz: float, mains_hz: float, voicing_cfg: dict) -> np.ndarray:
    """``x`` less its mains hum: the least-squares sinusoids at the hum's harmonics below ``hum_max_hz``.

    The hum is stationary over a glide window, so fixed sinusoids fitted to the window
    take it out and, unlike a notch filter, leave no ringing at the window's edges. Only
    harmonics below the voices' f0 range are fitted (``hum_max_hz``, at most the analysis'
    pitch floor): above it a fitted sinusoid would take the voice's own energy as it glides
    through, and a hum harmonic there cannot be told from the voice by level. The
    fundamental is first found within ``hum_search_hz`` of ``mains_hz`` (the grid's
    frequency drifts).
    """
    t = np.arange(x.size) / float(sample_rate_hz)
    f0 = _mains_peak(x, t, float(mains_hz), float(voicing_cfg["hum_search_hz"]))
    top = min(float(voicing_cfg["hum_max_hz"]), 0.5 * float(sample_rate_hz))
    freqs = [k * f0 for k in range(1, int(top // f0) + 1)]
    if not freqs:
        return x
    basis = np.column_stack([fn(2 * np.pi * f * t) for f in freqs for fn in (np.cos, np.sin)])
    coef, *_ = np.linalg.lstsq(basis, x, rcond=None)
    return x - basis @ coef


def _mains_peak(x: np.ndarray, t: np.ndarray, mains_hz: float, search_hz: float) -> float:
    """Frequency (Hz) of the largest spectral peak within ``search_hz`` of ``mains_hz``: a grid
    at a quarter of the window's resolution, refined by a parabola through the best three."""
    duration = max(float(t[-1]), 1e-3) if t.size else 1e-3
    step = 0.25 / duration
    if search_hz < step:
        return mains_hz
    grid = np.arange(mains_hz - search_hz, mains_hz + search_hz + step / 2, step)
    # the DFT at the grid frequencies, each a rotation of the first (one complex exponential per sample)
    base = x * np.exp(-2j * np.pi * grid[0] * t)
    turn = np.exp(-2j * np.pi * step * t)
    power = np.empty(grid.size)
    for i in range(grid.size):
        power[i] = abs(base.sum())
        base *= turn
    i = int(np.argmax(power))
    if 0 < i < grid.size - 1:
        den = power[i - 1] - 2 * power[i] + power[i + 1]
        if den < 0:
            return float(grid[i] + 0.5 * step * (power[i - 1] - power[i + 1]) / den)
    return float(grid[i])


def highpassed(
    samples: np.ndarray, sample_rate_hz: float, voicing_cfg: dict, mains_hz: float | None = None
) -> np.ndarray:
    """A zero-phase high-passed copy of ``samples`` (float64; DC removed first).

    Parameters
    ----------
    samples : numpy.ndarray
        Mono audio (full scale 1); not changed.
    sample_rate_hz : float
    voicing_cfg : dict
        ``config['analysis']['voicing']`` (``highpass_hz``, ``highpass_order``,
        ``hum_max_hz``, ``hum_search_hz``).
    mains_hz : float, optional
        The hum's mains frequency: the hum is first subtracted (:func:`remove_hum`; the
        high-pass alone takes only 13 dB off 60 Hz and nothing off its harmonics).
    """
    x = np.asarray(samples, dtype=np.float64)
    if x.size == 0:
        return x.copy()
    x = x - x.mean()
    sos = highpass_sos(sample_rate_hz, voicing_cfg)
    # filtfilt's padding needs a few times the filter's length; shorter stretches keep the DC removal only
    if x.size <= 3 * (2 * len(sos) + 1):
        return x
    if mains_hz is not None and np.isfinite(mains_hz):
        x = remove_hum(x, sample_rate_hz, float(mains_hz), voicing_cfg)
    return signal.sosfiltfilt(sos, x)


def frame_levels(samples: np.ndarray, sample_rate_hz: float, frame_s: float) -> np.ndarray:
    """Mean power of consecutive ``frame_s`` frames, in dB re full scale (:data:`SILENCE_DB` at silence)."""
    n = int(round(frame_s * sample_rate_hz))
    k = samples.size // n if n > 0 else 0
    if k == 0:
        return np.empty(0)
    frames = samples[: k * n].reshape(k, n)
    power = np.mean(frames * frames, axis=1)
    return 10 * np.log10(np.maximum(power, 10 ** (SILENCE_DB / 10)))


def noise_floor_db(levels: np.ndarray, voicing_cfg: dict) -> float:
    """The recording's noise floor: the ``floor_percentile`` percentile of its frame levels (dB re full scale).

    The frames of a glide session are mostly pauses between trials and lead-ins before
    the voice, so a low percentile is the level of the room, the preamplifier and the hum
    (:data:`SILENCE_DB` for a recording whose pauses are digital silence).
    """
    levels = np.asarray(levels, dtype=float)
    if levels.size == 0:
        return SILENCE_DB
    return float(np.percentile(levels, float(voicing_cfg["floor_percentile"])))


def voice_threshold_db(peak_db: float, floor_db: float, level_db: float, voicing_cfg: dict) -> float:
    """The level a frame must reach to count as voice: within ``level_db`` of ``peak_db`` and
    ``floor_margin_db`` above ``floor_db`` (dB re full scale)."""
    return max(peak_db - float(level_db), floor_db + float(voicing_cfg["floor_margin_db"]))


def voice_span_of(levels: np.ndarray, start_s: float, frame_s: float, threshold_db: float) -> tuple[float, float]:
    """Start and end (s, on the axis of ``start_s``) of the frames at or above ``threshold_db``.

    Returns
    -------
    (float, float)
        NaN, NaN when no frame reaches it (or there are no frames, or all are silence).
    """
    if levels.size == 0 or not np.any(levels > SILENCE_DB):
        return np.nan, np.nan
    loud = np.flatnonzero(levels >= threshold_db)
    if loud.size == 0:
        return np.nan, np.nan
    return start_s + loud[0] * frame_s, start_s + (loud[-1] + 1) * frame_s


def contamination(samples: np.ndarray, sample_rate_hz: float, voicing_cfg: dict) -> dict:
    """What one stretch of a recording carries besides the voice.

    Parameters
    ----------
    samples : numpy.ndarray
        Mono audio (full scale 1), e.g. one glide window with its lead-in.
    sample_rate_hz : float
    voicing_cfg : dict
        ``config['analysis']['voicing']``.

    Returns
    -------
    dict
        ``n`` (samples), ``dc`` (mean, full scale 1), ``hum_power`` (mean power of what
        the high-pass removes besides the DC) and ``mains`` (the magnitude of the
        stretch's 50 and 60 Hz components); :func:`combine_contamination` joins stretches.
    """
    x = np.asarray(samples, dtype=np.float64)
    if x.size == 0:
        return {"n": 0, "dc": 0.0, "hum_power": 0.0, "mains": np.zeros(len(MAINS_HZ))}
    dc = float(x.mean())
    low = (x - dc) - highpassed(x, sample_rate_hz, voicing_cfg)
    return {
        "n": int(x.size),
        "dc": dc,
        "hum_power": float(np.mean(low * low)),
        "mains": mains_magnitudes(x - dc, sample_rate_hz),
    }


def mains_magnitudes(x: np.ndarray, sample_rate_hz: float) -> np.ndarray:
    """Magnitude of the 50 and 60 Hz components of ``x`` (:data:`MAINS_HZ`; mean removed first)."""
    t = np.arange(x.size) / float(sample_rate_hz)
    x = x - x.mean() if x.size else x
    return np.array([abs(np.mean(x * np.exp(-2j * np.pi * f * t))) if x.size else 0.0 for f in MAINS_HZ])


def combine_contamination(parts: list[dict]) -> dict:
    """One recording's contamination from its stretches' (:func:`contamination`).

    Returns
    -------
    dict
        ``dc`` (full scale 1), ``hum_dbfs`` (RMS level of what the high-pass removes
        besides the DC, dB re full scale) and ``hum_hz`` (the mains frequency, 50 or 60 Hz,
        whose component is the larger; NaN without any).
    """
    n = np.array([p["n"] for p in parts], dtype=float)
    if not n.sum():
        return {"dc": 0.0, "hum_dbfs": SILENCE_DB, "hum_hz": np.nan}
    w = n / n.sum()
    dc = float(np.sum(w * [p["dc"] for p in parts]))
    power = float(np.sum(w * [p["hum_power"] for p in parts]))
    mains = np.sum([wi * p["mains"] for wi, p in zip(w, parts)], axis=0)
    return {
        "dc": dc,
        "hum_dbfs": 10 * np.log10(power) if power > 0 else SILENCE_DB,
        "hum_hz": MAINS_HZ[int(np.argmax(mains))] if mains.max() > 0 else np.nan,
    }
