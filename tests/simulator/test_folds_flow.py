"""Vocal folds and glottal flow: matrices, free oscillation, force limits, load continuity."""

from __future__ import annotations

import numpy as np
import pytest

from modallock.simulator.flow import (
    CLOSURE_FLOOR_M,
    SERIES_THRESHOLD,
    aero_forces,
    f1_shape,
    flow_velocity,
    glottal_load,
)
from modallock.simulator.folds import rk4_step
from modallock.simulator.model import female_parameters


def test_female_totals_follow_the_papers_scaling(config):
    fp = female_parameters(config["simulator"]["folds"])
    # "Model parameters": 0.48 g and 193 N/m (male) -> lambda^alpha, lambda^(alpha-2)
    assert fp.masses_kg.sum() * 1e3 == pytest.approx(0.48 * 0.55**2.3, rel=1e-12)
    assert fp.masses_kg.sum() * 1e3 == pytest.approx(0.12, abs=0.002)
    assert fp.springs_n_m.sum() == pytest.approx(161.3, abs=0.05)
    # both eigenfrequencies of a fold at P = 1 near the nominal female 187 Hz
    assert np.all(np.abs(fp.eigenfrequencies_hz(1.0) - 187.0) < 10.0)


def test_folds_without_flow_oscillate_at_their_eigenfrequency(config):
    fp = female_parameters(config["simulator"]["folds"])
    mi, kk = np.linalg.inv(fp.mass), fp.stiffness
    p = 4.0
    w2, vecs = np.linalg.eig(np.linalg.solve(fp.mass, p * kk))
    for mode in range(2):
        f_expected = np.sqrt(w2[mode].real) / (2 * np.pi)
        shape = vecs[:, mode].real * 1e-4
        # fold 1 displaced in the mode, fold 2 mirrored; no flow (p_sub = 0), no contact
        x = np.array([-shape[0], -shape[1], shape[0], shape[1], 0, 0, 0, 0], float)
        dt = 2e-5
        n = 20000
        w = np.empty(n)
        for i in range(n):
            rk4_step(x, p, p, p, 0.0, 0.0, 0.0, dt, mi, kk, 5e-3, 5e-3, 1.0, 1e-9, 0.0, 0.0, 0.0, 0.0)
            w[i] = x[2]
        zc = np.flatnonzero((w[:-1] < 0) & (w[1:] >= 0))
        tz = (zc + w[zc] / (w[zc] - w[zc + 1])) * dt
        f_measured = (len(tz) - 1) / (tz[-1] - tz[0])
        assert f_measured == pytest.approx(f_expected, rel=1e-4)
        # undamped, energy-conserving to RK4 accuracy: the amplitude stays
        assert np.max(np.abs(w[-2000:])) == pytest.approx(abs(shape[0]), rel=1e-3)


def test_f1_shape_series_joins_closed_form():
    for e in (SERIES_THRESHOLD * (1 - 1e-9), SERIES_THRESHOLD * (1 + 1e-9)):
        for sign in (1, -1):
            r = 1 + sign * e
            closed = -1 / (r - 1) + np.log(r) / (r - 1) ** 2
            assert f1_shape(r) == pytest.approx(closed, rel=1e-12, abs=1e-13)
    assert f1_shape(1.0) == -0.5  # parallel walls: half of the load at each end


def test_aero_forces_finite_and_continuous_across_parallel_walls():
    d1 = 1e-3
    d2 = d1 * (1 + np.array([-1e-6, -1e-9, 0.0, 1e-9, 1e-6]))
    fa1, fa2 = aero_forces(d1, d2, 5.0, 0.0, 1.2, 0.012, 0.005, 4e-4, 0.012)
    assert np.all(np.isfinite(fa1)) and np.all(np.isfinite(fa2))
    assert np.ptp(fa1) < 1e-5 * abs(fa1[2])
    assert np.ptp(fa2) < 1e-5 * abs(fa2[2])
    # total force = h ∫ (p − p_sub) dx = −½ρv² h L H1²/(ΔW1 ΔW2)
    fa1, fa2 = aero_forces(1e-3, 4e-3, 5.0, 0.0, 1.2, 0.012, 0.005, 4e-4, 0.012)
    assert float(fa1 + fa2) == pytest.approx(-0.5 * 1.2 * 25 * 0.012 * 0.005 * 1.6e-7 / (4e-6), rel=1e-12)


def test_load_is_continuous_across_closure():
    """The flow is taken so that the load has no jump at ΔW1 = 0 (no interpolation needed)."""
    coef, area, k_h, p_c = 0.5 * 1.2 * 0.012 * 0.005 * (4.2e-4) ** 2, 1e-6, 1e3, 300.0
    inertance, c_g, p_sub, dt = 1200 * 0.012 * 4.2e-4, 4.2e-10, 600.0, 2e-5
    v_old = 8.0  # a large velocity just before closure
    loads = []
    for eps in (1e-5, 1e-6, 1e-7):
        sides = []
        for d1 in (eps, -eps):
            v = flow_velocity(v_old, d1, 0.012, dt, inertance, c_g, p_sub)
            sides.append(np.array(glottal_load(d1, 0.012, v, p_c, coef, area, k_h)))
        loads.append(np.abs(sides[0] - sides[1]).max())
    # the jump of the load vanishes as the step across closure shrinks (like eps^1.5)
    assert loads[0] > loads[1] > loads[2]
    assert loads[2] < 1e-7
    # the closed-phase load at ΔW1 = 0 is just the counter-pressure moment
    f = glottal_load(0.0, 0.012, 0.0, p_c, coef, area, k_h)
    assert f == (pytest.approx(-area * p_c), pytest.approx(area * p_c))


def test_flow_velocity_vanishes_like_opening_cubed():
    v = [flow_velocity(8.0, d, 0.012, 2e-5, 6.0, 4.2e-10, 600.0) for d in (1e-7, 2e-7)]
    assert v[1] / v[0] == pytest.approx(8.0, rel=1e-3)
    assert flow_velocity(8.0, -1e-6, 0.012, 2e-5, 6.0, 4.2e-10, 600.0) == 0.0


def test_load_is_finite_for_vanishing_openings():
    """No 0/0 for openings down to the smallest doubles: below the floor the glottis counts as closed."""
    coef, area, k_h, p_c = 0.5 * 1.2 * 0.012 * 0.005 * (4.2e-4) ** 2, 1e-6, 1e3, 300.0
    for d1 in (1e-12, 1e-19, CLOSURE_FLOOR_M, 1e-200, 5e-324):
        v = flow_velocity(8.0, d1, 0.012, 2e-5, 6.0, 4.2e-10, 600.0)
        f = np.array(glottal_load(d1, 0.012, v, p_c, coef, area, k_h))
        assert np.all(np.isfinite(f)) and np.isfinite(v)
        assert np.abs(f + [area * p_c, -area * p_c]).max() < 1e-30  # the closed-phase load
    # the one-division closed form agrees with the textbook expression
    d1, d2, v = 3e-4, 1.2e-2, 30.0
    q = coef * v * v / d1**2
    r = d2 / d1
    f1 = -1 / (r - 1) + np.log(r) / (r - 1) ** 2
    fa1, fa2 = glottal_load(d1, d2, v, 0.0, coef, area, k_h)
    assert fa1 == pytest.approx(q * f1, rel=1e-12)
    assert fa2 == pytest.approx(q * (-1 / r - f1), rel=1e-12)
