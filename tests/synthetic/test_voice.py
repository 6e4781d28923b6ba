"""The virtual subjects' pitch model, measured on the true f0 (no audio)."""

import copy

import numpy as np
import pandas as pd
import pytest

from modallock.dr import critical_frequencies, duration_ratio, is_full
from modallock.stimuli.sounds import GlideSpec
from modallock.stimuli.trials import make_trial_list
from modallock.synthetic import FAILURE_KINDS, subject_pitch
from modallock.synthetic.voice import modal_locking, soft_limit, time_warp

F_A, F_a, F_b, F_B = critical_frequencies()


def with_synthetic(config, **overrides):
    cfg = copy.deepcopy(config)
    for key, value in overrides.items():
        node = cfg["synthetic"]
        *path, last = key.split("__")
        for part in path:
            node = node[part]
        node[last] = value
    return cfg


def test_time_warp_is_monotone_and_keeps_the_ends():
    u = np.linspace(0, 1, 1001)
    w = time_warp(u, np.array([0.3, -0.45, 0.1]))
    assert w[0] == pytest.approx(0.0, abs=1e-12) and w[-1] == pytest.approx(1.0, abs=1e-12)
    assert np.all(np.diff(w) > 0)
    assert np.max(np.abs(w - u)) > 0.02  # it does warp


def test_soft_limit_never_passes_its_limits_and_leaves_the_inside_alone():
    y = np.linspace(-1, 2, 3001)
    out = soft_limit(y, 0.0, 1.0, 0.1)
    assert out.min() > 0.0 - 1e-12 and out.max() < 1.0 + 1e-12
    inside = (y >= 0.1) & (y <= 0.9)
    np.testing.assert_array_equal(out[inside], y[inside])
    assert np.all(np.diff(out) >= 0)


@pytest.mark.parametrize("rising", [True, False])
def test_modal_locking_holds_at_F_tilde_and_jumps_by_a_fast_movement_not_a_step(rising):
    step, jump_s = 0.001, 0.04
    t = np.arange(0, 2.0, step)
    octaves = np.clip((t - 0.25) / 1.5, 0, 1)
    y = octaves if rising else 1 - octaves  # log-linear glide, octaves above 200 Hz
    f_tilde, size = 310.0, 30.0
    y_lock, y_rel = np.log2(f_tilde / 200), np.log2((f_tilde - size) / 200)
    out, t_in, t_out = modal_locking(t, y, rising, y_lock, y_rel, jump_s)
    f = 200 * 2**out
    # while the latent pitch is inside (F~ - size, F~), f0 is at F~ (after the jump)
    hold = (t >= t_in + jump_s) & (t < t_out) if rising else (t >= t_in) & (t < t_out)
    np.testing.assert_allclose(f[hold], f_tilde, rtol=1e-9)
    assert hold.sum() * step > 0.1
    # the jump: from F~ - size to F~ (rise) or F~ to the latent pitch (fall) over jump_s,
    # with a finite top speed (a step would be size / step Hz/s) that is reached mid-way
    speed = np.abs(np.diff(f)) / step
    moving = (t[1:] > (t_in if rising else t_out)) & (t[1:] <= (t_in if rising else t_out) + jump_s)
    assert speed[moving].max() < 2.0 * size / jump_s
    assert speed[moving].max() > 1.2 * size / jump_s  # accelerated: faster than a linear ramp mid-way
    assert np.all(speed[~moving & (t[1:] > 0.3)] < 0.6 * size / jump_s)
    # nothing changes outside the episode, and nothing at all if the band is never reached
    outside = (t < t_in) | (t > t_out + jump_s)
    np.testing.assert_array_equal(out[outside], y[outside])
    same, a, b = modal_locking(t, y, rising, np.log2(700 / 200), np.log2(650 / 200), jump_s)
    np.testing.assert_array_equal(same, y)
    assert np.isnan(a) and np.isnan(b)


