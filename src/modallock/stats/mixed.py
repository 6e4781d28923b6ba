"""The linear mixed-effects model of Table 2 and its model selection (paper, "Results").

``DR ~ vowel + direction + speed`` with a random intercept per subject, the factors
coded 0/1 as in the paper (vowel [i] = 1, direction rise = 1, speed slow = 1), fitted
by REML (R's ``nlme::lme`` default) with statsmodels' ``MixedLM``. Denominator degrees
of freedom follow nlme (Pinheiro & Bates 2000, sec. 2.4.2): a term that varies
within subjects, and the intercept, get ``N - groups - p_within``; a term constant
within every subject gets ``groups - 1 - p_between`` (paper: df = 856 - 8 - 3 = 845).

Model selection by log-likelihood (paper: "the model parameter selection was based on
log-likelihoods"): the additive model and the models with all two-way and with all
interactions are fitted by maximum likelihood and compared by likelihood-ratio tests
against the additive model, AIC and BIC (counting the fixed effects plus the two
variance parameters, as R does).

Trust in the fit: statsmodels' optimisers can stop at a collapsed fit (subject
variance ~ 0) and still report convergence (``lbfgs`` does on data like this). Every
fit here is checked against an independent maximisation of the *profiled*
log-likelihood of the random-intercept model over the variance ratio
``theta = var(subject) / var(residual)`` (closed form given ``theta``); a fit counts
as converged only if statsmodels says so *and* its log-likelihood is within
``tolerance`` of that maximum. Optimisers are tried in the configured order, first
from statsmodels' default start, then (if none passed) from the profile optimum --
needed at the ``theta = 0`` boundary, where statsmodels' Cholesky parametrisation
converges slowly.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass, field

import numpy as np
import pandas as pd
from scipy import optimize, stats

from modallock.design import LEVELS

#: Fixed-effect terms of Table 2 and the 0/1 coding of each factor (level coded 1).
CODED_LEVEL = {"vowel": "i", "direction": "rise", "speed": "slow"}
ADDITIVE = "dr ~ vowel + direction + speed"
MODELS = {
    "additive": ADDITIVE,
    "two-way": "dr ~ (vowel + direction + speed) ** 2",
    "all interactions": "dr ~ vowel * direction * speed",
}
#: Columns of ``lme.csv``; ``converged`` repeats on every row whether the REML fit passed
#: the check of :func:`fit_mixed` (False: the best fit found, not a verified maximum).
LME_COLUMNS = ("term", "estimate", "std_error", "df", "t_value", "p_value", "converged")
SELECTION_COLUMNS = (
    "model",
    "formula",
    "method",
    "n_obs",
    "n_groups",
    "n_params",
    "logLik",
    "AIC",
    "BIC",
    "lrt_vs",
    "lrt_df",
    "lrt_statistic",
    "lrt_p_value",
    "converged",
    "optimizer",
    "chosen",
    "reml_logLik",
    "note",
)


class FitError(RuntimeError):
    """A mixed model could not be fitted (message names the model and what failed)."""


def _level_name(factor: str, code: float) -> str:
    """The label of a 0/1 code of ``factor`` (1 = :data:`CODED_LEVEL`)."""
    other = next(level for level in LEVELS[factor] if level != CODED_LEVEL[factor])
    return CODED_LEVEL[factor] if code == 1 else other


def coded(rows: pd.DataFrame) -> pd.DataFrame:
    """``dr``, ``subject`` and the 0/1-coded factors (vowel [i], direction rise, speed slow = 1)."""
    out = pd.DataFrame({"dr": rows["dr"].to_numpy(dtype=float), "subject": rows["subject"].astype(str).to_numpy()})
    for factor, level in CODED_LEVEL.items():
        out[factor] = (rows[factor].to_numpy() == level).astype(float)
    return out


# --------------------------------------------------------------------------- profile
def _group_stats(y: np.ndarray, X: np.ndarray, groups: np.ndarray):
    """Per-group sums used by the closed-form random-intercept likelihood."""
    labels, inverse = np.unique(groups, return_inverse=True)
    n_i = np.bincount(inverse).astype(float)
    sx = np.zeros((labels.size, X.shape[1]))
    np.add.at(sx, inverse, X)
    sy = np.bincount(inverse, weights=y)
    return n_i, sx, sy, X.T @ X, X.T @ y, float(y @ y)


def profile_loglik(
    theta: float, y: np.ndarray, X: np.ndarray, groups: np.ndarray, reml: bool, _cache=None
) -> tuple[float, np.ndarray, float]:
    """Profiled (RE)ML log-likelihood of the random-intercept model at ``theta``.

    Parameters
    ----------
    theta : float
        ``var(subject intercept) / var(residual)``, >= 0.
    y, X, groups : arrays
        Response, fixed-effects design and subject labels.
    reml : bool
        REML or ML (both with nlme's constants: the values of ``logLik(fit)`` in R).

    Returns
    -------
    (loglik, beta, sigma2)
        Log-likelihood maximised over ``beta`` and ``sigma2`` at this ``theta``.
    """
    n_i, sx, sy, xtx, xty, yty = _cache if _cache is not None else _group_stats(y, X, groups)
    c = theta / (1.0 + n_i * theta)  # V_i^-1 = (I - c_i 1 1') / sigma2
    xwx = xtx - (sx * c[:, None]).T @ sx
    xwy = xty - (sx * c[:, None]).T @ sy
    ywy = yty - float(np.sum(c * sy**2))
    beta = np.linalg.solve(xwx, xwy)
    rss = ywy - float(beta @ xwy)
    n, p = X.shape
    logdet = float(np.sum(np.log1p(n_i * theta)))
    if reml:
        sigma2 = rss / (n - p)
        ll = -0.5 * ((n - p) * (np.log(2 * np.pi * sigma2) + 1) + logdet + np.linalg.slogdet(xwx)[1])
    else:
        sigma2 = rss / n
        ll = -0.5 * (n * (np.log(2 * np.pi * sigma2) + 1) + logdet)
    return float(ll), beta, float(sigma2)


def gls_covariance(theta: float, y: np.ndarray, X: np.ndarray, groups: np.ndarray, reml: bool) -> np.ndarray:
    """Covariance of the fixed effects as nlme reports it: ``sigma2_hat (X' W X)^-1`` at ``theta``.

    ``W = sigma2 V^-1``; ``sigma2_hat`` is the (RE)ML residual variance at ``theta``.
    (statsmodels' ``bse_fe`` come from a numerical Hessian and differ from nlme in the
    fifth digit.)
    """
    n_i, sx, sy, xtx, xty, yty = _group_stats(y, X, groups)
    c = theta / (1.0 + n_i * theta)
    xwx = xtx - (sx * c[:, None]).T @ sx
    sigma2 = profile_loglik(theta, y, X, groups, reml)[2]
    return sigma2 * np.linalg.inv(xwx)


def profile_maximum(
    y: np.ndarray, X: np.ndarray, groups: np.ndarray, reml: bool, log_theta_range: tuple[float, float] = (-12.0, 8.0)
) -> tuple[float, float]:
    """``(theta_hat, loglik_max)`` by a grid over ``log theta`` refined by bounded Brent; theta = 0 included."""
    cache = _group_stats(y, X, groups)
    f = lambda lt: -profile_loglik(np.exp(lt), y, X, groups, reml, cache)[0]  # noqa: E731
    grid = np.linspace(*log_theta_range, 81)
    values = np.array([f(g) for g in grid])
    k = int(np.argmin(values))
    lo, hi = grid[max(k - 1, 0)], grid[min(k + 1, grid.size - 1)]
    res = optimize.minimize_scalar(f, bounds=(lo, hi), method="bounded", options={"xatol": 1e-10})
    best_theta, best_ll = float(np.exp(res.x)), -float(res.fun)
    ll0 = profile_loglik(0.0, y, X, groups, reml, cache)[0]
    if ll0 >= best_ll:
        return 0.0, ll0
    return best_theta, best_ll


# --------------------------------------------------------------------------- fitting
@dataclass
class MixedFit:
    """A checked MixedLM fit."""

    formula: str
    reml: bool
    result: object  # statsmodels MixedLMResults
    optimizer: str
    converged: bool
    loglik: float
    profile_loglik_max: float
    theta: float
    messages: list[str] = field(default_factory=list)

    @property
    def n_obs(self) -> int:
        return int(self.result.nobs)

    @property
    def n_groups(self) -> int:
        return len(self.result.model.group_labels)

    @property
    def n_params(self) -> int:
        """Fixed effects + residual variance + subject variance (R's count for AIC/BIC)."""
        return len(self.result.fe_params) + 2


def fit_mixed(data: pd.DataFrame, formula: str, reml: bool, optimizers: list[str], tolerance: float) -> MixedFit:
    """Fit ``formula`` with a random subject intercept and check the fit (see module docstring).

    Parameters
    ----------
    data : DataFrame
        Output of :func:`coded`.
    formula : str
        Fixed-effects formula (patsy).
    reml : bool
        REML (True) or ML.
    optimizers : list of str
        statsmodels ``MixedLM.fit`` methods to try in order (e.g. ``bfgs``, ``powell``).
    tolerance : float
        Largest accepted shortfall of the log-likelihood below the profile maximum.

    Returns
    -------
    MixedFit
        The first fit that passes the check; else the best one, with ``converged`` False.
    """
    import statsmodels.formula.api as smf
    from statsmodels.regression.mixed_linear_model import MixedLMParams
    from statsmodels.tools.sm_exceptions import ConvergenceWarning

    model = smf.mixedlm(formula, data, groups=data["subject"])
    y, X = model.endog, model.exog
    groups = np.asarray(data["subject"])
    if np.linalg.matrix_rank(X) < X.shape[1]:
        single = [
            f"{f} (only {_level_name(f, data[f].iloc[0])})" for f in CODED_LEVEL if f in data and data[f].nunique() < 2
        ]
        why = (
            ("a factor has one level among the included glides: " + ", ".join(single))
            if single
            else "some factor combination has no included glide"
        )
        raise FitError(f"model {formula!r}: the fixed-effects design is rank deficient ({why})")
    theta_hat, ll_max = profile_maximum(y, X, groups, reml)
    best: MixedFit | None = None
    messages: list[str] = []
    if theta_hat == 0.0:
        messages.append("subject variance estimated at 0 (boundary of the parameter space)")
    beta_hat = profile_loglik(theta_hat, y, X, groups, reml)[1]
    warm = MixedLMParams.from_components(fe_params=beta_hat, cov_re=np.array([[theta_hat]]))
    # First every optimiser from statsmodels' own start, then (only if none passed the
    # check, typically at the theta = 0 boundary where convergence is slow) from the
    # profile optimum.
    attempts = [(m, None) for m in optimizers] + [(m, warm) for m in optimizers]
    for method, start in attempts:
        label = method if start is None else f"{method} (started at the profile optimum)"
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            try:
                res = model.fit(reml=reml, method=method, start_params=start)
            except (np.linalg.LinAlgError, ValueError) as exc:
                messages.append(f"{label}: failed ({exc})")
                continue
        # statsmodels warns "MLE may be on the boundary" whenever a variance is < 0.01
        # in absolute terms -- always, for DR data; the profile check replaces it.
        messages += [
            f"{label}: {w.message}"
            for w in caught
            if issubclass(w.category, ConvergenceWarning) and "boundary" not in str(w.message)
        ]
        theta_sm = max(float(np.asarray(res.cov_re)[0, 0] / res.scale), 0.0)
        ll_sm = profile_loglik(theta_sm, y, X, groups, reml)[0]
        ok = bool(res.converged) and ll_sm >= ll_max - tolerance and bool(np.isfinite(res.fe_params).all())
        if not ok:
            messages.append(
                f"{label}: rejected (converged={res.converged}, profile logLik {ll_sm:.6f} vs "
                f"maximum {ll_max:.6f}, theta {theta_sm:.4g} vs {theta_hat:.4g})"
            )
        fit = MixedFit(formula, reml, res, label, ok, ll_sm, ll_max, theta_sm, messages)
        if ok:
            return fit
        if best is None or fit.loglik > best.loglik:
            best = fit
    if best is None:
        raise FitError(f"model {formula!r}: every optimiser of {optimizers} failed: " + "; ".join(messages))
    return best


def nlme_df(data: pd.DataFrame, fit: MixedFit) -> pd.Series:
    """Denominator df per fixed effect as ``nlme`` computes them (see module docstring)."""
    model = fit.result.model
    X = pd.DataFrame(model.exog, columns=model.exog_names)
    groups = np.asarray(data["subject"])
    n, n_groups = X.shape[0], np.unique(groups).size
    within = {}
    for name in X.columns:
        if name == "Intercept":
            continue
        within[name] = bool((X[name].groupby(groups).nunique() > 1).any())
    p_within = sum(within.values())
    p_between = len(within) - p_within
    df = {"Intercept": n - n_groups - p_within}
    for name, w in within.items():
        df[name] = n - n_groups - p_within if w else n_groups - 1 - p_between
    return pd.Series(df)[X.columns]


def lme_table(rows: pd.DataFrame, optimizers: list[str], tolerance: float) -> tuple[pd.DataFrame, MixedFit]:
    """Table 2: REML fit of the additive model (columns :data:`LME_COLUMNS`).

    Parameters
    ----------
    rows : DataFrame
        Included glides.
    optimizers, tolerance
        As in :func:`fit_mixed`.

    Returns
    -------
    (DataFrame, MixedFit)
        Rows intercept, vowel, direction, speed (``converged``: whether the fit passed the
        check); and the fit (convergence details).
    """
    data = coded(rows)
    fit = fit_mixed(data, ADDITIVE, True, optimizers, tolerance)
    res = fit.result
    df = nlme_df(data, fit)
    est = res.fe_params
    cov = gls_covariance(fit.theta, res.model.endog, res.model.exog, np.asarray(data["subject"]), True)
    se = pd.Series(np.sqrt(np.diag(cov)), index=est.index)
    t = est / se
    p = 2 * stats.t.sf(np.abs(t), df)
    table = pd.DataFrame(
        {
            "term": [name.lower() for name in est.index],
            "estimate": est.to_numpy(),
            "std_error": se.to_numpy(),
            "df": df.to_numpy().astype(int),
            "t_value": t.to_numpy(),
            "p_value": np.asarray(p),
            "converged": bool(fit.converged),
        }
    )
    return table, fit


def lme_fit_summary(fit: MixedFit) -> pd.DataFrame:
    """Key/value table of a fit: sizes, variance components, REML logLik, convergence."""
    res = fit.result
    items = [
        ("formula", fit.formula),
        ("method", "REML" if fit.reml else "ML"),
        ("n_obs", fit.n_obs),
        ("n_groups", fit.n_groups),
        ("sd_subject", float(np.sqrt(max(np.asarray(res.cov_re)[0, 0], 0.0)))),
        ("sd_residual", float(np.sqrt(res.scale))),
        ("logLik", fit.loglik),
        ("profile_logLik_max", fit.profile_loglik_max),
        ("optimizer", fit.optimizer),
        ("converged", fit.converged),
        ("messages", " | ".join(fit.messages)),
    ]
    return pd.DataFrame(items, columns=["key", "value"])


def model_selection(rows: pd.DataFrame, optimizers: list[str], tolerance: float, alpha: float) -> pd.DataFrame:
    """ML fits of the additive, two-way and all-interaction models, compared with the additive one.

    Parameters
    ----------
    rows : DataFrame
        Included glides.
    optimizers, tolerance
        As in :func:`fit_mixed`.
    alpha : float
        Level of the likelihood-ratio tests.

    Returns
    -------
    DataFrame
        Columns :data:`SELECTION_COLUMNS`. ``reml_logLik`` is the REML log-likelihood
        of each model (R's default fit): it is not comparable between models with
        different fixed effects, but it is lower for the interaction models, which is
        probably what the paper's "the log-likelihoods of the models were lower"
        reports. ``converged`` covers both fits. ``chosen`` marks the selected model: the
        additive model unless a larger model's LRT against it rejects at ``alpha``,
        then the rejecting model with the lowest AIC.
    """
    data = coded(rows)
    fits, reml, failed = {}, {}, {}
    for name, formula in MODELS.items():
        try:
            fits[name] = fit_mixed(data, formula, False, optimizers, tolerance)
            reml[name] = fit_mixed(data, formula, True, optimizers, tolerance)
        except FitError as exc:
            if name == "additive":
                raise
            fits.pop(name, None)
            failed[name] = str(exc)
    base = fits["additive"]
    out = []
    for name, error in failed.items():
        out.append(
            dict(
                model=name,
                formula=MODELS[name],
                method="ML",
                n_obs=base.n_obs,
                n_groups=base.n_groups,
                converged=False,
                chosen=False,
                lrt_vs="additive",
                note=f"not fitted: {error}",
            )
        )
    for name, fit in fits.items():
        k, ll, n = fit.n_params, fit.loglik, fit.n_obs
        row = dict(
            model=name,
            formula=fit.formula,
            method="ML",
            n_obs=n,
            n_groups=fit.n_groups,
            n_params=k,
            logLik=ll,
            AIC=-2 * ll + 2 * k,
            BIC=-2 * ll + k * np.log(n),
            lrt_vs="",
            lrt_df=np.nan,
            lrt_statistic=np.nan,
            lrt_p_value=np.nan,
            converged=fit.converged and reml[name].converged,
            optimizer=fit.optimizer,
            chosen=False,
            reml_logLik=reml[name].loglik,
            note=" | ".join(fit.messages + [f"REML: {m}" for m in reml[name].messages]),
        )
        if name != "additive":
            stat = max(2 * (ll - base.loglik), 0.0)
            ddf = k - base.n_params
            row.update(lrt_vs="additive", lrt_df=ddf, lrt_statistic=stat, lrt_p_value=float(stats.chi2.sf(stat, ddf)))
        out.append(row)
    order = {name: k for k, name in enumerate(MODELS)}
    table = pd.DataFrame(out, columns=list(SELECTION_COLUMNS))
    table = table.sort_values("model", key=lambda m: m.map(order)).reset_index(drop=True)
    rejecting = table[(table["lrt_p_value"] < alpha)]
    chosen = "additive" if rejecting.empty else rejecting.sort_values("AIC")["model"].iloc[0]
    table["chosen"] = table["model"] == chosen
    rule = (
        f"chosen: {chosen} (rule: additive unless a larger model's LRT vs additive has p < {alpha:g}; "
        "then the rejecting model with the lowest AIC)"
    )
    table.loc[table["chosen"], "note"] = (
        rule + (" | " + table.loc[table["chosen"], "note"]).where(table.loc[table["chosen"], "note"] != "", "")
    ).to_numpy()
    if not table["converged"].all():
        bad = ", ".join(table.loc[~table["converged"], "model"])
        warnings.warn(f"model selection: fit(s) not converged: {bad}; see the note column", stacklevel=2)
    return table
