"""The envelope model and its fit on harmonic levels drawn from the model itself."""

import numpy as np
import pytest

from modallock.formants.bootstrap import bootstrap_f1, bootstrap_steps, held_part, percentile_f1
from modallock.formants.envelope import Rows, fit_envelope, resonance_db, rows_from_frames, source_basis
from modallock.formants.misfit import misfit_variance
from modallock.synthetic.source_filter import formant_response

TRUE = np.array([420.0, 90.0, 2300.0, 120.0, 3000.0, 180.0])  # F1, B1, F2, B2, F3, B3
BOUNDS = (np.array([150.0, 20.0] * 3), np.array([4500.0, 600.0] * 3))


def test_resonance_db_is_the_synthesiser_cascade_and_its_gradient_is_exact():
    f = np.linspace(40.0, 4000.0, 300)
    g, dg = resonance_db(f, TRUE[0::2], TRUE[1::2], gradient=True)
    ref = 20 * np.log10(np.abs(formant_response(f, TRUE[0::2], TRUE[1::2])))
    assert np.max(np.abs(g - ref)) < 1e-9
    for j in range(6):
        th = TRUE.copy()
        th[j] += 1e-3
        numeric = (resonance_db(f, th[0::2], th[1::2]) - g) / 1e-3
        assert np.max(np.abs(numeric - dg[:, j])) < 1e-4 * (1 + np.max(np.abs(dg[:, j])))


