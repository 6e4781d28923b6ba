"""Glottal flow: Eq. (Vout) and the aerodynamic force pair of Eq. (aeroforces).

Paper, "Flow". The flow velocity ``v_o`` (defined at the height ``H1``) obeys::

    v̇_o = (p_sub − C_g v_o / ΔW1³) / (C_iner h H1)

(Hagen–Poiseuille loss in the narrow aperture). It is stiff near closure (the time
constant ``C_iner h H1 ΔW1³ / C_g`` falls far below the time step), so it is integrated
by backward Euler, which is unconditionally stable and gives ``v_o ∝ ΔW1³ → 0`` as the
glottis closes.

Limits (no division by zero, no NaN):

* closure ``ΔW1 → 0+``: the backward-Euler velocity vanishes like ``ΔW1³``, so
  ``½ρ v_o² H1²/ΔW1² → 0`` like ``ΔW1⁴``; the load is continuous across ``ΔW1 = 0``,
  where the closed-phase Hertz force ``k_H |ΔW1|^{3/2}`` also starts from zero. For
  ``ΔW1 ≤ 0`` (or ``ΔW2 ≤ 0``) there is no flow: ``v_o = 0``.
* parallel walls ``ΔW2 → ΔW1``: with ``r = ΔW2/ΔW1`` and ``e = r − 1`` the bracket of
  ``F_A,1`` is ``f1(r) = −1/e + ln(r)/e²``, which cancels catastrophically near
  ``e = 0``; for ``|e| < 0.01`` its Taylor series ``−1/2 + e/3 − e²/4 + e³/5 − …`` (to
  ``e⁶``, error below ``1e-15``) is used. ``F_A,1 + F_A,2 = −½ρv_o² h L H1²/(ΔW1 ΔW2)``
  exactly, so ``f2 = −1/r − f1``.
* vanishing openings: an opening below :data:`CLOSURE_FLOOR_M` (1e-20 m, ten orders
  of magnitude below an atom) counts as closed (``v_o = 0``, load continuous: the open
  load there is ~``ΔW1⁴`` ≈ 1e-80 of its typical value). This keeps every product and
  quotient of the openings in floating-point range, so the load cannot become 0/0.

For speed the open-phase load is evaluated with two independent divisions (they run
side by side) and one log: with ``D = ΔW2 − ΔW1`` and ``t = 1/(ΔW1 ΔW2 D)``,
``q f1 = ½ρ v² h L H1² (−ΔW2 t + ln(r) (ΔW1 ΔW2 t)²)`` and
``q f2 = −½ρ v² h L H1² D t − q f1``; the same quantities as above, rearranged (they
differ by rounding only).
"""

from __future__ import annotations

import numpy as np
from numba import njit

#: |r − 1| below which the series of f1 replaces the closed form.
SERIES_THRESHOLD = 1e-2
#: Openings (m) below this count as closed (see the module docstring).
CLOSURE_FLOOR_M = 1e-20


@njit(cache=True, inline="always")
def f1_shape(r):
    """Dimensionless bracket of F_A,1: ``−1/(r−1) + ln(r)/(r−1)²`` for ``r = ΔW2/ΔW1 > 0``."""
    e = r - 1.0
    if abs(e) < SERIES_THRESHOLD:
        return -0.5 + e * (1.0 / 3.0 + e * (-0.25 + e * (0.2 + e * (-1.0 / 6.0 + e * (1.0 / 7.0 - e * 0.125)))))
    return -1.0 / e + np.log(r) / (e * e)


@njit(cache=True, inline="always")
def flow_velocity(v_old, d1, d2, dt, inertance, c_g, p_sub):
    """Backward-Euler step of Eq. (Vout): ``v_o`` (m/s) after ``dt`` (s) at the opening ``d1``.

    Parameters
    ----------
    v_old : float
        Velocity at the start of the step (m/s).
    d1, d2 : float
        Openings ΔW1 (narrow, superior end) and ΔW2 (m).
    inertance : float
        ``C_iner h H1`` (kg/m²).
    c_g : float
        Viscous loss coefficient C_g (Pa·m²·s).
    p_sub : float
        Subglottal pressure (Pa).
    """
    if d1 <= CLOSURE_FLOOR_M or d2 <= CLOSURE_FLOOR_M:
        return 0.0
    return flow_velocity_open(v_old + dt * p_sub / inertance, dt * c_g / inertance, d1)


