"""Ishizaka & Flanagan's two-mass folds with flow separation (``simulator.source: twomass``).

Each fold is two masses on springs (Ishizaka & Flanagan 1972, Bell Syst. Tech. J.
51:1233; SI values as restated by Steinecke & Herzel 1995, J. Acoust. Soc. Am. 97:1874):
the lower mass ``m1`` (thickness ``d1``) and the upper ``m2`` (``d2``), coupled by ``k_c``;
both folds move alike, so one fold is integrated and the glottal area of section i is
``a_i = A0 + 2 l_g x_i`` (``x_i`` the lateral displacement, ``l_g`` the glottal length)::

    (m_i/Q) ẍ_i = l_g d_i p_i − r_i ẋ_i − Q k_i x_i (1 + η_k x_i²) − Q k_c (x_i − x_j) − c_i,

with the collision force ``c_i = Q h_i δ_i (1 + η_h δ_i²)`` while ``δ_i = a_i/(2 l_g) < 0``
(the folds pass each other's midline: their own contact stiffness ``h_i = 3 k_i`` and
cubic ``η_h``) and the damping ``r_i = 2 ζ_i √(m_i k_i)`` with the open or the contact
damping ratio. The tension parameter Q scales the masses by 1/Q and the springs by Q
(Ishizaka & Flanagan's Q), so the mechanical frequencies are ∝ Q and the damping ratios
do not depend on it; Q is the loop's P, mapped to f̃0 by the source's own calibration
(:func:`..glides.calibrate` with ``p_c = 0``).

The flow (:func:`channel`) is the interactive source's momentum form
``d(I U)/dt = p_sub − p_c − R U − K |U| U`` over the two sections, solved with the tract
at each step as there (:mod:`.interactive`), by the trapezoidal rule (second order) or, as
the interactive source, backward Euler (first order; ``simulator.two_mass.flow_step``, see
:func:`stage_flow`): inertance ``I = ρ (d1/a1 + d2/a2)``, the
Hagen–Poiseuille resistance ``12 μ d_i l_g²/a_i³`` of each section upstream of the jet,
and the kinetic loss of Ishizaka & Flanagan: the entrance (vena contracta) loss
``k_e ρU²/(2a1²)`` and, the jet separating at the narrowest section, no pressure
recovery downstream of it (``ρU²/(2 a_min²)``). The pressure on each mass
(:func:`mass_pressures`) follows from that: downstream of the separation point the jet
is at ``p_c``; upstream of it the pressure rises by the Bernoulli and viscous terms
(quasi-steady, as in Steinecke & Herzel); while a section is closed the masses upstream
of the closure see ``p_sub`` and those downstream ``p_c``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numba import njit

from ..status import STATUS_NONFINITE, STATUS_OK, STATUS_OPENING, STATUS_PRESSURE
from .base import GlottalSource
from .interactive import backward_euler_flow, modal_free, modal_step_free

#: Entries of the constants array of the compiled loop (:meth:`TwoMassFolds.constants`).
CONSTANTS = (
    "m1",
    "m2",
    "k1",
    "k2",
    "kc",
    "d1",
    "d2",
    "r1_open",
    "r2_open",
    "r1_contact",
    "r2_contact",
    "eta1",
    "eta2",
    "h1",
    "h2",
    "eta_h1",
    "eta_h2",
    "a0",
    "lg",
    "rho",
    "mu",
    "k_entrance",
    "p_sub",
    "trapezoidal",
)

#: ``simulator.two_mass.flow_step`` values: the flow's integration rule (1 = trapezoidal).
FLOW_STEPS = {"backward_euler": 0.0, "trapezoidal": 1.0}


@dataclass(frozen=True)
class TwoMassFolds:
    """The two-mass folds (SI): per section i = 1 (lower), 2 (upper), both folds alike.

    ``width_m`` is the glottal length l_g (the channel width of the paper's variables, so that
    the exit velocity of ``physics.csv`` is ``U/a_min``); ``h1_m = A0/l_g``, the rest gap,
    only scales the tract's inlet velocity ``U/(l_g h1)``.
    """

    masses_kg: np.ndarray
    springs_n_m: np.ndarray
    coupling_n_m: float
    thickness_m: np.ndarray
    zeta_open: np.ndarray
    zeta_contact: np.ndarray
    spring_cubic_m2: np.ndarray
    contact_stiffness_n_m: np.ndarray
    contact_cubic_m2: np.ndarray
    rest_area_m2: float
    width_m: float

    @property
    def h1_m(self) -> float:
        return self.rest_area_m2 / self.width_m

    @property
    def mass(self) -> np.ndarray:
        """Mass matrix at Q = 1 (kg)."""
        return np.diag(self.masses_kg)

    @property
    def stiffness(self) -> np.ndarray:
        """Linear stiffness matrix at Q = 1 (N/m)."""
        k1, k2 = self.springs_n_m
        kc = self.coupling_n_m
        return np.array([[k1 + kc, -kc], [-kc, k2 + kc]])

    def damping(self, zeta: np.ndarray) -> np.ndarray:
        """``r_i = 2 ζ_i √(m_i k_i)`` (kg/s)."""
        return 2.0 * np.asarray(zeta, float) * np.sqrt(self.masses_kg * self.springs_n_m)

    def modal_damping_ratios(self) -> np.ndarray:
        """Damping ratios ``φᵀRφ / (2ω φᵀMφ)`` of the two undamped modes, open phase (any Q)."""
        from scipy.linalg import eigh

        w2, phi = eigh(self.stiffness, self.mass)
        r = np.diag(self.damping(self.zeta_open))
        return np.array(
            [phi[:, i] @ r @ phi[:, i] / (2.0 * np.sqrt(w2[i]) * (phi[:, i] @ self.mass @ phi[:, i])) for i in range(2)]
        )

    def eigenfrequencies_hz(self, q: float = 1.0) -> np.ndarray:
        """Undamped eigenfrequencies (Hz) of one fold at tension Q (no flow)."""
        from scipy.linalg import eigh

        return q * np.sqrt(eigh(self.stiffness, self.mass, eigvals_only=True)) / (2 * np.pi)

    def constants(
        self, rho: float, mu: float, k_entrance: float, p_sub: float, flow_step: str = "trapezoidal"
    ) -> np.ndarray:
        """The constants array of :func:`run_loop` (:data:`CONSTANTS`); ``flow_step`` one of
        :data:`FLOW_STEPS`."""
        if flow_step not in FLOW_STEPS:
            raise ValueError(f"simulator.two_mass.flow_step must be one of {', '.join(FLOW_STEPS)}, got {flow_step!r}")
        ro, rc = self.damping(self.zeta_open), self.damping(self.zeta_contact)
        values = (
            *self.masses_kg,
            *self.springs_n_m,
            self.coupling_n_m,
            *self.thickness_m,
            *ro,
            *rc,
            *self.spring_cubic_m2,
            *self.contact_stiffness_n_m,
            *self.contact_cubic_m2,
            self.rest_area_m2,
            self.width_m,
            rho,
            mu,
            k_entrance,
            p_sub,
            FLOW_STEPS[flow_step],
        )
        return np.array(values, float)


def two_mass_parameters(cfg: dict) -> TwoMassFolds:
    """:class:`TwoMassFolds` from ``config['simulator']['two_mass']``: Ishizaka & Flanagan's
    values at their glottal length, masses, springs and rest area scaled per unit length
    to ``glottal_length_mm`` (the frequencies, thicknesses and damping ratios unchanged)."""
    s = float(cfg["glottal_length_mm"]) / float(cfg["reference_length_mm"])
    springs = np.asarray(cfg["springs_n_m"], float) * s
    return TwoMassFolds(
        masses_kg=np.asarray(cfg["masses_g"], float) * 1e-3 * s,
        springs_n_m=springs,
        coupling_n_m=float(cfg["coupling_n_m"]) * s,
        thickness_m=np.asarray(cfg["thickness_mm"], float) * 1e-3,
        zeta_open=np.asarray(cfg["damping_ratio_open"], float),
        zeta_contact=np.asarray(cfg["damping_ratio_contact"], float),
        spring_cubic_m2=np.asarray(cfg["spring_cubic_per_cm2"], float) * 1e4,
        contact_stiffness_n_m=np.asarray(cfg["contact_stiffness_ratio"], float) * springs,
        contact_cubic_m2=np.asarray(cfg["contact_cubic_per_cm2"], float) * 1e4,
        rest_area_m2=float(cfg["rest_area_cm2"]) * 1e-4 * s,
        width_m=float(cfg["glottal_length_mm"]) * 1e-3,
    )


@njit(cache=True, inline="always")
def channel(a1, a2, cst):
    """``(I, R, K)`` of the open glottis with section areas ``a1, a2 > 0`` (m²).

    The resistance counts the sections upstream of the jet only (separated at the
    narrowest: after section 1 when ``a1 < a2``); ``K = ρ/2 (k_e/a1² + 1/a_min²)``.
    """
    rho = cst[19]
    lg2 = cst[18] * cst[18]
    r1 = 12.0 * cst[20] * cst[5] * lg2 / (a1 * a1 * a1)
    inertance = rho * (cst[5] / a1 + cst[6] / a2)
    if a1 < a2:
        return inertance, r1, 0.5 * rho * (cst[21] + 1.0) / (a1 * a1)
    r2 = 12.0 * cst[20] * cst[6] * lg2 / (a2 * a2 * a2)
    return inertance, r1 + r2, 0.5 * rho * (cst[21] / (a1 * a1) + 1.0 / (a2 * a2))


@njit(cache=True, inline="always")
def momentum_solve(phi_old, f_old, a1, a2, drive_pa, extra_r, inv_dt, cst):
    """``(U, I U)`` after a step ``1/inv_dt`` of ``d(I U)/dt = drive − (R + extra_r) U − K |U| U``
    at the areas ``a1, a2``; closed glottis: ``(0, 0)``.

    Backward Euler (as :func:`.interactive.momentum_step`) or, with ``cst[23] = 1``, the
    trapezoidal rule ``I U − Φ_old = h/2 (f_old + f(U))``, ``f_old`` the right-hand side at
    the start of the step (Pa): the same quadratic in U with ``2/h`` for ``1/h`` and
    ``drive + f_old`` for ``drive``.
    """
    if a1 <= 0.0 or a2 <= 0.0:
        return 0.0, 0.0
    inertance, resistance, kinetic = channel(a1, a2, cst)
    if cst[23] > 0.0:
        return backward_euler_flow(phi_old, inertance, resistance, extra_r, kinetic, drive_pa + f_old, 2.0 * inv_dt)
    return backward_euler_flow(phi_old, inertance, resistance, extra_r, kinetic, drive_pa, inv_dt)


@njit(cache=True, inline="always")
def flow_rate_of_change(u, a1, a2, p_sub, p_c, cst):
    """``d(I U)/dt = p_sub − p_c − R U − K |U| U`` (Pa) at the flow ``u``; 0 while closed."""
    if a1 <= 0.0 or a2 <= 0.0:
        return 0.0
    _, resistance, kinetic = channel(a1, a2, cst)
    return p_sub - p_c - resistance * u - kinetic * abs(u) * u


@njit(cache=True, inline="always")
def stage_flow(phi_old, f_old, a1, a2, drive_pa, h, inv_dt, cst):
    """The flow U at an RK4 stage a time ``h`` (s) into the step, at that stage's areas.

    Trapezoidal (``cst[23] = 1``): the momentum integrated over ``h`` from the step's start
    (``U = Φ_old/I`` at ``h = 0``), so that the stages see a flow consistent to second
    order. Backward Euler: the value after the whole step at every stage (the interactive
    source's rule).
    """
    if cst[23] > 0.0:
        if h <= 0.0:
            if a1 <= 0.0 or a2 <= 0.0:
                return 0.0
            return phi_old / channel(a1, a2, cst)[0]
        return momentum_solve(phi_old, f_old, a1, a2, drive_pa, 0.0, 1.0 / h, cst)[0]
    return momentum_solve(phi_old, 0.0, a1, a2, drive_pa, 0.0, inv_dt, cst)[0]


@njit(cache=True, inline="always")
def mass_pressures(a1, a2, u, p_c, p_sub, cst):
    """Mean pressures ``(p1, p2)`` (Pa) on the lower and upper mass (see the module docstring)."""
    if a1 <= 0.0:
        return p_sub, p_c
    if a2 <= 0.0:
        return p_sub, p_sub
    lg2 = cst[18] * cst[18]
    r1 = 12.0 * cst[20] * cst[5] * lg2 / (a1 * a1 * a1)
    if a1 < a2:  # the jet separates after the lower mass: the upper one is in the jet
        return p_c + 0.5 * r1 * u, p_c
    r2 = 12.0 * cst[20] * cst[6] * lg2 / (a2 * a2 * a2)
    kinetic = 0.5 * cst[19] * u * abs(u) * (1.0 / (a2 * a2) - 1.0 / (a1 * a1))
    return p_c + r2 * u + kinetic + 0.5 * r1 * u, p_c + 0.5 * r2 * u


@njit(cache=True, inline="always")
def mass_force(x, xo, v, q, p, i, cst):
    """Force (N) on mass ``i`` (0 lower, 1 upper) at displacement ``x`` (m), the other mass at
    ``xo``, velocity ``v`` (m/s), tension ``q`` and pressure ``p`` (Pa)."""
    lg = cst[18]
    delta = x + 0.5 * cst[17] / lg  # half the section's area over l_g: < 0 in contact
    f = lg * cst[5 + i] * p - q * (cst[2 + i] * x * (1.0 + cst[11 + i] * x * x) + cst[4] * (x - xo))
    if delta < 0.0:
        return f - q * cst[13 + i] * delta * (1.0 + cst[15 + i] * delta * delta) - cst[9 + i] * v
    return f - cst[7 + i] * v


@njit(cache=True)
def rhs(x1, x2, v1, v2, q, phi_old, f_old, p_c, h, inv_dt, cst):
    """Accelerations ``(ẍ1, ẍ2)`` with the flow of :func:`stage_flow` at these areas, a time
    ``h`` into the step, against the counter pressure ``p_c`` (Pa)."""
    a1 = cst[17] + 2.0 * cst[18] * x1
    a2 = cst[17] + 2.0 * cst[18] * x2
    p_sub = cst[22]
    u = stage_flow(phi_old, f_old, a1, a2, p_sub - p_c, h, inv_dt, cst)
    p1, p2 = mass_pressures(a1, a2, u, p_c, p_sub, cst)
    return (q * mass_force(x1, x2, v1, q, p1, 0, cst) / cst[0], q * mass_force(x2, x1, v2, q, p2, 1, cst) / cst[1])


@njit(cache=True)
def rk4(x, q0, qm, q1, phi_old, f_old, p_c0, p_c1, dt, cst):
    """One RK4 step of ``x = (x1, x2, ẋ1, ẋ2)`` in place (Q at the start, middle and end).

    The stages see the counter pressure ``p_c0`` at the start of the step and ``p_c1`` at
    its end (with the trapezoidal flow, ``p_c1`` is extrapolated from the last two steps;
    with backward Euler both are ``p_c(t_n)``, held as in the paper's variant).
    """
    inv_dt = 1.0 / dt
    h = 0.5 * dt
    p_cm = 0.5 * (p_c0 + p_c1)
    x1, x2, v1, v2 = x[0], x[1], x[2], x[3]
    a1, a2 = rhs(x1, x2, v1, v2, q0, phi_old, f_old, p_c0, 0.0, inv_dt, cst)
    b1, b2 = rhs(x1 + h * v1, x2 + h * v2, v1 + h * a1, v2 + h * a2, qm, phi_old, f_old, p_cm, h, inv_dt, cst)
    c1, c2 = rhs(
        x1 + h * (v1 + h * a1),
        x2 + h * (v2 + h * a2),
        v1 + h * b1,
        v2 + h * b2,
        qm,
        phi_old,
        f_old,
        p_cm,
        h,
        inv_dt,
        cst,
    )
    e1, e2 = rhs(
        x1 + dt * (v1 + h * b1),
        x2 + dt * (v2 + h * b2),
        v1 + dt * c1,
        v2 + dt * c2,
        q1,
        phi_old,
        f_old,
        p_c1,
        dt,
        inv_dt,
        cst,
    )
    s = dt / 6.0
    x[0] = x1 + s * (v1 + 2.0 * (v1 + h * a1) + 2.0 * (v1 + h * b1) + (v1 + dt * c1))
    x[1] = x2 + s * (v2 + 2.0 * (v2 + h * a2) + 2.0 * (v2 + h * b2) + (v2 + dt * c2))
    x[2] = v1 + s * (a1 + 2.0 * b1 + 2.0 * c1 + e1)
    x[3] = v2 + s * (a2 + 2.0 * b2 + 2.0 * c2 + e2)


@njit(cache=True)
def run_loop(x, u, y, pi0, pi0_prev, q_steps, feedback, dt, inv_area, cst, modal, opening_limit, pressure_limit, out):
    """Advance the two-mass model ``len(q_steps) − 1`` steps; fill ``out`` (n_steps x 6).

    As :func:`.interactive.run_loop` (the flow and the tract solved together; ``inv_area``
    turns the volume flow into the tract's inlet velocity). ``pi0_prev`` is Π(0) one step
    before ``pi0`` (the trapezoidal flow's stages extrapolate p_c from the two). Columns of
    ``out``: the narrowest opening ``a_min/l_g``, the inlet velocity ``U inv_area``, lip
    pressure, counter pressure, the lower mass's damping ``r1`` (kg/s) and ``a1/l_g``.
    Returns ``(status, last step, U, Π(0), Π(0) one step before)``.
    """
    n_steps = q_steps.shape[0] - 1
    rho = cst[19]
    p_sub = cst[22]
    a0 = cst[17]
    lg = cst[18]
    trapezoidal = cst[23] > 0.0
    inv_dt = 1.0 / dt
    free0, _, gain0 = modal_free(y, modal)
    a1 = a0 + 2.0 * lg * x[0]
    a2 = a0 + 2.0 * lg * x[1]
    phi = 0.0
    if a1 > 0.0 and a2 > 0.0:
        phi = channel(a1, a2, cst)[0] * u
    for n in range(n_steps):
        p_c = rho * pi0 if feedback else 0.0
        p_c_end = p_c
        f_old = 0.0
        if trapezoidal:
            if feedback:
                p_c_end = rho * (2.0 * pi0 - pi0_prev)
            f_old = flow_rate_of_change(u, a1, a2, p_sub, p_c, cst)
        q0 = q_steps[n]
        q1 = q_steps[n + 1]
        rk4(x, q0, 0.5 * (q0 + q1), q1, phi, f_old, p_c, p_c_end, dt, cst)
        a1 = a0 + 2.0 * lg * x[0]
        a2 = a0 + 2.0 * lg * x[1]
        if feedback:
            drive = p_sub - rho * (free0 + gain0 * u * inv_area)
            extra = rho * gain0 * inv_area
        else:
            drive = p_sub
            extra = 0.0
        u_new, phi = momentum_solve(phi, f_old, a1, a2, drive, extra, inv_dt, cst)
        pi0_prev = pi0
        pi0, pil, free0 = modal_step_free(y, (u + u_new) * inv_area, modal)
        u = u_new
        amin = min(a1, a2)
        out[n, 0] = amin / lg
        out[n, 1] = u * inv_area
        out[n, 2] = rho * pil
        out[n, 3] = rho * pi0
        out[n, 4] = cst[9] if a1 < 0.0 else cst[7]
        out[n, 5] = a1 / lg
        if not (np.isfinite(a1) and np.isfinite(a2) and np.isfinite(x[2]) and np.isfinite(pi0) and np.isfinite(u)):
            return STATUS_NONFINITE, n, u, pi0, pi0_prev
        if abs(a1) > opening_limit * lg or abs(a2) > opening_limit * lg:
            return STATUS_OPENING, n, u, pi0, pi0_prev
        if abs(rho * pi0) > pressure_limit:
            return STATUS_PRESSURE, n, u, pi0, pi0_prev
    return STATUS_OK, n_steps, u, pi0, pi0_prev


class TwoMassSource(GlottalSource):
    """The two-mass source of this module (``simulator.two_mass``)."""

    name = "twomass"
    sees_counter_pressure = True
    # each mass damped at its published open-phase ratio (Ishizaka & Flanagan 1972): ζ is set, not free
    damping_ratio_by_construction = True

    @classmethod
    def fold_parameters(cls, sim_cfg: dict) -> TwoMassFolds:
        return two_mass_parameters(sim_cfg["two_mass"])

    def __init__(self, model):
        super().__init__(model)
        fl = model.cfg["flow"]
        tm = model.cfg["two_mass"]
        self.constants = model.folds.constants(
            model.rho, float(fl["viscosity_pa_s"]), float(tm["entrance_loss"]), model.p_sub, tm["flow_step"]
        )
        self.zeta = float(model.folds.modal_damping_ratios().max())

    def initial_state(self, controller=None) -> dict:
        m = self.model
        d = m.initial_scale * m.cfg["initial"]["displacement_mm"] * 1e-3  # both sections opened by d
        return {
            "x": np.array([d / 2, d / 2, 0.0, 0.0]),
            "u": 0.0,
            "y": np.zeros(2 * m.modal.n_modes),
            "pi0": 0.0,
            "pi0_prev": 0.0,
        }

    def resume_state(self, final_state: dict, controller=None) -> dict:
        m = self.model
        y = final_state["y"].copy() if "y" in final_state else m.modal.to_modal(final_state["psi"], final_state["pi"])
        pi0 = float(final_state["pi"][0])
        return {
            "x": final_state["x"].copy(),
            "u": float(final_state["u"]),
            "y": np.ascontiguousarray(y),
            "pi0": pi0,
            "pi0_prev": float(final_state.get("pi0_prev", pi0)),
        }

    def advance(self, state, p_steps, feedback, out):
        m = self.model
        status, step, state["u"], state["pi0"], state["pi0_prev"] = run_loop(
            state["x"],
            state["u"],
            state["y"],
            state["pi0"],
            state["pi0_prev"],
            p_steps,
            bool(feedback),
            m.dt,
            1.0 / self.flow_area_m2,
            self.constants,
            m.modal.table,
            m.opening_limit,
            m.pressure_limit,
            out,
        )
        return status, step

    def final_state(self, state):
        psi, pi = self.model.modal.from_modal(state["y"])
        return {
            "x": state["x"],
            "u": state["u"],
            "v": state["u"] / self.flow_area_m2,
            "y": state["y"],
            "psi": psi,
            "pi": pi,
            "pi0_prev": state["pi0_prev"],
            "beta_i": 0.0,
        }

    def describe_state(self, state):
        return f"masses x1, x2 = {np.array2string(state['x'][:2] * 1e3, precision=4)} mm"

    def volume_flow(self, out):
        return out[:, 1] * self.flow_area_m2

    def damping_ratio(self, res):
        return np.full(len(res.p), self.zeta)

    def operating_point(self):
        c = self.model.cfg["two_mass"]
        fp = self.model.folds
        return [
            f"two-mass folds (Ishizaka & Flanagan 1972 per unit length) l_g {c['glottal_length_mm']:g} mm",
            f"A0 {fp.rest_area_m2 * 1e4:.4g} cm^2",
            f"zeta open {c['damping_ratio_open'][0]:g}/{c['damping_ratio_open'][1]:g}",
            f"p_sub {self.model.p_sub:g} Pa",
        ]
