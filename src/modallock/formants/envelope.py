"""The envelope fit: F1-F3 as resonances, a smooth source term and a level per frame.

Every usable harmonic of every frame (:mod:`~modallock.formants.harmonics`) is one row::

    L_fk = a_f + S(k) + G(k·f0_f; F1, B1, F2, B2, F3, B3) + c·(k·f0_f / 1 kHz)² + e_fk   (dB)

``a_f`` is the frame's own level (absorbs level changes, shimmer and the glide's loudness
and, since log f = log k + log f0, any tilt linear in log frequency); ``S(k)`` the source
spectrum, a polynomial of degree ``source_degree`` in ``log k`` (the Rosenberg-like pulse of
a fixed shape has its spectrum on the harmonic number, not on the frequency); ``G`` the
all-pole transfer magnitude of three resonances, each ``|p|² / ((s - p)(s - p*))`` with
``p = -πB + j2πF`` (unity at 0 Hz, as in Fant 1960); ``c`` the low-frequency skirt of the
formants above F3 (Fant's higher-pole correction, quadratic in f well below F4). Least
squares in dB. The linear parameters (``a_f``, ``S``, ``c``) are projected out, exactly
(they do not depend on the resonances), so the nonlinear search is over the six F, B.
Over an octave of f0, harmonic k sweeps k·f0 over an octave: ``S`` and ``G`` separate.

Per glide, F1 and B1 are fitted with the rest held at the subject's pooled fit of the
vowel (one glide of 2 s is too little to fit the source again).

Intervals: :mod:`~modallock.formants.bootstrap` and :mod:`~modallock.formants.misfit`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

LN10 = np.log(10.0)
#: Reference frequency of the higher-pole correction term (Hz).
TILT_REF_HZ = 1000.0


@dataclass
class Rows:
    """The usable harmonics of a set of frames, one entry per harmonic.

    Attributes
    ----------
    frame : numpy.ndarray of int
        Frame index of each row (0..n_frames-1, rows of a frame contiguous).
    cluster : numpy.ndarray of int
        Bootstrap cluster of each row (0..n_clusters-1).
    k : numpy.ndarray of int
        Harmonic number.
    f_hz : numpy.ndarray
        Harmonic frequency k·f0 (Hz).
    level_db : numpy.ndarray
        Level (dB).
    """

    frame: np.ndarray
    cluster: np.ndarray
    k: np.ndarray
    f_hz: np.ndarray
    level_db: np.ndarray

    @property
    def n_frames(self) -> int:
        return int(self.frame.max()) + 1 if self.frame.size else 0

    def subset(self, mask: np.ndarray) -> Rows:
        """The rows of ``mask``, frames and clusters renumbered from 0."""
        frame = np.unique(self.frame[mask], return_inverse=True)[1]
        cluster = np.unique(self.cluster[mask], return_inverse=True)[1]
        return Rows(frame, cluster, self.k[mask], self.f_hz[mask], self.level_db[mask])


def rows_from_frames(
    levels: list[np.ndarray], f0s: list[np.ndarray], usable: list[np.ndarray], clusters: list[np.ndarray]
) -> Rows:
    """Stack the usable harmonics of several frame sets (e.g. the glides of a vowel).

    Parameters
    ----------
    levels, usable : list of numpy.ndarray, shape (n_i, K_i)
        Levels (dB) and the usable mask of each set.
    f0s : list of numpy.ndarray, shape (n_i,)
        f0 of each frame (Hz).
    clusters : list of numpy.ndarray of int, shape (n_i,)
        Bootstrap cluster of each frame (numbered across the sets by the caller).
    """
    out = {"frame": [], "cluster": [], "k": [], "f_hz": [], "level_db": []}
    base = 0
    for lev, f0, use, clu in zip(levels, f0s, usable, clusters):
        fi, ki = np.nonzero(use)
        out["frame"].append(fi + base)
        out["cluster"].append(np.asarray(clu)[fi])
        out["k"].append(ki + 1)
        out["f_hz"].append((ki + 1) * f0[fi])
        out["level_db"].append(lev[fi, ki])
        base += lev.shape[0]
    cat = {key: np.concatenate(v) if v else np.empty(0) for key, v in out.items()}
    rows = Rows(
        cat["frame"].astype(int), cat["cluster"].astype(int), cat["k"].astype(int), cat["f_hz"], cat["level_db"]
    )
    # frames without a usable harmonic drop out; renumber
    return rows.subset(np.ones(rows.k.size, bool)) if rows.k.size else rows


#: The constant factors of d(20 log10 |H|)/dF and /dB (:func:`_resonance`), as resonance_db has computed them.
_DF_DB = 2.0 * np.pi * 20.0 / LN10
_DB_DB = np.pi * 20.0 / LN10


def _resonance(w: np.ndarray, formant_hz: float, bandwidth_hz: float, level: bool = True, gradient: bool = False):
    """One resonance at the angular frequencies ``w`` (rad/s): ``|H|²`` and/or the gradient of ``20 log10 |H|``.

    Returns
    -------
    h2 : numpy.ndarray or None
        ``|H(w)|²`` (unity at 0 Hz); only with ``level``.
    d_f, d_b : numpy.ndarray or None
        ``d 20 log10 |H| / dF``, ``/ dB`` (dB/Hz); only with ``gradient``.

    The operations are those of the formula written out, in place where an array is not needed
    again: every value keeps its last bit whichever of the parts is asked for.
    """
    wn, sig = 2.0 * np.pi * formant_hz, np.pi * bandwidth_hz
    s2 = sig * sig
    p2 = s2 + wn * wn
    below, above = w - wn, w + wn
    dm = np.square(below)
    dm += s2
    dp = np.square(above)
    dp += s2
    h2 = d_f = d_b = None
    if level:
        h2 = p2 / dm
        h2 *= p2 / dp
    if gradient:
        d_f = below
        d_f /= dm
        d_f += 2.0 * wn / p2
        above /= dp
        d_f -= above
        d_f *= _DF_DB
        d_b = np.divide(1.0, dm, out=dm)
        np.subtract(2.0 / p2, d_b, out=d_b)
        d_b -= np.divide(1.0, dp, out=dp)
        d_b *= _DB_DB * sig
    return h2, d_f, d_b


def resonance_db(f_hz: np.ndarray, formants_hz, bandwidths_hz, gradient: bool = False):
    """Level of a cascade of resonances (dB, 0 dB at 0 Hz) and, with ``gradient``, its derivatives.

    Returns
    -------
    g : numpy.ndarray
        ``sum_n 20 log10 |H_n(f)|``.
    dg : numpy.ndarray, shape (len(f), 2 N)
        ``d g / d F_1, d g / d B_1, d g / d F_2, ...`` (dB/Hz); only with ``gradient``.
    """
    w = 2.0 * np.pi * np.asarray(f_hz, float)
    ratio = np.ones(w.shape)  # prod_n |H_n|², one logarithm for the cascade
    dg = np.empty(w.shape + (2 * len(formants_hz),)) if gradient else None
    for n, (F, B) in enumerate(zip(formants_hz, bandwidths_hz)):
        h2, d_f, d_b = _resonance(w, F, B, gradient=gradient)
        ratio *= h2
        if gradient:
            dg[:, 2 * n], dg[:, 2 * n + 1] = d_f, d_b
    g = 10.0 * np.log10(ratio)
    return (g, dg) if gradient else g


def source_basis(rows: Rows, source_degree: int) -> np.ndarray:
    """Columns of the smooth terms: ``(log k)^1..^d`` and ``(f / 1 kHz)²`` (the constant is in ``a_f``)."""
    lk = np.log(rows.k.astype(float))
    cols = [lk**d for d in range(1, int(source_degree) + 1)] + [(rows.f_hz / TILT_REF_HZ) ** 2]
    return np.column_stack(cols)


def _frame_segments(frame: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """First row and number of rows of each frame (the rows of a frame are contiguous)."""
    starts = np.flatnonzero(np.r_[True, frame[1:] != frame[:-1]])
    return starts, np.diff(np.r_[starts, frame.size])


def demean(values: np.ndarray, frame: np.ndarray, n_frames: int, segments: tuple | None = None) -> np.ndarray:
    """Subtract each frame's mean (the projection that removes ``a_f``); columns of a 2-D array alike.

    The rows of a frame are contiguous (:func:`rows_from_frames`), so the sums are one
    ``reduceat`` over the frames' first rows; ``segments`` (:func:`_frame_segments`) saves
    finding them again for every call on the same rows.
    """
    starts, counts = _frame_segments(frame) if segments is None else segments
    means = np.add.reduceat(values, starts, axis=0) / (counts if values.ndim == 1 else counts[:, None])
    return values - np.repeat(means, counts, axis=0)


@dataclass
class EnvelopeFit:
    """A fitted envelope.

    Attributes
    ----------
    formants_hz, bandwidths_hz : numpy.ndarray
        F1-F3 and B1-B3 (Hz), sorted by frequency.
    beta : numpy.ndarray
        The smooth terms' coefficients (:func:`source_basis`).
    rms_db : float
        RMS residual (dB).
    n_rows, n_frames : int
    ci_hz : tuple of float
        Bootstrap percentile interval of F1 (Hz), NaN if not computed.
    """

    formants_hz: np.ndarray
    bandwidths_hz: np.ndarray
    beta: np.ndarray
    rms_db: float
    n_rows: int
    n_frames: int
    ci_hz: tuple = (np.nan, np.nan)

    @property
    def f1_hz(self) -> float:
        return float(self.formants_hz[0])

    @property
    def b1_hz(self) -> float:
        return float(self.bandwidths_hz[0])

    @property
    def theta(self) -> np.ndarray:
        """``(F1, B1, F2, B2, F3, B3)`` (Hz), the parameters' order in a fit."""
        return np.column_stack([self.formants_hz, self.bandwidths_hz]).ravel()


