"""The misfit a pooled envelope fit shares across its glides, as a variance of F1.

A model that misfits at some frequencies misfits there in every glide of the vowel: the
residuals are correlated across glides at the same k·f0, so resampling glides (the
bootstrap of :mod:`~modallock.formants.envelope`) cannot show the error it leaves in F1.
Two-way cluster-robust inference (Cameron, Gelbach & Miller 2011, J. Bus. Econ. Stat. 29,
238-249) clusters the residuals by glide and by band of frequency, from the fit's own
Jacobian and residuals.
"""

from __future__ import annotations

import numpy as np

from .bootstrap import jacobian
from .envelope import TILT_REF_HZ, EnvelopeFit, Rows


def frequency_bands(f_hz: np.ndarray, bands_per_octave: int) -> np.ndarray:
    """Band of each row's frequency k·f0: ``floor(n · log2(f / 1 kHz))``, bands of 1/n octave
    (edges at 1 kHz, the skirt term's reference frequency, and every 1/n octave from it)."""
    return np.floor(int(bands_per_octave) * np.log2(np.asarray(f_hz, float) / TILT_REF_HZ)).astype(np.int64)


def _meat(scores: np.ndarray, labels: np.ndarray) -> np.ndarray:
    """``G/(G-1) Σ_g S_g S_gᵀ`` over the ``G`` clusters of ``labels``, ``S_g`` the sum of its rows' scores."""
    uniq, inv = np.unique(labels, return_inverse=True)
    order = np.argsort(inv, kind="stable")
    sums = np.add.reduceat(scores[order], np.searchsorted(inv[order], np.arange(uniq.size)), axis=0)
    return uniq.size / (uniq.size - 1.0) * (sums.T @ sums) if uniq.size > 1 else sums.T @ sums


def misfit_variance(rows: Rows, fit: EnvelopeFit, source_degree: int, bands_per_octave: int) -> float:
    """The variance of a pooled fit's F1 (Hz²) that the misfit shared across glides adds.

    Two-way cluster-robust covariance (Cameron, Gelbach & Miller 2011, J. Bus. Econ. Stat. 29,
    238-249, eq. 2.13), by glide (``rows.cluster``) and by band of the harmonic's frequency
    (:func:`frequency_bands`): ``V = V_glide + V_band - V_glide∩band``, each the sandwich
    ``A⁻¹ M A⁻¹`` with ``A = JᵀJ`` and ``M`` the clusters' summed scores ``Jᵀr`` (with
    G/(G-1)), eigenvalues below zero clipped (their section 2.3). A model that misfits at
    some frequencies misfits there in every glide: clustering by glide alone, which the
    bootstrap does, sees none of it. What two-way clustering adds to glide clustering,
    ``max(0, V[F1] - V_glide[F1])``, is returned (NaN with fewer than two glides).

    Parameters
    ----------
    rows : Rows
        The pooled fit's rows, ``rows.cluster`` the glides.
    fit : EnvelopeFit
        The pooled fit, all six resonances and the smooth terms free.
    source_degree : int
    bands_per_octave : int
        Bands per octave of k·f0.

    Returns
    -------
    float
        Hz²; NaN with fewer than two glides.
    """
    if rows.cluster.size == 0 or int(rows.cluster.max()) < 1:
        return np.nan
    resid, jac, _ = jacobian(rows, fit, source_degree, np.ones(6, bool), False)
    scores = jac * resid[:, None]
    a_inv = np.linalg.inv(jac.T @ jac)
    band = frequency_bands(rows.f_hz, bands_per_octave)
    band = band - band.min()
    both = rows.cluster.astype(np.int64) * (int(band.max()) + 1) + band
    v_glide, v_band, v_both = (a_inv @ _meat(scores, labels) @ a_inv for labels in (rows.cluster, band, both))
    v = v_glide + v_band - v_both
    v = 0.5 * (v + v.T)
    w, u = np.linalg.eigh(v)
    if w.min() < 0:
        v = (u * np.clip(w, 0.0, None)) @ u.T
    return max(0.0, float(v[0, 0] - v_glide[0, 0]))
