"""The paper's glottal source (``source: paper``): Eq. (Vout) as written, a stiff flow source.

The compiled time loop: folds (RK4) + flow (backward Euler) + tract (Crank–Nicolson).

One step of ``dt``, from the state at ``t_n``:

1. folds: RK4 over ``[t_n, t_n + dt]`` with P at the start, middle and end of the step,
   the counter pressure ``p_c(t_n)`` (0 without feedback) and, in each stage, the
   backward-Euler flow velocity at that stage's opening;
2. flow: ``v_o(t_{n+1})`` by backward Euler at the new opening ``ΔW1(t_{n+1})``;
3. tract: Crank–Nicolson with the source ``(v_o(t_n) + v_o(t_{n+1}))/2``, run in its
   eigenbasis (:func:`.tract.modal_step`, the same map as the tridiagonal solve of
   :func:`.tract.cn_step`); then ``p_c(t_{n+1}) = ρ Ψ_t(0)`` and the lip pressure ``ρ Ψ_t(ℓ)``;
4. the β controller (see :mod:`.controls`).

A non-finite state, an opening beyond ``opening_limit`` or a pressure beyond
``pressure_limit`` stops the loop; the run raises :class:`~..status.SimulationUnstable`
naming the time and the state. :class:`PaperSource` gives the loop its arguments and state.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from ..flow import flow_velocity
from ..folds import rk4_step
from ..status import STATUS_NONFINITE, STATUS_OK, STATUS_OPENING, STATUS_PRESSURE
from ..tract import modal_step
from .base import GlottalSource


@njit(cache=True)
def run_loop(
    x,
    v,
    y,
    pi0,
    p_steps,
    feedback,
    dt,
    rho,
    mi,
    kk,
    g,
    h0,
    inertance,
    c_g,
    p_sub,
    aero_coef,
    moment_area,
    k_hertz,
    modal,
    ctrl,
    opening_limit,
    pressure_limit,
    out,
):
    """Advance the coupled model ``len(p_steps) − 1`` steps; fill ``out`` (n_steps x 6).

    Parameters
    ----------
    x : ndarray (8,)
        Fold state (m, m/s), updated in place.
    v : float
        Initial flow velocity (m/s).
    y : ndarray (2 n_modes,)
        Modal coordinates of the tract (:meth:`.tract.ModalCrankNicolson.to_modal`),
        updated in place.
    pi0 : float
        Initial Ψ_t at the glottis (m²/s²).
    p_steps : ndarray
        P at each time level ``t_0 … t_n``.
    feedback : bool
        ``False`` sets ``p_c = 0`` in the fold equations (no filter–source feedback).
    modal : ndarray (8, n_modes)
        :attr:`.tract.ModalCrankNicolson.table`.
    ctrl : ndarray (9,)
        :meth:`DampingController.as_array`.

    Returns
    -------
    status : int
        0, or the code of the failure.
    step : int
        The last step completed.
    v : float
        Final flow velocity (m/s).
    beta_i : float
        Final integral part β_I of the damping (kg/s).
    pi0 : float
        Final Ψ_t at the glottis (m²/s²).
    """
    n_steps = p_steps.shape[0] - 1
    target = ctrl[0]
    beta_i = ctrl[1]
    kp = ctrl[2]
    ki = ctrl[3]
    n_env = int(ctrl[4])
    n_blocks = int(ctrl[5])
    beta_min = ctrl[6]
    beta_max = ctrl[7]
    beta_scale = ctrl[8]
    inv_target = 1.0 / target
    beta = min(max(beta_i, beta_min), beta_max)
    dmax = -1e30
    dmin = 1e30
    amp = target
    err_sum = 0.0
    block = 0
    k_env = 0
    for n in range(n_steps):
        p_c = rho * pi0 if feedback else 0.0
        p0 = p_steps[n]
        p1 = p_steps[n + 1]
        rk4_step(
            x,
            p0,
            0.5 * (p0 + p1),
            p1,
            beta,
            v,
            p_c,
            dt,
            mi,
            kk,
            g,
            h0,
            inertance,
            c_g,
            p_sub,
            aero_coef,
            moment_area,
            k_hertz,
        )
        d1 = x[2] - x[0] + g
        d2 = x[3] - x[1] + h0
        v_new = flow_velocity(v, d1, d2, dt, inertance, c_g, p_sub)
        pi0, pil = modal_step(y, v + v_new, modal)
        v = v_new
        # β controller
        if d1 > dmax:
            dmax = d1
        if d1 < dmin:
            dmin = d1
        k_env += 1
        if k_env == n_env:
            amp = 0.5 * (dmax - dmin)
            rel = (amp - target) * inv_target
            err_sum += rel
            block += 1
            if block == n_blocks:
                beta_i = beta_i * np.exp(ki * err_sum / n_blocks)
                beta_i = min(max(beta_i, beta_min), beta_max)
                err_sum = 0.0
                block = 0
            beta = min(max(beta_i + kp * max(beta_i, beta_scale) * rel, beta_min), beta_max)
            k_env = 0
            dmax = -1e30
            dmin = 1e30
        out[n, 0] = d1
        out[n, 1] = v
        out[n, 2] = rho * pil
        out[n, 3] = rho * pi0
        out[n, 4] = beta
        out[n, 5] = amp
        if not (np.isfinite(d1) and np.isfinite(x[4]) and np.isfinite(pi0) and np.isfinite(v)):
            return STATUS_NONFINITE, n, v, beta_i, pi0
        if abs(d1) > opening_limit or abs(d2) > opening_limit + h0:
            return STATUS_OPENING, n, v, beta_i, pi0
        if abs(rho * pi0) > pressure_limit:
            return STATUS_PRESSURE, n, v, beta_i, pi0
    return STATUS_OK, n_steps, v, beta_i, pi0


class PaperSource(GlottalSource):
    """Eq. (Vout) as the paper writes it: ``C_iner h H1 v̇ = p_sub − C_g v/ΔW1³``, β by the
    amplitude controller of :mod:`..controls` (its integral part carried from one run to the
    next, its envelope window restarted at each)."""

    name = "paper"
    controlled = True

    def __init__(self, model):
        super().__init__(model)
        m, fp = model, model.folds
        self._before = (
            m.dt,
            m.rho,
            m.mass_inverse,
            fp.stiffness,
            fp.g_m,
            fp.h0_m,
            m.c_iner * fp.width_m * fp.h1_m,
            m.c_g,
            m.p_sub,
            0.5 * m.rho * fp.width_m * fp.length_m * fp.h1_m**2,
            fp.moment_area_m2,
            fp.k_hertz,
            m.modal.table,
        )

    def initial_state(self, controller=None) -> dict:
        m = self.model
        return {
            "x": m.initial_state(),
            "v": 0.0,
            "y": np.zeros(2 * m.modal.n_modes),
            "pi0": 0.0,
            "ctrl": (controller or m.controller).as_array(m.dt),
        }

    def resume_state(self, final_state: dict, controller=None) -> dict:
        m = self.model
        y = final_state["y"].copy() if "y" in final_state else m.modal.to_modal(final_state["psi"], final_state["pi"])
        ctrl = (controller or m.controller).as_array(m.dt)
        ctrl[1] = final_state["beta_i"]
        return {
            "x": final_state["x"].copy(),
            "v": float(final_state["v"]),
            "y": np.ascontiguousarray(y),
            "pi0": float(final_state["pi"][0]),
            "ctrl": ctrl,
        }

    def advance(self, state, p_steps, feedback, out):
        m = self.model
        status, step, state["v"], beta_i, state["pi0"] = run_loop(
            state["x"],
            state["v"],
            state["y"],
            state["pi0"],
            p_steps,
            bool(feedback),
            *self._before,
            state["ctrl"],
            m.opening_limit,
            m.pressure_limit,
            out,
        )
        state["ctrl"][1] = beta_i
        return status, step

    def final_state(self, state):
        psi, pi = self.model.modal.from_modal(state["y"])
        return {
            "x": state["x"],
            "v": state["v"],
            "y": state["y"],
            "psi": psi,
            "pi": pi,
            "beta_i": float(state["ctrl"][1]),
        }

    def amplitude(self, out):
        return out[:, 5]

    def operating_point(self):
        dc = self.model.cfg["damping_controller"]
        return self.wedge_parts() + [
            f"beta by the amplitude controller ({dc['envelope_s'] * 1e3:g} ms proportional, "
            f"{dc['update_s'] * 1e3:g} ms integral)"
        ]
