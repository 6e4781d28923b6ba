"""Glides of the simulator: the f̃0 calibration, glide specifications and runs.

Paper, "Simulation results": P is raised (lowered) so that ``f̃0`` -- the oscillation
frequency of the folds without the counter pressure -- is linear in time. ``f̃0(P)`` is
measured here by slow glides of P with ``p_c = 0``, one per direction
(:func:`calibrate`), and P(t) is its inverse applied to the intended ``f̃0(t)``
(:class:`~.controls.PitchSchedule`). Every
run starts from a settled oscillation: a pre-roll that is not written out holds P
constant for ``settle_s`` at the glide's first ``f̃0``, so that the oscillation and the β
controller have settled when the glide begins. A glide whose first ``f̃0`` is one at
which the coupled model does not start from rest may name a ``settle_from_hz``: the
pre-roll then holds that ``f̃0`` and glides linearly down (or up) to the first ``f̃0``
over ``settle_ramp_s``. (Over the [ø:] stand-in, started from rest with feedback at
187 Hz the oscillation decays to about 0.01 mm, regrows only after about 0.5 s with
f0 near 137 Hz, far below f̃0, and the inferior ends drift until the run fails after
about 1 s at that P; started at 300 Hz it settles within 0.3 s and stays sustained
through the ramp down to 187 Hz and the whole glide.)
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from .controls import PitchSchedule
from .model import SimulationResult, VowelModel
from .tracking import track_f0

CALIBRATION_COLUMNS = ("direction", "p", "f_tilde_hz")


def calibrate(sim_cfg: dict, vowel: str | None = None) -> pd.DataFrame:
    """Measure ``f̃0(P)`` with ``p_c = 0``, separately for rising and falling P.

    Without the counter pressure the folds of this reconstruction are bistable over part
    of the range (two oscillation branches a few per cent apart, with and without a
    firm closure), so ``f̃0`` depends on the direction from which P is reached. Each
    direction is calibrated by a slow glide of P without feedback, geometric in P from
    ``p_min`` to ``p_max`` (or back) over ``glide_s`` after ``settle_s`` at the first P;
    ``f̃0`` is the median cycle frequency of the glottal opening in each of ``n_points``
    log-equal bins of P. Without feedback the tract does not act on the folds, so the
    result does not depend on the vowel.

    Returns
    -------
    pandas.DataFrame
        Columns ``direction`` (``rise``/``fall``), ``p``, ``f_tilde_hz`` (increasing in P
        within each direction).

    Raises
    ------
    RuntimeError
        If a bin holds no cycle or f̃0 is not increasing in P (the message shows the table).
    """
    from .tracking import cycle_f0

    cal = sim_cfg["calibration"]
    model = VowelModel(sim_cfg, vowel or cal["vowel"])
    dt = model.dt
    n_settle = int(round(cal["settle_s"] / dt))
    n_glide = int(round(cal["glide_s"] / dt))
    lo, hi = np.log(cal["p_min"]), np.log(cal["p_max"])
    edges = np.linspace(lo, hi, int(cal["n_points"]) + 1)
    tables = []
    for direction in ("rise", "fall"):
        u = np.concatenate([np.zeros(n_settle), np.linspace(0.0, 1.0, n_glide + 1)])
        log_p = lo + (hi - lo) * (u if direction == "rise" else 1.0 - u)
        res = model.simulate(np.exp(log_p), feedback=False)
        tc, fc = cycle_f0(res.opening_m[n_settle:], dt)
        log_p_cycle = np.interp(tc, res.time_s[n_settle:] - res.time_s[n_settle], log_p[n_settle + 1 :])
        rows = []
        for a, b in zip(edges[:-1], edges[1:]):
            inside = (log_p_cycle >= a) & (log_p_cycle < b)
            if not inside.any():
                raise RuntimeError(
                    f"calibration ({direction}): no oscillation cycle for P in "
                    f"[{np.exp(a):.3g}, {np.exp(b):.3g}] (check simulator.damping_controller)"
                )
            rows.append((direction, float(np.exp(np.median(log_p_cycle[inside]))), float(np.median(fc[inside]))))
        table = pd.DataFrame(rows, columns=list(CALIBRATION_COLUMNS))
        if np.any(np.diff(table["f_tilde_hz"]) <= 0):
            raise RuntimeError(f"calibration ({direction}): f̃0(P) is not increasing:\n{table.to_string()}")
        tables.append(table)
    return pd.concat(tables, ignore_index=True)


def schedule_from(calibration: pd.DataFrame, direction: str) -> PitchSchedule:
    """The :class:`PitchSchedule` of the ``direction`` part of a calibration table."""
    part = calibration[calibration["direction"] == direction]
    if part.empty:
        raise ValueError(f"calibration table has no rows for direction {direction!r}")
    return PitchSchedule(part["p"].to_numpy(float), part["f_tilde_hz"].to_numpy(float))


@dataclass(frozen=True)
class GlideSpec:
    """One simulated glide.

    Attributes
    ----------
    name : str
        Label (file names, the ``glide`` column).
    vowel : str
        Key of ``simulator.tract.vowels``.
    f_start_hz, f_end_hz : float
        ``f̃0`` at the start and end of the gliding part (Hz).
    duration_s : float
        Duration of the gliding part (s).
    law : str
        ``linear`` (f̃0 linear in time, the paper's simulations) or ``log`` (log-linear,
        the experiment's reference glides).
    feedback : bool
        Counter pressure on or off.
    constant_s : float
        Constant ``f̃0`` before and after the gliding part (s; the experiment's 0.25 s).
    settle_from_hz : float, optional
        ``f̃0`` (Hz) at which the pre-roll starts (default: ``f_start_hz``).
    """

    name: str
    vowel: str
    f_start_hz: float
    f_end_hz: float
    duration_s: float
    law: str = "linear"
    feedback: bool = True
    constant_s: float = 0.0
    settle_from_hz: float | None = None

    @property
    def direction(self) -> str:
        return "rise" if self.f_end_hz > self.f_start_hz else "fall"

    @property
    def total_s(self) -> float:
        return self.duration_s + 2 * self.constant_s

    def f_tilde(self, t: np.ndarray) -> np.ndarray:
        """Intended ``f̃0`` (Hz) at times ``t`` (s) from the start of the first constant part."""
        u = np.clip((np.asarray(t, float) - self.constant_s) / self.duration_s, 0.0, 1.0)
        if self.law == "linear":
            return self.f_start_hz + (self.f_end_hz - self.f_start_hz) * u
        if self.law == "log":
            return self.f_start_hz * (self.f_end_hz / self.f_start_hz) ** u
        raise ValueError(f"glide {self.name}: law must be 'linear' or 'log', got {self.law!r}")


def paper_glides(sim_cfg: dict) -> dict[str, GlideSpec]:
    """The paper's simulated glides of ``simulator.glides`` (name -> spec)."""
    out = {}
    for name, g in sim_cfg["glides"].items():
        out[name] = GlideSpec(
            name=name,
            vowel=g["vowel"],
            f_start_hz=float(g["f_start_hz"]),
            f_end_hz=float(g["f_end_hz"]),
            duration_s=float(g["duration_s"]),
            law=g.get("law", "linear"),
            feedback=bool(g["feedback"]),
            settle_from_hz=(float(g["settle_from_hz"]) if "settle_from_hz" in g else None),
        )
    return out


def experiment_glides(stimuli_cfg: dict, vowel: str) -> dict[str, GlideSpec]:
    """The experiment's glides over ``vowel`` (label ``{speed}-{direction}-{vowel}``), with feedback.

    Taken from ``config['stimuli']['glide']``: 200 <-> 400 Hz log-linear, T = 1.5 s or
    3.0 s, 0.25 s constant parts.
    """
    from ..design import CONDITIONS

    g = stimuli_cfg["glide"]
    out = {}
    for cond in CONDITIONS:
        if cond.vowel != vowel:
            continue
        lo, hi = float(g["f_low_hz"]), float(g["f_high_hz"])
        start, end = (lo, hi) if cond.direction == "rise" else (hi, lo)
        out[cond.label] = GlideSpec(
            name=cond.label,
            vowel=vowel,
            f_start_hz=start,
            f_end_hz=end,
            duration_s=float(g["duration_s"][cond.speed]),
            law="log",
            feedback=True,
            constant_s=float(g["constant_part_s"]),
        )
    return out


def every_glide(sim_cfg: dict, stimuli_cfg: dict) -> dict[str, GlideSpec]:
    """The paper's glides and the experiment's glides over each of ``simulator.predicted_vowels``
    (name -> spec): every glide a variant runs in the default target."""
    specs = paper_glides(sim_cfg)
    for vowel in sim_cfg["predicted_vowels"]:
        specs.update(experiment_glides(stimuli_cfg, vowel))
    return specs


def run_glide(
    sim_cfg: dict, spec: GlideSpec, calibration: pd.DataFrame, model: VowelModel | None = None
) -> tuple[SimulationResult, np.ndarray]:
    """Simulate ``spec``; return the result (pre-roll removed, time from 0) and f̃0 per step.

    The pre-roll -- ``simulator.settle_s`` at ``spec.settle_from_hz`` (default the first
    ``f̃0``), then, if that differs from the first ``f̃0``, a linear ramp to it over
    ``simulator.settle_ramp_s`` -- is simulated with the glide's feedback setting and
    discarded; see the module docstring.
    """
    model = model or VowelModel(sim_cfg, spec.vowel)
    sched = schedule_from(calibration, spec.direction)
    dt = model.dt
    f_first = float(spec.f_tilde(0.0))
    f_from = f_first if spec.settle_from_hz is None else float(spec.settle_from_hz)
    n_ramp = int(round(sim_cfg["settle_ramp_s"] / dt)) if f_from != f_first else 0
    n_settle = int(round(sim_cfg["settle_s"] / dt)) + n_ramp
    n_glide = int(round(spec.total_s / dt))
    t = dt * np.arange(-n_settle, n_glide + 1)
    f_tilde = spec.f_tilde(t)
    if n_ramp:
        n_hold = n_settle - n_ramp
        f_tilde[:n_hold] = f_from
        f_tilde[n_hold:n_settle] = f_from + (f_first - f_from) * np.arange(n_ramp) / n_ramp
    res = model.simulate(sched.p_of(f_tilde), feedback=spec.feedback)
    keep = slice(n_settle, None)
    out = SimulationResult(
        time_s=res.time_s[keep] - n_settle * dt,
        p=res.p[keep],
        opening_m=res.opening_m[keep],
        flow_velocity_m_s=res.flow_velocity_m_s[keep],
        glottal_flow_m3_s=res.glottal_flow_m3_s[keep],
        lip_pressure_pa=res.lip_pressure_pa[keep],
        counter_pressure_pa=res.counter_pressure_pa[keep],
        beta_kg_s=res.beta_kg_s[keep],
        amplitude_m=res.amplitude_m[keep],
        dt=dt,
        final_state=res.final_state,
    )
    return out, f_tilde[n_settle + 1 :]


TRAJECTORY_COLUMNS = (
    "glide",
    "vowel",
    "direction",
    "feedback",
    "time_s",
    "f_tilde_hz",
    "f0_hz",
    "p",
    "glottal_flow_cm3_s",
    "glottal_flow_peak_cm3_s",
    "opening_amplitude_mm",
    "opening_min_mm",
    "beta_kg_s",
    "counter_pressure_rms_pa",
    "lip_pressure_rms_pa",
)


def trajectory(sim_cfg: dict, spec: GlideSpec, res: SimulationResult, f_tilde: np.ndarray) -> pd.DataFrame:
    """The tidy trajectory of a run: one row per analysis frame (``tracking.time_step_s``).

    f0 is Praat's autocorrelation pitch of the lip pressure; the other columns are
    means (flow, β), maxima (peak flow), half peak-to-peak (opening amplitude) or RMS
    (pressures) over the frame centred at ``time_s``.
    """
    tr = sim_cfg["tracking"]
    times, f0 = track_f0(
        res.lip_pressure_pa,
        res.sample_rate_hz,
        tr["time_step_s"],
        tr["floor_hz"],
        tr["ceiling_hz"],
        tr["voicing_threshold"],
        tr["octave_jump_cost"],
    )
    dt = res.dt
    half = max(1, int(round(tr["time_step_s"] / dt / 2)))
    idx = np.clip(np.round(times / dt).astype(int) - 1, 0, len(res.time_s) - 1)

    def frames(x, fn):
        return np.array([fn(x[max(0, i - half) : i + half + 1]) for i in idx])

    rms = lambda x: float(np.sqrt(np.mean((x - x.mean()) ** 2)))  # noqa: E731
    amp = lambda x: 0.5 * float(x.max() - x.min())  # noqa: E731
    return pd.DataFrame(
        {
            "glide": spec.name,
            "vowel": spec.vowel,
            "direction": spec.direction,
            "feedback": spec.feedback,
            "time_s": times,
            "f_tilde_hz": f_tilde[idx],
            "f0_hz": f0,
            "p": res.p[idx],
            "glottal_flow_cm3_s": frames(res.glottal_flow_m3_s, np.mean) * 1e6,
            "glottal_flow_peak_cm3_s": frames(res.glottal_flow_m3_s, np.max) * 1e6,
            "opening_amplitude_mm": frames(res.opening_m, amp) * 1e3,
            "opening_min_mm": frames(res.opening_m, np.min) * 1e3,
            "beta_kg_s": frames(res.beta_kg_s, np.mean),
            "counter_pressure_rms_pa": frames(res.counter_pressure_pa, rms),
            "lip_pressure_rms_pa": frames(res.lip_pressure_pa, rms),
        },
        columns=list(TRAJECTORY_COLUMNS),
    )


PREDICTED_DR_COLUMNS = ("vowel", "direction", "speed", "f1_hz", "t_A", "t_B", "t_a", "t_b", "dr")


def predicted_dr_table(trajectories: pd.DataFrame, f_low_hz: float, dr_cfg: dict) -> pd.DataFrame:
    """DR of each predicted trajectory (one row per condition, the paper's Table 1 order).

    Parameters
    ----------
    trajectories : pandas.DataFrame
        Rows of :func:`trajectory` for the experiment's glides (``glide`` =
        ``{speed}-{direction}-{vowel}``), with an ``f1_hz`` column.
    f_low_hz : float
        Lower end of the octave glides (``stimuli.glide.f_low_hz``).
    dr_cfg : dict
        ``config['analysis']['dr']`` (``gamma``, ``treatment``): the same DR as the analysis.
    """
    from ..design import CONDITIONS
    from ..dr import duration_ratio

    rows = []
    for cond in CONDITIONS:
        traj = trajectories[trajectories["glide"] == cond.label]
        if traj.empty:
            continue
        r = duration_ratio(
            traj["time_s"].to_numpy(float),
            traj["f0_hz"].to_numpy(float),
            f_low_hz=f_low_hz,
            gamma=dr_cfg["gamma"],
            **dr_cfg.get("treatment", {}),
        )
        rows.append(
            {
                "vowel": cond.vowel,
                "direction": cond.direction,
                "speed": cond.speed,
                "f1_hz": float(traj["f1_hz"].iloc[0]),
                "t_A": r.t_A,
                "t_B": r.t_B,
                "t_a": r.t_a,
                "t_b": r.t_b,
                "dr": r.dr,
            }
        )
    return pd.DataFrame(rows, columns=list(PREDICTED_DR_COLUMNS))


def predicted_dr_by_source(trajectories: pd.DataFrame, f_low_hz: float, dr_cfg: dict) -> pd.DataFrame:
    """``predicted_dr.csv``: :func:`predicted_dr_table` of each variant's predicted trajectories
    (``source`` column, variants in their order of appearance), with its ``source``."""
    parts = []
    for source, part in trajectories.groupby("source", sort=False):
        parts.append(predicted_dr_table(part, f_low_hz, dr_cfg).assign(source=source))
    return pd.concat(parts, ignore_index=True)