def test_locking_moves_DR_the_way_the_paper_says():
    """Paper, "Quantification of the jumping pattern": DR < 1/3 if the jump crosses f_b only,
    DR > 1/3 if it crosses f_a only, DR = 1/3 without a jump in range."""
    t = np.arange(0, 2.0, 0.002)
    y = np.clip((t - 0.25) / 1.5, 0, 1)

    def dr_with(f_tilde, size):
        out, *_ = modal_locking(t, y, True, np.log2(f_tilde / 200), np.log2((f_tilde - size) / 200), 0.03)
        return duration_ratio(t, 200 * 2**out).dr

    assert duration_ratio(t, 200 * 2**y).dr == pytest.approx(1 / 3, abs=0.005)
    assert dr_with(F_b + 10, 25) < 1 / 3 - 0.05  # crosses f_b only
    assert dr_with(F_a + 10, 25) > 1 / 3 + 0.05  # crosses f_a only
    assert dr_with(700.0, 25) == pytest.approx(1 / 3, abs=0.005)  # [ɑ]: F1 far above the glide


def test_nearly_instantaneous_jumps_reproduce_the_papers_numerical_experiment():
    """Paper: jump 100 Hz, F~ ~ N(mu, 50 Hz): E[DR] = 0.354, 0.308, 0.240 at mu = 250, 300, 350."""
    t = np.arange(0, 1.0, 0.0005)
    y = t.copy()  # one octave, log-linear
    rng = np.random.default_rng(3)
    means = {}
    for mu in (250.0, 300.0, 350.0):
        drs = []
        for f_tilde in rng.normal(mu, 50.0, 1500):
            out, *_ = modal_locking(t, y, True, np.log2(f_tilde / 200), np.log2(max(f_tilde - 100, 1) / 200), 0.001)
            drs.append(duration_ratio(t, 200 * 2**out).dr)
        means[mu] = np.mean(drs)
    assert means[300.0] == pytest.approx(0.308, abs=0.025)
    assert means[350.0] == pytest.approx(0.240, abs=0.025)
    assert means[250.0] == pytest.approx(0.354, abs=0.03)
    assert means[250.0] > means[300.0] > means[350.0]


def _glides(config, profile, n_blocks=2, seed=11):
    trials = make_trial_list(n_blocks, seed)
    _, pitches = subject_pitch(trials, profile, seed, config)
    rows = []
    for p in pitches:
        spec = GlideSpec.from_config(config["stimuli"], p.info["direction"], p.info["speed"])
        voiced = np.isfinite(p.f0_hz)
        f, t = p.f0_hz[voiced], p.time_s[voiced]
        ref = spec.f0_hz(t)
        lo, hi = np.percentile(f, [5, 95])
        rows.append(
            {
                **p.info,
                "range_oct": np.log2(hi / lo),
                "median_ratio": float(np.median(f / ref)),
                "corr": float(np.corrcoef(np.log2(f), np.log2(ref))[0, 1]) if np.std(f) > 0 else 0.0,
                "min_hz": f.min(),
                "max_hz": f.max(),
                "full": is_full(p.f0_hz),
                "dr": duration_ratio(p.time_s, p.f0_hz).dr,
                "voice_start": t[0],
                "voice_end": t[-1],
                "total_s": spec.total_s,
            }
        )
    return pd.DataFrame(rows)


def test_passing_glides_follow_the_guide_inside_the_octave(config):
    g = _glides(config, "pass", n_blocks=2)
    ordinary = g[g.kind == "glide"]
    assert len(ordinary) >= 44
    assert (ordinary["corr"] > 0.93).all() and ordinary["corr"].median() > 0.97
    assert (ordinary.range_oct > 0.8).all()
    assert np.abs(np.log2(ordinary.median_ratio)).max() < 0.25  # within 3 semitones of the guide
    # inside the paper's pitch-analysis range 200-400 Hz (the config's range_limit_hz)
    low, high = config["synthetic"]["voice"]["range_limit_hz"]
    assert 200 <= low and high <= 400
    assert ordinary.min_hz.min() >= low and ordinary.max_hz.max() <= high
    assert ordinary.min_hz.min() < low * 2 ** (30 / 1200) and ordinary.max_hz.max() > high * 2 ** (-30 / 1200)
    assert ordinary.full.mean() > 0.95
    # silent before a plausible onset lag, a short tail after the reference's end
    assert ordinary.voice_start.between(0.04, 0.25 + 0.005).all()
    assert ((ordinary.voice_end - ordinary.total_s).between(0.05 - 0.005, 0.2)).all()


