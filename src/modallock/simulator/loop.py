"""The compiled time loop: folds (RK4) + flow (backward Euler) + tract (Crank–Nicolson).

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
``pressure_limit`` stops the loop; the Python wrapper raises :class:`SimulationUnstable`
naming the time and the state.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from .folds import rk4_step
from .flow import flow_velocity
from .tract import modal_step

#: Columns of the per-step output array.
OUT_COLUMNS = ("opening_m", "flow_velocity_m_s", "lip_pressure_pa", "counter_pressure_pa", "beta_kg_s", "amplitude_m")
STATUS_OK, STATUS_NONFINITE, STATUS_OPENING, STATUS_PRESSURE = 0, 1, 2, 3


@njit(cache=True)
def run_loop(x, v, y, pi0, p_steps, feedback, dt, rho, mi, kk, g, h0, inertance, c_g, p_sub,
             aero_coef, moment_area, k_hertz, modal, ctrl, opening_limit, pressure_limit, out):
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
        rk4_step(x, p0, 0.5 * (p0 + p1), p1, beta, v, p_c, dt, mi, kk,
                 g, h0, inertance, c_g, p_sub, aero_coef, moment_area, k_hertz)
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
            return STATUS_NONFINITE, n, v, beta_i
        if abs(d1) > opening_limit or abs(d2) > opening_limit + h0:
            return STATUS_OPENING, n, v, beta_i
        if abs(rho * pi0) > pressure_limit:
            return STATUS_PRESSURE, n, v, beta_i
    return STATUS_OK, n_steps, v, beta_i


def _flush_stale_cache() -> None:
    """Drop the cached machine code of :func:`run_loop` when a module it inlines changed.

    Numba validates a cache entry against the source file of the cached function only
    (``loop.py``), not against the kernels it calls from ``folds``, ``flow`` and
    ``tract`` (nor for the interactive source's loop, against ``interactive.py`` only); after
    an edit of those the stale code would run. A digest of all four
    sources is kept next to the cache; when it differs the cache indexes of the loop and
    of every kernel it calls are flushed, so the next call recompiles (once) and caches
    again.
    """
    import hashlib
    from pathlib import Path

    here = Path(__file__).resolve().parent
    digest = hashlib.sha256(
        b"".join((here / name).read_bytes()
                 for name in ("loop.py", "folds.py", "flow.py", "tract.py", "interactive.py"))
    ).hexdigest()[:16]
    from . import flow, folds, interactive, tract

    kernels = (run_loop, folds.rk4_step, folds.fold_rhs, flow.flow_velocity, flow.flow_velocity_open,
               flow.glottal_load, flow.open_load, flow.f1_shape, tract.cn_step, tract.modal_step,
               interactive.run_loop, interactive.rk4, interactive.rhs, interactive.flow_step, interactive.momentum_step,
               interactive.wedge_coefficients, interactive.modal_free, interactive.modal_step_free)
    try:
        stamp = Path(run_loop._cache.cache_path) / "run_loop.sources"
        if not stamp.is_file() or stamp.read_text() != digest:
            for kernel in kernels:  # callees too: their own entries are checked against their own file only
                kernel._cache.flush()
            stamp.parent.mkdir(parents=True, exist_ok=True)
            stamp.write_text(digest)
    except (AttributeError, OSError):  # pragma: no cover - caching unavailable: compile every run
        pass


_flush_stale_cache()
