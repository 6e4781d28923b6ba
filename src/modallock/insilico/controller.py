"""The virtual singer's auditory pitch controller: feed-forward plus delayed auditory feedback.

The singer sets the fold tension P(t) from her intended pitch ``f_int(t)`` (Hz) through the
calibrated inverse of ``f̃0(P)`` (the fold frequency without the counter pressure,
:class:`~modallock.simulator.controls.PitchSchedule`), with the target raised or lowered
by an integral correction ``c(t)`` (cents) that she builds from what she hears::

    P(t)   = f̃0⁻¹( f_int(t) · 2^(c(t)/1200) )                          (feed-forward + correction)
    e(t)   = 1200 log2( f_int(t − τ) / f_heard(t − τ) )    [cents]      (the error she hears, τ late)
    dc/dt  = g · e(t)                                      [cents/s]    (integral feedback, gain g in 1/s)
    c      clipped to ± c_max (the singer does not correct without bound)

``f_heard`` is the simulator's cycle-by-cycle f0 (the folds' oscillation as she hears it);
where she hears no voice (no oscillation), ``e = 0`` and ``c`` is held. The intention is
compared at the time the heard sound was made, ``t − τ`` (what she meant then with what
came out then: a perturbation of her voice at ``t0`` starts moving ``c`` at ``t0 + τ``).
τ = 0.12 s: pitch-shift reflex latencies of 0.1–0.2 s (Burnett et al. 1998, JASA 103:3153).

Discretisation: ``c`` is updated every control interval ``Δ`` (a multiple of the
simulator's step; τ a multiple of ``Δ``) by the forward-Euler sum
``c_{k+1} = clip(c_k + g Δ e_k)`` and held over the next interval, while the feed-forward
part is evaluated at every simulator step. With ``g = 0``, ``c ≡ 0`` and P(t) is the
feed-forward schedule ``f̃0⁻¹(f_int(t))`` exactly.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..simulator.controls import PitchSchedule

CENTS_PER_OCTAVE = 1200.0


@dataclass
class AuditoryController:
    """Integral auditory feedback on the intended pitch (see the module docstring).

    Parameters
    ----------
    schedule : PitchSchedule
        The calibrated ``f̃0(P)`` and its inverse.
    gain_per_s : float
        g (1/s); 0 is feed-forward only.
    delay_s : float
        τ (s), the auditory feedback latency; a whole number of control intervals.
    interval_s : float
        Δ (s), the control interval.
    max_correction_cents : float
        c_max (cents), the bound of the correction.
    """

    schedule: PitchSchedule
    gain_per_s: float
    delay_s: float
    interval_s: float
    max_correction_cents: float

    def __post_init__(self):
        if self.gain_per_s < 0:
            raise ValueError(f"insilico gain must be >= 0 per second, got {self.gain_per_s}")
        if self.interval_s <= 0:
            raise ValueError(f"insilico.control_interval_s must be > 0, got {self.interval_s}")
        ratio = self.delay_s / self.interval_s
        if self.delay_s < 0 or abs(ratio - round(ratio)) > 1e-9:
            raise ValueError(
                f"insilico.delay_s = {self.delay_s} s must be >= 0 and a whole number of "
                f"insilico.control_interval_s = {self.interval_s} s; choose e.g. "
                f"{round(ratio) * self.interval_s:g} s"
            )
        self.delay_steps = int(round(ratio))
        self.reset()

    def reset(self) -> None:
        """Start a new glide: no correction, nothing heard yet."""
        self.correction_cents = 0.0
        self.heard_hz: list[float] = []
        self.intended_hz: list[float] = []

    def target_hz(self, intention_hz) -> np.ndarray:
        """The f̃0 (Hz) the singer aims at: the intention times the current correction."""
        return np.asarray(intention_hz, float) * 2.0 ** (self.correction_cents / CENTS_PER_OCTAVE)

    def p_of(self, intention_hz) -> np.ndarray:
        """P for the intention (Hz) under the current correction (the target clipped to the
        calibrated range, as a singer's tension is bounded)."""
        lo, hi = self.schedule.calib_f_tilde_hz[0], self.schedule.calib_f_tilde_hz[-1]
        return self.schedule.p_of(np.clip(self.target_hz(intention_hz), lo, hi))

    def error_cents(self) -> float:
        """e_k: the error she hears now, from the sound of ``delay_steps`` intervals ago (0 if none)."""
        k = len(self.heard_hz) - 1 - self.delay_steps
        if k < 0:
            return 0.0
        heard, meant = self.heard_hz[k], self.intended_hz[k]
        if not (np.isfinite(heard) and heard > 0 and np.isfinite(meant) and meant > 0):
            return 0.0
        return float(CENTS_PER_OCTAVE * np.log2(meant / heard))

    def update(self, intended_hz: float, heard_hz: float) -> float:
        """End of a control interval: record what was meant and heard at its end, update c.

        Returns
        -------
        float
            The new correction c (cents), held over the next interval.
        """
        self.intended_hz.append(float(intended_hz))
        self.heard_hz.append(float(heard_hz))
        c = self.correction_cents + self.gain_per_s * self.interval_s * self.error_cents()
        self.correction_cents = float(np.clip(c, -self.max_correction_cents, self.max_correction_cents))
        return self.correction_cents
