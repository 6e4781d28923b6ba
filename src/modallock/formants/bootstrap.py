"""The intervals of an envelope fit's F1: the one-step cluster bootstrap.

The k-step bootstrap of Andrews (2002, Econometrica 70, 119-162) with k = 1, clusters
resampled with replacement (whole glides for the pooled fit, blocks of frames for a glide):
each resample takes one Gauss-Newton step from the full fit, with the clusters' Jacobians
and residuals at the full fit. Percentile interval of F1. The misfit a pooled fit shares
across its glides, which resampling glides cannot show: :mod:`~modallock.formants.misfit`.
"""

from __future__ import annotations

import numpy as np

from .envelope import EnvelopeFit, Rows, demean, resonance_db, source_basis


def jacobian(rows: Rows, fit: EnvelopeFit, source_degree: int, free: np.ndarray, held: bool):
    """The rows' residuals at ``fit`` and their Jacobian in the free parameters (the free
    resonances and, with all free, the smooth terms), both with the frame levels projected out
    (per-frame demeaning: by Frisch-Waugh-Lovell, the frame levels' part of the fit); with
    ``held``, also the Jacobian in the parameters held fixed. Returns ``(resid, jac, jac_held)``."""
    nf = rows.n_frames
    g, dg = resonance_db(rows.f_hz, fit.formants_hz, fit.bandwidths_hz, gradient=True)
    basis = source_basis(rows, source_degree)
    resid = demean(rows.level_db - g - basis @ fit.beta, rows.frame, nf)
    cols = [-dg[:, free]] + ([-basis] if free.all() else [])
    jac = demean(np.column_stack(cols), rows.frame, nf)
    jh = demean(np.column_stack([-dg[:, ~free], -basis]), rows.frame, nf) if held else None
    return resid, jac, jh


def _cluster_normals(rows: Rows, fit: EnvelopeFit, source_degree: int, free: np.ndarray, held: bool):
    """Per-cluster ``JᵀJ``, ``Jᵀr`` of the free parameters at ``fit`` (``J = d resid / d param``) and,
    with ``held``, ``J_freeᵀ J_held`` for the parameters held fixed (the other resonances and the
    smooth terms). Returns ``(a_c, b_c, c_c)``, ``c_c`` None without ``held``."""
    n_cl = int(rows.cluster.max()) + 1
    resid, jac, jh = jacobian(rows, fit, source_degree, free, held)
    # one matrix product per cluster over its rows (np.add.at over the rows' outer products is slow)
    order = np.argsort(rows.cluster, kind="stable")
    edges = np.searchsorted(rows.cluster[order], np.arange(n_cl + 1))
    a_c, b_c, c_c = [], [], []
    for lo, hi in zip(edges[:-1], edges[1:]):
        j = jac[order[lo:hi]]
        a_c.append(j.T @ j)
        b_c.append(j.T @ resid[order[lo:hi]])
        if held:
            c_c.append(j.T @ jh[order[lo:hi]])
    return np.array(a_c), np.array(b_c), (np.array(c_c) if held else None)


def bootstrap_steps(
    rows: Rows,
    fit: EnvelopeFit,
    source_degree: int,
    free,
    n_boot: int,
    rng: np.random.Generator,
    held_steps: np.ndarray | None = None,
) -> np.ndarray | None:
    """One-step cluster bootstrap: each resample's Gauss-Newton step from ``fit`` (Andrews 2002).

    Parameters
    ----------
    rows : Rows
        The rows the fit was made on; ``rows.cluster`` are resampled with replacement.
    fit : EnvelopeFit
    source_degree : int
    free : array-like of bool
        The parameters that were fitted; with all six free the smooth terms were fitted
        too and take their step as well.
    n_boot : int
        Resamples.
    rng : numpy.random.Generator
    held_steps : numpy.ndarray, shape (n_boot, n_held), optional
        For a fit with parameters held at another fit (a glide's F1 and B1 with the rest at
        the subject's pooled fit): that fit's own bootstrap steps of the held parameters
        (the resonances not free, in order, then the smooth terms), one row per resample.
        Resample ``b`` then steps with the held parameters moved by row ``b``: the
        interval carries the uncertainty of the fit it is conditional on.

    Returns
    -------
    numpy.ndarray, shape (n_boot, p) or None
        Steps of the free resonances (in order) and, with all free, of the smooth terms;
        None with fewer than two clusters or a singular step.
    """
    free = np.asarray(free, bool)
    n_cl = int(rows.cluster.max()) + 1 if rows.cluster.size else 0
    if n_cl < 2:
        return None
    a_c, b_c, c_c = _cluster_normals(rows, fit, source_degree, free, held_steps is not None)
    counts = rng.multinomial(n_cl, np.full(n_cl, 1.0 / n_cl), size=int(n_boot)).astype(float)
    a_b = np.einsum("bc,cij->bij", counts, a_c)
    b_b = counts @ b_c
    if held_steps is not None:  # the residual moves by J_held · (held parameters' step)
        b_b = b_b + np.einsum("bc,cij,bj->bi", counts, c_c, held_steps)
    try:
        return -np.linalg.solve(a_b, b_b[:, :, None])[:, :, 0]
    except np.linalg.LinAlgError:
        return None


def held_part(steps: np.ndarray, free: np.ndarray) -> np.ndarray:
    """Of a pooled fit's bootstrap steps (all six resonances and the smooth terms), the columns a
    fit with ``free`` holds: the resonance parameters not in ``free``, then the smooth terms."""
    free = np.asarray(free, bool)
    return np.column_stack([steps[:, :6][:, ~free], steps[:, 6:]])


def percentile_f1(fit: EnvelopeFit, steps: np.ndarray | None, free, level: float) -> tuple[float, float]:
    """Percentile interval (Hz) of F1 over the bootstrap ``steps`` (NaN, NaN without steps or F1 free)."""
    if steps is None or not np.asarray(free, bool)[0]:
        return np.nan, np.nan
    alpha = 0.5 * (1.0 - float(level))
    lo, hi = np.quantile(fit.formants_hz[0] + steps[:, 0], [alpha, 1.0 - alpha])
    return float(lo), float(hi)


def bootstrap_f1(
    rows: Rows, fit: EnvelopeFit, source_degree: int, free, n_boot: int, level: float, rng: np.random.Generator
) -> tuple[float, float]:
    """One-step cluster bootstrap percentile interval of F1 (Hz) (:func:`bootstrap_steps`).

    Returns
    -------
    (low, high) : tuple of float
        NaN, NaN with fewer than two clusters or a singular step.
    """
    return percentile_f1(fit, bootstrap_steps(rows, fit, source_degree, free, n_boot, rng), free, level)