def model_rows(
    rng, n_glides, frames_per_glide, noise_db, f0_range=(207.0, 400.0), max_hz=4000.0, degree=3, shared_db=None
):
    """Harmonic levels drawn from the model: random frame levels, a smooth source, noise; and
    ``shared_db(f)``, if given, added to every glide's (a misfit of the model at frequency f)."""
    levels, f0s, usable, clusters = [], [], [], []
    source = np.array([-3.0, -1.5, 0.2])[:degree]
    for g in range(n_glides):
        f0 = np.geomspace(*f0_range, frames_per_glide) * 2 ** (rng.normal(0, 0.01, frames_per_glide))
        k = np.arange(1, int(max_hz // f0.min()) + 1)
        f = np.outer(f0, k)
        lk = np.log(k)
        level = (
            rng.normal(-20, 3, (frames_per_glide, 1))
            + sum(c * lk ** (d + 1) for d, c in enumerate(source))
            + resonance_db(f.ravel(), TRUE[0::2], TRUE[1::2]).reshape(f.shape)
            + 0.8 * (f / 1000) ** 2
            + rng.normal(0, noise_db, f.shape)
            + (shared_db(f) if shared_db is not None else 0.0)
        )
        levels.append(level)
        f0s.append(f0)
        usable.append(f <= max_hz)
        clusters.append(np.full(frames_per_glide, g))
    return rows_from_frames(levels, f0s, usable, clusters)


def test_pooled_fit_recovers_the_formants_from_a_sweep():
    rows = model_rows(np.random.default_rng(1), 10, 60, noise_db=1.0)
    start = np.array([600.0, 80.0, 1800.0, 100.0, 3000.0, 150.0])
    fit = fit_envelope(rows, [start], BOUNDS, 3)
    assert fit.f1_hz == pytest.approx(TRUE[0], rel=0.005)
    assert fit.b1_hz == pytest.approx(TRUE[1], rel=0.1)
    assert fit.formants_hz[1] == pytest.approx(TRUE[2], rel=0.01)
    assert fit.rms_db == pytest.approx(1.0, rel=0.1)  # the noise put in, nothing more


def test_glide_fit_holds_the_rest_and_finds_f1():
    rng = np.random.default_rng(2)
    pooled = fit_envelope(model_rows(rng, 10, 60, 1.0), [TRUE], BOUNDS, 3)
    glide = model_rows(rng, 1, 60, 1.0)
    free = np.array([True, True, False, False, False, False])
    start = np.r_[0.85 * TRUE[0], TRUE[1:]]
    fit = fit_envelope(glide, [start], BOUNDS, 3, free=free, fixed_beta=pooled.beta)
    assert fit.f1_hz == pytest.approx(TRUE[0], rel=0.02)
    assert fit.formants_hz[1] == TRUE[2]  # held


def test_bootstrap_interval_covers_the_truth_at_its_level():
    """Over 60 simulated glides the 95 % one-step cluster bootstrap covers F1 in >= 85 % (binomial
    5th percentile of 95 % coverage over 60 draws: 53/60)."""
    rng = np.random.default_rng(3)
    pooled = fit_envelope(model_rows(rng, 20, 60, 2.0), [TRUE], BOUNDS, 3)
    free = np.array([True, True, False, False, False, False])
    hits, widths = 0, []
    for _ in range(60):
        glide = _blocks_of(model_rows(rng, 1, 60, 2.0))
        fit = fit_envelope(
            glide, [np.r_[TRUE[0], pooled.bandwidths_hz[0], TRUE[2:]]], BOUNDS, 3, free=free, fixed_beta=pooled.beta
        )
        lo, hi = bootstrap_f1(glide, fit, 3, free, 200, 0.95, rng)
        hits += lo <= TRUE[0] <= hi
        widths.append(hi - lo)
    assert hits >= 53
    assert 0 < np.median(widths) < 0.1 * TRUE[0]


def _blocks_of(rows, frames_per_block=6):
    blocks = np.floor(np.arange(rows.n_frames) / frames_per_block).astype(int)
    return Rows(rows.frame, blocks[rows.frame], rows.k, rows.f_hz, rows.level_db)


def test_the_joint_bootstrap_carries_the_pooled_fits_error_into_a_glides_interval():
    """80 subjects of 4 model glides: a glide's F1 is fitted at its subject's pooled rest (fitted on
    the same 4 glides, so with an error of its own). Conditional on that rest the 95 % interval
    covers the truth in < 85 %; resampled jointly with the pooled fit (each of the glide's
    resamples steps from the pooled fit's resample of the same index) in >= 72 of 80 (the
    binomial 5th percentile of 95 % coverage)."""
    rng = np.random.default_rng(7)
    free = np.array([True, True, False, False, False, False])
    hits = {"conditional": 0, "joint": 0}
    for _ in range(80):
        glides = [model_rows(rng, 1, 60, 2.0) for _ in range(4)]
        pool = Rows(
            np.concatenate([g.frame + 1000 * i for i, g in enumerate(glides)]),
            np.concatenate([np.full(g.k.size, i) for i, g in enumerate(glides)]),
            np.concatenate([g.k for g in glides]),
            np.concatenate([g.f_hz for g in glides]),
            np.concatenate([g.level_db for g in glides]),
        )
        pool = pool.subset(np.ones(pool.k.size, bool))
        pooled = fit_envelope(pool, [TRUE], BOUNDS, 3)
        pooled_steps = bootstrap_steps(pool, pooled, 3, np.ones(6, bool), 200, rng)
        assert pooled_steps.shape == (200, 6 + 4)  # six resonance parameters, three source terms and the skirt
        glide = _blocks_of(glides[0])
        rest = np.column_stack([pooled.formants_hz, pooled.bandwidths_hz]).ravel()
        fit = fit_envelope(glide, [np.r_[TRUE[0], rest[1:]]], BOUNDS, 3, free=free, fixed_beta=pooled.beta)
        for name, held in (("conditional", None), ("joint", held_part(pooled_steps, free))):
            lo, hi = percentile_f1(fit, bootstrap_steps(glide, fit, 3, free, 200, rng, held), free, 0.95)
            hits[name] += lo <= TRUE[0] <= hi
    assert hits["conditional"] < 0.85 * 80
    assert hits["joint"] >= 72


def test_misfit_variance_sees_a_misfit_every_glide_shares():
    """60 subjects of 6 model glides. Where the model is right, the misfit term adds nearly
    nothing to the bootstrap; where every glide of a subject carries the same ripple of 0.5 dB
    in frequency (3 cycles an octave, its phase drawn per subject), the pooled F1 is off by
    more than resampling glides shows, and the misfit term brings the coverage back."""
    z = 1.959964
    for amplitude_db in (0.0, 0.5):
        covered_boot = covered = 0
        ratios = []
        for s in range(60):
            rng = np.random.default_rng(100 + s)
            phase = rng.uniform(0, 2 * np.pi)

            def ripple(f, phase=phase, amplitude_db=amplitude_db):
                return amplitude_db * np.sin(2 * np.pi * 3 * np.log2(f / 1000.0) + phase)

            rows = model_rows(rng, 6, 40, 1.0, shared_db=ripple)
            fit = fit_envelope(rows, [TRUE], BOUNDS, 3)
            steps = bootstrap_steps(rows, fit, 3, np.ones(6, bool), 200, np.random.default_rng(s))
            lo, hi = percentile_f1(fit, steps, np.ones(6, bool), 0.95)
            sd = np.sqrt(misfit_variance(rows, fit, 3, 6))
            lo2 = fit.f1_hz - np.hypot(fit.f1_hz - lo, z * sd)
            hi2 = fit.f1_hz + np.hypot(hi - fit.f1_hz, z * sd)
            covered_boot += lo <= TRUE[0] <= hi
            covered += lo2 <= TRUE[0] <= hi2
            ratios.append(sd / ((hi - lo) / (2 * z)))
        if amplitude_db == 0.0:  # measured: 52 and 53 of 60, median ratio 0
            assert np.median(ratios) < 0.25 and covered >= covered_boot >= 50
        else:  # measured: 39 and 54 of 60, median ratio 1.9
            assert covered_boot <= 45 and covered >= 52 and np.median(ratios) > 1.0
    # fewer than two glides: no second cluster to compare, no term
    assert np.isnan(misfit_variance(model_rows(np.random.default_rng(0), 1, 40, 1.0), fit, 3, 6))


def test_source_basis_has_the_degree_and_the_skirt():
    rows = Rows(
        np.array([0, 0, 1]), np.array([0, 0, 0]), np.array([1, 2, 3]), np.array([300.0, 600.0, 900.0]), np.zeros(3)
    )
    b = source_basis(rows, 2)
    assert b.shape == (3, 3)
    assert b[1, 0] == pytest.approx(np.log(2)) and b[2, 2] == pytest.approx(0.81)


def test_a_vowel_without_prior_has_f2_searched_and_a_back_vowel_is_found(config):
    """A back vowel (F2 near F1) from the uniform-tube start: the F2 search finds its basin."""
    from modallock.formants import envelope
    from modallock.formants.subject import _bounds, pooled_starts

    cfg = config["formants"]
    back = np.array([350.0, 80.0, 800.0, 100.0, 2600.0, 150.0])
    saved = TRUE.copy()
    TRUE[:] = back  # model_rows draws from TRUE
    try:
        rows = model_rows(np.random.default_rng(4), 6, 60, 1.0, f0_range=(150.0, 450.0))
    finally:
        TRUE[:] = saved
    fit = envelope.fit_envelope(rows, pooled_starts(rows, "o", cfg), _bounds(cfg), 3)
    assert fit.f1_hz == pytest.approx(350.0, rel=0.02)
    assert fit.formants_hz[1] == pytest.approx(800.0, rel=0.03)
