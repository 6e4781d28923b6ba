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

from .flow import CLOSURE_FLOOR_M, flow_velocity_open, glottal_load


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
def fold_rhs(
    x0,
    x1,
    x2,
    x3,
    x4,
    x5,
    x6,
    x7,
    p,
    beta,
    drive,
    loss,
    p_c,
    m00,
    m01,
    m10,
    m11,
    k00,
    k01,
    k10,
    k11,
    g,
    h0,
    aero_coef,
    moment_area,
    k_hertz,
):
    """Right-hand side of the folds' first-order system; returns the 8 derivatives.

    State ``x = (w11, w12, w21, w22, ẇ11, ẇ12, ẇ21, ẇ22)`` (m, m/s). ``m..`` are the
    entries of the 2x2 inverse mass matrix, ``k..`` of the stiffness at P = 1 (both folds
    alike). The flow velocity is the backward-Euler value at this state's opening,
    from ``drive = v_old + dt p_sub/(C_iner h H1)`` and ``loss = dt C_g/(C_iner h H1)``
    (see :func:`.flow.flow_velocity_open`).
    """
    d1 = x2 - x0 + g
    d2 = x3 - x1 + h0
    if d1 > CLOSURE_FLOOR_M and d2 > CLOSURE_FLOOR_M:
        v = flow_velocity_open(drive, loss, d1)
    else:
        v = 0.0
    f1, f2 = glottal_load(d1, d2, v, p_c, aero_coef, moment_area, k_hertz)
    # fold 1: M a = −F − β ẇ − P K w
    r0 = -f1 - beta * x4 - p * (k00 * x0 + k01 * x1)
    r1 = -f2 - beta * x5 - p * (k10 * x0 + k11 * x1)
    r2 = f1 - beta * x6 - p * (k00 * x2 + k01 * x3)
    r3 = f2 - beta * x7 - p * (k10 * x2 + k11 * x3)
    a0 = m00 * r0 + m01 * r1
    a1 = m10 * r0 + m11 * r1
    a2 = m00 * r2 + m01 * r3
    a3 = m10 * r2 + m11 * r3
    return x4, x5, x6, x7, a0, a1, a2, a3


@njit(cache=True)
def rk4_step(
    x, p0, pm, p1, beta, v_old, p_c, dt, mi, kk, g, h0, inertance, c_g, p_sub, aero_coef, moment_area, k_hertz
):
    """One classical RK4 step of the folds in place (P at the start, middle, end of the step).

    ``mi`` is the 2x2 inverse mass matrix (1/kg), ``kk`` the stiffness at P = 1 (N/m),
    ``inertance = C_iner h H1`` (kg/m²); ``v_old`` the flow velocity at the start of the step.
    """
    drive = v_old + dt * p_sub / inertance
    loss = dt * c_g / inertance
    a = (
        drive,
        loss,
        p_c,
        mi[0, 0],
        mi[0, 1],
        mi[1, 0],
        mi[1, 1],
        kk[0, 0],
        kk[0, 1],
        kk[1, 0],
        kk[1, 1],
        g,
        h0,
        aero_coef,
        moment_area,
        k_hertz,
    )
    x0, x1, x2, x3, x4, x5, x6, x7 = x[0], x[1], x[2], x[3], x[4], x[5], x[6], x[7]
    h = 0.5 * dt
    a0, a1, a2, a3, a4, a5, a6, a7 = fold_rhs(x0, x1, x2, x3, x4, x5, x6, x7, p0, beta, *a)
    b0, b1, b2, b3, b4, b5, b6, b7 = fold_rhs(
        x0 + h * a0,
        x1 + h * a1,
        x2 + h * a2,
        x3 + h * a3,
        x4 + h * a4,
        x5 + h * a5,
        x6 + h * a6,
        x7 + h * a7,
        pm,
        beta,
        *a,
    )
    c0, c1, c2, c3, c4, c5, c6, c7 = fold_rhs(
        x0 + h * b0,
        x1 + h * b1,
        x2 + h * b2,
        x3 + h * b3,
        x4 + h * b4,
        x5 + h * b5,
        x6 + h * b6,
        x7 + h * b7,
        pm,
        beta,
        *a,
    )
    e0, e1, e2, e3, e4, e5, e6, e7 = fold_rhs(
        x0 + dt * c0,
        x1 + dt * c1,
        x2 + dt * c2,
        x3 + dt * c3,
        x4 + dt * c4,
        x5 + dt * c5,
        x6 + dt * c6,
        x7 + dt * c7,
        p1,
        beta,
        *a,
    )
    s = dt / 6.0
    x[0] = x0 + s * (a0 + 2.0 * b0 + 2.0 * c0 + e0)
    x[1] = x1 + s * (a1 + 2.0 * b1 + 2.0 * c1 + e1)
    x[2] = x2 + s * (a2 + 2.0 * b2 + 2.0 * c2 + e2)
    x[3] = x3 + s * (a3 + 2.0 * b3 + 2.0 * c3 + e3)
    x[4] = x4 + s * (a4 + 2.0 * b4 + 2.0 * c4 + e4)
    x[5] = x5 + s * (a5 + 2.0 * b5 + 2.0 * c5 + e5)
    x[6] = x6 + s * (a6 + 2.0 * b6 + 2.0 * c6 + e6)
    x[7] = x7 + s * (a7 + 2.0 * b7 + 2.0 * c7 + e7)


