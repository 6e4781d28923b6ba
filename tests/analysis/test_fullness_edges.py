"""Edge cases of fullness and the Duration Ratio, each with its expected value derived by hand.

With f_low = 200 Hz and γ = 2^(1/5) the critical frequencies are f_A = 200·2^0.2,
f_a = 200·2^0.4, f_b = 200·2^0.6, f_B = 200·2^0.8 Hz, and the ten fullness bands of
[f_A, f_B] (0.6 octave) are 0.06 octave wide: band j is [200·2^(0.2 + 0.06 j),
200·2^(0.26 + 0.06 j)), the top band closed at f_B.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from modallock import dr
from modallock.analysis.glides import glide_fullness

HAND_EDGES = 200.0 * 2.0 ** (0.2 + 0.06 * np.arange(11))  # by hand, see the module docstring
HAND_CRITICAL = tuple(200.0 * 2.0**e for e in (0.2, 0.4, 0.6, 0.8))
# "exactly at" an edge means at the float the code computes for it (equal to the hand
# values to 1e-13, the first test)
EDGES = dr.band_edges()
F_A, F_a, F_b, F_B = dr.critical_frequencies()
EPS = 1e-9  # relative: "just inside" / "just outside"
TREATMENT = dict(dr.DEFAULT_TREATMENT)


def test_band_edges_are_the_hand_derived_ones():
    np.testing.assert_allclose(dr.band_edges(), HAND_EDGES, rtol=1e-13)
    assert dr.critical_frequencies() == pytest.approx(HAND_CRITICAL, rel=1e-13)


@pytest.mark.parametrize("j", range(11))
def test_each_band_edge_belongs_to_the_band_above_it_and_f_b_to_the_top_band(j):
    """An f0 exactly at edge j lies in band j (bands are closed below); f_B = edge 10 in the
    top band 9. Just below edge j: band j − 1 (none below f_A); just above: band j (none
    above f_B)."""
    occupied = lambda f: list(np.flatnonzero(dr.band_occupancy(np.array([f]))))  # noqa: E731
    assert occupied(EDGES[j]) == [min(j, 9)]
    assert occupied(EDGES[j] * (1 - EPS)) == ([j - 1] if j > 0 else [])
    assert occupied(EDGES[j] * (1 + EPS)) == ([j] if j < 10 else [])


def test_one_value_per_band_is_full_and_any_band_missing_is_not():
    """The band centres 200·2^(0.23 + 0.06 j) fill all ten bands; leaving out band j (the
    bottom one included) leaves that band empty: not full."""
    centres = 200.0 * 2.0 ** (0.23 + 0.06 * np.arange(10))
    assert dr.is_full(centres)
    for j in range(10):
        assert not dr.is_full(np.delete(centres, j)), j
    # the ends just inside f_A and f_B stand for the bottom and the top band
    ends = np.r_[F_A * (1 + EPS), centres[1:9], F_B * (1 - EPS)]
    assert dr.is_full(ends)
    # just outside, they count for nothing
    assert not dr.is_full(np.r_[F_A * (1 - EPS), centres[1:]])
    assert not dr.is_full(np.r_[centres[:9], F_B * (1 + EPS)])


def _rising(top_hz: float, step_s: float = 0.01):
    """f0 rising log-linearly at 1 octave/s from 165 Hz to ``top_hz``."""
    t = np.arange(0.0, math.log2(top_hz / 165.0) + 1e-9, step_s)
    return t, 165.0 * 2.0**t


def test_an_octave_error_does_not_make_a_glide_full():
    """The voice rises to 333 Hz, below the top band [200·2^0.74, f_B] = [334.0, 348.2] Hz:
    not full. One frame at 171.3 Hz read an octave up (342.6 Hz, inside the top band) is an
    octave error (its neighbours 169.7 and 172.9 Hz agree, it is 2× their log-mean): it is
    dropped from the bands and the glide stays not full. Kept (octave_errors: keep), the
    error fills the top band and the glide is full."""
    t, f = _rising(333.0)
    assert not dr.is_full(f)
    k = int(np.argmin(abs(f - 171.3)))
    assert f[k] == pytest.approx(171.3, abs=1.0)
    f_err = f.copy()
    f_err[k] *= 2.0
    assert EDGES[9] < f_err[k] < F_B
    full, octave = glide_fullness(f_err, 200.0, dr.GAMMA, 10, TREATMENT)
    assert full is False and list(np.flatnonzero(octave)) == [k]
    full_kept, octave_kept = glide_fullness(f_err, 200.0, dr.GAMMA, 10, dict(TREATMENT, octave_errors="keep"))
    assert full_kept is True and not octave_kept.any()
    # the voice itself reaching the top band makes it full, octave errors or not
    assert glide_fullness(_rising(340.0)[1], 200.0, dr.GAMMA, 10, TREATMENT)[0] is True


def test_an_empty_glide_is_not_full():
    full, octave = glide_fullness(np.array([]), 200.0, dr.GAMMA, 10, TREATMENT)
    assert full is False and octave.size == 0


# ---------------------------------------------------------------- DR at f_A, f_a, f_b, f_B

T = np.arange(0.0, 1.001, 0.01)  # 101 frames, 0..1 s


@pytest.mark.parametrize(
    ("level", "dr_value"),
    [
        # exactly at f_A or f_B: in the outer band (closed) throughout, never in the inner: DR = 0
        (F_A, 0.0),
        (F_B, 0.0),
        # exactly at f_a or f_b: in both bands throughout: DR = 1
        (F_a, 1.0),
        (F_b, 1.0),
        # just inside f_a from below / f_b from above: both bands, DR = 1
        (F_a * (1 + EPS), 1.0),
        (F_b * (1 - EPS), 1.0),
        # just outside f_a (below) or f_b (above): outer band only, DR = 0
        (F_a * (1 - EPS), 0.0),
        (F_b * (1 + EPS), 0.0),
    ],
)
def test_a_constant_f0_at_a_critical_frequency(level, dr_value):
    """Constant f0 from 0 to 1 s: the outer interval is the whole track [0, 1]."""
    r = dr.duration_ratio(T, np.full(T.size, level))
    assert (r.t_A, r.t_B) == (0.0, 1.0)
    assert r.dr == dr_value
    if dr_value == 1.0:
        assert (r.t_a, r.t_b) == (0.0, 1.0)
    else:
        assert math.isnan(r.t_a) and math.isnan(r.t_b)


@pytest.mark.parametrize("level", [F_A * (1 - EPS), F_B * (1 + EPS)])
def test_a_constant_f0_just_outside_the_outer_band_has_no_dr(level):
    r = dr.duration_ratio(T, np.full(T.size, level))
    assert all(math.isnan(v) for v in r)


def test_crossings_are_log_linear_between_frames():
    """Frames at 0, 1, 2 s with f0 = f_A·2^−0.5, f_A·2^0.5, f_A·2^0.5: log2 f0 rises by one
    octave from frame 0 to 1, so it crosses f_A (+0.5 oct) at 0.5 s, f_a (+0.7) at 0.7 s and
    f_b (+0.9) at 0.9 s; f_B = f_A·2^0.6 lies above f_A·2^0.5, so the outer interval runs to
    the last frame: [0.5, 2], the inner a transit [0.7, 0.9]; DR = 0.2 / 1.5."""
    f = F_A * 2.0 ** np.array([-0.5, 0.5, 0.5])
    r = dr.duration_ratio(np.array([0.0, 1.0, 2.0]), f)
    assert (r.t_A, r.t_B, r.t_a, r.t_b) == pytest.approx((0.5, 2.0, 0.7, 0.9), abs=1e-12)
    assert r.dr == pytest.approx(0.2 / 1.5, abs=1e-12)


# ---------------------------------------------------------------- ties


def _two_segments(first_hz: float, second_hz: float):
    """Two voiced runs of 51 frames (0.5 s each), 0–0.5 s and 0.6–1.1 s, apart by an
    unvoiced gap (max_gap_s = 0 breaks there): two outer intervals of exactly equal length."""
    t = np.round(np.arange(0.0, 1.1001, 0.01), 10)
    f = np.full(t.size, np.nan)
    f[t <= 0.5] = first_hz
    f[t >= 0.6] = second_hz
    return t, f


def test_an_exact_tie_of_outer_intervals_takes_the_one_with_the_longer_inner_interval():
    """240 Hz lies in [f_A, f_a) (outer band only), 280 Hz in [f_a, f_b] (both). The two
    outer intervals [0, 0.5] and [0.6, 1.1] are equally long; the one with the longer inner
    interval wins: the second, whose inner interval is all of it: t_A = t_a = 0.6,
    t_B = t_b = 1.1, DR = 1. Reversed in time the same interval wins (DR = 1 again), so the
    DR of a tie does not depend on the direction of the glide."""
    t, f = _two_segments(240.0, 280.0)
    r = dr.duration_ratio(t, f, max_gap_s=0.0)
    assert (r.t_A, r.t_B, r.t_a, r.t_b) == pytest.approx((0.6, 1.1, 0.6, 1.1), abs=1e-12)
    assert r.dr == pytest.approx(1.0, abs=1e-12)
    rev = dr.duration_ratio(-t[::-1], f[::-1], max_gap_s=0.0)
    assert (rev.t_A, rev.t_B) == pytest.approx((-1.1, -0.6), abs=1e-12) and rev.dr == pytest.approx(1.0, abs=1e-12)


def test_a_tie_in_both_lengths_takes_the_earliest_interval():
    """Both runs at 280 Hz: equal outer and inner lengths; the earliest, [0, 0.5], is taken."""
    t, f = _two_segments(280.0, 280.0)
    r = dr.duration_ratio(t, f, max_gap_s=0.0)
    assert (r.t_A, r.t_B) == pytest.approx((0.0, 0.5), abs=1e-12) and r.dr == pytest.approx(1.0, abs=1e-12)


def test_a_longer_outer_interval_wins_over_a_longer_inner_one():
    """The first run one frame longer (0–0.51 s at 240 Hz, outer 0.51 s, no inner) beats the
    second (0.6–1.1 s at 280 Hz, 0.5 s) although its inner interval is empty: DR = 0."""
    t, f = _two_segments(240.0, 280.0)
    f[np.isclose(t, 0.51)] = 240.0
    r = dr.duration_ratio(t, f, max_gap_s=0.0)
    assert (r.t_A, r.t_B) == pytest.approx((0.0, 0.51), abs=1e-12)
    assert r.dr == 0.0 and math.isnan(r.t_a)


# ---------------------------------------------------------------- the options, each on its own


def test_fewer_bands_and_another_gamma_move_the_bands():
    """n_bands = 5 on the default range: edges 200·2^(0.2 + 0.12 j); one value in the lower
    half of each of the five bands, 200·2^(0.23 + 0.12 j), makes a glide full for 5 bands but
    not for 10 (it lies in bands 0, 2, 4, 6, 8 of ten).
    γ = 2^(1/4), f_low = 200 Hz: f_A = 200·2^0.25, f_B = 200·2^1 = 400 Hz."""
    np.testing.assert_allclose(dr.band_edges(n_bands=5), 200.0 * 2.0 ** (0.2 + 0.12 * np.arange(6)), rtol=1e-13)
    lower5 = 200.0 * 2.0 ** (0.23 + 0.12 * np.arange(5))
    assert dr.is_full(lower5, n_bands=5) and not dr.is_full(lower5)
    assert list(np.flatnonzero(dr.band_occupancy(lower5))) == [0, 2, 4, 6, 8]
    gamma = 2.0**0.25
    np.testing.assert_allclose(dr.band_edges(200.0, gamma, 1), [200.0 * 2.0**0.25, 400.0], rtol=1e-13)
    assert dr.is_full(np.array([390.0]), 200.0, gamma, 1) and not dr.is_full(np.array([390.0]), 200.0, gamma, 2)
    with pytest.raises(ValueError, match="n_bands must be >= 1, got 0"):
        dr.band_occupancy(np.array([300.0]), n_bands=0)


def test_a_gap_of_exactly_max_gap_is_bridged():
    """On a 10 ms grid (np.arange) the frames 0.09 s and 0.14 s lie a few 1e-17 s more than
    0.05 s apart in floating point: a gap that long is still bridged at max_gap_s = 0.05 (the
    rule's relative slack of 1e-12), and at max_gap_s = 0.049 it is not."""
    t = np.arange(0.0, 0.3, 0.01)
    f = np.full(t.size, 280.0)
    f[10:14] = np.nan  # unvoiced from 0.10 to 0.13 s: the span is t[14] − t[9]
    assert t[14] - t[9] > 0.05
    assert np.isfinite(dr.treat_f0(t, f, max_gap_s=0.05)).all()
    assert np.isnan(dr.treat_f0(t, f, max_gap_s=0.049)[10:14]).all()


def test_an_empty_track_has_no_dr():
    r = dr.duration_ratio(np.array([]), np.array([]))
    assert all(math.isnan(v) for v in r)


def _octave_error_track():
    """A log-linear rise, 200 -> 400 Hz over 1.5 s in 3.75 ms frames, with the frame nearest
    1.0 s (about 283 Hz) read an octave up."""
    t = np.arange(0.0, 2.0, 0.00375)
    f = 200.0 * 2.0 ** np.clip((t - 0.25) / 1.5, 0.0, 1.0)
    k = int(np.argmin(abs(t - 1.0)))
    f_err = f.copy()
    f_err[k] *= 2.0
    return t, f, f_err, k


@pytest.mark.parametrize("mode", ["drop", "fix", "keep"])
def test_octave_error_frames_are_found_whatever_the_treatment(mode):
    """The mask names the octave error whether it is dropped, fixed or kept."""
    _, _, f_err, k = _octave_error_track()
    assert list(np.flatnonzero(dr.octave_error_frames(f_err, octave_errors=mode))) == [k]


def test_treat_f0_drops_or_fixes_the_octave_error():
    """drop with max_gap_s = 0: the frame becomes unvoiced; fix: it comes back to f/2."""
    t, f, f_err, k = _octave_error_track()
    dropped = dr.treat_f0(t, f_err, octave_errors="drop", max_gap_s=0.0)
    assert np.isnan(dropped[k]) and np.isfinite(np.delete(dropped, k)).all()
    assert dr.treat_f0(t, f_err, octave_errors="fix")[k] == pytest.approx(f[k], rel=1e-12)


@pytest.mark.parametrize(
    "opts",
    [
        dict(octave_errors="drop", max_gap_s=0.0),
        dict(octave_errors="fix"),
        dict(octave_errors="drop", octave_max_frames=0, max_gap_s=0.0),
    ],
)
def test_the_batch_applies_the_octave_treatment_as_single_calls_do(opts):
    """With the error dropped and no bridging the outer interval is split at the error
    (shorter than 0.9 s); fixed, the glide is the log-linear one (DR 1/3); with
    octave_max_frames = 0 the error is kept and splits it too."""
    t, f, f_err, _ = _octave_error_track()
    batch = dr.duration_ratio_batch(t, np.vstack([f, f_err]), gamma=dr.GAMMA, **opts)
    single = [dr.duration_ratio(t, x, **opts) for x in (f, f_err)]
    for k, field in enumerate(dr.DurationRatio._fields):
        np.testing.assert_allclose(batch[k], [s[k] for s in single], rtol=0, atol=1e-12, err_msg=field)
    assert batch.dr[0] == pytest.approx(1 / 3, abs=1e-9)
    assert (batch.t_B[1] - batch.t_A[1] < 0.5) == (opts.get("octave_errors") == "drop")


def test_the_batch_takes_gamma_and_names_a_bad_shape():
    """γ = 2^(1/4), f0 = 200·2^t (1 octave/s, 0–1.5 s): f_A, f_a, f_b, f_B lie 0.25, 0.5, 0.75,
    1 octave above 200 Hz, crossed at t = 0.25, 0.5, 0.75, 1.0 s: DR = 0.25/0.75."""
    t = np.arange(0.0, 1.5, 0.00375)
    r = dr.duration_ratio_batch(t, (200.0 * 2.0**t)[None, :], gamma=2.0**0.25)
    assert r.dr[0] == pytest.approx(1 / 3, abs=1e-9)
    assert (r.t_A[0], r.t_B[0]) == pytest.approx((0.25, 1.0), abs=1e-9)
    with pytest.raises(ValueError, match=r"two-dimensional \(glides x frames\)"):
        dr.duration_ratio_batch(t, np.zeros((1, 1, t.size)))


def test_glide_fullness_follows_the_treatment_and_the_band_count():
    """With octave_max_frames = 0 no frame is an octave error, so the error of
    test_an_octave_error_does_not_make_a_glide_full fills the top band: full. With five
    bands the voice's rise to 333 Hz (above 200·2^0.68 = 320.2 Hz, the top band's lower edge)
    is full without it. The mask is boolean either way."""
    t, f = _rising(333.0)
    k = int(np.argmin(abs(f - 171.3)))
    f_err = f.copy()
    f_err[k] *= 2.0
    full, octave = glide_fullness(f_err, 200.0, dr.GAMMA, 10, dict(TREATMENT, octave_max_frames=0))
    assert full is True and octave.dtype == bool and not octave.any()
    assert glide_fullness(f, 200.0, dr.GAMMA, 5, TREATMENT)[0] is True
    assert glide_fullness(f, 200.0, dr.GAMMA, 10, dict(TREATMENT, octave_errors="keep"))[1].dtype == bool


def test_the_batch_names_times_that_do_not_fit_the_tracks():
    with pytest.raises(ValueError, match=r"time_s shape \(2, 5\) does not match f0_hz shape \(3, 5\)"):
        dr.duration_ratio_batch(np.tile(np.arange(5.0), (2, 1)), np.full((3, 5), 280.0))


def test_a_falling_transit_through_the_whole_band_between_two_frames():
    """Frames at 0, 1, 3 s, log2(f0/f_A) = −0.3, +0.9, −0.3: a rise through the band in 1 s
    (outer [0.25, 0.75] s) and a fall through it in 2 s: f_B (+0.6) at 1 + 2·0.3/1.2 = 1.5 s,
    f_A at 1 + 2·0.9/1.2 = 2.5 s, f_b (+0.4) at 1 + 2·0.5/1.2 and f_a (+0.2) at 1 + 2·0.7/1.2 s.
    The fall is the longer outer interval: t_A = 1.5, t_B = 2.5, DR = (1/3 s)/(1 s)."""
    f = F_A * 2.0 ** np.array([-0.3, 0.9, -0.3])
    r = dr.duration_ratio(np.array([0.0, 1.0, 3.0]), f)
    assert (r.t_A, r.t_B) == pytest.approx((1.5, 2.5), abs=1e-12)
    assert (r.t_a, r.t_b) == pytest.approx((1 + 2 * 0.5 / 1.2, 1 + 2 * 0.7 / 1.2), abs=1e-12)
    assert r.dr == pytest.approx(1 / 3, abs=1e-12)


def test_outer_intervals_longer_by_more_than_the_tie_tolerance_are_not_tied():
    """On a time axis 1000 s from its origin, the run at 240 Hz (outer band only) is 1e-10 s
    longer than the run at 280 Hz (both bands): more than the tie tolerance, 1e-12 of the
    track's span (1.1 s), so the longer wins and DR = 0."""
    t0 = 1000.0
    first = t0 + np.linspace(0.0, 0.5 + 1e-10, 51)
    second = t0 + 0.6 + np.linspace(0.0, 0.5, 51)
    t = np.r_[first, t0 + 0.55, second]
    f = np.r_[np.full(51, 240.0), np.nan, np.full(51, 280.0)]
    r = dr.duration_ratio(t, f, max_gap_s=0.0)
    assert r.t_A == pytest.approx(t0, abs=1e-9) and r.dr == 0.0


def test_two_equally_long_inner_intervals_report_the_earliest():
    """One outer interval [0, 1] s at 240 Hz with 280 Hz (inner band) on 0.2–0.3 s and on
    0.6–0.7 s: the inner intervals are equally long, the earliest is reported (its ends
    interpolated log-linearly between the 10 ms frames)."""
    t = np.round(np.arange(0.0, 1.0001, 0.01), 10)
    f = np.full(t.size, 240.0)
    f[(t >= 0.2 - 1e-9) & (t <= 0.3 + 1e-9)] = 280.0
    f[(t >= 0.6 - 1e-9) & (t <= 0.7 + 1e-9)] = 280.0
    r = dr.duration_ratio(t, f)
    assert 0.19 < r.t_a < 0.2 and 0.3 < r.t_b < 0.31


def test_a_single_voiced_frame_in_the_band_is_an_outer_interval_of_zero_length():
    """One frame at 240 Hz between unvoiced ones (max_gap_s = 0): t_A = t_B = 0.01 s, and a
    DR of a zero-length interval is undefined (NaN)."""
    r = dr.duration_ratio(np.array([0.0, 0.01, 0.02]), np.array([np.nan, 240.0, np.nan]), max_gap_s=0.0)
    assert (r.t_A, r.t_B) == (0.01, 0.01) and math.isnan(r.dr)


def test_an_inner_band_touched_at_one_frame_is_an_inner_interval_of_zero_length():
    """240 Hz, exactly f_a, 240 Hz: the inner band is reached at t = 0.01 s only, t_a = t_b =
    0.01 s, DR = 0 (not "no inner interval": t_a is defined)."""
    r = dr.duration_ratio(np.array([0.0, 0.01, 0.02]), np.array([240.0, F_a, 240.0]))
    assert (r.t_a, r.t_b) == (0.01, 0.01) and r.dr == 0.0


@pytest.mark.parametrize("k", [1, -2])
def test_an_octave_error_next_to_either_end_is_found(k):
    """The second frame and the second-to-last frame (each with a neighbour on both sides) can
    be octave errors: 20 frames at 280 Hz with one read at 560 Hz."""
    f = np.full(20, 280.0)
    f[k] = 560.0
    assert list(np.flatnonzero(dr.octave_error_frames(f))) == [k % 20]


def test_octave_max_frames_of_one_treats_a_single_frame():
    """octave_max_frames = 1: a one-frame error is dropped, a two-frame one is kept."""
    f = np.full(20, 280.0)
    f[5] = 560.0
    assert list(np.flatnonzero(dr.octave_error_frames(f, octave_max_frames=1))) == [5]
    f[6] = 560.0
    assert not dr.octave_error_frames(f, octave_max_frames=1).any()


def test_a_rising_transit_after_a_falling_one():
    """Frames at 0, 1, 3 s, log2(f0/f_A) = +0.9, −0.3, +0.9: a fall through the band in 1 s
    (outer [0.25, 0.75] s), then a rise in 2 s, the longer: f_A at 1 + 2·0.3/1.2 = 1.5 s,
    f_B (+0.6) at 1 + 2·0.9/1.2 = 2.5 s; DR 1/3."""
    f = F_A * 2.0 ** np.array([0.9, -0.3, 0.9])
    r = dr.duration_ratio(np.array([0.0, 1.0, 3.0]), f)
    assert (r.t_A, r.t_B) == pytest.approx((1.5, 2.5), abs=1e-12) and r.dr == pytest.approx(1 / 3, abs=1e-12)


def test_duration_ratio_takes_gamma_and_names_a_two_dimensional_track():
    """As the batch test: γ = 2^(1/4), f0 = 200·2^t: t_A = 0.25 s, t_B = 1 s, DR 1/3."""
    t = np.arange(0.0, 1.5, 0.00375)
    r = dr.duration_ratio(t, 200.0 * 2.0**t, gamma=2.0**0.25)
    assert (r.t_A, r.t_B) == pytest.approx((0.25, 1.0), abs=1e-9) and r.dr == pytest.approx(1 / 3, abs=1e-9)
    with pytest.raises(
        ValueError, match="^f0_hz must be one-dimensional, got shape \\(2, 3\\); use duration_ratio_batch$"
    ):
        dr.duration_ratio(np.arange(3.0), np.full((2, 3), 280.0))


def test_an_octave_error_at_the_second_frame_of_a_glide():
    """A rise of 1 octave/s in 10 ms frames with the second frame read an octave up: found (the
    step into it from the first frame is an octave, whatever the last frame of the glide is)."""
    t = np.arange(0.0, 1.0, 0.01)
    f = 200.0 * 2.0**t
    f[1] *= 2.0
    assert list(np.flatnonzero(dr.octave_error_frames(f))) == [1]


@pytest.mark.parametrize(
    ("time_s", "f0_hz", "message"),
    [
        (np.arange(4.0), np.full(3, 280.0), "^time_s has 4 frames but f0_hz has 3$"),
        (np.array([0.0, np.inf, 2.0]), np.full(3, 280.0), "^time_s must be finite$"),
        (np.array([1.0, 0.0]), np.full(2, 280.0), "^time_s must be strictly increasing$"),
        (np.array([0.0, 1.0, 1.0]), np.full(3, 280.0), "^time_s must be strictly increasing$"),
    ],
)
def test_bad_time_axes_are_named(time_s, f0_hz, message):
    with pytest.raises(ValueError, match=message):
        dr.duration_ratio(time_s, f0_hz)


# ---------------------------------------------------------------- octave errors, rule by rule


def _flat(n: int = 30, hz: float = 280.0) -> np.ndarray:
    return np.full(n, hz)


@pytest.mark.parametrize(("cents_off", "is_error"), [(150.0, True), (-150.0, True), (250.0, False), (-250.0, False)])
def test_an_octave_error_is_within_the_tolerance_of_an_octave(cents_off, is_error):
    """octave_tolerance_cents = 200: a frame 1200 ± 150 cents above its neighbours is an
    octave error, 1200 ± 250 cents is not."""
    f = _flat()
    f[10] = 280.0 * 2.0 ** ((1200.0 + cents_off) / 1200.0)
    assert list(np.flatnonzero(dr.octave_error_frames(f))) == ([10] if is_error else [])


def test_the_neighbours_of_an_octave_error_must_agree():
    """Left 280 Hz, right 300 cents higher, the frame between at 560 Hz: the enclosing frames
    differ by more than the tolerance, so it is no octave error (it may be a jump)."""
    f = np.r_[np.full(10, 280.0), 560.0, np.full(10, 280.0 * 2.0**0.25)]
    assert not dr.octave_error_frames(f).any()


def test_a_run_with_frames_on_both_sides_of_the_line_is_no_octave_error():
    """280, 560, 140, 280 Hz: one frame an octave up, the next an octave down: not one error."""
    f = _flat()
    f[10], f[11] = 560.0, 140.0
    assert not dr.octave_error_frames(f).any()


def test_a_two_frame_run_below_is_fixed_up_by_an_octave_and_a_second_error_is_found_too():
    """Frames 5–6 an octave down and frame 20 an octave up: all three are found; "fix" moves
    5–6 up and 20 down, back to 280 Hz."""
    t = np.arange(30) * 0.01
    f = _flat()
    f[5:7] = 140.0
    f[20] = 560.0
    assert list(np.flatnonzero(dr.octave_error_frames(f))) == [5, 6, 20]
    np.testing.assert_allclose(dr.treat_f0(t, f, octave_errors="fix"), 280.0, rtol=1e-12)


def test_a_run_without_a_voiced_frame_after_it_is_no_octave_error():
    """The last two frames an octave up (no frame after them), or an octave-up frame followed
    by an unvoiced one: no enclosing pair, no octave error."""
    f = _flat()
    f[-2:] = 560.0
    assert not dr.octave_error_frames(f).any()
    g = _flat()
    g[10], g[11] = 560.0, np.nan
    assert not dr.octave_error_frames(g).any()


def test_an_octave_error_just_after_an_unvoiced_frame():
    """Frame 9 unvoiced, frame 10 at 280 Hz, frame 11 an octave up: frame 11 is found (its left
    neighbour is voiced although the one before that is not)."""
    f = _flat()
    f[9], f[11] = np.nan, 560.0
    assert list(np.flatnonzero(dr.octave_error_frames(f))) == [11]


# ---------------------------------------------------------------- the options' bounds


def test_the_octave_tolerance_is_in_cents_of_1200_per_octave():
    """octave_tolerance_cents = 150: a frame 1349.95 cents above its neighbours (149.95 cents
    off the octave) is an octave error; 150.05 cents off is not."""
    for off, found in ((149.95, True), (150.05, False)):
        f = _flat()
        f[10] = 280.0 * 2.0 ** ((1200.0 + off) / 1200.0)
        assert dr.octave_error_frames(f, octave_tolerance_cents=150.0).any() == found


@pytest.mark.parametrize(
    ("options", "message"),
    [
        ({"octave_max_frames": -1}, "^octave_max_frames must be >= 0, got -1$"),
        ({"octave_tolerance_cents": 600.0}, r"^octave_tolerance_cents must be in \[0, 600\), got 600.0$"),
        ({"octave_tolerance_cents": -1.0}, r"^octave_tolerance_cents must be in \[0, 600\), got -1.0$"),
    ],
)
def test_option_values_out_of_range_are_named(options, message):
    with pytest.raises(ValueError, match=message):
        dr.duration_ratio(np.arange(3.0), np.full(3, 280.0), **options)


def test_a_tolerance_of_zero_cents_still_finds_an_exact_octave():
    f = _flat()
    f[10] = 560.0
    assert list(np.flatnonzero(dr.octave_error_frames(f, octave_tolerance_cents=0.0))) == [10]


def test_critical_frequencies_need_a_positive_f_low_and_gamma_above_one():
    assert dr.critical_frequencies(0.5, 2.0) == (1.0, 2.0, 4.0, 8.0)
    with pytest.raises(ValueError, match="^need f_low_hz > 0 and gamma > 1, got 0.0, 2.0$"):
        dr.critical_frequencies(0.0, 2.0)


def test_zero_negative_and_infinite_f0_are_unvoiced_without_a_warning():
    import warnings

    t = np.arange(6) * 0.01
    f = np.array([280.0, 0.0, -5.0, np.inf, np.nan, 280.0])
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        treated = dr.treat_f0(t, f, max_gap_s=0.0)
    assert np.isnan(treated[1:5]).all() and treated[0] == treated[5] == pytest.approx(280.0)


@pytest.mark.parametrize(
    ("options", "message"),
    [
        ({"octave_errors": "ignore"}, "^octave_errors must be one of keep, drop, fix, got 'ignore'$"),
        ({"max_gap_s": -0.01}, r"^max_gap_s must be >= 0 \(inf bridges every gap\), got -0.01$"),
    ],
)
def test_the_treatment_errors_name_the_allowed_values(options, message):
    with pytest.raises(ValueError, match=message):
        dr.duration_ratio(np.arange(3.0), np.full(3, 280.0), **options)
