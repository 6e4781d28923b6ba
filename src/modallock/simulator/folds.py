"""The vocal folds: two wedge-shaped elements with two degrees of freedom each.

Paper, "Glottis model", Eqs. (liikeyhtalot) and (matrices)::

    M_1 Ẅ_1 + B_1 Ẇ_1 + P K_1 W_1 = −F,     M_2 Ẅ_2 + B_2 Ẇ_2 + P K_2 W_2 = F,

``W_j = (w_j1, w_j2)`` the displacements of the superior (x = L) and inferior (x = 0)
ends of fold j, ``[ΔW1, ΔW2] = W_2 − W_1 + [g, H0]``. Masses ``m_j1`` at x = L, ``m_j2``
at x = 0, ``m_j3`` at x = L/2; springs ``k_j1, k_j2`` at x = aL, bL with
``a = (L/2 + l)/L``, ``b = (L/2 − l)/L``; dampers ``b_j1 = b_j2 = β`` at the ends.
Female values from the male ones by ``M_f = λ^α M_m``, ``K_f = λ^{α−2} K_m``
("Model parameters"). Integrated by the classical fourth-order Runge–Kutta scheme; the
flow velocity in each stage is the backward-Euler value at that stage's opening (see
:mod:`.flow`), which keeps the load continuous across ``ΔW1 = 0``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numba import njit

from .flow import flow_velocity, glottal_load


def mass_matrix(m1: float, m2: float, m3: float) -> np.ndarray:
    """Eq. (matrices): ``M_j`` (kg) from the point masses at x = L, 0, L/2 (kg)."""
    return np.array([[m1 + m3 / 4, m3 / 4], [m3 / 4, m2 + m3 / 4]])


def stiffness_matrix(k1: float, k2: float, length: float, offset: float) -> np.ndarray:
    """Eq. (matrices): ``K_j`` (N/m) at P = 1 for springs ``k1, k2`` (N/m) at ``L/2 ± l``.

    Parameters
    ----------
    length : float
        L (m).
    offset : float
        l (m), ``0 ≤ l ≤ L/2``.
    """
    a = (length / 2 + offset) / length
    b = (length / 2 - offset) / length
    return np.array([[a * a * k1 + b * b * k2, a * b * (k1 + k2)], [a * b * (k1 + k2), b * b * k1 + a * a * k2]])


@dataclass(frozen=True)
class FoldParameters:
    """Mechanical and geometric parameters of the glottis (SI units).

    Attributes
    ----------
    masses_kg : ndarray
        ``(m_1, m_2, m_3)`` of one fold (both folds are equal, as in all of the paper's
        simulations).
    springs_n_m : ndarray
        ``(k_1, k_2)`` at P = 1.
    length_m, offset_m, width_m, h0_m, h1_m, g_m : float
        L, l, h, H0, H1, g.
    k_hertz : float
        k_H (N/m^{3/2}).
    """

    masses_kg: np.ndarray
    springs_n_m: np.ndarray
    length_m: float
    offset_m: float
    width_m: float
    h0_m: float
    h1_m: float
    g_m: float
    k_hertz: float

    @property
    def mass(self) -> np.ndarray:
        return mass_matrix(*self.masses_kg)

    @property
    def stiffness(self) -> np.ndarray:
        return stiffness_matrix(*self.springs_n_m, self.length_m, self.offset_m)

    @property
    def moment_area_m2(self) -> float:
        """``H1 (H0 − H1/2) h / (4L)``: the counter-pressure moment per pascal (m²)."""
        return self.h1_m * (self.h0_m - self.h1_m / 2) * self.width_m / (4 * self.length_m)

    def eigenfrequencies_hz(self, p: float = 1.0) -> np.ndarray:
        """Undamped eigenfrequencies (Hz) of one fold at pitch parameter P (no flow)."""
        from scipy.linalg import eigh

        w2 = eigh(p * self.stiffness, self.mass, eigvals_only=True)
        return np.sqrt(w2) / (2 * np.pi)


@njit(cache=True)
def fold_rhs(x0, x1, x2, x3, x4, x5, x6, x7, p, beta, v_old, p_c, dt, mi, kk,
             g, h0, inertance, c_g, p_sub, aero_coef, moment_area, k_hertz):
    """Right-hand side of the folds' first-order system; returns the 8 derivatives.

    State ``x = (w11, w12, w21, w22, ẇ11, ẇ12, ẇ21, ẇ22)`` (m, m/s). ``mi`` is the 2x2
    inverse mass matrix, ``kk`` the stiffness at P = 1 (both folds alike). The flow
    velocity is the backward-Euler value from ``v_old`` at this state's opening.
    """
    d1 = x2 - x0 + g
    d2 = x3 - x1 + h0
    v = flow_velocity(v_old, d1, d2, dt, inertance, c_g, p_sub)
    f1, f2 = glottal_load(d1, d2, v, p_c, aero_coef, moment_area, k_hertz)
    # fold 1: M a = −F − β ẇ − P K w
    r0 = -f1 - beta * x4 - p * (kk[0, 0] * x0 + kk[0, 1] * x1)
    r1 = -f2 - beta * x5 - p * (kk[1, 0] * x0 + kk[1, 1] * x1)
    r2 = f1 - beta * x6 - p * (kk[0, 0] * x2 + kk[0, 1] * x3)
    r3 = f2 - beta * x7 - p * (kk[1, 0] * x2 + kk[1, 1] * x3)
    a0 = mi[0, 0] * r0 + mi[0, 1] * r1
    a1 = mi[1, 0] * r0 + mi[1, 1] * r1
    a2 = mi[0, 0] * r2 + mi[0, 1] * r3
    a3 = mi[1, 0] * r2 + mi[1, 1] * r3
    return x4, x5, x6, x7, a0, a1, a2, a3


@njit(cache=True)
def rk4_step(x, p0, pm, p1, beta, v_old, p_c, dt, mi, kk,
             g, h0, inertance, c_g, p_sub, aero_coef, moment_area, k_hertz):
    """One classical RK4 step of the folds in place (P at the start, middle, end of the step)."""
    a = (g, h0, inertance, c_g, p_sub, aero_coef, moment_area, k_hertz)
    k1 = fold_rhs(x[0], x[1], x[2], x[3], x[4], x[5], x[6], x[7], p0, beta, v_old, p_c, dt, mi, kk, *a)
    h = 0.5 * dt
    k2 = fold_rhs(x[0] + h * k1[0], x[1] + h * k1[1], x[2] + h * k1[2], x[3] + h * k1[3],
                  x[4] + h * k1[4], x[5] + h * k1[5], x[6] + h * k1[6], x[7] + h * k1[7],
                  pm, beta, v_old, p_c, dt, mi, kk, *a)
    k3 = fold_rhs(x[0] + h * k2[0], x[1] + h * k2[1], x[2] + h * k2[2], x[3] + h * k2[3],
                  x[4] + h * k2[4], x[5] + h * k2[5], x[6] + h * k2[6], x[7] + h * k2[7],
                  pm, beta, v_old, p_c, dt, mi, kk, *a)
    k4 = fold_rhs(x[0] + dt * k3[0], x[1] + dt * k3[1], x[2] + dt * k3[2], x[3] + dt * k3[3],
                  x[4] + dt * k3[4], x[5] + dt * k3[5], x[6] + dt * k3[6], x[7] + dt * k3[7],
                  p1, beta, v_old, p_c, dt, mi, kk, *a)
    s = dt / 6.0
    for i in range(8):
        x[i] += s * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])
