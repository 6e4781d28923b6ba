"""Known-answer tests of the physics verdict (``simulator/diagnostics.py``, ``physics.csv``).

A synthetic glide of 1 s (steps of 0.1 ms, 20 windows of 50 ms; f0 frames of 5 ms, 10 per
window) meets every limit of the default config by a small margin. Each test breaks one
limit, over the whole glide or in one 50 ms window only, and the verdict must fail and
name exactly that limit.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from modallock.simulator import diagnostics

DT, N = 1e-4, 10_000  # 1 s
WINDOW = 500  # samples in 50 ms
FRAME_S, N_FRAMES = 0.005, 200
P_SUB, RHO, WIDTH = 600.0, 1.2, 0.01
V_B = np.sqrt(2 * P_SUB / RHO)  # 31.6 m/s
# two uncoupled modes: ω = sqrt(k/m) = 1000, 2000 rad/s, ζ = β / (2 m ω): c_max = 5 s/kg
MASS, STIFFNESS = np.eye(2) * 1e-4, np.diag([100.0, 400.0])
BETA_CLIP = (1e-4, 1.0)
ZETA = 0.195  # damping ratio of the baseline (limit 0.2)
LAST = slice(N - WINDOW, N)  # the last 50 ms window
JUMPS = {"n_jumps": 1, "jump_from_hz": 290.0, "jump_to_hz": 330.0, "lock_f0_hz": 335.0}


@pytest.fixture
def cfg(config):
    return config["simulator"]["physics"]


def baseline() -> diagnostics.GlideSignals:
    """Every figure just inside its limit:

    * opening ΔW1 = 0.1 mm + 0.198 mm cos(2π 200 t): the folds overlap by 0.098 mm (≤ 0.1);
    * flow U = 1.08 V_B h max(ΔW1, 0): the exit velocity is 1.08 V_B wherever open (≤ 1.1);
    * p_c = 1.03 p_sub while the glottis is open, 0 while closed: the tract takes
      1.03 of the lungs' power up to the steps at the closures (≤ 1.05); its RMS is
      1.03 p_sub sqrt(open fraction 0.66) = 0.84 p_sub (≤ 1);
    * β = 0.039 kg/s at P = 1: ζ = 5 · 0.039 = 0.195 (≤ 0.2), except 80 steps (0.8 %, ≤ 1 %)
      at the controller's lower clip 1e-4 kg/s;
    * f0 300 Hz on every frame; the perturbed run 0.9 Hz off on every frame (≤ 1 Hz,
      no voicing flip); the run at dt/2 4.9 Hz off (≤ 5 Hz) and unvoiced on 8 of the 200
      frames (mismatch 0.04 ≤ 0.05); the jump figures at dt/2 4.9 Hz off (≤ 5 Hz).
    """
    t = DT * np.arange(N)
    opening = 1e-4 + 1.98e-4 * np.cos(2 * np.pi * 200 * t)
    flow = 1.08 * V_B * WIDTH * np.maximum(opening, 0.0)
    p_c = np.where(opening > 0, 1.03 * P_SUB, 0.0)
    beta = np.full(N, ZETA / 5.0)
    beta[1000:1080] = BETA_CLIP[0]
    f0 = np.full(N_FRAMES, 300.0)
    half = f0 + 4.9
    half[100:108] = np.nan
    return diagnostics.GlideSignals(
        dt=DT,
        p_sub=P_SUB,
        rho=RHO,
        width_m=WIDTH,
        mass=MASS,
        stiffness=STIFFNESS,
        p_c=p_c,
        p_drive=p_c,
        flow=flow,
        opening=opening,
        beta=beta,
        p=np.ones(N),
        beta_clip_kg_s=BETA_CLIP,
        damping_ratio_checked=True,
        frame_step_s=FRAME_S,
        f0=f0,
        f0_perturbed=f0 + 0.9,
        f0_half_step=half,
        jumps=dict(JUMPS),
        jumps_half_step={k: v + 4.9 if k != "n_jumps" else v for k, v in JUMPS.items()},
    )


def changed(sig: diagnostics.GlideSignals, **arrays) -> diagnostics.GlideSignals:
    return dataclasses.replace(sig, **arrays)


def test_the_baseline_meets_every_limit_by_a_small_margin(cfg):
    row = diagnostics.glide_verdict(baseline(), cfg)
    assert row["passes"] and row["failed"] == ""
    limits = cfg["limits"]
    # the figures are where the baseline puts them, each within 5 % of its limit (RMS: 16 %)
    assert 1.0 < row["power_ratio"] <= limits["power_ratio_max"]
    assert row["pc_rms_over_psub_max"] == pytest.approx(0.84, abs=0.01)
    assert row["velocity_over_bernoulli_max"] == pytest.approx(1.08, rel=1e-9)
    assert row["fold_overlap_max_mm"] == pytest.approx(0.098, rel=1e-6)
    assert row["damping_ratio_max"] == pytest.approx(ZETA, rel=1e-9)
    assert row["beta_limit_fraction"] == pytest.approx(0.008)
    assert row["chaos_f0_diff_hz"] == pytest.approx(0.9) and row["chaos_voicing_flips"] == 0
    assert row["chaos_frames"] == 0
    assert row["step_f0_diff_hz"] == pytest.approx(4.9) and row["step_voicing_mismatch"] == pytest.approx(0.04)
    assert row["step_jump_diff_hz"] == pytest.approx(4.9)


def _window_only(x: np.ndarray, value) -> np.ndarray:
    y = np.array(x, float)
    y[LAST] = value(y[LAST]) if callable(value) else value
    return y


def _frames(x: np.ndarray, sel: slice, value) -> np.ndarray:
    y = np.array(x, float)
    y[sel] = value(y[sel]) if callable(value) else value
    return y


FRAME_WINDOW = slice(190, 200)  # the frames of the last 50 ms window


def _breaks() -> dict:
    """For each limit, (the whole glide, one 50 ms window only) broken."""
    b = baseline()
    open_ = b.opening > 0
    return {
        "power_ratio": (
            changed(b, p_c=np.where(open_, 1.08 * P_SUB, 0.0)),
            changed(b, p_c=_window_only(b.p_c, lambda x: x * 1.08 / 1.03)),
        ),
        # while closed (no flow, so no power) a counter pressure of 1.3 p_sub: RMS 1.08 p_sub
        "pc_rms_over_psub_max": (
            changed(b, p_c=np.where(open_, 1.03 * P_SUB, 1.3 * P_SUB)),
            changed(b, p_c=_window_only(b.p_c, lambda x: np.where(x > 0, x, 1.3 * P_SUB))),
        ),
        # one instant of 1.12 V_B
        "velocity_over_bernoulli_max": (
            changed(b, flow=b.flow * 1.12 / 1.08),
            changed(b, flow=_frames(b.flow, slice(N - 3, N - 2), lambda x: x * 1.12 / 1.08)),
        ),
        # the closed phase 10 % deeper (no flow there): overlap 0.108 mm
        "fold_overlap_max_mm": (
            changed(b, opening=np.where(b.opening < 0, 1.1 * b.opening, b.opening)),
            changed(b, opening=_window_only(b.opening, lambda x: np.where(x < 0, x * 1.1, x))),
        ),
        # β up to 0.042 kg/s: ζ 0.21 (not at a clip)
        "damping_ratio_max": (
            changed(b, beta=np.where(b.beta > BETA_CLIP[0], 0.042, b.beta)),
            changed(b, beta=_window_only(b.beta, 0.042)),
        ),
        # β at the lower clip on 2 % of the steps, or on one whole window (5 %)
        "beta_limit_fraction": (
            changed(b, beta=_frames(b.beta, slice(3000, 3120), BETA_CLIP[0])),
            changed(b, beta=_window_only(b.beta, BETA_CLIP[0])),
        ),
        "chaos_f0_diff_hz": (
            changed(b, f0_perturbed=b.f0 + 1.2),
            changed(b, f0_perturbed=_frames(b.f0_perturbed, slice(195, 196), lambda x: x + 0.3)),
        ),
        "chaos_voicing_flips": (
            changed(b, f0_perturbed=_frames(b.f0_perturbed, slice(0, N_FRAMES, 20), np.nan)),
            changed(b, f0_perturbed=_frames(b.f0_perturbed, slice(195, 196), np.nan)),
        ),
        "step_jump_diff_hz": (
            changed(b, jumps_half_step=dict(b.jumps_half_step, lock_f0_hz=JUMPS["lock_f0_hz"] - 5.2)),
            changed(b, jumps_half_step=dict(b.jumps_half_step, n_jumps=0)),
        ),
        # the median of one window at 5.4 Hz: 6 of its 10 frames 5.4 Hz off
        "step_f0_diff_hz": (
            changed(b, f0_half_step=b.f0_half_step + 0.5),
            changed(b, f0_half_step=_frames(b.f0_half_step, slice(190, 196), lambda x: x + 0.5)),
        ),
        # 8 + 3 = 11 of 200 frames (0.055), or one whole window more (18 of 200)
        "step_voicing_mismatch": (
            changed(b, f0_half_step=_frames(b.f0_half_step, slice(0, N_FRAMES, 50), np.nan)),
            changed(b, f0_half_step=_frames(b.f0_half_step, FRAME_WINDOW, np.nan)),
        ),
    }


LIMIT_NAMES = [column for column, _ in diagnostics.LIMITS]


def test_every_limit_has_its_known_answer_test():
    assert sorted(_breaks()) == sorted(LIMIT_NAMES)


@pytest.mark.parametrize("where", ["glide", "one window"])
@pytest.mark.parametrize("name", LIMIT_NAMES)
def test_breaking_one_limit_fails_the_glide_and_names_that_limit_alone(cfg, name, where):
    sig = _breaks()[name][0 if where == "glide" else 1]
    row = diagnostics.glide_verdict(sig, cfg)
    assert row["failed"] == name
    assert row["passes"] is False


def test_a_damping_ratio_set_by_the_damping_law_is_reported_not_judged(cfg):
    sig = dataclasses.replace(_breaks()["damping_ratio_max"][0], damping_ratio_checked=False)
    row = diagnostics.glide_verdict(sig, cfg)
    assert row["damping_ratio_max"] == pytest.approx(0.21) and row["damping_ratio_checked"] is False
    assert row["passes"] and row["failed"] == ""


def test_without_a_controller_no_step_is_at_a_clip(cfg):
    sig = dataclasses.replace(_breaks()["beta_limit_fraction"][1], beta_clip_kg_s=None)
    row = diagnostics.glide_verdict(sig, cfg)
    assert row["beta_limit_fraction"] == 0.0 and row["passes"]


def test_every_limit_broken_at_once_is_named_in_the_order_of_the_limits(cfg):
    b = baseline()
    opening = np.where(b.opening < 0, 1.1 * b.opening, b.opening)  # overlap 0.108 mm
    beta = np.where(b.beta > BETA_CLIP[0], 0.042, b.beta)  # ζ 0.21
    beta[3000:3120] = BETA_CLIP[0]  # 2 % at the clip
    sig = changed(
        b,
        opening=opening,
        flow=b.flow * 1.12 / 1.08,
        beta=beta,
        p_c=np.where(b.opening > 0, 1.08 * P_SUB, 1.3 * P_SUB),
        f0_perturbed=_frames(b.f0 + 1.2, slice(0, N_FRAMES, 20), np.nan),
        f0_half_step=_frames(b.f0_half_step + 0.5, slice(0, N_FRAMES, 50), np.nan),
        jumps_half_step=dict(b.jumps_half_step, n_jumps=0),
    )
    row = diagnostics.glide_verdict(sig, cfg)
    assert row["failed"].split(";") == LIMIT_NAMES


def test_a_nan_figure_breaks_its_limit(cfg):
    """A glide whose glottis never opens has no lung power: its power ratio is NaN, a failure."""
    b = baseline()
    closed = np.full(N, -1e-5)
    with pytest.warns(RuntimeWarning):
        row = diagnostics.glide_verdict(changed(b, opening=closed, flow=np.zeros(N), p_c=np.zeros(N)), cfg)
    assert np.isnan(row["power_ratio"]) and row["failed"] == "power_ratio"


def test_track_difference_frame_by_frame():
    """Windows of 3 frames; |a − b| = 1, 5, 9 | 2, –, 4 | (a unvoiced) : medians 5 and 3;
    voiced in either: 8 frames, in one only: 2 (the unvoiced frame of b and of a)."""
    a = np.array([100.0, 100.0, 100.0, 100.0, 100.0, 100.0, np.nan, 100.0])
    b = np.array([101.0, 105.0, 109.0, 102.0, np.nan, 104.0, 100.0, 100.0])
    assert diagnostics.track_difference(a, b, 3) == (5.0, pytest.approx(2 / 8))
    assert diagnostics.track_difference(np.full(4, np.nan), np.full(4, np.nan), 2) == (0.0, 0.0)
    assert diagnostics.voicing_flips(a, b) == 2
    with pytest.raises(ValueError, match="differ in length"):
        diagnostics.track_difference(a, b[:-1], 3)


def test_each_source_says_what_its_equations_imply_for_the_verdict():
    """The paper's flow ignores p_c and its β comes from the controller; the interactive
    and two-mass flows see p_c; the damping ratio is set by construction on the interactive
    folds in mode damping_ratio and on the two-mass folds (published per-mass ratios)."""
    from types import SimpleNamespace

    from modallock.simulator.sources import SOURCES

    paper, interactive, twomass = (SOURCES[name] for name in ("paper", "interactive", "twomass"))
    assert paper.controlled and not paper.sees_counter_pressure and not paper.damping_ratio_by_construction
    assert interactive.sees_counter_pressure and not interactive.controlled
    assert twomass.sees_counter_pressure and not twomass.controlled and twomass.damping_ratio_by_construction
    for mode, fixed in (("damping_ratio", True), ("constant", False)):
        source = object.__new__(interactive)
        source.model = SimpleNamespace(cfg={"damping": {"mode": mode}})
        assert source.damping_ratio_by_construction is fixed


def test_a_damping_ratio_given_by_the_source_is_the_one_judged(cfg):
    """Folds of another kind give their own modal ratio: 0.25 on every step breaks the 0.2
    limit whatever β, P, M and K say (the baseline's own ζ is 0.195)."""
    b = baseline()
    row = diagnostics.glide_verdict(changed(b, damping_ratio=np.full(N, 0.25)), cfg)
    assert row["damping_ratio_max"] == pytest.approx(0.25) and row["failed"] == "damping_ratio_max"
    row = diagnostics.glide_verdict(changed(b, damping_ratio=np.full(N, 0.25), damping_ratio_checked=False), cfg)
    assert row["passes"]


def test_the_powers_of_the_baseline(cfg):
    """Lungs: p_sub times the mean flow; tract: 1.03 p_sub times the flow while open, which
    is all the flow (U = 0 while closed), up to the steps into and out of closure."""
    b = baseline()
    row = diagnostics.glide_verdict(b, cfg)
    mean_flow = np.mean(0.5 * (b.flow[1:] + b.flow[:-1]))
    assert row["lung_power_w"] == pytest.approx(P_SUB * mean_flow, rel=1e-12)
    assert row["power_ratio_mean"] == pytest.approx(row["tract_power_w"] / row["lung_power_w"], rel=1e-12)
    # every window alike: the glide's ratio is the windows' (up to the steps between windows)
    assert 1.0 < row["power_ratio_mean"] == pytest.approx(row["power_ratio"], rel=1e-4)


def test_a_damping_ratio_not_judged_does_not_stop_the_later_limits(cfg):
    """ζ 0.21 set by the damping law and β at a clip on 2 % of the steps: only the clip fails."""
    b = baseline()
    beta = np.where(b.beta > BETA_CLIP[0], 0.042, b.beta)
    beta[3000:3120] = BETA_CLIP[0]
    row = diagnostics.glide_verdict(changed(b, beta=beta, damping_ratio_checked=False), cfg)
    assert row["failed"] == "beta_limit_fraction"


def test_a_minority_of_frames_off_in_a_window_does_not_move_its_median(cfg):
    """4 of the 10 frames of one window 8 Hz off at dt/2, the other 6 at 4.9 Hz: the window's
    median is 4.9 Hz, within the limit (frame by frame, not the largest frame)."""
    b = baseline()
    row = diagnostics.glide_verdict(changed(b, f0_half_step=_frames(b.f0_half_step, slice(190, 194), 308.0)), cfg)
    assert row["step_f0_diff_hz"] == pytest.approx(4.9) and row["passes"]


def test_an_opening_of_half_a_micrometre_is_open(cfg):
    """closed_below_mm = 1e-6 mm (1 nm): at ΔW1 = 0.5 µm the glottis is open, and a flow of
    1.2 V_B h ΔW1 there is an exit velocity of 1.2 V_B, which breaks the limit."""
    b = baseline()
    opening, flow = b.opening.copy(), b.flow.copy()
    opening[N - 10] = 5e-7
    flow[N - 10] = 1.2 * V_B * WIDTH * 5e-7
    row = diagnostics.glide_verdict(changed(b, opening=opening, flow=flow), cfg)
    assert row["velocity_over_bernoulli_max"] == pytest.approx(1.2, rel=1e-9)
    assert row["failed"] == "velocity_over_bernoulli_max"


def test_the_reported_figures_of_the_baseline(cfg):
    """Every column of physics.csv but the glide's identity and operating point, with the
    baseline's values: exit velocity 1.08 V_B (V_B = sqrt(2 · 600 / 1.2) = 31.6 m/s), over the
    drive 1.08 too (p_c ≥ 0 adds nothing), transglottal limit V_B (min p_c = 0), β 1e-4 to
    0.039 kg/s, ζ from 5 · 1e-4 = 5e-4 to 0.195."""
    row = diagnostics.glide_verdict(baseline(), cfg)
    identity = {"glide", "source", "vowel", "direction", "feedback", "duration_s", "p_sub_pa", "operating_point"}
    assert set(row) == set(diagnostics.PHYSICS_COLUMNS) - identity
    assert row["velocity_max_m_s"] == pytest.approx(1.08 * V_B, rel=1e-12)
    assert row["bernoulli_limit_m_s"] == pytest.approx(V_B, rel=1e-12)
    assert row["velocity_over_drive_max"] == pytest.approx(1.08, rel=1e-12)
    assert row["transglottal_limit_m_s"] == pytest.approx(V_B, rel=1e-12)
    assert row["velocity_over_transglottal_max"] == pytest.approx(1.08, rel=1e-12)
    assert (row["beta_min_kg_s"], row["beta_max_kg_s"]) == pytest.approx((1e-4, ZETA / 5.0), rel=1e-12)
    assert (row["damping_ratio_min"], row["damping_ratio_max"]) == pytest.approx((5e-4, ZETA), rel=1e-9)


def test_a_negative_counter_pressure_raises_the_transglottal_and_the_drive_limits(cfg):
    """p_c = −200 Pa on one closed-phase sample: the transglottal limit is
    sqrt(2 (600 + 200) / 1.2) = 36.5 m/s; the drive's counter pressure there (no flow) leaves
    velocity_over_drive_max at 1.08, and the verdict unchanged."""
    b = baseline()
    p_c = b.p_c.copy()
    closed = int(np.flatnonzero(b.opening <= 0)[0])
    p_c[closed] = -200.0
    row = diagnostics.glide_verdict(changed(b, p_c=p_c, p_drive=p_c), cfg)
    assert row["transglottal_limit_m_s"] == pytest.approx(np.sqrt(2 * 800 / RHO), rel=1e-12)
    assert row["velocity_over_transglottal_max"] == pytest.approx(1.08 * V_B / np.sqrt(2 * 800 / RHO), rel=1e-12)
    assert row["velocity_over_drive_max"] == pytest.approx(1.08, rel=1e-12) and row["passes"]


def test_chaos_difference_of_tracks_never_voiced_together():
    """No frame voiced in both: no f0 difference (0), and each one-sided frame counts."""
    a = np.array([300.0, np.nan, np.nan])
    b = np.array([np.nan, 301.0, np.nan])
    assert diagnostics.chaos_difference(a, b, 1.0) == (0.0, 2)


JUMP = {"n_jumps": 1, "jump_from_hz": 490.0, "jump_to_hz": 610.0, "lock_f0_hz": 640.0}


@pytest.mark.parametrize(
    ("half_step", "expected"),
    [
        ({}, 0.0),  # the same figures: no difference
        ({"lock_f0_hz": np.nan}, np.inf),  # a lock in one run only
        ({"jump_from_hz": np.nan}, np.inf),
    ],
)
def test_step_difference_of_jump_figures(half_step, expected):
    assert diagnostics.step_difference(JUMP, dict(JUMP, **half_step)) == expected


def test_step_difference_skips_a_figure_undefined_in_both_runs():
    """jump_from undefined in both runs, lock 2 Hz apart: the difference is 2 Hz."""
    a = dict(JUMP, jump_from_hz=np.nan)
    assert diagnostics.step_difference(a, dict(a, lock_f0_hz=642.0)) == pytest.approx(2.0)


def test_track_difference_windows_start_at_the_first_frame():
    """Windows of 2 frames: (0, 1) with |diff| 20 and 0, median 10; (2, 3) with 0: the
    largest is 10 Hz. Windows of 1 frame: the largest frame, 20 Hz."""
    a = np.full(4, 100.0)
    b = np.array([120.0, 100.0, 100.0, 100.0])
    assert diagnostics.track_difference(a, b, 2) == (10.0, 0.0)
    assert diagnostics.track_difference(a, b, 1) == (20.0, 0.0)


def test_interval_mean_power_needs_two_samples_of_the_same_length():
    assert diagnostics.interval_mean_power(np.array([2.0, 4.0]), np.array([1.0, 3.0])) == pytest.approx(6.0)
    for p, u in ((np.ones(1), np.ones(1)), (np.ones(3), np.ones(4))):
        with pytest.raises(ValueError, match="^pressure and flow must be arrays of the same length >= 2$"):
            diagnostics.interval_mean_power(p, u)


def test_windows_of_two_samples_and_a_signal_shorter_than_a_window():
    """Windows of 2: RMS of [3, 4] and [0, 0] (the fifth sample, a partial window, is left
    out); a signal of 3 samples in windows of 10 is one window of all of it."""
    np.testing.assert_allclose(diagnostics.windowed_rms(np.array([3.0, 4.0, 0.0, 0.0, 9.0]), 2), [np.sqrt(12.5), 0.0])
    np.testing.assert_allclose(diagnostics.windowed_rms(np.array([9.0, 0.0, 0.0]), 10), [np.sqrt(27.0)])
    assert diagnostics.windowed_rms(np.arange(19.0), 10).size == 1  # 2 n − 1 samples: one whole window


def test_beta_at_a_clip_within_one_part_in_a_billion_of_beta_max():
    """β_max = 0.5 kg/s: the tolerance is 1e-9 β_max = 5e-10 kg/s. β = 0.5 − 3e-10 is at the
    clip, 0.5 − 7e-10 is not."""
    beta = np.array([0.2, 0.5 - 3e-10, 0.5 - 7e-10, 0.2])
    assert diagnostics.beta_limit_fraction(beta, 1e-4, 0.5, True) == 0.25


def test_a_difference_of_exactly_the_tolerance_is_no_chaos_frame():
    assert diagnostics.chaos_difference(np.array([300.0, 300.0]), np.array([301.0, 302.0]), 1.0) == (2.0, 1)


def test_a_positive_counter_pressure_leaves_the_transglottal_limit_at_the_lungs(cfg):
    """p_c ≥ 100 Pa throughout: the transglottal pressure never exceeds p_sub, its limit is V_B."""
    b = baseline()
    row = diagnostics.glide_verdict(changed(b, p_c=b.p_c + 100.0), cfg)
    assert row["transglottal_limit_m_s"] == pytest.approx(V_B, rel=1e-12)
