"""Physics diagnostics of a simulated glide (the columns of ``physics.csv``).

Each simulated glide is checked against what a vocal apparatus can do; the limits are
``simulator.physics`` in the config:

* **power**: the mean power the lungs deliver, ``p_sub·U``, and the mean acoustic power
  that enters the tract at the glottis, ``p_c·U`` (W). A passive glottis cannot give the
  tract more than the lungs give it, so ``power_ratio = mean(p_c U) / mean(p_sub U)``
  stays at or below 1 (the limit allows 5 % for the energy stored in the tract and in
  the flow over a window). Computed over consecutive windows of ``window_s`` (the
  largest window ratio is the checked figure) and over the whole glide.
* **counter pressure**: the largest RMS of ``p_c`` over a window of ``window_s``,
  relative to ``p_sub`` (an acoustic pressure at the glottis above the lung pressure
  that drives the flow is not produced by a voice).
* **particle velocity**: the largest glottal exit velocity ``U / (h ΔW1)`` against the
  Bernoulli limit ``sqrt(2 p_sub / ρ)``, the speed that the lungs' pressure can give to the
  air (``velocity_over_bernoulli_max``, the checked figure). For information:
  ``velocity_over_drive_max``, the velocity at each instant over the Bernoulli speed of
  the pressure that drives the flow then, ``sqrt(2 (p_sub − min(p_c(t), 0)) / ρ)`` (for
  a source whose flow sees the tract, the interactive variant with feedback, a negative
  counter pressure adds to the drive: level-1 interaction, Titze 2008, JASA 123:2733; for
  the paper's source and without feedback it equals the checked figure), and
  ``transglottal_limit_m_s``, the speed for the largest transglottal pressure of the
  glide, ``p_sub − min p_c``.
* **fold overlap**: the largest ``−ΔW1`` (mm): how far the Hertz contact lets the folds
  pass through each other.
* **damping ratio**: of the folds' two modes at the pitch parameter P(t), with
  ``b_j1 = b_j2 = β(t)``: ``ζ_i = β φ_iᵀφ_i / (2 ω_i φ_iᵀ M φ_i)`` (``φ_i``, ``ω_i`` the
  undamped modes of ``(P K, M)``), from the β the run applied at each step; per frame
  the larger of the two, and its least and largest value along the glide. It is a limit
  where the damping is free to depart from a configured ratio (a controller, a constant
  β); a source whose damping law sets ζ by construction (``damping_ratio_checked``
  False: the interactive folds' β from P at a configured ratio, the two-mass folds'
  published per-mass ratios) gets it reported, not judged: there it cannot fail. A source
  with other folds gives its own modal ratio (``GlottalSource.damping_ratio``).
* **β at a clip**: ``beta_limit_fraction``, the fraction of steps at which a β
  controller sits at one of its clip values (0 where no controller acts), is a limit:
  there the damping is set by the clip, not by the law the source declares.
* **chaos**: the glide again from an initial state changed by a relative
  ``perturbation``; a stable oscillation forgets the change, a chaotic one amplifies it.
  ``chaos_f0_diff_hz``, the largest difference of the tracked f0 (Hz) over frames voiced
  in both runs, and ``chaos_voicing_flips``, the frames voiced in one run only, are both
  limits (``chaos_frames``: the frames that differ by more than ``chaos_f0_diff_hz`` or in
  voicing, for information).
* **step**: the glide again at ``dt/2``. ``step_f0_diff_hz``: the f0 tracks compared frame
  by frame, the largest median ``|f0_dt − f0_dt/2|`` over the frames of a window of
  ``window_s`` voiced in both; ``step_voicing_mismatch``: the fraction of the frames voiced
  in either run that are voiced in one only; ``step_jump_diff_hz``: the largest difference
  of the jump figures (``jump_from_hz``, ``jump_to_hz``, ``lock_f0_hz``; 0 when neither has
  a jump, infinite when only one of them jumps). All three are limits, jumps or not.

The verdict (:func:`glide_verdict`) is a function of :class:`GlideSignals`, arrays and
numbers that say nothing of which source made them; what a source's equations imply for
it (whether its flow sees ``p_c``, whether a controller sets β, whether its damping law
fixes ζ) the source itself says (``simulator.sources.base.GlottalSource``).

All functions are pure (arrays in, numbers out).

Length: the physics verdict is one referee, mutated as one file against its own tests
(``[tool.mutmut]`` in ``pyproject.toml``; docs/development.md, "Mutation testing"); its
limits, their measures and this description of them stay together.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .folds import damping_ratio, modal_damping  # noqa: F401 - the fold damping helpers live with the folds
from .status import SimulationUnstable
from .tracking import steady_f0

#: Columns of ``physics.csv``.
PHYSICS_COLUMNS = (
    "glide",
    "source",
    "vowel",
    "direction",
    "feedback",
    "duration_s",
    "p_sub_pa",
    "lung_power_w",
    "tract_power_w",
    "power_ratio_mean",
    "power_ratio",
    "pc_rms_over_psub_max",
    "velocity_max_m_s",
    "bernoulli_limit_m_s",
    "velocity_over_bernoulli_max",
    "velocity_over_drive_max",
    "transglottal_limit_m_s",
    "velocity_over_transglottal_max",
    "fold_overlap_max_mm",
    "beta_min_kg_s",
    "beta_max_kg_s",
    "damping_ratio_min",
    "damping_ratio_max",
    "damping_ratio_checked",
    "beta_limit_fraction",
    "chaos_f0_diff_hz",
    "chaos_frames",
    "chaos_voicing_flips",
    "step_jump_diff_hz",
    "step_f0_diff_hz",
    "step_voicing_mismatch",
    "passes",
    "failed",
    "operating_point",
)

#: The limits of ``simulator.physics.limits``: (checked column, limit key), in the order
#: :func:`failed_limits` names them.
LIMITS = (
    ("power_ratio", "power_ratio_max"),
    ("pc_rms_over_psub_max", "pc_rms_over_psub_max"),
    ("velocity_over_bernoulli_max", "velocity_over_bernoulli_max"),
    ("fold_overlap_max_mm", "fold_overlap_max_mm"),
    ("damping_ratio_max", "damping_ratio_max"),
    ("beta_limit_fraction", "beta_limit_fraction_max"),
    ("chaos_f0_diff_hz", "chaos_f0_diff_hz"),
    ("chaos_voicing_flips", "chaos_voicing_flips_max"),
    ("step_jump_diff_hz", "step_jump_diff_hz"),
    ("step_f0_diff_hz", "step_f0_diff_hz"),
    ("step_voicing_mismatch", "step_voicing_mismatch_max"),
)

#: Jump figures compared by the step check.
STEP_FIGURES = ("jump_from_hz", "jump_to_hz", "lock_f0_hz")


def interval_mean_power(pressure: np.ndarray, flow: np.ndarray) -> float:
    """Mean power (W) of ``pressure`` (Pa) times ``flow`` (m³/s) sampled at equal steps.

    Each interval contributes ``½(p_n + p_{n+1}) · ½(U_n + U_{n+1})``: the product the
    Crank–Nicolson tract integrates exactly, so that for a lossless closed tract the
    work ``dt · Σ`` equals the change of its acoustic energy.
    """
    p = np.asarray(pressure, float)
    u = np.asarray(flow, float)
    if p.shape != u.shape or p.size < 2:
        raise ValueError("pressure and flow must be arrays of the same length >= 2")
    return float(np.mean(0.25 * (p[1:] + p[:-1]) * (u[1:] + u[:-1])))


def work_j(pressure: np.ndarray, flow: np.ndarray, dt: float) -> float:
    """Work (J) done by ``pressure`` (Pa) on ``flow`` (m³/s) over ``len − 1`` steps of ``dt`` (s)."""
    return interval_mean_power(pressure, flow) * dt * (len(pressure) - 1)


def _windows(n: int, n_window: int) -> list[slice]:
    n_window = max(2, int(n_window))
    if n < n_window:
        return [slice(0, n)]
    return [slice(a, a + n_window) for a in range(0, n - n_window + 1, n_window)]


def power_ratios(p_c: np.ndarray, flow: np.ndarray, p_sub: float, n_window: int) -> np.ndarray:
    """``mean(p_c U) / mean(p_sub U)`` in consecutive windows of ``n_window`` samples.

    A window with no lung power (the glottis closed throughout) gives NaN.
    """
    p_c = np.asarray(p_c, float)
    flow = np.asarray(flow, float)
    out = []
    for w in _windows(len(p_c), n_window):
        lung = interval_mean_power(np.full(w.stop - w.start, float(p_sub)), flow[w])
        out.append(interval_mean_power(p_c[w], flow[w]) / lung if lung > 0 else np.nan)
    return np.asarray(out)


def windowed_rms(x: np.ndarray, n_window: int) -> np.ndarray:
    """RMS of ``x`` in consecutive windows of ``n_window`` samples (the mean is kept)."""
    x = np.asarray(x, float)
    return np.array([np.sqrt(np.mean(x[w] ** 2)) for w in _windows(len(x), n_window)])


def particle_velocity(flow: np.ndarray, opening: np.ndarray, width: float, floor: float) -> np.ndarray:
    """Glottal exit velocity ``U / (h ΔW1)`` (m/s); 0 where ``ΔW1 <= floor`` (m, closed)."""
    flow = np.asarray(flow, float)
    d = np.asarray(opening, float)
    out = np.zeros_like(flow)
    open_ = d > floor
    out[open_] = flow[open_] / (width * d[open_])
    return out


def bernoulli_limit(p_sub: float, rho: float) -> float:
    """``sqrt(2 p_sub / ρ)`` (m/s): the speed the whole driving pressure gives to the air."""
    return float(np.sqrt(2.0 * p_sub / rho))


def driven_velocity_ratio(velocity: np.ndarray, p_c: np.ndarray, p_sub: float, rho: float) -> float:
    """Largest ``v(t) / sqrt(2 (p_sub − min(p_c(t), 0)) / ρ)``: the exit velocity (m/s) over the
    Bernoulli speed of the pressure (Pa) that drives the flow at the same instant.

    ``p_c`` is the counter pressure the source sees (zeros for a source that ignores it);
    a negative ``p_c`` adds to the drive, a positive one is not counted.
    """
    v = np.asarray(velocity, float)
    drive = p_sub - np.minimum(np.asarray(p_c, float), 0.0)
    return float(np.max(v / np.sqrt(2.0 * drive / rho)))


def self_oscillation(model, p: float, run_s: float, settle_s: float, feedback: bool = True) -> tuple[float, float]:
    """Does ``model`` self-oscillate at constant fold tension ``p``?

    The folds start from the model's initial state (at rest, the superior ends displaced
    by ``initial.displacement_mm``: the kick) and run ``run_s`` s at constant P; after
    ``settle_s`` s the kick's transient has gone and what remains is self-sustained.

    Returns
    -------
    amplitude_mm, f0_hz : float
        Half peak-to-peak of the opening after ``settle_s`` (mm; NaN if the run leaves the
        simulator's range) and its cycle f0 (Hz; NaN at rest).
    """
    try:
        res = model.simulate(np.full(int(round(run_s / model.dt)) + 1, float(p)), feedback=feedback)
    except SimulationUnstable:
        return float("nan"), float("nan")
    opening = res.opening_m[int(round(settle_s / model.dt)) :]
    amplitude = 0.5 * float(np.ptp(opening)) * 1e3
    return amplitude, steady_f0(opening, model.dt) if amplitude > 0 else float("nan")


def fold_overlap_max_mm(opening: np.ndarray) -> float:
    """Largest ``−ΔW1`` (mm), 0 if the folds never overlap."""
    return float(max(0.0, -np.min(opening)) * 1e3)


def beta_limit_fraction(beta: np.ndarray, beta_min: float, beta_max: float, controlled: bool) -> float:
    """Fraction of steps with β at a clip value of its controller (0 if β is not controlled)."""
    if not controlled:
        return 0.0
    beta = np.asarray(beta, float)
    tol = 1e-9 * max(abs(beta_max), 1e-30)
    return float(np.mean((beta <= beta_min + tol) | (beta >= beta_max - tol)))


def chaos_difference(f0_a: np.ndarray, f0_b: np.ndarray, tolerance_hz: float) -> tuple[float, int]:
    """Largest ``|f0_a − f0_b|`` (Hz) over frames voiced in both, and the number of frames
    that differ by more than ``tolerance_hz`` or are voiced in one track only."""
    a, b = _same_frames(f0_a, f0_b)
    both = np.isfinite(a) & np.isfinite(b)
    diff = np.abs(a[both] - b[both])
    flips = voicing_flips(a, b)
    return (float(diff.max()) if diff.size else 0.0), int(np.sum(diff > tolerance_hz)) + flips


def voicing_flips(f0_a: np.ndarray, f0_b: np.ndarray) -> int:
    """Number of frames voiced (finite f0) in one track and not in the other."""
    a, b = _same_frames(f0_a, f0_b)
    return int(np.sum(np.isfinite(a) != np.isfinite(b)))


def track_difference(f0_a: np.ndarray, f0_b: np.ndarray, n_window: int) -> tuple[float, float]:
    """Two f0 tracks (Hz, NaN unvoiced) of the same frames compared frame by frame.

    Returns
    -------
    f0_diff_hz : float
        The largest median ``|f0_a − f0_b|`` over the frames voiced in both within
        consecutive windows of ``n_window`` frames (the last window may be shorter;
        a window with no such frame is skipped; 0 if there is none at all).
    voicing_mismatch : float
        The fraction of the frames voiced in either track that are voiced in one only
        (0 if neither is voiced anywhere).
    """
    a, b = _same_frames(f0_a, f0_b)
    both = np.isfinite(a) & np.isfinite(b)
    either = np.isfinite(a) | np.isfinite(b)
    n_window = max(1, int(n_window))
    worst = 0.0
    for start in range(0, a.size, n_window):
        w = slice(start, start + n_window)
        if both[w].any():
            worst = max(worst, float(np.median(np.abs(a[w][both[w]] - b[w][both[w]]))))
    n_either = int(either.sum())
    return worst, (float(np.sum(either & ~both)) / n_either if n_either else 0.0)


def _same_frames(f0_a, f0_b) -> tuple[np.ndarray, np.ndarray]:
    a = np.asarray(f0_a, float)
    b = np.asarray(f0_b, float)
    if a.shape != b.shape:
        raise ValueError(f"f0 tracks differ in length ({a.size} vs {b.size} frames)")
    return a, b


def step_difference(row_a: dict, row_b: dict) -> float:
    """Largest difference (Hz) of :data:`STEP_FIGURES` between two rows of ``jumps.csv``.

    0 when neither glide jumps; ``inf`` when they differ in whether they jump or lock.
    """
    if (row_a["n_jumps"] > 0) != (row_b["n_jumps"] > 0):
        return float("inf")
    if row_a["n_jumps"] == 0:
        return 0.0
    out = 0.0
    for key in STEP_FIGURES:
        a, b = float(row_a[key]), float(row_b[key])
        if np.isnan(a) and np.isnan(b):
            continue
        if np.isnan(a) or np.isnan(b):
            return float("inf")
        out = max(out, abs(a - b))
    return out


def failed_limits(row: dict, limits: dict) -> list[str]:
    """Names of the limits of ``simulator.physics.limits`` that ``row`` breaks (NaN breaks).

    Every figure of :data:`LIMITS` is checked against its limit, except the damping ratio
    where ``row['damping_ratio_checked']`` is False (a damping law that sets it).
    """
    failed = []
    for column, key in LIMITS:
        if column == "damping_ratio_max" and not row["damping_ratio_checked"]:
            continue
        if not bool(row[column] <= limits[key]):
            failed.append(column)
    return failed


@dataclass
class GlideSignals:
    """Everything the verdict of one glide is computed from (SI units, arrays per step).

    Attributes
    ----------
    dt : float
        Time step (s) of the per-step arrays.
    p_sub, rho : float
        Subglottal pressure (Pa) and air density (kg/m³).
    width_m : float
        Glottal width h (m) of the exit velocity ``U / (h ΔW1)``.
    mass, stiffness : ndarray
        The folds' mass and stiffness matrices at P = 1 (kg, N/m).
    p_c : ndarray
        Counter pressure the source works against (Pa; zeros where it does not see it).
    p_drive : ndarray
        Counter pressure in the flow's drive (Pa; zeros for a source that ignores it).
    flow, opening, beta, p : ndarray
        Volume flow (m³/s), opening ΔW1 (m), damping β (kg/s) and pitch parameter P.
    beta_clip_kg_s : tuple of float or None
        ``(β_min, β_max)`` of a β controller that acts; None where none does.
    damping_ratio_checked : bool
        False where the damping law sets the damping ratio by construction.
    damping_ratio : ndarray or None
        The folds' larger modal damping ratio per step, where the source computes it for
        folds of its own; None: from ``beta``, ``p``, ``mass`` and ``stiffness``.
    frame_step_s : float
        Step (s) of the f0 tracks.
    f0, f0_perturbed, f0_half_step : ndarray
        Tracked f0 (Hz, NaN unvoiced) of the glide, of the glide from the perturbed
        initial state, and of the glide at ``dt/2``, on the same frames.
    jumps, jumps_half_step : dict
        The glide's jump figures (:data:`STEP_FIGURES`, ``n_jumps``) at ``dt`` and ``dt/2``.
    """

    dt: float
    p_sub: float
    rho: float
    width_m: float
    mass: np.ndarray
    stiffness: np.ndarray
    p_c: np.ndarray
    p_drive: np.ndarray
    flow: np.ndarray
    opening: np.ndarray
    beta: np.ndarray
    p: np.ndarray
    beta_clip_kg_s: tuple[float, float] | None
    damping_ratio_checked: bool
    frame_step_s: float
    f0: np.ndarray
    f0_perturbed: np.ndarray
    f0_half_step: np.ndarray
    jumps: dict
    jumps_half_step: dict
    damping_ratio: np.ndarray | None = None


def glide_verdict(sig: GlideSignals, cfg: dict) -> dict:
    """The measured figures of :data:`PHYSICS_COLUMNS` and the verdict (``passes``, ``failed``).

    ``cfg`` is ``config['simulator']['physics']``; the 50 ms windows (``window_s``) are
    counted in steps of ``sig.dt`` for the signals and in frames of ``sig.frame_step_s``
    for the f0 tracks.
    """
    n_window = int(round(cfg["window_s"] / sig.dt))
    n_frames = int(round(cfg["window_s"] / sig.frame_step_s))
    limits = cfg["limits"]
    lung = interval_mean_power(np.full(sig.flow.shape, sig.p_sub), sig.flow)
    tract = interval_mean_power(sig.p_c, sig.flow)
    velocity = particle_velocity(sig.flow, sig.opening, sig.width_m, cfg["closed_below_mm"] * 1e-3)
    limit_v = bernoulli_limit(sig.p_sub, sig.rho)
    zeta = (
        sig.damping_ratio if sig.damping_ratio is not None else damping_ratio(sig.beta, sig.p, sig.mass, sig.stiffness)
    )
    clip = sig.beta_clip_kg_s
    chaos, chaos_frames = chaos_difference(sig.f0, sig.f0_perturbed, limits["chaos_f0_diff_hz"])
    step_f0, step_voicing = track_difference(sig.f0, sig.f0_half_step, n_frames)
    row = {
        "lung_power_w": lung,
        "tract_power_w": tract,
        "power_ratio_mean": tract / lung if lung > 0 else np.nan,
        "power_ratio": float(np.nanmax(power_ratios(sig.p_c, sig.flow, sig.p_sub, n_window))),
        "pc_rms_over_psub_max": float(windowed_rms(sig.p_c, n_window).max() / sig.p_sub),
        "velocity_max_m_s": float(velocity.max()),
        "bernoulli_limit_m_s": limit_v,
        "velocity_over_bernoulli_max": float(velocity.max() / limit_v),
        "velocity_over_drive_max": driven_velocity_ratio(velocity, sig.p_drive, sig.p_sub, sig.rho),
        "transglottal_limit_m_s": bernoulli_limit(sig.p_sub - min(0.0, float(sig.p_c.min())), sig.rho),
        "fold_overlap_max_mm": fold_overlap_max_mm(sig.opening),
        "beta_min_kg_s": float(sig.beta.min()),
        "beta_max_kg_s": float(sig.beta.max()),
        "damping_ratio_min": float(zeta.min()),
        "damping_ratio_max": float(zeta.max()),
        "damping_ratio_checked": bool(sig.damping_ratio_checked),
        "beta_limit_fraction": beta_limit_fraction(sig.beta, *(clip or (0.0, 0.0)), clip is not None),
        "chaos_f0_diff_hz": chaos,
        "chaos_frames": chaos_frames,
        "chaos_voicing_flips": voicing_flips(sig.f0, sig.f0_perturbed),
        "step_jump_diff_hz": step_difference(sig.jumps, sig.jumps_half_step),
        "step_f0_diff_hz": step_f0,
        "step_voicing_mismatch": step_voicing,
    }
    row["velocity_over_transglottal_max"] = float(velocity.max() / row["transglottal_limit_m_s"])
    failed = failed_limits(row, limits)
    row["passes"] = not failed
    row["failed"] = ";".join(failed)
    return row


def glide_physics(
    res,
    model,
    spec,
    f0: np.ndarray,
    f0_perturbed: np.ndarray,
    f0_half_step: np.ndarray,
    jumps_row: dict,
    jumps_row_half_step: dict,
    cfg: dict,
    frame_step_s: float,
) -> dict:
    """One row of ``physics.csv`` for a simulated glide.

    Parameters
    ----------
    res : SimulationResult
        The glide (pre-roll removed).
    model : VowelModel
        The model that ran it (p_sub, ρ, the folds, the damping law, ``source``).
    spec : GlideSpec
        The glide.
    f0, f0_perturbed, f0_half_step : ndarray
        Tracked f0 (Hz) of the glide, of the same glide from the perturbed initial state
        and of the same glide at ``dt/2``.
    jumps_row, jumps_row_half_step : dict
        :func:`.jumps.analyse_glide` of the glide at ``dt`` and at ``dt/2``.
    cfg : dict
        ``config['simulator']['physics']``.
    frame_step_s : float
        Step of the f0 tracks (s; ``simulator.tracking.time_step_s``).

    Notes
    -----
    Without feedback the source does not see the tract (``p_c = 0`` in its equations),
    so the power it delivers to the tract and the counter pressure it meets are 0: the
    tract of such a glide only listens. The acoustic ``p_c`` of the listening tract is
    not a load and is not counted.
    """
    fp = model.folds
    p_c = res.counter_pressure_pa if spec.feedback else np.zeros_like(res.counter_pressure_pa)
    glottis = model.glottis
    controller = glottis.controlled
    ctrl = model.controller
    sig = GlideSignals(
        dt=res.dt,
        p_sub=model.p_sub,
        rho=model.rho,
        width_m=fp.width_m,
        mass=fp.mass,
        stiffness=fp.stiffness,
        p_c=p_c,
        p_drive=p_c if glottis.sees_counter_pressure else np.zeros_like(p_c),
        flow=res.glottal_flow_m3_s,
        opening=res.opening_m,
        beta=res.beta_kg_s,
        p=res.p,
        beta_clip_kg_s=(ctrl.beta_min, ctrl.beta_max) if controller else None,
        damping_ratio_checked=not glottis.damping_ratio_by_construction,
        damping_ratio=glottis.damping_ratio(res),
        frame_step_s=frame_step_s,
        f0=f0,
        f0_perturbed=f0_perturbed,
        f0_half_step=f0_half_step,
        jumps=jumps_row,
        jumps_half_step=jumps_row_half_step,
    )
    row = {
        "glide": spec.name,
        "source": model.source,
        "vowel": spec.vowel,
        "direction": spec.direction,
        "feedback": bool(spec.feedback),
        "duration_s": float(res.time_s[-1] - res.time_s[0] + res.dt),
        "p_sub_pa": model.p_sub,
        **glide_verdict(sig, cfg),
    }
    row["operating_point"] = operating_point(model)
    return row


def operating_point(model) -> str:
    """What the glide's numbers were obtained with: the scalings, the folds and the damping law."""
    vcfg = model.cfg["tract"]["vowels"][model.vowel]
    parts = [f"{model.vowel} areas x{vcfg.get('area_scale', 1.0):g}, lengths x{vcfg.get('length_scale', 1.0):g}"]
    return "; ".join(parts + model.glottis.operating_point())
