"""Time-varying controls of a simulation: the pitch parameter P(t) and the damping β(t).

* :class:`PitchSchedule` -- P at every time step. The paper raises or lowers P
  quadratically in time so that ``f̃0`` (the oscillation frequency with ``p_c = 0``) is
  linear in time, assuming ``f̃0 ∝ √P``. Here ``f̃0(P)`` is calibrated numerically (with
  ``p_c = 0``; contact and aerodynamic stiffening make it depart from ``√P`` at low P),
  and P(t) is the calibrated inverse of the intended ``f̃0(t)``.
* :class:`DampingController` -- ``b_ji = β`` (paper, "Model parameters"): β is adjusted
  so that the oscillation stays sustained and stable. The paper adjusts β every 100 ms;
  on its own that swings between decay and blow-up (the flow law has no kinetic loss,
  so the energy input grows faster than linear damping), so a proportional term on a
  short envelope of the glottal opening's amplitude is added::

      every envelope window (5 ms):  a = (max ΔW1 − min ΔW1)/2 over the window
                                     β = β_I + k_P max(β_I, β_s) (a − a*)/a*, clipped to [β_min, β_max]
      every update interval (100 ms): β_I ← β_I · exp(k_I · mean((a − a*)/a*)), clipped

  ``a*`` is the target amplitude and ``β_s`` a damping scale: the proportional term acts
  even when β_I has become small (a PI controller on the relative amplitude error,
  multiplicative in its integral part so that β stays positive and adapts in ratio).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class DampingController:
    """The β(t) controller (see module docstring).

    Attributes
    ----------
    target_amplitude_m : float
        a*, target amplitude of the glottal opening ΔW1 (m).
    beta_initial : float
        Initial β_I (kg/s).
    proportional_gain, integral_gain : float
        k_P, k_I (dimensionless).
    envelope_s, update_s : float
        Envelope window and integral update interval (s).
    beta_min, beta_max : float
        Clip range of β (kg/s).
    beta_scale : float
        β_s (kg/s), the change of β per unit relative amplitude error.
    """

    target_amplitude_m: float
    beta_initial: float
    proportional_gain: float
    integral_gain: float
    envelope_s: float
    update_s: float
    beta_min: float
    beta_max: float
    beta_scale: float

    @classmethod
    def from_config(cls, cfg: dict) -> DampingController:
        """From ``config['simulator']['damping_controller']``."""
        return cls(
            target_amplitude_m=cfg["target_amplitude_mm"] * 1e-3,
            beta_initial=cfg["beta_initial_kg_s"],
            proportional_gain=cfg["proportional_gain"],
            integral_gain=cfg["integral_gain"],
            envelope_s=cfg["envelope_s"],
            update_s=cfg["update_s"],
            beta_min=cfg["beta_min_kg_s"],
            beta_max=cfg["beta_max_kg_s"],
            beta_scale=cfg["beta_scale_kg_s"],
        )

    def as_array(self, dt: float) -> np.ndarray:
        """Parameters for the compiled loop: a*, β_I, k_P, k_I, n_env, n_per_update, β_min, β_max, β_s."""
        n_env = max(1, int(round(self.envelope_s / dt)))
        n_blocks = max(1, int(round(self.update_s / (n_env * dt))))
        return np.array(
            [
                self.target_amplitude_m,
                self.beta_initial,
                self.proportional_gain,
                self.integral_gain,
                float(n_env),
                float(n_blocks),
                self.beta_min,
                self.beta_max,
                self.beta_scale,
            ]
        )


@dataclass(frozen=True)
class PitchSchedule:
    """The pitch parameter P at each time step, from an intended ``f̃0(t)`` and a calibration.

    Attributes
    ----------
    calib_p, calib_f_tilde_hz : ndarray
        Calibration: P values and the measured ``f̃0`` (Hz, with ``p_c = 0``), increasing.
    """

    calib_p: np.ndarray
    calib_f_tilde_hz: np.ndarray

    def __post_init__(self):
        if np.any(np.diff(self.calib_f_tilde_hz) <= 0):
            raise ValueError(
                "f̃0(P) calibration is not increasing in P; recalibrate (results/simulation/calibration.csv)"
            )

    def p_of(self, f_tilde_hz: np.ndarray) -> np.ndarray:
        """P giving ``f̃0`` (Hz): interpolation in (log f̃0, log P) of the calibration.

        Raises
        ------
        ValueError
            If ``f_tilde_hz`` is outside the calibrated range.
        """
        f = np.asarray(f_tilde_hz, float)
        lo, hi = self.calib_f_tilde_hz[0], self.calib_f_tilde_hz[-1]
        if f.min() < lo * (1 - 1e-9) or f.max() > hi * (1 + 1e-9):
            raise ValueError(
                f"f̃0 {f.min():.1f}..{f.max():.1f} Hz is outside the calibrated range {lo:.1f}..{hi:.1f} Hz; "
                "widen simulator.calibration in config/config.yaml"
            )
        return np.exp(np.interp(np.log(f), np.log(self.calib_f_tilde_hz), np.log(self.calib_p)))

    def f_tilde_of(self, p: np.ndarray) -> np.ndarray:
        """Inverse: the calibrated ``f̃0`` (Hz) at P."""
        return np.exp(np.interp(np.log(p), np.log(self.calib_p), np.log(self.calib_f_tilde_hz)))