@njit(cache=True, inline="always")
def flow_velocity_open(drive, loss, d1):
    """Backward-Euler ``v_o = drive / (1 + loss/ΔW1³)``, written ``drive ΔW1³/(ΔW1³ + loss)``.

    ``drive = v_old + dt p_sub / (C_iner h H1)`` (m/s), ``loss = dt C_g / (C_iner h H1)``
    (m³): both constant within a time step, so the loop computes them once per step.
    """
    c = d1 * d1 * d1
    return drive * c / (c + loss)


@njit(cache=True, inline="always")
def glottal_load(d1, d2, v, p_c, aero_coef, moment_area, k_hertz):
    """The load pair ``F = (F1, F2)`` (N) on the folds, open or closed phase.

    Open phase (``ΔW1 > 0``): Eq. (aeroforces), ``F_A,1 = q f1(r) − a_m p_c``,
    ``F_A,2 = q f2(r) + a_m p_c`` with ``q = ½ρ v² h L H1²/ΔW1²``. Closed phase: the Hertz
    impact force ``k_H |ΔW1|^{3/2}`` on the superior point and the same counter-pressure
    moment pair. ``a_m = H1 (H0 − H1/2) h / (4L)`` is ``moment_area`` (m²).

    Parameters
    ----------
    d1, d2 : float
        Openings ΔW1, ΔW2 (m).
    v : float
        Flow velocity v_o (m/s), 0 when closed.
    p_c : float
        Counter pressure (Pa).
    aero_coef : float
        ``½ ρ h L H1²`` (kg/m).
    moment_area : float
        ``H1 (H0 − H1/2) h / (4L)`` (m²).
    k_hertz : float
        Hertz impact coefficient k_H (N/m^{3/2}).
    """
    mp = moment_area * p_c
    if d1 > CLOSURE_FLOOR_M and d2 > CLOSURE_FLOOR_M:
        a1, a2 = open_load(d1, d2, v, aero_coef)
        return a1 - mp, a2 + mp
    if d1 < 0.0:
        return k_hertz * (-d1) * np.sqrt(-d1) - mp, mp
    return -mp, mp


@njit(cache=True, inline="always")
def open_load(d1, d2, v, aero_coef):
    """``(q f1(r), q f2(r))`` (N) of Eq. (aeroforces) for openings ``d1, d2 > 0`` (m).

    Two divisions in the closed-form branch (see the module docstring); the series of
    :func:`f1_shape` where ``|ΔW2/ΔW1 − 1| < SERIES_THRESHOLD``.
    """
    dd = d2 - d1
    c = aero_coef * v * v
    if abs(dd) < SERIES_THRESHOLD * d1:
        inv1 = 1.0 / d1
        q = c * inv1 * inv1
        f1 = f1_shape(d2 * inv1)
        return q * f1, q * (-d1 / d2 - f1)
    t = 1.0 / (d1 * d2 * dd)
    r = d2 / d1  # its own division: runs beside t's, and shortens the path to the log
    u = d1 * d2 * t  # 1/D
    qf1 = c * (-d2 * t + np.log(r) * u * u)
    return qf1, -c * dd * t - qf1


def aero_forces(d1, d2, v, p_c, rho, h, length, h1, h0):
    """Eq. (aeroforces) in the paper's variables (vectorised helper for tests and plots).

    Returns ``(F_A1, F_A2)`` (N) for openings ``d1, d2`` (m) > 0, velocity ``v`` (m/s),
    counter pressure ``p_c`` (Pa), density ``rho``, channel width ``h``, fold length
    ``length`` (= L), heights ``h1``, ``h0`` (m).
    """
    d1 = np.asarray(d1, float)
    d2 = np.asarray(d2, float)
    coef = 0.5 * rho * h * length * h1**2
    area = h1 * (h0 - h1 / 2) * h / (4 * length)
    out = np.array([glottal_load(a, b, v, p_c, coef, area, 0.0) for a, b in np.broadcast(d1, d2)])
    return out[:, 0].reshape(np.broadcast(d1, d2).shape), out[:, 1].reshape(np.broadcast(d1, d2).shape)
