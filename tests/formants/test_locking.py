"""Crossings and locking measures at F1 on constructed f0 tracks."""

import numpy as np
import pandas as pd
import pytest

from modallock.formants.locking import (
    GLIDE_F1_COLUMNS,
    LOCK_COLUMNS,
    SUBJECT_LOCK_COLUMNS,
    first_crossing,
    glide_locking,
    join_glides,
    largest_jump,
    locking_statistics,
    longest_stay,
    subject_locking,
)
from modallock.stimuli.sounds import GlideSpec

CFG = {"lock_tolerance": 0.03, "jump_band": 0.10, "jump_window_s": 0.05, "max_gap_s": 0.05}
T = np.arange(0.0, 2.25, 0.005)


def test_first_crossing_interpolates_and_is_nan_without_one():
    assert first_crossing(np.array([0.0, 1.0, 2.0]), np.array([100.0, 200.0, 300.0]), 250.0) == pytest.approx(1.5)
    assert np.isnan(first_crossing(np.array([0.0, 1.0]), np.array([100.0, 200.0]), 850.0))


def test_a_follower_stays_as_long_as_the_reference_a_locked_voice_longer_and_jumps():
    spec = GlideSpec("rise", 1.5)
    ref = spec.f0_hz(T)
    f1 = 300.0
    follow = glide_locking(T, ref, spec, f1, f1, CFG)
    band_s = np.log2(1.03 / 0.97) * spec.duration_s  # the reference's time in the band
    assert follow["lock_at_f1_s"] == pytest.approx(band_s, abs=0.011)
    assert follow["t_f1_cross_s"] == pytest.approx(follow["t_f1_cross_reference_s"], abs=1e-3)
    assert follow["jump_at_f1_hz"] < 10.0
    # locked: f0 held at F1 for 0.1 s, then a 25 Hz jump within 40 ms (inside the ±10 % band)
    t_in = first_crossing(T, ref, f1)
    locked = np.where((T > t_in) & (T < t_in + 0.1), f1, ref)
    locked = np.where((T >= t_in + 0.1) & (T < t_in + 0.14), f1 + 25 * (T - t_in - 0.1) / 0.04, locked)
    locked = np.where(T >= t_in + 0.14, np.maximum(ref, f1 + 25), locked)
    lock = glide_locking(T, locked, spec, f1, f1, CFG)
    assert lock["lock_at_f1_s"] == pytest.approx(0.1 + band_s / 2, abs=0.02)
    assert lock["jump_at_f1_hz"] == pytest.approx(25.0, abs=1.0)


def test_f1_outside_the_reference_leaves_the_own_measures_empty_and_the_control_filled():
    spec = GlideSpec("fall", 3.0)
    out = glide_locking(T, spec.f0_hz(T), spec, 850.0, 310.0, CFG)
    assert np.isnan(out["lock_at_f1_s"]) and np.isnan(out["jump_at_f1_hz"]) and np.isnan(out["t_f1_cross_s"])
    assert out["lock_at_f1_i_s"] > 0


def test_gaps_bridged_up_to_the_limit_only():
    t = np.arange(0, 1, 0.01)
    f = np.full(t.size, 300.0)
    f[40:44] = np.nan  # 40 ms gap: bridged
    assert longest_stay(t, f, 300.0, 0.03, 0.05) == pytest.approx(1.0)
    f[40:50] = np.nan  # 100 ms: broken
    assert longest_stay(t, f, 300.0, 0.03, 0.05) == pytest.approx(0.5)
    assert largest_jump(t, np.full(t.size, np.nan), 300.0, 0.1, 0.05) != largest_jump(t, f, 300.0, 0.1, 0.05)


def test_statistics_run_the_drs_code_on_the_lock_duration():
    rng = np.random.default_rng(0)
    rows = []
    for s in range(4):
        for trial, (vowel, direction, speed) in enumerate(
            [(v, d, sp) for v in "ai" for d in ("rise", "fall") for sp in ("fast", "slow")] * 3
        ):
            lock = 0.15 + 0.1 * (vowel == "i") + rng.normal(0, 0.02) + 0.01 * s
            rows.append(
                {
                    "subject": f"s{s}",
                    "trial": trial,
                    "vowel": vowel,
                    "direction": direction,
                    "speed": speed,
                    "included": True,
                    "lock_at_f1_i_s": lock,
                }
            )
    table = pd.DataFrame(rows).reindex(columns=list(LOCK_COLUMNS))
    table1, lme, note = locking_statistics(table, ["bfgs", "powell", "nm"], 1e-6)
    assert note == ""
    assert table1.loc[table1["speed"] == "all"].set_index("vowel")["mean"]["i"] == pytest.approx(0.265, abs=0.02)
    vowel = lme.set_index("term").loc["vowel"]
    assert vowel["estimate"] == pytest.approx(0.1, abs=0.02) and vowel["p_value"] < 1e-6


def test_one_subject_gives_table1_but_no_mixed_model():
    rows = [
        {
            "subject": "s0",
            "trial": t,
            "vowel": v,
            "direction": "rise",
            "speed": "fast",
            "included": True,
            "lock_at_f1_i_s": 0.1 + 0.01 * t,
        }
        for t, v in enumerate("aiai")
    ]
    table1, lme, note = locking_statistics(pd.DataFrame(rows).reindex(columns=list(LOCK_COLUMNS)), ["bfgs"], 1e-6)
    assert lme.empty and "needs 2 subjects" in note
    assert table1.set_index("condition")["n"].sum() == 8  # the 4 glides in their cells and the 2 vowel rows


