"""Running the simulator in control intervals with its state carried over.

:meth:`modallock.simulator.model.VowelModel.simulate` can continue from a previous
run's ``final_state``, but each call rebuilds the tract state from its modal coordinates
and a full result; over the thousands of 5 ms intervals of a singer's session that costs
more than the physics. :class:`IntervalRunner` calls the same compiled loop
(:func:`modallock.simulator.interactive.run_loop` or :func:`modallock.simulator.loop.run_loop`)
on the model's own arrays and constants, keeping its state arrays in place between calls.

For the interactive source, β is held over each interval at the value of the source's
100 ms update from P (set at the same steps as in one uninterrupted run, so the damping
is the same); the paper variant's amplitude controller carries its integral part β_I
from one interval to the next but restarts its envelope window at each interval.
"""

from __future__ import annotations

import numpy as np

from ..simulator import interactive, loop
from ..simulator.model import SimulationUnstable, VowelModel


class IntervalRunner:
    """Advance ``model`` one control interval at a time (see the module docstring).

    Parameters
    ----------
    model : VowelModel
    n_steps : int
        Simulator steps per interval.
    counter_pressure : bool
        The tract's pressure acts on the folds (``p_c = ρΨ_t(0)``) or not (``p_c = 0``).
    """

    def __init__(self, model: VowelModel, n_steps: int, counter_pressure: bool = True):
        self.model = model
        self.n = int(n_steps)
        self.feedback = bool(counter_pressure)
        self.out = np.zeros((self.n, len(loop.OUT_COLUMNS)))
        self.interactive = model.source == "interactive"
        fp = model.folds
        h, length = fp.width_m, fp.length_m
        if self.interactive:
            self.n_update = int(model.damping[2])
            self.zeta_factor = float(model.damping[1])
            if self.zeta_factor > 0 and self.n_update % self.n:
                raise ValueError(f"simulator.damping.update_s ({self.n_update} steps) must be a whole number of "
                                 f"insilico.control_interval_s ({self.n} steps)")
            self._args = (model.dt, model.rho, model.mass_inverse, fp.stiffness, fp.g_m, fp.h0_m,
                          6.0 * model.viscosity * length / h, model.rho * length / h,
                          0.5 * model.kinetic_coefficient * model.rho / h**2, 1.0 / (h * fp.h1_m), model.p_sub,
                          0.5 * model.rho * h * length * fp.h1_m**2, fp.moment_area_m2, fp.k_hertz, model.modal.table)
        else:
            self.ctrl = model.controller.as_array(model.dt)
            self._args = (model.dt, model.rho, model.mass_inverse, fp.stiffness, fp.g_m, fp.h0_m,
                          model.c_iner * fp.width_m * fp.h1_m, model.c_g, model.p_sub,
                          0.5 * model.rho * fp.width_m * fp.length_m * fp.h1_m**2, fp.moment_area_m2, fp.k_hertz,
                          model.modal.table)

    def start(self, p_steps: np.ndarray) -> None:
        """The pre-roll: ``model.simulate(p_steps)``; its end state is kept."""
        res = self.model.simulate(np.asarray(p_steps, float), feedback=self.feedback)
        st = res.final_state
        self.x = st["x"].copy()
        self.y = np.ascontiguousarray(st["y"].copy())
        self.pi0 = float(st["pi"][0])
        self.flow = float(st["u"]) if self.interactive else float(st["v"])
        self.beta_i = float(st["beta_i"])
        self.step_count = len(p_steps) - 1
        self.beta = (self.zeta_factor * np.sqrt(p_steps[-1 - (self.step_count % self.n_update)])
                     if self.interactive and self.zeta_factor > 0 else None)
        self.opening_tail = res.opening_m

    def advance(self, p_steps: np.ndarray) -> np.ndarray:
        """Advance one interval with P at its ``n + 1`` time levels; return ``out`` (n x 6:
        opening ΔW1, v_o, lip pressure, counter pressure, β, ΔW2 or the amplitude)."""
        m = self.model
        p_steps = np.ascontiguousarray(p_steps, float)
        if self.interactive:
            if self.zeta_factor > 0:
                if self.step_count % self.n_update == 0:
                    self.beta = self.zeta_factor * np.sqrt(p_steps[0])
                damping = np.array([self.beta, 0.0, 1.0])
            else:
                damping = m.damping
            status, step, self.flow = interactive.run_loop(
                self.x, self.flow, self.y, self.pi0, p_steps, self.feedback, *self._args, damping, m.opening_limit,
                m.pressure_limit, self.out)
        else:
            self.ctrl[1] = self.beta_i
            status, step, self.flow, self.beta_i = loop.run_loop(
                self.x, self.flow, self.y, self.pi0, p_steps, self.feedback, *self._args, self.ctrl, m.opening_limit,
                m.pressure_limit, self.out)
        if status != loop.STATUS_OK:
            try:
                m._raise_unstable(status, step, self.out, p_steps, self.x)
            except SimulationUnstable as exc:
                raise SimulationUnstable(f"{exc} (at {(self.step_count + step + 1) * m.dt:.4f} s of the run)") from None
        self.pi0 = self.out[-1, 3] / m.rho
        self.step_count += self.n
        return self.out