class EnvelopeProblem:
    """The envelope model on ``rows`` with some of F1..B3 free, as normal equations.

    With ``P`` the projection that removes the linear terms (frame levels, and the smooth
    terms unless held fixed), the cost is ``|P (y - G)|² / 2``; ``P = D - Q Qᵀ`` with ``D``
    the per-frame demeaning and ``Q`` an orthonormal basis of the demeaned smooth terms,
    so only ``D`` touches the rows and ``Q`` enters through small products.

    ``P`` depends on the rows and the model only, so one problem serves every start of a
    fit (:meth:`hold`). What a search asks twice at the same point is computed once: the
    residual of the last :meth:`cost` is reused by :meth:`normal` there (an accepted
    Levenberg-Marquardt step), and a resonance whose F and B are both held has its
    ``|H|²`` computed once per :meth:`hold`.
    """

    def __init__(
        self, rows: Rows, source_degree: int, fixed_theta: np.ndarray, free: np.ndarray, fixed_beta: np.ndarray | None
    ):
        self.rows = rows
        self.nf = rows.n_frames
        self.segments = _frame_segments(rows.frame)
        self.w = 2.0 * np.pi * np.asarray(rows.f_hz, float)  # as resonance_db's
        self.free = np.asarray(free, bool)
        self.basis = demean(source_basis(rows, source_degree), rows.frame, self.nf, self.segments)
        self.y = demean(rows.level_db, rows.frame, self.nf, self.segments)
        self.fixed_beta = fixed_beta
        if fixed_beta is None:  # project the smooth terms out (they are linear)
            self.q = np.ascontiguousarray(np.linalg.qr(self.basis)[0].T)
        else:
            self.y = self.y - self.basis @ fixed_beta
            self.q = np.zeros((0, rows.k.size))
        self.theta = None
        self.hold(fixed_theta)

    def hold(self, theta: np.ndarray) -> None:
        """Hold the parameters not free at ``theta`` (F1, B1, F2, B2, F3, B3; Hz)."""
        theta = np.asarray(theta, float).copy()
        same = self.theta is not None and np.array_equal(theta[~self.free], self.theta[~self.free])
        self.theta = theta
        if same:  # what was computed with the held values stands (every start of a pooled fit)
            return
        held = ~self.free.reshape(-1, 2).any(axis=1)
        self._held_h2 = {int(n): _resonance(self.w, theta[2 * n], theta[2 * n + 1])[0] for n in np.flatnonzero(held)}
        self._last = None  # (x, z, cost) of the last cost evaluation

    def full(self, x):
        theta = self.theta.copy()
        theta[self.free] = x
        return theta

    def _z(self, x) -> np.ndarray:
        """The projected-in-``D`` residual ``y - D G`` at ``x``."""
        th = self.full(x)
        ratio = None  # prod_n |H_n|², multiplied in the order of resonance_db
        for n in range(th.size // 2):
            h2 = self._held_h2[n] if n in self._held_h2 else _resonance(self.w, th[2 * n], th[2 * n + 1])[0]
            if ratio is None:
                ratio = h2.copy()  # resonance_db's 1 · |H|², exactly
            else:
                ratio *= h2
        g = 10.0 * np.log10(ratio)
        return self.y - demean(g, self.rows.frame, self.nf, self.segments)

    def _jacobian(self, x) -> np.ndarray:
        """``d G / d x`` of the free parameters (dB/Hz), shape (rows, free), before ``D``."""
        th = self.full(x)
        cols = []
        for n in range(th.size // 2):
            if self.free[2 * n : 2 * n + 2].any():
                _, d_f, d_b = _resonance(self.w, th[2 * n], th[2 * n + 1], level=False, gradient=True)
                cols += [c for c, f in zip((d_f, d_b), self.free[2 * n : 2 * n + 2]) if f]
        return np.column_stack(cols)

    def _cached(self, x):
        """``(z, cost)`` at ``x``, from the last cost evaluation if it was there."""
        if self._last is not None and np.array_equal(self._last[0], x):
            return self._last[1], self._last[2]
        z = self._z(x)
        qz = self.q @ z
        c = 0.5 * float(z @ z - qz @ qz)
        self._last = (np.array(x, float), z, c)
        return z, c

    def cost(self, x) -> float:
        return self._cached(x)[1]

    def normal(self, x):
        """``(JᵀJ, Jᵀr, cost)`` at ``x`` for the free parameters."""
        z, c = self._cached(x)
        d = demean(self._jacobian(x), self.rows.frame, self.nf, self.segments)
        qz, qd = self.q @ z, self.q @ d
        a = d.T @ d - qd.T @ qd
        g = -(d.T @ z - qd.T @ qz)
        return a, g, c

    def beta(self, x):
        """The smooth terms' coefficients at ``x`` (least squares, given the resonances)."""
        if self.fixed_beta is not None:
            return self.fixed_beta
        return np.linalg.lstsq(self.basis, self._cached(x)[0], rcond=None)[0]


def _sorted_theta(theta: np.ndarray) -> np.ndarray:
    pairs = theta.reshape(-1, 2)
    return pairs[np.argsort(pairs[:, 0])].ravel()


def levenberg_marquardt(
    normal, cost, x0: np.ndarray, lo: np.ndarray, hi: np.ndarray, max_iter: int, tol: float = 1e-9
) -> tuple[np.ndarray, float]:
    """Minimise a least-squares cost within box bounds (Levenberg-Marquardt, steps clipped to the box).

    A few parameters and many rows: the problem hands over its normal equations (p x p),
    much cheaper than a factorisation of the rows' Jacobian.

    Parameters
    ----------
    normal : callable
        ``x -> (JᵀJ, Jᵀr, cost)``.
    cost : callable
        ``x -> cost``.

    Returns
    -------
    x, cost : numpy.ndarray, float
    """
    x = np.clip(np.asarray(x0, float), lo, hi)
    lam = 1e-3
    for _ in range(int(max_iter)):
        a, g, c = normal(x)
        diag = np.diag(a).copy()
        diag[diag <= 0] = 1.0
        improved = False
        for _ in range(12):
            x_new = np.clip(x - np.linalg.solve(a + lam * np.diag(diag), g), lo, hi)
            c_new = cost(x_new)
            if c_new < c:
                improved = True
                break
            lam *= 10.0
        if not improved:
            return x, c
        x = x_new
        lam = max(lam / 10.0, 1e-9)
        if c - c_new <= tol * c:
            return x, c_new
    return x, cost(x)


def fit_envelope(
    rows: Rows,
    starts: list,
    bounds: tuple,
    source_degree: int,
    free=None,
    fixed_beta: np.ndarray | None = None,
    max_iter: int = 50,
) -> EnvelopeFit:
    """Least-squares envelope fit from several starting points; the lowest cost wins.

    Parameters
    ----------
    rows : Rows
    starts : list of array-like
        Starting ``(F1, B1, F2, B2, F3, B3)`` (Hz); parameters not free keep these values.
    bounds : (lower, upper)
        Bounds of the six parameters (Hz).
    source_degree : int
        Degree of ``S(k)`` in ``log k``.
    free : array-like of bool, optional
        Which of the six are fitted (all by default).
    fixed_beta : numpy.ndarray, optional
        Hold the smooth terms at these coefficients (per-glide fits) instead of fitting them.

    Returns
    -------
    EnvelopeFit
    """
    free = np.ones(6, bool) if free is None else np.asarray(free, bool)
    lo, hi = (np.asarray(b, float) for b in bounds)
    best = None
    prob = EnvelopeProblem(rows, source_degree, np.asarray(starts[0], float), free, fixed_beta)  # one per fit
    for start in starts:
        prob.hold(np.asarray(start, float))
        x, cost = levenberg_marquardt(
            prob.normal, prob.cost, np.asarray(start, float)[free], lo[free], hi[free], max_iter
        )
        if best is None or cost < best[1]:
            best = (x, cost, prob.full(x))
    x, cost, theta = best
    prob.hold(theta)
    beta = prob.beta(x)
    theta = _sorted_theta(theta) if free.all() else theta
    rms = float(np.sqrt(2.0 * cost / max(rows.k.size, 1)))
    return EnvelopeFit(theta[0::2], theta[1::2], beta, rms, int(rows.k.size), rows.n_frames)


def tract_levels(rows: Rows, fit: EnvelopeFit, source_degree: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The harmonics' levels with the fit's frame levels and smooth terms removed, and the fit.

    What is left of ``L_fk`` once ``a_f``, ``S(k)`` and the skirt term are taken away is the
    resonances' ``G`` plus the residual: plotted against k·f0 it shows the tract's response
    that every harmonic of the pool sampled.

    Returns
    -------
    f_hz, tract_db, fit_db : numpy.ndarray
        Per row: frequency (Hz), level (dB, 0 dB at 0 Hz as G) and the fitted G there (dB).
    """
    g = resonance_db(rows.f_hz, fit.formants_hz, fit.bandwidths_hz)
    r = rows.level_db - source_basis(rows, source_degree) @ fit.beta
    frame_level = r - g - demean(r - g, rows.frame, rows.n_frames)  # a_f of each row's frame
    return rows.f_hz, r - frame_level, g