def modal_damping(mass: np.ndarray, stiffness: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``(ω_i at P = 1 (rad/s), c_i)`` with ``ζ_i = β c_i / √P`` for diagonal damping ``β I``.

    ``c_i = φ_iᵀφ_i / (2 ω_i φ_iᵀ M φ_i)`` for the undamped modes ``φ_i`` of ``(K, M)``;
    at P the modes are the same and ``ω_i`` scales as ``√P``.
    """
    from scipy.linalg import eigh

    w2, phi = eigh(stiffness, mass)
    omega = np.sqrt(w2)
    c = np.einsum("ji,ji->i", phi, phi) / (2.0 * omega * np.einsum("ji,jk,ki->i", phi, mass, phi))
    return omega, c


def damping_ratio(beta: np.ndarray, p: np.ndarray, mass: np.ndarray, stiffness: np.ndarray) -> np.ndarray:
    """The larger modal damping ratio of the folds at each sample of ``β`` (kg/s) and P."""
    _, c = modal_damping(mass, stiffness)
    return np.asarray(beta, float) * c.max() / np.sqrt(np.asarray(p, float))


def female_parameters(fcfg: dict) -> FoldParameters:
    """Fold parameters from ``config['simulator']['folds']``: the male totals split by the
    configured fractions, scaled by ``M_f = λ^α M_m``, ``K_f = λ^{α−2} K_m``."""
    lam, alpha = fcfg["scale_lambda"], fcfg["scale_alpha"]
    mass_frac = np.asarray(fcfg["mass_fractions"], float)
    spring_frac = np.asarray(fcfg["spring_fractions"], float)
    for name, frac in (("mass_fractions", mass_frac), ("spring_fractions", spring_frac)):
        if abs(frac.sum() - 1.0) > 1e-9:
            raise ValueError(f"simulator.folds.{name} must sum to 1, got {frac.sum():.6f}")
    m_male = fcfg["male_total_mass_g"] * 1e-3 * mass_frac
    k_male = fcfg["male_spring_sum_n_m"] * spring_frac
    return FoldParameters(
        masses_kg=lam**alpha * m_male,
        springs_n_m=lam ** (alpha - 2) * k_male,
        length_m=float(fcfg["length_mm"]) * 1e-3,
        offset_m=float(fcfg["spring_offset_mm"]) * 1e-3,
        width_m=float(fcfg["width_mm"]) * 1e-3,
        h0_m=float(fcfg["h0_mm"]) * 1e-3,
        h1_m=float(fcfg["h1_mm"]) * 1e-3,
        g_m=float(fcfg["rest_opening_mm"]) * 1e-3,
        k_hertz=float(fcfg["hertz_n_m1_5"]),
    )