def _subject_f0(trials, stimuli_cfg, f1_hz, hold_s):
    """f0 tracks (the analysis format) that follow each reference and, on [i], hold at F1 for ``hold_s``."""
    parts = []
    for r in trials.itertuples(index=False):
        spec = GlideSpec.from_config(stimuli_cfg, r.direction, r.speed)
        t = np.arange(0.0, spec.total_s + 0.25, 0.005)
        f0 = spec.f0_hz(t)
        if r.vowel == "i":
            f0 = locked_f0(t, f0, f1_hz, hold_s)
        parts.append(pd.DataFrame({"trial": r.trial, "time_s": t, "f0_hz": f0}))
    return pd.concat(parts, ignore_index=True)


def locked_f0(t, follower, f1_hz, hold_s):
    """A follower that stays at F1 for ``hold_s`` after reaching it, then jumps back onto its path."""
    near = np.abs(follower / f1_hz - 1.0) <= 0.002
    assert near.any()
    reach = t[np.argmax(near)]
    out = follower.copy()
    out[(t >= reach) & (t < reach + hold_s)] = f1_hz
    return out


def test_subject_measures_join_the_drs_table_without_changing_it(config):
    trials = pd.DataFrame(
        {
            "trial": [1, 2, 3, 4],
            "vowel": ["i", "a", "i", "a"],
            "direction": ["rise", "rise", "fall", "fall"],
            "speed": ["slow", "fast", "fast", "slow"],
        }
    )
    f0 = _subject_f0(trials, config["stimuli"], 320.0, 0.4)
    f1 = {("s1", "i"): 320.0, ("s1", "a"): 800.0}
    locks = subject_locking("s1", trials, f0[f0["trial"] != 4], f1, config["stimuli"], config["formants"]["locking"])
    assert list(locks.columns) == list(SUBJECT_LOCK_COLUMNS) and list(locks["trial"]) == [1, 2, 3, 4]
    i = locks.set_index("trial")
    # the hold and the approach inside the +-3 % band (half of the slow reference's 0.26 s)
    assert 0.4 + 0.1 <= i.loc[1, "lock_at_f1_s"] <= 0.4 + 0.15
    # f0 held at F1 crosses it when it leaves: the reference's crossing plus the hold
    assert i.loc[1, "t_f1_cross_s"] - i.loc[1, "t_f1_cross_reference_s"] == pytest.approx(0.4, abs=0.02)
    assert np.isnan(i.loc[2, "lock_at_f1_s"])  # F1 of [a] above the glides: no own measure
    assert i.loc[2, "lock_at_f1_i_s"] < 0.2  # the follower passes the F1 of [i] at the reference's pace
    assert i.loc[4, ["t_f1_cross_s", "lock_at_f1_i_s"]].isna().all()  # no f0 frames: empty, not a failure
    dr = pd.DataFrame(
        {
            "subject": ["s1"] * 4 + ["s2"],
            "trial": [4, 3, 2, 1, 1],
            "vowel": ["a", "i", "a", "i", "i"],
            "direction": ["fall", "fall", "rise", "rise", "rise"],
            "speed": ["slow", "fast", "fast", "slow", "slow"],
            "included": [True, False, True, True, True],
            "dr": [0.3, 0.4, 0.5, 0.6, 0.7],
        }
    )
    glides, table = join_glides(dr, [locks])
    pd.testing.assert_frame_equal(glides[list(dr.columns)], dr)
    assert list(glides.columns) == list(dr.columns) + list(GLIDE_F1_COLUMNS)
    assert glides["f1_hz"].tolist()[:4] == [800.0, 320.0, 800.0, 320.0] and np.isnan(glides["f1_hz"].iloc[4])
    assert glides.loc[3, "lock_at_f1_s"] == i.loc[1, "lock_at_f1_s"]
    assert list(table.columns) == list(LOCK_COLUMNS) and table["included"].tolist() == dr["included"].tolist()


def test_the_f1_tier_opens_in_praat(tmp_path):
    import parselmouth

    from modallock.analysis.textgrid import textgrid_text, with_point_tier

    base = textgrid_text({"glide": [(1.0, 3.0, "fast-rise-i #1")]}, 10.0)
    text = with_point_tier(
        base,
        "F1",
        [
            (2.5, "#1 f0 crosses F1 (320 Hz)"),
            (1.8, "#1 reference crosses F1 (320 Hz)"),
            (12.0, "outside the grid"),
            (np.nan, "no crossing"),
        ],
    )
    path = tmp_path / "s.TextGrid"
    path.write_text(text)
    grid = parselmouth.read(str(path))
    assert parselmouth.praat.call(grid, "Get number of tiers") == 2
    assert parselmouth.praat.call(grid, "Is interval tier", 2) == 0
    assert parselmouth.praat.call(grid, "Get number of points", 2) == 2
    assert parselmouth.praat.call(grid, "Get time of point", 2, 1) == pytest.approx(1.8)
    assert parselmouth.praat.call(grid, "Get label of point", 2, 2) == "#1 f0 crosses F1 (320 Hz)"
    with pytest.raises(ValueError, match="long text format"):
        with_point_tier("not a grid", "F1", [])
