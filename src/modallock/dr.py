"""The Duration Ratio of a glide (paper, "Quantification of the jumping pattern").

For critical frequencies ``f_A < f_a < f_b < f_B`` the Duration Ratio of a glide
``f0(t)`` is ``DR = (t_b - t_a) / (t_B - t_A)``, where ``(t_A, t_B)`` is the longest
open interval on which ``f_A <= f0(t) <= f_B`` and ``(t_a, t_b)`` the longest on which
``f_a <= f0(t) <= f_b`` with ``[t_a, t_b]`` inside ``(t_A, t_B)``. With
``f_A = γ·f_low, f_a = γ f_A, f_b = γ f_a, f_B = γ f_b`` and ``γ = 2^{1/5}`` the octave
``[f_low, 2 f_low]`` is cut into five log-equal parts, and a logarithmically linear
full glide has ``DR = 1/3``.

From frames to a continuous trajectory (project choices; the paper's MATLAB algorithm is
not published)
----------------------------------------------------------------------------------
* **Crossings between frames**: between two consecutive voiced frames ``f0`` is taken
  to be linear in ``log f0`` (and in time), so a threshold crossing lies at
  ``t_k + (log f_c - log f_k) / (log f_{k+1} - log f_k) · (t_{k+1} - t_k)``. This is
  exact for a logarithmically linear glide, and is invariant under time reversal and
  time scaling (both of which the paper's definition has). A step between two frames
  that passes through a whole band gives a short "transit" interval inside the band.
* **Unvoiced frames** (NaN f0): an unvoiced run whose bridging span, the time from the
  last voiced frame before it to the first voiced frame after it, is at most
  ``max_gap_s`` is bridged by the same log-linear interpolation; a longer gap breaks the
  trajectory, and an interval that reaches it ends at the last voiced frame (the
  condition "for all t" cannot be checked where f0 is not defined). ``max_gap_s = 0``
  breaks at every unvoiced frame; ``inf`` bridges every gap. Leading and trailing
  unvoiced frames are never extrapolated.
* **Octave errors**: a run of at most ``octave_max_frames`` voiced frames, each of
  which lies an octave (within ``octave_tolerance_cents``) above, or each below, the
  log-line between the voiced frames that enclose the run -- those two frames agreeing
  with each other within the same tolerance -- is an octave error of the pitch tracker,
  not a vocal jump (a modal-locking jump is a fraction of an octave). ``"drop"`` makes
  those frames unvoiced (then bridged by the gap rule), ``"fix"`` moves them by the
  octave, ``"keep"`` leaves them.
* **Nesting**: every interval of the inner band lies inside an interval of the outer
  band; the inner interval is searched among those inside ``[t_A, t_B]``. It may touch
  ``t_A`` or ``t_B`` only where the outer interval ends at the edge of the voiced
  trajectory rather than at a crossing (the paper's strict ``t_A < t_a`` cannot be
  met there; such glides are not full).
* **Ties and empty inner interval**: among equally long outer intervals the one with
  the longest inner interval is taken (then the earliest), so DR itself is invariant
  under time reversal even in ties. If the outer interval holds no inner-band value
  (f0 jumps over both ``f_a`` and ``f_b`` between frames never happens with the
  transit rule, but can with gaps), ``t_a = t_b = NaN`` and ``DR = 0``. Without any
  outer interval everything is NaN; a zero-length outer interval gives ``DR = NaN``.

Fullness (paper, "Data analysis"): ``[f_A, f_B]`` is divided into ``n_bands`` (ten)
bands equal on a log scale; a glide is full when every band holds an f0 value.

The core is compiled with Numba: one trajectory of a few hundred frames takes a few
microseconds, and :func:`duration_ratio_batch` handles many trajectories in one call.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numba
import numpy as np

#: ``gamma`` of the paper: the octave cut into five log-equal parts.
GAMMA = 2.0**0.2
#: Lower end of the octave glides (paper: 200 Hz to 400 Hz).
F_LOW_HZ = 200.0

#: Default treatment of unvoiced frames and octave errors (see the module docstring);
#: ``config/config.yaml`` (analysis.dr) holds the values the workflow uses.
DEFAULT_TREATMENT = {
    "max_gap_s": 0.05,
    "octave_errors": "drop",
    "octave_max_frames": 3,
    "octave_tolerance_cents": 200.0,
}
OCTAVE_MODES = {"keep": 0, "drop": 1, "fix": 2}


class DurationRatio(NamedTuple):
    """Result of :func:`duration_ratio` (seconds on the caller's time axis; NaN = undefined).

    Attributes
    ----------
    t_A, t_B : float
        Ends of the longest interval with ``f_A <= f0 <= f_B`` (s).
    t_a, t_b : float
        Ends of the longest interval with ``f_a <= f0 <= f_b`` inside it (s).
    dr : float
        ``(t_b - t_a) / (t_B - t_A)``, in ``[0, 1]``.
    """

    t_A: float
    t_B: float
    t_a: float
    t_b: float
    dr: float


def critical_frequencies(f_low_hz: float = F_LOW_HZ, gamma: float = GAMMA) -> tuple[float, float, float, float]:
    """The critical frequencies ``(f_A, f_a, f_b, f_B)`` in Hz.

    Parameters
    ----------
    f_low_hz : float
        Lower end of the octave glide (Hz); the paper's 200 Hz.
    gamma : float
        Ratio between consecutive critical frequencies; the paper's ``2**(1/5)``.

    Returns
    -------
    tuple of float
        ``(γ f, γ² f, γ³ f, γ⁴ f)``: about (229.7, 263.9, 303.1, 348.2) Hz by default.
    """
    if not (f_low_hz > 0 and gamma > 1):
        raise ValueError(f"need f_low_hz > 0 and gamma > 1, got {f_low_hz}, {gamma}")
    return tuple(float(f_low_hz * gamma**k) for k in range(1, 5))  # type: ignore[return-value]


def _treatment_args(treatment: dict) -> tuple[float, int, int, float]:
    unknown = set(treatment) - set(DEFAULT_TREATMENT)
    if unknown:
        raise TypeError(f"unknown DR treatment option(s) {sorted(unknown)}; known: {sorted(DEFAULT_TREATMENT)}")
    opts = {**DEFAULT_TREATMENT, **treatment}
    mode = opts["octave_errors"]
    if mode not in OCTAVE_MODES:
        raise ValueError(f"octave_errors must be one of {', '.join(OCTAVE_MODES)}, got {mode!r}")
    max_gap = float(opts["max_gap_s"])
    if not max_gap >= 0:
        raise ValueError(f"max_gap_s must be >= 0 (inf bridges every gap), got {max_gap}")
    n_oct = int(opts["octave_max_frames"])
    if n_oct < 0:
        raise ValueError(f"octave_max_frames must be >= 0, got {n_oct}")
    tol = float(opts["octave_tolerance_cents"]) / 1200.0
    if not 0 <= tol < 0.5:
        raise ValueError(f"octave_tolerance_cents must be in [0, 600), got {opts['octave_tolerance_cents']}")
    return max_gap, OCTAVE_MODES[mode], n_oct, tol


# --------------------------------------------------------------------------- kernels
# All kernels work on x = log2(f0) (NaN = unvoiced) and strictly increasing times t.


def _octave_errors_kernel(x, mode, max_frames, tol):  # pragma: no cover - compiled
    """Treat runs of <= max_frames frames an octave off the enclosing log-line."""
    n = x.shape[0]
    out = x.copy()
    if mode == 0 or max_frames == 0:
        return out
    i = 1
    while i < n - 1:
        if math.isnan(x[i]) or math.isnan(x[i - 1]):
            i += 1
            continue
        # cheap necessary condition: the step into the run is an octave within 2 tol
        if abs(abs(x[i] - x[i - 1]) - 1.0) > 2.0 * tol:
            i += 1
            continue
        found = 0
        sign = 0.0
        for m in range(1, max_frames + 1):
            j = i + m  # the frame after the run
            if j >= n or math.isnan(x[j - 1]):
                break
            if math.isnan(x[j]):
                continue
            left = x[i - 1]
            right = x[j]
            if abs(right - left) > tol:
                continue
            ok = True
            s0 = 0.0
            for k in range(i, j):
                ref = left + (right - left) * (k - i + 1) / (m + 1)
                d = x[k] - ref
                s = 1.0 if d > 0 else -1.0
                if abs(abs(d) - 1.0) > tol or (k > i and s != s0):
                    ok = False
                    break
                s0 = s
            if ok:
                found = m
                sign = s0
                break
        if found:
            for k in range(i, i + found):
                if mode == 1:
                    out[k] = np.nan
                else:
                    out[k] = x[k] - sign
            i += found + 1
        else:
            i += 1
    return out


def _bridge_kernel(t, x, max_gap):  # pragma: no cover - compiled
    """Fill unvoiced runs spanning <= max_gap s between voiced frames (linear in x)."""
    n = x.shape[0]
    out = x.copy()
    last = -1
    for k in range(n):
        if math.isnan(x[k]):
            continue
        if last >= 0 and k - last > 1 and t[k] - t[last] <= max_gap * (1.0 + 1e-12):
            for j in range(last + 1, k):
                u = (t[j] - t[last]) / (t[k] - t[last])
                out[j] = x[last] + u * (x[k] - x[last])
        last = k
    return out


def _crossing(t0, t1, x0, x1, c):  # pragma: no cover - compiled
    return t0 + (c - x0) / (x1 - x0) * (t1 - t0)


def _band_intervals(t, x, lo, hi):  # pragma: no cover - compiled
    """All maximal intervals on which lo <= x <= hi (piecewise-linear x, NaN breaks)."""
    n = x.shape[0]
    starts = np.empty(n + 1)
    ends = np.empty(n + 1)
    m = 0
    is_open = False
    start = 0.0
    for k in range(n):
        xk = x[k]
        if math.isnan(xk):
            if is_open:
                starts[m] = start
                ends[m] = t[k - 1]
                m += 1
                is_open = False
            continue
        inside = lo <= xk <= hi
        if k > 0 and not math.isnan(x[k - 1]):
            x0 = x[k - 1]
            t0 = t[k - 1]
            t1 = t[k]
            if is_open:  # x0 inside
                if not inside:
                    c = hi if xk > hi else lo
                    starts[m] = start
                    ends[m] = _crossing(t0, t1, x0, xk, c)
                    m += 1
                    is_open = False
            else:  # x0 outside
                if inside:
                    c = hi if x0 > hi else lo
                    start = _crossing(t0, t1, x0, xk, c)
                    is_open = True
                elif x0 < lo and xk > hi:
                    starts[m] = _crossing(t0, t1, x0, xk, lo)
                    ends[m] = _crossing(t0, t1, x0, xk, hi)
                    m += 1
                elif x0 > hi and xk < lo:
                    starts[m] = _crossing(t0, t1, x0, xk, hi)
                    ends[m] = _crossing(t0, t1, x0, xk, lo)
                    m += 1
        elif inside:
            start = t[k]
            is_open = True
    if is_open:
        starts[m] = start
        ends[m] = t[n - 1]
        m += 1
    return starts[:m], ends[:m]


def _dr_kernel(t, x, lA, la, lb, lB, max_gap, mode, max_frames, tol):  # pragma: no cover - compiled
    """(t_A, t_B, t_a, t_b, dr) of one trajectory x = log2 f0 (NaN unvoiced)."""
    nan = np.nan
    y = _octave_errors_kernel(x, mode, max_frames, tol)
    y = _bridge_kernel(t, y, max_gap)
    os_, oe = _band_intervals(t, y, lA, lB)
    if os_.shape[0] == 0:
        return nan, nan, nan, nan, nan
    is_, ie = _band_intervals(t, y, la, lb)
    # relative tolerance for "equally long" (crossings are computed in floating point)
    eps = 1e-12 * abs(t[t.shape[0] - 1] - t[0])
    best_len = -1.0
    best_inner = -1.0
    bA = nan
    bB = nan
    ba = nan
    bb = nan
    for i in range(os_.shape[0]):
        length = oe[i] - os_[i]
        inner = -1.0
        ca = nan
        cb = nan
        for j in range(is_.shape[0]):
            if is_[j] >= os_[i] - eps and ie[j] <= oe[i] + eps:
                if ie[j] - is_[j] > inner + eps:
                    inner = ie[j] - is_[j]
                    ca = is_[j]
                    cb = ie[j]
        if length > best_len + eps or (abs(length - best_len) <= eps and inner > best_inner + eps):
            best_len = length
            best_inner = inner
            bA = os_[i]
            bB = oe[i]
            ba = ca
            bb = cb
    if best_len <= 0.0:
        return bA, bB, ba, bb, nan
    if best_inner < 0.0:
        return bA, bB, nan, nan, 0.0
    return bA, bB, ba, bb, min(1.0, max(0.0, (bb - ba) / best_len))


def _dr_batch_kernel(t, x, lA, la, lb, lB, max_gap, mode, max_frames, tol):  # pragma: no cover - compiled
    m = x.shape[0]
    out = np.empty((m, 5))
    for i in range(m):
        r = _dr_kernel(t[i], x[i], lA, la, lb, lB, max_gap, mode, max_frames, tol)
        for k in range(5):
            out[i, k] = r[k]
    return out


# Compiled here rather than by decorators, so that mutation testing reaches the kernels'
# Python source (mutmut leaves decorated functions alone and runs them with
# NUMBA_DISABLE_JIT=1; docs/development.md). Each kernel calls the others by their global
# names, which are bound to the compiled dispatchers by the time the first call compiles.
_octave_errors_kernel = numba.njit(cache=True)(_octave_errors_kernel)
_bridge_kernel = numba.njit(cache=True)(_bridge_kernel)
_crossing = numba.njit(cache=True)(_crossing)
_band_intervals = numba.njit(cache=True)(_band_intervals)
_dr_kernel = numba.njit(cache=True)(_dr_kernel)
_dr_batch_kernel = numba.njit(cache=True)(_dr_batch_kernel)


# --------------------------------------------------------------------------- public API


def _log2_f0(f0_hz: np.ndarray) -> np.ndarray:
    f = np.asarray(f0_hz, dtype=np.float64)
    with np.errstate(divide="ignore", invalid="ignore"):
        x = np.log2(f)
    x[~np.isfinite(x)] = np.nan  # zero, negative, NaN and inf f0 = unvoiced
    return x


def _check_time(t: np.ndarray, n: int) -> np.ndarray:
    t = np.ascontiguousarray(t, dtype=np.float64)
    if t.shape[-1] != n:
        raise ValueError(f"time_s has {t.shape[-1]} frames but f0_hz has {n}")
    if not np.all(np.isfinite(t)):
        raise ValueError("time_s must be finite")
    if t.shape[-1] > 1 and not np.all(np.diff(t, axis=-1) > 0):
        raise ValueError("time_s must be strictly increasing")
    return t


def duration_ratio(time_s, f0_hz, f_low_hz: float = F_LOW_HZ, gamma: float = GAMMA, **treatment) -> DurationRatio:
    """Duration Ratio of one glide (paper, Eq. "gpi").

    Parameters
    ----------
    time_s : array_like, shape (n,)
        Frame times (s), strictly increasing; any origin and unit of scaling.
    f0_hz : array_like, shape (n,)
        f0 of each frame (Hz); NaN (or <= 0) marks an unvoiced frame.
    f_low_hz, gamma : float
        Define the critical frequencies (:func:`critical_frequencies`).
    **treatment
        ``max_gap_s`` (s), ``octave_errors`` (``drop``/``fix``/``keep``),
        ``octave_max_frames``, ``octave_tolerance_cents``: see the module docstring;
        defaults in :data:`DEFAULT_TREATMENT`.

    Returns
    -------
    DurationRatio
        ``t_A, t_B, t_a, t_b`` (s on the axis of ``time_s``) and ``dr``.
    """
    x = np.ascontiguousarray(_log2_f0(f0_hz))
    if x.ndim != 1:
        raise ValueError(f"f0_hz must be one-dimensional, got shape {x.shape}; use duration_ratio_batch")
    t = _check_time(time_s, x.shape[0])
    lA, la, lb, lB = np.log2(critical_frequencies(f_low_hz, gamma))
    r = _dr_kernel(t, x, lA, la, lb, lB, *_treatment_args(treatment))
    return DurationRatio(*(float(v) for v in r))


def duration_ratio_batch(time_s, f0_hz, f_low_hz: float = F_LOW_HZ, gamma: float = GAMMA, **treatment) -> DurationRatio:
    """Duration Ratio of many glides at once (same rules as :func:`duration_ratio`).

    Parameters
    ----------
    time_s : array_like, shape (n,) or (m, n)
        Frame times (s), shared by all glides or one row per glide.
    f0_hz : array_like, shape (m, n)
        One glide per row (Hz; NaN unvoiced). Pad shorter glides with NaN.

    Returns
    -------
    DurationRatio
        Whose fields are float arrays of shape (m,).
    """
    x = np.ascontiguousarray(_log2_f0(f0_hz))
    if x.ndim != 2:
        raise ValueError(f"f0_hz must be two-dimensional (glides x frames), got shape {x.shape}")
    t = np.asarray(time_s, dtype=np.float64)
    if t.ndim == 1:
        t = np.broadcast_to(t, x.shape)
    t = _check_time(t, x.shape[1])
    if t.shape != x.shape:
        raise ValueError(f"time_s shape {t.shape} does not match f0_hz shape {x.shape}")
    lA, la, lb, lB = np.log2(critical_frequencies(f_low_hz, gamma))
    out = _dr_batch_kernel(np.ascontiguousarray(t), x, lA, la, lb, lB, *_treatment_args(treatment))
    return DurationRatio(*(out[:, k].copy() for k in range(5)))


def treat_f0(time_s, f0_hz, **treatment) -> np.ndarray:
    """The f0 track as :func:`duration_ratio` sees it (octave errors treated, short gaps bridged).

    Parameters
    ----------
    time_s, f0_hz : array_like, shape (n,)
        Frame times (s) and f0 (Hz; NaN unvoiced).

    Returns
    -------
    numpy.ndarray
        f0 in Hz, NaN where still unvoiced.
    """
    x = np.ascontiguousarray(_log2_f0(f0_hz))
    t = _check_time(time_s, x.shape[0])
    max_gap, mode, n_oct, tol = _treatment_args(treatment)
    y = _bridge_kernel(t, _octave_errors_kernel(x, mode, n_oct, tol), max_gap)
    return np.exp2(y)


def octave_error_frames(f0_hz, **treatment) -> np.ndarray:
    """Boolean mask of the frames taken for octave errors (``octave_errors`` must not be ``keep``)."""
    x = np.ascontiguousarray(_log2_f0(f0_hz))
    _, mode, n_oct, tol = _treatment_args(treatment)
    y = _octave_errors_kernel(x, 1 if mode == 0 else mode, n_oct, tol)
    return ~np.isnan(x) & ((np.isnan(y)) | (y != x))


def band_edges(f_low_hz: float = F_LOW_HZ, gamma: float = GAMMA, n_bands: int = 10) -> np.ndarray:
    """Edges (Hz) of the ``n_bands`` log-equal fullness bands between ``f_A`` and ``f_B``."""
    f_A, _, _, f_B = critical_frequencies(f_low_hz, gamma)
    return np.geomspace(f_A, f_B, int(n_bands) + 1)


def band_occupancy(f0_hz, f_low_hz: float = F_LOW_HZ, gamma: float = GAMMA, n_bands: int = 10) -> np.ndarray:
    """Which fullness bands hold an f0 value.

    Parameters
    ----------
    f0_hz : array_like, shape (..., n)
        f0 values (Hz; NaN ignored).

    Returns
    -------
    numpy.ndarray of bool, shape (..., n_bands)
    """
    if int(n_bands) < 1:
        raise ValueError(f"n_bands must be >= 1, got {n_bands}")
    f = np.asarray(f0_hz, dtype=np.float64)
    edges = band_edges(f_low_hz, gamma, n_bands)
    with np.errstate(invalid="ignore"):
        valid = np.isfinite(f) & (f >= edges[0]) & (f <= edges[-1])
    idx = np.clip(np.searchsorted(edges, np.where(valid, f, edges[0]), side="right") - 1, 0, int(n_bands) - 1)
    idx = np.where(valid, idx, -1)
    return np.stack([(idx == j).any(axis=-1) for j in range(int(n_bands))], axis=-1)


def is_full(f0_hz, f_low_hz: float = F_LOW_HZ, gamma: float = GAMMA, n_bands: int = 10):
    """Whether a glide is full: each of ``n_bands`` log-equal bands of ``[f_A, f_B]`` holds an f0 value.

    Parameters
    ----------
    f0_hz : array_like, shape (n,) or (m, n)
        f0 of the frames of one glide (or one glide per row), Hz; NaN ignored.

    Returns
    -------
    bool, or numpy.ndarray of bool of shape (m,)
    """
    full = band_occupancy(f0_hz, f_low_hz, gamma, n_bands).all(axis=-1)
    return bool(full) if np.ndim(full) == 0 else full
