"""The energy-consistent interactive glottal source (``simulator.source: interactive``).

Level-1 source–tract interaction in the form of Ishizaka & Flanagan (1972, Bell Syst.
Tech. J. 51:1233) and Titze (2008, JASA 123:2733): the volume flow ``U`` through the
glottis is driven by the *transglottal* pressure ``p_sub − p_c`` against the kinetic
(Bernoulli) loss, the viscous (Hagen–Poiseuille) loss and the inertance of the air in
the glottis::

    d(I(ΔW) U)/dt = p_sub − p_c − R(ΔW) U − K(ΔW) |U| U,

over the paper's wedge (gap ``H(x)`` linear from ``ΔW2`` at x = 0 to ``ΔW1`` at x = L,
channel width h):

* ``R = 12 μ ∫ dx / (h H³) = 6 μ L (ΔW1 + ΔW2) / (h ΔW1² ΔW2²)`` (Hagen–Poiseuille);
* ``I = ρ ∫ dx / (h H) = ρ L ln(ΔW2/ΔW1) / (h (ΔW2 − ΔW1))`` (series near ΔW1 = ΔW2);
* ``K = k_t ρ / (2 h² ΔW_min²)``, ``k_t`` the transglottal pressure coefficient of the
  kinetic loss at the narrowest gap (Ishizaka & Flanagan: entrance loss 0.37, no
  pressure recovery: 1.37).

The inertance term is the unsteady Bernoulli equation integrated through the wedge,
``ρ ∫ ∂v/∂t dx`` with ``v = U/(h H(x, t))``, i.e. the momentum form ``d(I U)/dt`` (see
:func:`momentum_step`): the loop carries ``I U`` from step to step.

The counter pressure enters the flow, so the glottis is a source with a finite, flow-
dependent impedance instead of a stiff volume-velocity source: the tract can take from
it only what the lungs give (minus what the glottis dissipates). The flow and the tract
are solved together at each step: Crank–Nicolson makes ``p_c(t_{n+1})`` affine in
``U(t_{n+1})`` (``p_c = ρ (Π_free + G (v_n + v_{n+1}))``, G the instantaneous input
response of the modal map), so backward Euler for U is one quadratic equation, solved in
the cancellation-free form ``U = 2c / (b + sqrt(b² + 4 K |c|))``. Inside the folds' RK4
stages the flow is the same backward-Euler value at each stage's opening with ``p_c``
held at ``p_c(t_n)`` (as the paper's variant holds it).

The aerodynamic force pair is the paper's Eq. (aeroforces) with the paper's velocity
``v_o = U/(h H1)`` (the Bernoulli pressure along the wedge, referred to ``p_sub``) and
the counter-pressure moment; the folds, the tract and the time stepping are those of the
paper's variant. β follows the damping law of ``simulator.damping`` (see
:func:`damping_array`), never the amplitude controller.

Length: one glottal source is one module, as the other sources in this folder: its
equations and its compiled time loop beside the steps the loop inlines (numba
``inline="always"``), which are the equations above in code.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from ..flow import CLOSURE_FLOOR_M, glottal_load
from ..folds import modal_damping
from ..status import STATUS_NONFINITE, STATUS_OK, STATUS_OPENING, STATUS_PRESSURE
from ..tract import SAFE_FASTMATH
from .base import GlottalSource

#: |ΔW2/ΔW1 − 1| below which the inertance uses its series.
INERTANCE_SERIES = 1e-3


@njit(cache=True, inline="always")
def wedge_coefficients(d1, d2, c_visc, c_iner, c_kin):
    """``(I, R, K)`` of the wedge for openings ``d1, d2 > 0`` (m).

    ``c_visc = 6 μ L / h`` (Pa·s·m), ``c_iner = ρ L / h`` (kg/m³·m⁻¹·m = kg/m³),
    ``c_kin = k_t ρ / (2 h²)`` (kg/m⁵).
    """
    r = d2 / d1
    e = r - 1.0
    if abs(e) < INERTANCE_SERIES:
        ln_ratio = 1.0 - e * (0.5 - e * (1.0 / 3.0 - 0.25 * e))  # ln(r)/(r − 1)
    else:
        ln_ratio = np.log(r) / e
    inertance = c_iner * ln_ratio / d1
    resistance = c_visc * (d1 + d2) / (d1 * d1 * d2 * d2)
    dmin = min(d1, d2)
    kinetic = c_kin / (dmin * dmin)
    return inertance, resistance, kinetic


@njit(cache=True, inline="always")
def momentum_step(phi_old, d1, d2, drive_pa, extra_r, inv_dt, c_visc, c_iner, c_kin):
    """Backward-Euler ``(U, I U)`` after one step of ``d(I U)/dt = drive − (R + extra_r) U − K |U| U``.

    ``phi_old = I U`` (kg/m⁴·m³/s = Pa·s) at the start of the step. The momentum form is
    the unsteady Bernoulli equation integrated through the glottis with ``v = U/(h H)``:
    ``ρ ∫ ∂v/∂t dx = d(I U)/dt = I U̇ + İ U``; the term ``İ U`` decelerates the flow while
    the gap closes (``İ > 0``), which ``I U̇`` alone leaves out. Closed glottis: ``(0, 0)``
    (the air column's momentum is lost at closure).
    """
    if d1 <= CLOSURE_FLOOR_M or d2 <= CLOSURE_FLOOR_M:
        return 0.0, 0.0
    inertance, resistance, kinetic = wedge_coefficients(d1, d2, c_visc, c_iner, c_kin)
    return backward_euler_flow(phi_old, inertance, resistance, extra_r, kinetic, drive_pa, inv_dt)


@njit(cache=True, inline="always")
def backward_euler_flow(phi_old, inertance, resistance, extra_r, kinetic, drive_pa, inv_dt):
    """``(U, I U)`` of the backward-Euler step of ``d(I U)/dt = drive − (R + extra_r) U − K |U| U``
    from the momentum ``phi_old``: one quadratic in U, in its cancellation-free form."""
    b = inertance * inv_dt + resistance + extra_r
    c = phi_old * inv_dt + drive_pa
    ac = abs(c)
    u = 2.0 * ac / (b + np.sqrt(b * b + 4.0 * kinetic * ac))
    u = u if c >= 0.0 else -u
    return u, inertance * u


@njit(cache=True, inline="always")
def flow_step(u_old, d1, d2, drive_pa, extra_r, inv_dt, c_visc, c_iner, c_kin):
    """Backward-Euler volume flow ``U`` (m³/s) after one step at the openings ``d1, d2`` (m)
    with the inertance held at its value for these openings: ``I (U − U_old)/dt = drive −
    (R + extra_r) U − K |U| U`` (:func:`momentum_step` from the momentum ``I U_old``; the
    loop uses the momentum form itself). ``drive_pa`` is the pressure that drives the flow,
    ``extra_r`` (Pa·s/m³) the tract's instantaneous resistance. Closed glottis: U = 0.
    """
    if d1 <= CLOSURE_FLOOR_M or d2 <= CLOSURE_FLOOR_M:
        return 0.0
    inertance = wedge_coefficients(d1, d2, c_visc, c_iner, c_kin)[0]
    return momentum_step(inertance * u_old, d1, d2, drive_pa, extra_r, inv_dt, c_visc, c_iner, c_kin)[0]


@njit(cache=True)
def rhs(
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
    u_old,
    drive_pa,
    p_c,
    inv_dt,
    c_visc,
    c_iner,
    c_kin,
    inv_hh1,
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
    """Right-hand side of the folds with the interactive flow (see :func:`.folds.fold_rhs`);
    ``u_old`` is the flow's momentum ``I U`` (Pa·s) at the start of the step."""
    d1 = x2 - x0 + g
    d2 = x3 - x1 + h0
    u, _ = momentum_step(u_old, d1, d2, drive_pa, 0.0, inv_dt, c_visc, c_iner, c_kin)
    f1, f2 = glottal_load(d1, d2, u * inv_hh1, p_c, aero_coef, moment_area, k_hertz)
    r0 = -f1 - beta * x4 - p * (k00 * x0 + k01 * x1)
    r1 = -f2 - beta * x5 - p * (k10 * x0 + k11 * x1)
    r2 = f1 - beta * x6 - p * (k00 * x2 + k01 * x3)
    r3 = f2 - beta * x7 - p * (k10 * x2 + k11 * x3)
    return (x4, x5, x6, x7, m00 * r0 + m01 * r1, m10 * r0 + m11 * r1, m00 * r2 + m01 * r3, m10 * r2 + m11 * r3)


@njit(cache=True)
def rk4(
    x,
    p0,
    pm,
    p1,
    beta,
    u_old,
    p_c,
    p_sub,
    dt,
    mi,
    kk,
    c_visc,
    c_iner,
    c_kin,
    inv_hh1,
    g,
    h0,
    aero_coef,
    moment_area,
    k_hertz,
):
    """One RK4 step of the folds in place (P at the start, middle and end of the step)."""
    inv_dt = 1.0 / dt
    a = (
        u_old,
        p_sub - p_c,
        p_c,
        inv_dt,
        c_visc,
        c_iner,
        c_kin,
        inv_hh1,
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
    a0, a1, a2, a3, a4, a5, a6, a7 = rhs(x0, x1, x2, x3, x4, x5, x6, x7, p0, beta, *a)
    b0, b1, b2, b3, b4, b5, b6, b7 = rhs(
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
    c0, c1, c2, c3, c4, c5, c6, c7 = rhs(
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
    e0, e1, e2, e3, e4, e5, e6, e7 = rhs(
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


@njit(cache=True, fastmath=SAFE_FASTMATH)
def modal_free(y, table):
    """``(Π(0), Π(ℓ))`` after one step with no input, and the input response of Π(0)."""
    pi0 = 0.0
    pil = 0.0
    gain0 = 0.0
    for k in range(table.shape[1]):
        a = y[2 * k]
        b = y[2 * k + 1]
        yr = table[0, k] * a - table[1, k] * b
        yi = table[0, k] * b + table[1, k] * a
        pi0 += table[4, k] * yr - table[5, k] * yi
        pil += table[6, k] * yr - table[7, k] * yi
        gain0 += table[4, k] * table[2, k] - table[5, k] * table[3, k]
    return pi0, pil, gain0


@njit(cache=True, fastmath=SAFE_FASTMATH)
def modal_step_free(y, u, table):
    """:func:`.tract.modal_step` in place, returning ``(Π(0), Π(ℓ))`` and, from the same
    pass, the free part of the next step's ``Π(0)`` (the input-free response of ``y``)."""
    pi0 = 0.0
    pil = 0.0
    free0 = 0.0
    for k in range(table.shape[1]):
        lr = table[0, k]
        li = table[1, k]
        a = y[2 * k]
        b = y[2 * k + 1]
        yr = lr * a - li * b + table[2, k] * u
        yi = lr * b + li * a + table[3, k] * u
        y[2 * k] = yr
        y[2 * k + 1] = yi
        pi0 += table[4, k] * yr - table[5, k] * yi
        pil += table[6, k] * yr - table[7, k] * yi
        free0 += table[4, k] * (lr * yr - li * yi) - table[5, k] * (lr * yi + li * yr)
    return pi0, pil, free0


@njit(cache=True)
def run_loop(
    x,
    u,
    y,
    pi0,
    step0,
    beta,
    p_steps,
    feedback,
    dt,
    rho,
    mi,
    kk,
    g,
    h0,
    c_visc,
    c_iner,
    c_kin,
    inv_hh1,
    p_sub,
    aero_coef,
    moment_area,
    k_hertz,
    modal,
    damping,
    opening_limit,
    pressure_limit,
    out,
):
    """Advance the interactive model ``len(p_steps) − 1`` steps; fill ``out`` (n_steps x 6).

    As :func:`.paper.run_loop`, with the volume flow ``u`` (m³/s) as the flow state,
    ``inv_hh1 = 1/(h H1)`` (the paper's ``v_o = U/(h H1)``, also the tract's inlet
    velocity) and ``damping = (β_const, ζ/c, n_update)`` from :func:`damping_array`: β is
    set from P at the steps ``step0 + n`` that are multiples of ``n_update`` (``step0``, the
    steps run before this call, and ``beta``, the β then, let a run continue in pieces).
    Columns of ``out``: opening ΔW1, ``v_o``, lip pressure, counter pressure, β, ΔW2.
    Returns ``(status, last step, U, β, Π(0))``.
    """
    n_steps = p_steps.shape[0] - 1
    beta_const = damping[0]
    zeta_factor = damping[1]  # β = (ζ/c) √P
    n_update = int(damping[2])
    inv_dt = 1.0 / dt
    if zeta_factor <= 0.0:
        beta = beta_const
    elif step0 % n_update == 0:
        beta = zeta_factor * np.sqrt(p_steps[0])
    free0, _, gain0 = modal_free(y, modal)  # gain0 is constant; free0 is updated in the tract pass
    d1 = x[2] - x[0] + g
    d2 = x[3] - x[1] + h0
    phi = 0.0  # the flow's momentum I U at the initial openings
    if d1 > CLOSURE_FLOOR_M and d2 > CLOSURE_FLOOR_M:
        phi = wedge_coefficients(d1, d2, c_visc, c_iner, c_kin)[0] * u
    for n in range(n_steps):
        if zeta_factor > 0.0 and (step0 + n) % n_update == 0:
            beta = zeta_factor * np.sqrt(p_steps[n])
        p_c = rho * pi0 if feedback else 0.0
        p0 = p_steps[n]
        p1 = p_steps[n + 1]
        rk4(
            x,
            p0,
            0.5 * (p0 + p1),
            p1,
            beta,
            phi,
            p_c,
            p_sub,
            dt,
            mi,
            kk,
            c_visc,
            c_iner,
            c_kin,
            inv_hh1,
            g,
            h0,
            aero_coef,
            moment_area,
            k_hertz,
        )
        d1 = x[2] - x[0] + g
        d2 = x[3] - x[1] + h0
        if feedback:
            # p_c(t_{n+1}) = ρ (free0 + gain0 (v_n + v_{n+1})), v = U/(h H1)
            drive = p_sub - rho * (free0 + gain0 * u * inv_hh1)
            extra = rho * gain0 * inv_hh1
        else:
            drive = p_sub
            extra = 0.0
        u_new, phi = momentum_step(phi, d1, d2, drive, extra, inv_dt, c_visc, c_iner, c_kin)
        v_sum = (u + u_new) * inv_hh1
        # the tract step with this input, and the free response of Π(0) for the next step
        pi0, pil, free0 = modal_step_free(y, v_sum, modal)
        u = u_new
        out[n, 0] = d1
        out[n, 1] = u * inv_hh1
        out[n, 2] = rho * pil
        out[n, 3] = rho * pi0
        out[n, 4] = beta
        out[n, 5] = d2
        if not (np.isfinite(d1) and np.isfinite(x[4]) and np.isfinite(pi0) and np.isfinite(u)):
            return STATUS_NONFINITE, n, u, beta, pi0
        if abs(d1) > opening_limit or abs(d2) > opening_limit + h0:
            return STATUS_OPENING, n, u, beta, pi0
        if abs(rho * pi0) > pressure_limit:
            return STATUS_PRESSURE, n, u, beta, pi0
    return STATUS_OK, n_steps, u, beta, pi0


def damping_array(cfg: dict, dt: float, c_max: float) -> np.ndarray:
    """``(β_const, ζ/c, n_update)`` for :func:`run_loop` from ``simulator.damping``.

    ``mode: constant``: β = ``beta_kg_s`` throughout. ``mode: damping_ratio``: β is set
    every ``update_s`` from P so that the larger modal damping ratio of the folds is
    ``damping_ratio`` (ζ = β c/√P, see :func:`..folds.modal_damping`), the paper's
    "adjusted every 100 ms", but from P only, never from the oscillation.
    """
    mode = cfg["mode"]
    if mode == "constant":
        return np.array([float(cfg["beta_kg_s"]), 0.0, 1.0])
    if mode == "damping_ratio":
        n_update = max(1, int(round(float(cfg["update_s"]) / dt)))
        return np.array([0.0, float(cfg["damping_ratio"]) / c_max, float(n_update)])
    raise ValueError(f"simulator.damping.mode must be 'constant' or 'damping_ratio', got {mode!r}")


class InteractiveSource(GlottalSource):
    """The energy-consistent level-1 source of this module over the paper's wedge folds."""

    name = "interactive"
    sees_counter_pressure = True

    @property
    def damping_ratio_by_construction(self) -> bool:
        """β from P at a configured ratio (``damping.mode: damping_ratio``) fixes ζ; a constant β does not."""
        return self.model.cfg["damping"]["mode"] == "damping_ratio"

    def __init__(self, model):
        super().__init__(model)
        m, fp = model, model.folds
        fl = m.cfg["flow"]
        self.damping = damping_array(m.cfg["damping"], m.dt, float(modal_damping(fp.mass, fp.stiffness)[1].max()))
        h, length = fp.width_m, fp.length_m
        self._before = (
            m.dt,
            m.rho,
            m.mass_inverse,
            fp.stiffness,
            fp.g_m,
            fp.h0_m,
            6.0 * float(fl["viscosity_pa_s"]) * length / h,
            m.rho * length / h,
            0.5 * float(fl["kinetic_coefficient"]) * m.rho / h**2,
            1.0 / (h * fp.h1_m),
            m.p_sub,
            0.5 * m.rho * h * length * fp.h1_m**2,
            fp.moment_area_m2,
            fp.k_hertz,
            m.modal.table,
            self.damping,
            m.opening_limit,
            m.pressure_limit,
        )

    def initial_state(self, controller=None) -> dict:
        m = self.model
        return {
            "x": m.initial_state(),
            "u": 0.0,
            "y": np.zeros(2 * m.modal.n_modes),
            "pi0": 0.0,
            "step": 0,
            "beta": 0.0,
        }

    def resume_state(self, final_state: dict, controller=None) -> dict:
        m = self.model
        y = final_state["y"].copy() if "y" in final_state else m.modal.to_modal(final_state["psi"], final_state["pi"])
        fp = m.folds
        u = float(final_state["u"]) if "u" in final_state else float(final_state["v"]) * fp.width_m * fp.h1_m
        return {
            "x": final_state["x"].copy(),
            "u": u,
            "y": np.ascontiguousarray(y),
            "pi0": float(final_state["pi"][0]),
            "step": 0,
            "beta": 0.0,
        }

    def advance(self, state, p_steps, feedback, out):
        status, step, state["u"], state["beta"], state["pi0"] = run_loop(
            state["x"],
            state["u"],
            state["y"],
            state["pi0"],
            state["step"],
            state["beta"],
            p_steps,
            bool(feedback),
            *self._before,
            out,
        )
        state["step"] += len(p_steps) - 1
        return status, step

    def final_state(self, state):
        psi, pi = self.model.modal.from_modal(state["y"])
        u = state["u"]
        return {
            "x": state["x"],
            "v": u / self.flow_area_m2,
            "u": u,
            "y": state["y"],
            "psi": psi,
            "pi": pi,
            "beta_i": 0.0,
        }

    def operating_point(self):
        return self.wedge_parts() + [damping_words(self.model.cfg["damping"])]


def damping_words(d: dict) -> str:
    """``simulator.damping`` in words (``physics.csv``'s operating point)."""
    return (
        f"damping ratio {d['damping_ratio']:g}, beta from P every {d['update_s'] * 1e3:g} ms"
        if d["mode"] == "damping_ratio"
        else f"beta {d['beta_kg_s']:g} kg/s constant"
    )
