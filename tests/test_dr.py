"""The Duration Ratio (paper, "Quantification of the jumping pattern") and fullness."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from modallock.dr import (
    DurationRatio,
    band_edges,
    critical_frequencies,
    duration_ratio,
    duration_ratio_batch,
    is_full,
    octave_error_frames,
    treat_f0,
)

F_A, F_a, F_b, F_B = critical_frequencies()


def loglinear(t, f_start=200.0, f_end=400.0, t0=0.25, T=1.5):
    """Reference-like glide: constant, log-linear over T, constant."""
    u = np.clip((np.asarray(t) - t0) / T, 0.0, 1.0)
    return f_start * (f_end / f_start) ** u


def test_critical_frequencies_match_the_paper():
    # paper: f_A ≈ 230 Hz, f_a ≈ 264 Hz, f_b ≈ 303 Hz, f_B ≈ 348 Hz, gamma ≈ 1.148698
    assert [round(f) for f in (F_A, F_a, F_b, F_B)] == [230, 264, 303, 348]
    assert F_a / F_A == pytest.approx(1.148698, abs=1e-6)
    assert critical_frequencies(100.0, 2.0) == (200.0, 400.0, 800.0, 1600.0)
    with pytest.raises(ValueError):
        critical_frequencies(200.0, 1.0)


# Fig. "i_glide": a fast falling [i]; knots (time s, log2(f0 / 200 Hz)). The trajectory
# crosses f_B at 0.52 s, f_b at 0.77 s, f_a at 1.03 s (a fast downward movement), comes
# back into the mid band briefly (1.10-1.18 s, a shorter inner interval) and crosses f_A
# at 1.59 s.
I_GLIDE_KNOTS = np.array(
    [
        (0.05, 0.98),
        (0.30, 0.97),
        (0.52, 0.80),
        (0.77, 0.60),
        (0.95, 0.45),
        (1.03, 0.40),
        (1.06, 0.33),
        (1.12, 0.43),
        (1.16, 0.43),
        (1.20, 0.36),
        (1.40, 0.30),
        (1.59, 0.20),
        (1.75, 0.05),
        (1.95, 0.03),
    ]
)


def i_glide(t):
    return 200.0 * 2.0 ** np.interp(t, I_GLIDE_KNOTS[:, 0], I_GLIDE_KNOTS[:, 1])


def test_paper_worked_example_on_a_10ms_grid():
    t = np.round(np.arange(0.05, 1.9501, 0.01), 10)
    r = duration_ratio(t, i_glide(t))
    assert (r.t_A, r.t_B) == pytest.approx((0.52, 1.59), abs=1e-9)
    assert (r.t_a, r.t_b) == pytest.approx((0.77, 1.03), abs=1e-9)
    assert round(r.dr, 3) == 0.243


def test_paper_worked_example_on_praat_frames():
    # Praat's default step for a 200 Hz floor: 0.75 / 200 = 3.75 ms, grid not on the knots
    t = 0.0517 + 0.00375 * np.arange(500)
    t = t[t <= 1.95]
    r = duration_ratio(t, i_glide(t))
    assert (r.t_A, r.t_B, r.t_a, r.t_b) == pytest.approx((0.52, 1.59, 0.77, 1.03), abs=0.004)
    assert r.dr == pytest.approx(0.243, abs=0.004)
    # the reverse (a rise) and a slow version (T = 3 s) give the same DR
    assert duration_ratio(-t[::-1], i_glide(t)[::-1]).dr == pytest.approx(r.dr, abs=1e-12)
    assert duration_ratio(2.0 * t, i_glide(t)).dr == pytest.approx(r.dr, abs=1e-12)


@pytest.mark.parametrize("direction", ["rise", "fall"])
@pytest.mark.parametrize("T", [1.5, 3.0])
def test_loglinear_full_glide_gives_one_third(direction, T):
    t = np.arange(0.0, T + 0.5, 0.00375)
    f = loglinear(t, T=T) if direction == "rise" else loglinear(t, 400.0, 200.0, T=T)
    r = duration_ratio(t, f)
    assert r.dr == pytest.approx(1 / 3, abs=1e-9)
    assert r.t_B - r.t_A == pytest.approx(0.6 * T, abs=1e-9)
    assert is_full(f)


@settings(max_examples=60, deadline=None)
@given(
    f_start=st.floats(150.0, 229.0),
    octaves=st.floats(0.62, 1.5),
    T=st.floats(0.05, 50.0),
    step=st.floats(1e-3, 0.05),
    falling=st.booleans(),
)
def test_any_loglinear_full_glide_gives_one_third(f_start, octaves, T, step, falling):
    t = np.arange(0.0, T, step * T)
    assume(t.size >= 3)
    f = f_start * 2.0 ** (octaves * t / T)
    assume(f[-1] > F_B)
    if falling:
        f = f[::-1]
    assert duration_ratio(t, f).dr == pytest.approx(1 / 3, abs=1e-9)


def random_trajectory(seed: int, n: int, voiced_fraction: float):
    rng = np.random.default_rng(seed)
    t = np.cumsum(rng.uniform(0.001, 0.02, n))
    x = np.log2(200.0) + np.clip(0.5 + np.cumsum(rng.normal(0, 0.08, n)), -0.3, 1.3)
    f = 2.0**x
    f[rng.random(n) > voiced_fraction] = np.nan
    return t, f


@settings(max_examples=150, deadline=None)
@given(
    seed=st.integers(0, 2**32 - 1),
    n=st.integers(2, 300),
    voiced=st.sampled_from([1.0, 0.9, 0.6]),
    a=st.floats(0.01, 100.0),
    shift=st.floats(-100.0, 100.0),
    max_gap_s=st.sampled_from([0.0, 0.03, math.inf]),
    octave_errors=st.sampled_from(["drop", "fix", "keep"]),
)
def test_dr_invariant_under_time_reversal_and_scaling(seed, n, voiced, a, shift, max_gap_s, octave_errors):
    t, f = random_trajectory(seed, n, voiced)
    opts = dict(max_gap_s=max_gap_s, octave_errors=octave_errors)
    r = duration_ratio(t, f, **opts)
    rev = duration_ratio(-t[::-1], f[::-1], **opts)
    # scaling time by a also scales the gap rule (a gap is a time span)
    scaled = duration_ratio(a * t + shift, f, **{**opts, "max_gap_s": a * max_gap_s})
    if math.isnan(r.dr):
        assert math.isnan(rev.dr) and math.isnan(scaled.dr)
        return
    assert 0.0 <= r.dr <= 1.0
    assert rev.dr == pytest.approx(r.dr, abs=1e-7)
    assert scaled.dr == pytest.approx(r.dr, abs=1e-7)
    assert (rev.t_B - rev.t_A) == pytest.approx(r.t_B - r.t_A, rel=1e-9, abs=1e-12)
    assert (scaled.t_B - scaled.t_A) == pytest.approx(a * (r.t_B - r.t_A), rel=1e-9, abs=1e-9)
    # nesting: [t_a, t_b] inside [t_A, t_B]
    if not math.isnan(r.t_a):
        assert r.t_A <= r.t_a <= r.t_b <= r.t_B


def test_batch_matches_single_calls():
    rows = [random_trajectory(s, 200, 0.9) for s in range(40)]
    t = np.vstack([r[0] for r in rows])
    f = np.vstack([r[1] for r in rows])
    batch = duration_ratio_batch(t, f)
    single = [duration_ratio(ti, fi) for ti, fi in zip(t, f)]
    for k in range(len(DurationRatio._fields)):
        np.testing.assert_allclose(batch[k], [s[k] for s in single], equal_nan=True)
    shared = duration_ratio_batch(t[0], f[:3])
    np.testing.assert_allclose(shared.dr, [duration_ratio(t[0], fi).dr for fi in f[:3]], equal_nan=True)


def test_jump_over_f_b_lowers_dr_and_over_f_a_raises_it():
    # paper: DR < 1/3 if the jump intersects f_b only, DR > 1/3 if it intersects f_a only
    t = np.arange(0.0, 2.0, 0.001)
    base = np.log2(loglinear(t))

    def with_jump(from_hz, size_hz):
        # f0 follows the reference up to from_hz, jumps up by size_hz within 5 ms and
        # holds there until the reference catches up (a leading modal-locking jump)
        lo, hi = np.log2(from_hz), np.log2(from_hz + size_hz)
        k = int(np.argmax(base >= lo))
        x = base.copy()
        x[k : k + 5] = np.linspace(lo, hi, 5)
        x[k + 5 :] = np.maximum(base[k + 5 :], hi)
        return 2.0**x

    assert duration_ratio(t, with_jump(290.0, 25.0)).dr < 1 / 3 - 0.05  # over f_b only
    assert duration_ratio(t, with_jump(252.0, 25.0)).dr > 1 / 3 + 0.05  # over f_a only
    assert duration_ratio(t, with_jump(360.0, 30.0)).dr == pytest.approx(1 / 3, abs=1e-9)  # above f_B


def test_no_interval_is_nan_and_empty_inner_is_zero():
    t = np.arange(0.0, 1.0, 0.01)
    r = duration_ratio(t, np.full(t.size, 210.0))
    assert all(math.isnan(v) for v in r)
    # a step from 240 Hz to 340 Hz across an unvoiced gap that breaks nothing:
    # inside the outer band throughout, never inside the inner band
    f = np.where(t < 0.5, 240.0, 340.0)
    f[50] = np.nan
    r = duration_ratio(t, f, max_gap_s=1.0)
    # bridged log-linearly, the step becomes a transit through the inner band
    assert 0 < r.dr < 0.03
    r = duration_ratio(t, f, max_gap_s=0.0)
    assert r.dr == 0.0 and math.isnan(r.t_a) and r.t_B - r.t_A == pytest.approx(0.49)


# ---------------------------------------------------------------- unvoiced frames


def test_short_unvoiced_gap_is_bridged():
    t = np.arange(0.0, 2.0, 0.005)
    f = loglinear(t)
    gap = (t > 0.95) & (t < 0.98)  # 5 frames inside the mid band, span 0.035 s
    f[gap] = np.nan
    r = duration_ratio(t, f)  # default max_gap_s = 0.05
    assert r.dr == pytest.approx(1 / 3, abs=1e-9)
    assert np.isfinite(treat_f0(t, f)).all()


def test_long_unvoiced_gap_breaks_the_interval():
    t = np.arange(0.0, 2.0, 0.005)
    f = loglinear(t)
    gap = (t > 0.95) & (t < 0.98)
    f[gap] = np.nan
    last_voiced = t[np.flatnonzero(gap)[0] - 1]
    r = duration_ratio(t, f, max_gap_s=0.02)
    # f0 enters [f_A, f_B] at 0.55 s and leaves at 1.45 s; the gap splits it and the
    # longer part (gap to 1.45 s) wins, starting at the first voiced frame after the gap
    first_after = t[np.flatnonzero(gap)[-1] + 1]
    assert r.t_A == pytest.approx(first_after)
    assert r.t_B == pytest.approx(1.45)
    assert r.t_b == pytest.approx(1.15)
    assert r.t_a == pytest.approx(first_after)
    assert r.dr == pytest.approx((1.15 - first_after) / (1.45 - first_after))
    assert last_voiced < 0.95
    assert np.isnan(treat_f0(t, f, max_gap_s=0.02)[gap]).all()


def test_leading_and_trailing_unvoiced_frames_are_not_extrapolated():
    t = np.arange(0.0, 2.0, 0.005)
    f = loglinear(t)
    f[(t < 0.7) | (t > 1.3)] = np.nan
    r = duration_ratio(t, f, max_gap_s=math.inf)
    assert r.t_A == pytest.approx(t[t >= 0.7][0])
    assert r.t_B == pytest.approx(t[t <= 1.3][-1])


# ---------------------------------------------------------------- octave errors


@pytest.mark.parametrize("factor", [2.0, 0.5])
def test_single_frame_octave_error(factor):
    t = np.arange(0.0, 2.0, 0.00375)
    f = loglinear(t)
    k = int(np.argmin(abs(t - 1.0)))  # inside the mid band (about 283 Hz)
    f[k] *= factor
    assert octave_error_frames(f).sum() == 1
    for mode in ("drop", "fix"):
        assert duration_ratio(t, f, octave_errors=mode).dr == pytest.approx(1 / 3, abs=1e-9)
    kept = duration_ratio(t, f, octave_errors="keep")
    assert kept.t_B - kept.t_A < 0.5  # the error splits [t_A, t_B] (0.9 s without it)
    fixed = treat_f0(t, f, octave_errors="fix")
    assert fixed[k] == pytest.approx(loglinear(t)[k])


def test_octave_error_runs_longer_than_the_limit_are_kept():
    t = np.arange(0.0, 2.0, 0.00375)
    f = loglinear(t)
    k = int(np.argmin(abs(t - 1.0)))
    f[k : k + 3] *= 2.0
    assert duration_ratio(t, f, octave_max_frames=3).dr == pytest.approx(1 / 3, abs=1e-9)
    kept = duration_ratio(t, f, octave_max_frames=2)
    assert kept.t_B - kept.t_A < 0.5
    assert octave_error_frames(f, octave_max_frames=0).sum() == 0


def test_a_modal_locking_jump_is_not_an_octave_error():
    t = np.arange(0.0, 2.0, 0.00375)
    f = loglinear(t)
    k = int(np.argmin(abs(t - 1.0)))
    f[k] *= 1.3  # a third of an octave up for one frame
    assert octave_error_frames(f).sum() == 0


def test_bad_treatment_options_are_rejected():
    t = np.arange(0.0, 1.0, 0.01)
    with pytest.raises(TypeError, match="unknown DR treatment"):
        duration_ratio(t, loglinear(t), max_gap=0.1)
    with pytest.raises(ValueError, match="octave_errors"):
        duration_ratio(t, loglinear(t), octave_errors="ignore")
    with pytest.raises(ValueError, match="strictly increasing"):
        duration_ratio(t[::-1], loglinear(t))


# ---------------------------------------------------------------- fullness


def test_fullness_bands():
    edges = band_edges()
    assert edges[0] == pytest.approx(F_A) and edges[-1] == pytest.approx(F_B)
    assert np.diff(np.log(edges)) == pytest.approx(np.full(10, np.log(F_B / F_A) / 10))
    t = np.arange(0.0, 2.0, 0.00375)
    f = loglinear(t)
    assert is_full(f)
    # a range that stops short of f_B misses the top band
    assert not is_full(np.minimum(f, edges[-2] * 0.999))
    # a fast jump that leaves one band without a frame
    holey = f.copy()
    holey[(f > edges[4]) & (f < edges[5])] = np.nan
    assert not is_full(holey)
    # one value per band suffices; NaN is ignored
    centres = np.sqrt(edges[:-1] * edges[1:])
    assert is_full(np.r_[centres, np.nan])
    assert is_full(np.vstack([f, holey])).tolist() == [True, False]
    assert not is_full(f, n_bands=10, f_low_hz=240.0)  # f_B = 418 Hz > 400 Hz