def test_short_glides_are_not_full_and_are_rare_by_default(config):
    everyone_short = with_synthetic(config, not_full_probability=1.0)
    g = _glides(everyone_short, "pass", n_blocks=1)
    assert (g.kind == "short").all()
    assert not g.full.any()
    assert (g.range_oct > 0.4).all()  # still a glide, only its range falls short of f_A or f_B
    default = _glides(config, "pass", n_blocks=4)
    assert 0 < (~default.full).sum() <= 0.05 * len(default)


@pytest.mark.parametrize("profile", ["octave", "static", "undulating", "narrow"])
def test_disqualified_profiles_show_their_failure_in_most_glides(config, profile):
    g = _glides(config, profile, n_blocks=2)
    failed = g[g.kind.isin(FAILURE_KINDS)]
    assert len(failed) > 0.6 * len(g)  # "most of their productions" (failure_fraction 0.8)
    if profile == "octave":  # one octave away from the guide (below, by default)
        assert (np.abs(np.log2(failed.median_ratio) + 1) < 0.25).all()
        assert (failed["corr"] > 0.9).all()
    elif profile == "static":  # held or undulating pitch: the glide pattern is missing
        static = failed[failed.kind == "static"]
        assert len(static) > 0 and (static.range_oct < 0.15).all()
        assert (failed["corr"].abs() < 0.9).all()
    elif profile == "undulating":
        assert (failed.range_oct > 0.15).all()
        assert (failed["corr"].abs() < 0.9).all()
    else:  # range under a quarter of the octave, in the guide's direction
        assert (failed.range_oct < 0.25).all()
        assert failed["corr"].median() > 0.4  # mostly still in the guide's direction
    assert not failed.full.any() or profile == "undulating"
    ordinary = g[g.kind == "glide"]
    assert (ordinary["corr"] > 0.93).all()


def test_unknown_profile_and_bad_config_name_the_key(config):
    trials = make_trial_list(1, 1)
    with pytest.raises(ValueError, match="unknown synthetic profile 'singer'.*pass"):
        subject_pitch(trials, "singer", 1, config)
    with pytest.raises(ValueError, match="synthetic.voice.tail_s"):
        subject_pitch(trials, "pass", 1, with_synthetic(config, voice__tail_s=[0.3, 0.1]))
    with pytest.raises(ValueError, match="truth_step_s"):
        subject_pitch(trials, "pass", 1, with_synthetic(config, truth_step_s=0.00503))


def test_cohort_truth_looks_like_the_papers_table_1(config):
    """The default cohort (8 passing subjects, 4 x 5 + 4 x 4 blocks), DR of the true f0 on
    full glides: means near the paper's 0.31-0.34, SDs near 0.07-0.11, [i] below [ɑ]."""
    from modallock.stimuli.trials import subject_seed

    rows = []
    for k in range(8):
        sid = f"syn{k + 1:02d}"
        seed = subject_seed(sid, config["seed"])
        g = _glides(config, "pass", n_blocks=5 if k < 4 else 4, seed=seed)
        rows.append(g.assign(subject=sid))
    g = pd.concat(rows)
    assert len(g) == 864
    full = g[g.full]
    assert 0.003 * len(g) <= (~g.full).sum() <= 0.03 * len(g)  # the paper: 8 of 864
    by_vowel = full.groupby("vowel").dr.agg(["mean", "std"])
    assert 0.32 < by_vowel.loc["a", "mean"] < 0.35
    assert 0.30 < by_vowel.loc["i", "mean"] < 0.335
    assert 0.005 < by_vowel.loc["a", "mean"] - by_vowel.loc["i", "mean"] < 0.035
    cells = full.groupby(["speed", "direction", "vowel"]).dr.agg(["mean", "std"])
    assert cells["mean"].between(0.29, 0.36).all()
    assert cells["std"].between(0.06, 0.13).all()
