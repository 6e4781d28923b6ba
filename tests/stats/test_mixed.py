"""The mixed model of Table 2 and the model selection against R's nlme.

Reference numbers: ``tests/stats/data/nlme_reference.csv``, computed with R 4.2.2 and
nlme 3.1.162 (Debian packages r-base-core, r-cran-nlme) on the fixed data set
``tests/stats/data/glides_fixture.csv`` (made once by ``make_fixture.py``; 91
included glides of 6 subjects) by the script ``tests/stats/data/nlme_reference.R``.
Recompute them from the project root with::

    Rscript tests/stats/data/nlme_reference.R tests/stats/data/glides_fixture.csv \
        tests/stats/data/nlme_reference.csv

The project itself does not depend on R.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from modallock.stats.data import read_glides
from modallock.stats.mixed import (
    ADDITIVE,
    coded,
    fit_mixed,
    gls_covariance,
    lme_table,
    model_selection,
    nlme_df,
    profile_loglik,
    profile_maximum,
)

DATA = Path(__file__).parent / "data"
OPTIMIZERS = ["bfgs", "powell", "nm"]
TOL = 1e-6


@pytest.fixture(scope="module")
def rows():
    return read_glides(DATA / "glides_fixture.csv")


@pytest.fixture(scope="module")
def ref():
    table = pd.read_csv(DATA / "nlme_reference.csv", keep_default_na=False)
    return {(r.quantity, r.model, r.term): float(r.value) for r in table.itertuples()}


def test_fixture_is_what_the_reference_was_computed_on(rows):
    assert len(rows) == 91 and rows["subject"].nunique() == 6


def test_table2_matches_nlme_reml(rows, ref):
    table, fit = lme_table(rows, OPTIMIZERS, TOL)
    assert fit.converged
    assert list(table["term"]) == ["intercept", "vowel", "direction", "speed"]
    assert list(table.columns) == ["term", "estimate", "std_error", "df", "t_value", "p_value", "converged"]
    assert table["converged"].tolist() == [True] * 4
    for r in table.itertuples():
        assert r.estimate == pytest.approx(ref["estimate", "additive", r.term], abs=2e-6)
        assert r.std_error == pytest.approx(ref["std_error", "additive", r.term], rel=1e-4)
        assert r.df == ref["df", "additive", r.term] == 91 - 6 - 3
        assert r.t_value == pytest.approx(ref["t_value", "additive", r.term], rel=1e-4, abs=1e-4)
        assert r.p_value == pytest.approx(ref["p_value", "additive", r.term], rel=1e-3)
    assert fit.loglik == pytest.approx(ref["reml_logLik", "additive", ""], abs=1e-5)
    sd_res = np.sqrt(fit.result.scale)
    sd_subj = np.sqrt(np.asarray(fit.result.cov_re)[0, 0])
    assert sd_res == pytest.approx(ref["sd_residual", "additive", ""], rel=1e-4)
    assert sd_subj == pytest.approx(ref["sd_subject", "additive", ""], rel=1e-3)


def test_model_selection_matches_nlme_ml(rows, ref):
    table = model_selection(rows, OPTIMIZERS, TOL, alpha=0.05)
    assert list(table["model"]) == ["additive", "two-way", "all interactions"]
    assert table["converged"].all()
    for r in table.itertuples():
        assert r.logLik == pytest.approx(ref["ml_logLik", r.model, ""], abs=1e-5)
        assert r.AIC == pytest.approx(ref["AIC", r.model, ""], abs=1e-4)
        assert r.BIC == pytest.approx(ref["BIC", r.model, ""], abs=1e-4)
        assert r.reml_logLik == pytest.approx(ref["reml_logLik", r.model, ""], abs=1e-5)
    two = table.set_index("model").loc["two-way"]
    assert two["lrt_df"] == 3
    assert two["lrt_statistic"] == pytest.approx(
        2 * (ref["ml_logLik", "two-way", ""] - ref["ml_logLik", "additive", ""]), abs=1e-4
    )
    # nothing significant in the fixture: the additive model is chosen, and named
    assert table.loc[table["chosen"], "model"].tolist() == ["additive"]
    assert "chosen: additive" in table.loc[table["chosen"], "note"].iloc[0]


def test_between_subject_term_gets_nlme_df(rows, ref):
    data = coded(rows)
    data["group"] = data["subject"].isin(["S1", "S2", "S3"]).astype(float)
    formula = ADDITIVE + " + group"
    fit = fit_mixed(data, formula, True, OPTIMIZERS, TOL)
    df = nlme_df(data, fit)
    se = np.sqrt(
        np.diag(
            gls_covariance(fit.theta, fit.result.model.endog, fit.result.model.exog, np.asarray(data["subject"]), True)
        )
    )
    terms = ["intercept", "vowel", "direction", "speed", "group"]
    for k, term in enumerate(terms):
        assert df.iloc[k] == ref["df", "between", term]
        assert fit.result.fe_params.iloc[k] == pytest.approx(ref["estimate", "between", term], abs=2e-6)
        assert se[k] == pytest.approx(ref["std_error", "between", term], rel=1e-4)
    assert df["group"] == 6 - 1 - 1


def _cohort(seed: int) -> pd.DataFrame:
    """8 subjects x 100 glides, DR-like values with a small subject effect (lbfgs collapses here)."""
    rng = np.random.default_rng(seed)
    rows = []
    for s in range(8):
        b = rng.normal(0, 0.02)
        for _ in range(100):
            v, d, sp = rng.integers(0, 2, 3)
            rows.append(
                dict(
                    subject=f"S{s}",
                    vowel=float(v),
                    direction=float(d),
                    speed=float(sp),
                    dr=1 / 3 + b - 0.017 * v + rng.normal(0, 0.098),
                )
            )
    return pd.DataFrame(rows)


def test_collapsed_lbfgs_fit_is_rejected_and_fallback_converges():
    import statsmodels.formula.api as smf

    data = _cohort(8)  # a seed on which lbfgs collapses and bfgs does not converge
    with pytest.warns(Warning):
        raw = smf.mixedlm(ADDITIVE, data, groups=data["subject"]).fit(reml=True, method="lbfgs")
    assert raw.converged  # what statsmodels claims ...
    assert np.asarray(raw.cov_re)[0, 0] == pytest.approx(0.0, abs=1e-12)  # ... for a collapsed fit
    lbfgs = fit_mixed(data, ADDITIVE, True, ["lbfgs"], TOL)
    assert any(m.startswith("lbfgs: rejected (converged=True") for m in lbfgs.messages)
    assert lbfgs.optimizer != "lbfgs"  # only the start at the profile optimum passes
    fit = fit_mixed(data, ADDITIVE, True, OPTIMIZERS, TOL)
    assert fit.converged and fit.theta > 0.001
    assert fit.loglik == pytest.approx(fit.profile_loglik_max, abs=TOL)
    assert fit.optimizer == "powell"  # bfgs fails on this seed and is reported
    assert any(m.startswith("bfgs: rejected (converged=False") for m in fit.messages)


def test_a_fit_that_fails_the_check_is_marked_in_table2(rows, tmp_path):
    """A negative log-likelihood tolerance no fit can meet: the best fit is reported, and
    every row of lme.csv says converged = False (not only the log)."""
    table, fit = lme_table(rows, OPTIMIZERS, -1.0)
    assert not fit.converged
    assert table["converged"].tolist() == [False] * 4
    from modallock.stats.stage import run_mixed

    glides = DATA / "glides_fixture.csv"
    cfg = {
        "min_subjects": 2,
        "lme": {"optimizers": OPTIMIZERS, "loglik_tolerance": -1.0},
        "model_selection": {"alpha": 0.05},
    }
    with pytest.warns(UserWarning, match="not converged"):
        run_mixed(glides, tmp_path / "lme.csv", tmp_path / "sel.csv", tmp_path / "fit.csv", cfg)
    assert pd.read_csv(tmp_path / "lme.csv")["converged"].tolist() == [False] * 4


def test_profile_maximum_is_the_maximum_of_a_fine_grid():
    data = _cohort(3)
    import statsmodels.formula.api as smf

    model = smf.mixedlm(ADDITIVE, data, groups=data["subject"])
    y, X, g = model.endog, model.exog, np.asarray(data["subject"])
    for reml in (True, False):
        theta, ll = profile_maximum(y, X, g, reml)
        grid = np.exp(np.linspace(np.log(theta) - 1, np.log(theta) + 1, 401))
        values = [profile_loglik(t, y, X, g, reml)[0] for t in grid]
        assert ll >= max(values) - 1e-9
        assert grid[int(np.argmax(values))] == pytest.approx(theta, rel=0.01)


def test_no_subject_variance_is_a_boundary_fit_that_still_converges():
    rng = np.random.default_rng(0)
    data = _cohort(1)
    data["dr"] = 1 / 3 + rng.normal(0, 0.1, len(data)) - 0.0 * data["vowel"]
    # remove any subject offset exactly: centre each subject's mean on the grand mean
    data["dr"] = data["dr"] - data.groupby("subject")["dr"].transform("mean") + data["dr"].mean()
    fit = fit_mixed(data, ADDITIVE, True, OPTIMIZERS, TOL)
    assert fit.converged
    assert fit.theta < 1e-3
    assert any("boundary" in m for m in fit.messages)


def test_missing_cell_leaves_the_interaction_models_unfitted_and_says_why(rows):
    cell = (rows["vowel"] == "i") & (rows["direction"] == "rise") & (rows["speed"] == "slow")
    with pytest.warns(UserWarning, match="not converged: all interactions"):
        table = model_selection(rows[~cell], OPTIMIZERS, TOL, alpha=0.05).set_index("model")
    assert table.loc["additive", "converged"] and table.loc["additive", "chosen"]
    assert not table.loc["all interactions", "converged"]
    assert "rank deficient (some factor combination has no included glide)" in table.loc["all interactions", "note"]
    assert np.isfinite(table.loc["two-way", "logLik"])


def test_single_level_factor_is_named(rows):
    from modallock.stats.mixed import FitError

    with pytest.raises(FitError, match=r"one level among the included glides: speed \(only fast\)"):
        lme_table(rows[rows["speed"] == "fast"], OPTIMIZERS, TOL)
