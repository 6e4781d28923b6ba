"""Praat's Burg formant tracker on the same glides: what a phonetician would try first.

Parselmouth's ``Sound.to_formant_burg`` (Praat "To Formant (burg)"), every parameter from
``config['formants']['burg']`` (Praat's defaults for a female voice: five formants below
5500 Hz, a 25 ms window, pre-emphasis from 50 Hz). F1 of a glide is the median of the F1
track over the frames where the Praat f0 track is voiced.

Praat resamples the sound to twice the maximum formant before its analysis; here the
glide is resampled to that rate first with a polyphase filter (``scipy.signal.resample_poly``),
which Praat then uses as it is: the same analysis at a third of Praat's cost (its own
resampling is a slow sinc interpolation).
"""

from __future__ import annotations

from fractions import Fraction
from functools import lru_cache

import numpy as np
import parselmouth
from scipy.signal import firwin, resample_poly

#: ``resample_poly``'s default anti-aliasing window and filter half-length per unit of the larger rate factor.
RESAMPLE_WINDOW = ("kaiser", 5.0)
RESAMPLE_HALF_LEN = 10


@lru_cache(maxsize=8)
def _resample_filter(up: int, down: int) -> np.ndarray:
    """``resample_poly``'s own low-pass filter for ``up/down`` (lowest terms), designed once per ratio.

    ``resample_poly`` designs it again on every call (a third of its time on a glide); given
    as its ``window``, the same filter gives the same samples. Read-only: it is shared.
    """
    max_rate = max(up, down)
    h = firwin(2 * RESAMPLE_HALF_LEN * max_rate + 1, 1.0 / max_rate, window=RESAMPLE_WINDOW)
    h.flags.writeable = False
    return h


def burg_track(
    samples: np.ndarray, sample_rate_hz: float, start_s: float, burg_cfg: dict
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """F1 and B1 of Praat's Burg tracker on one stretch of audio.

    ``samples`` (mono, full scale 1) at ``sample_rate_hz`` start at ``start_s`` (s);
    ``burg_cfg`` is ``config['formants']['burg']``.

    Returns
    -------
    time_s, f1_hz, b1_hz : numpy.ndarray
        Frame times (s) and F1, B1 (Hz; NaN where Praat found no formant).
    """
    window = float(burg_cfg["window_length_s"])
    if samples.size / sample_rate_hz < 2.0 * window:
        return np.empty(0), np.empty(0), np.empty(0)
    target = 2.0 * float(burg_cfg["maximum_formant_hz"])
    rate = float(sample_rate_hz)
    if rate > target:
        ratio = Fraction(target / rate).limit_denominator(1000)
        samples = np.asarray(samples)
        h = _resample_filter(ratio.numerator, ratio.denominator)
        if np.issubdtype(samples.dtype, np.floating):
            h = h.astype(samples.dtype)  # as resample_poly matches its own filter to the samples
        samples = resample_poly(samples, ratio.numerator, ratio.denominator, window=h)
        rate = rate * ratio.numerator / ratio.denominator
    sound = parselmouth.Sound(np.ascontiguousarray(samples, dtype=np.float64), rate, start_time=float(start_s))
    formant = sound.to_formant_burg(
        time_step=float(burg_cfg["time_step_s"]),
        max_number_of_formants=float(burg_cfg["max_number_of_formants"]),
        maximum_formant=float(burg_cfg["maximum_formant_hz"]),
        window_length=window,
        pre_emphasis_from=float(burg_cfg["pre_emphasis_from_hz"]),
    )
    t = np.asarray(formant.xs(), dtype=float)
    f1 = np.array([formant.get_value_at_time(1, ti) for ti in t], dtype=float)
    b1 = np.array([formant.get_bandwidth_at_time(1, ti) for ti in t], dtype=float)
    return t, f1, b1


def voiced_at(times_s: np.ndarray, track_t: np.ndarray, track_f0: np.ndarray) -> np.ndarray:
    """Whether the f0 track's nearest frame to each of ``times_s`` is voiced."""
    if track_t.size == 0:
        return np.zeros(np.shape(times_s), bool)
    i = np.clip(np.searchsorted(track_t, times_s), 1, track_t.size - 1)
    nearest = np.where(np.abs(track_t[i - 1] - times_s) <= np.abs(track_t[i] - times_s), i - 1, i)
    inside = (times_s >= track_t[0]) & (times_s <= track_t[-1])
    return inside & np.isfinite(track_f0[nearest])
