"""The paper's published numbers beside the project's (for the report).

The numbers live in ``modallock/data/paper/*.csv`` with their source (see the README
there); nothing here or in any figure hard-codes them.
"""

from __future__ import annotations

from pathlib import Path

import pandas as pd

from . import agreement as ag

PAPER_DIR = Path(__file__).resolve().parents[1] / "data" / "paper"


def paper_values(name: str) -> pd.DataFrame:
    """One of the paper's tables: ``table1``, ``table2``, ``ttests``, ``montecarlo``, ``simulation``."""
    path = PAPER_DIR / f"{name}.csv"
    if not path.is_file():
        raise FileNotFoundError(f"no paper values {path}; available: {sorted(p.stem for p in PAPER_DIR.glob('*.csv'))}")
    return pd.read_csv(path, keep_default_na=False, na_values=[""])


def paper_text(name: str) -> pd.DataFrame:
    """One of the paper's tables as printed (every cell a string: ``"0.270"`` keeps its digits)."""
    paper_values(name)  # the same check and message for a missing table
    return pd.read_csv(PAPER_DIR / f"{name}.csv", dtype=str, keep_default_na=False)


def _judged(rows: list[tuple[float, str, str]], prefix: str = "") -> dict[str, list]:
    """Columns ``z, verdict, why`` (with ``prefix``) from per-row :func:`agreement.verdict` results."""
    return {
        f"{prefix}z": [round(r[0], 2) for r in rows],
        f"{prefix}verdict": [r[1] for r in rows],
        f"{prefix}why": [r[2] for r in rows],
    }


def compare_table1(project: pd.DataFrame, z_within: float | None = None) -> pd.DataFrame:
    """Table 1 (mean, SD, N of DR per condition) of the paper beside the project's.

    Parameters
    ----------
    project : pandas.DataFrame
        ``results/stats/table1.csv`` (``condition, speed, direction, vowel, mean, sd, n``).
    z_within : float, optional
        The largest ``|z|`` within sampling error (config ``report.agreement.z_within``);
        None: no ``paper_se, z, verdict, why`` columns.

    Returns
    -------
    pandas.DataFrame
        ``condition, speed, direction, vowel, paper_mean, project_mean, diff_mean, paper_sd,
        project_sd, paper_n, project_n, paper_se, z, verdict, why`` in the paper's row order;
        ``paper_se`` is the paper's ``sd/sqrt(n)`` with its rounding, ``z`` the difference of
        the means in its units (:mod:`modallock.report.agreement`).
    """
    paper = paper_values("table1")
    printed = paper_text("table1")
    keys = ["speed", "direction", "vowel"]
    merged = paper.merge(project, on=keys, how="left", validate="one_to_one")
    out = pd.DataFrame(
        {
            "condition": merged["condition"],
            "speed": merged["speed"],
            "direction": merged["direction"],
            "vowel": merged["vowel"],
            "paper_mean": merged["mean_dr"],
            "project_mean": merged["mean"].round(3),
            "diff_mean": (merged["mean"] - merged["mean_dr"]).round(3),
            "paper_sd": merged["sd_dr"],
            "project_sd": merged["sd"].round(3),
            "paper_n": merged["n_x"],
            "project_n": merged["n_y"],
        }
    )
    if z_within is None:
        return out
    se = [
        ag.paper_se(ag.se_of_mean(sd, n), text) for sd, n, text in zip(paper["sd_dr"], paper["n"], printed["mean_dr"])
    ]
    judged = [ag.verdict(p, q, e, z_within) for p, q, e in zip(merged["mean"], merged["mean_dr"], se)]
    out["paper_se"] = [round(e, 4) for e in se]
    for name, values in _judged(judged).items():
        out[name] = values
    return out


def compare_table2(project: pd.DataFrame, z_within: float) -> pd.DataFrame:
    """Table 2 (mixed model) of the paper beside the project's ``results/stats/lme.csv``.

    ``z`` is the difference of the estimates in units of the paper's standard error of the
    estimate (with its rounding); see :mod:`modallock.report.agreement`.
    """
    paper = paper_values("table2")
    printed = paper_text("table2")
    merged = paper.merge(project, on="term", how="left", suffixes=("_paper", "_project"), validate="one_to_one")
    out = pd.DataFrame({"term": merged["term"]})
    for column in ("estimate", "std_error", "df", "t_value", "p_value"):
        out[f"paper_{column}"] = merged[f"{column}_paper"]
        out[f"project_{column}"] = merged[f"{column}_project"].round(4 if column != "df" else 0)
    se = [ag.paper_se(e, text) for e, text in zip(paper["std_error"], printed["estimate"])]
    out["paper_se"] = [round(e, 4) for e in se]
    judged = [
        ag.verdict(p, q, e, z_within) for p, q, e in zip(merged["estimate_project"], merged["estimate_paper"], se)
    ]
    for name, values in _judged(judged).items():
        out[name] = values
    return out


def compare_ttests(project: pd.DataFrame, z_within: float) -> pd.DataFrame:
    """The t-tests the paper reports beside the project's rows of the same name.

    ``z`` is the difference of the t statistics in units of a t statistic's standard deviation
    with the paper's df, ``sqrt(df/(df - 2))`` (with the rounding of the printed t); a t the
    paper gives only as a bound is not comparable, and ``why`` says whether the project's t
    meets that bound.
    """
    paper = paper_values("ttests")
    merged = paper.merge(project, on="test", how="left", suffixes=("_paper", "_project"), validate="one_to_one")
    judged = [
        _judge_t(text, df, t, z_within) for text, df, t in zip(paper["t_reported"], paper["df"], merged["statistic"])
    ]
    return pd.DataFrame(
        {
            "test": merged["test"],
            "description": merged["description"],
            "paper_df": merged["df_paper"],
            "project_df": merged["df_project"].round(1),
            "paper_t": merged["t_reported"],
            "project_t": merged["statistic"].round(2),
            "paper_p": merged["p_reported"],
            "project_p": merged["p_value"].round(4),
            **_judged(judged),
        }
    )


def _judge_t(printed, df, project_t, z_within: float) -> tuple[float, str, str]:
    """One t statistic against the paper's (printed as a number, or as a bound ``|t| < b``)."""
    value = ag.printed_value(printed)
    if value is not None:
        return ag.verdict(project_t, value, ag.paper_se(ag.se_of_t(df), printed), z_within)
    bound = str(printed).replace(" ", "")
    if bound.startswith("|t|<") and ag.printed_value(bound[4:]) is not None and not ag.is_missing(project_t):
        meets = abs(float(project_t)) < ag.printed_value(bound[4:])
        return ag.not_comparable(
            f"the paper gives only the bound {printed}; the project's |t| = "
            f"{abs(float(project_t)):.2f} {'meets' if meets else 'does not meet'} it"
        )
    return ag.not_comparable(f"the paper gives only {printed}")


def compare_montecarlo(project: pd.DataFrame, z_within: float) -> pd.DataFrame:
    """The Monte Carlo's (E[DR], SD[DR]) per μ of the paper beside ``results/montecarlo/dr_jump.csv``.

    ``mean_z`` and ``sd_z``: the differences in units of the paper's standard errors of E[DR]
    (``sd/sqrt(n)``) and of SD[DR] (``sd/sqrt(2(n - 1))``), each with its rounding.
    """
    paper = paper_values("montecarlo")
    printed = paper_text("montecarlo")
    merged = paper.merge(project, on=["mu_hz", "sigma_hz", "jump_hz"], how="left", suffixes=("_paper", "_project"))
    se_mean = [ag.paper_se(ag.se_of_mean(sd, n), t) for sd, n, t in zip(paper["sd_dr"], paper["n"], printed["mean_dr"])]
    se_sd = [ag.paper_se(ag.se_of_sd(sd, n), t) for sd, n, t in zip(paper["sd_dr"], paper["n"], printed["sd_dr"])]
    mean_judged = [
        ag.verdict(p, q, e, z_within) for p, q, e in zip(merged["mean_dr_project"], merged["mean_dr_paper"], se_mean)
    ]
    sd_judged = [
        ag.verdict(p, q, e, z_within) for p, q, e in zip(merged["sd_dr_project"], merged["sd_dr_paper"], se_sd)
    ]
    return pd.DataFrame(
        {
            "mu_hz": merged["mu_hz"],
            "paper_mean_dr": merged["mean_dr_paper"],
            "project_mean_dr": merged["mean_dr_project"].round(4),
            "paper_sd_dr": merged["sd_dr_paper"],
            "project_sd_dr": merged["sd_dr_project"].round(4),
            "max_abs_diff": (
                (merged["mean_dr_project"] - merged["mean_dr_paper"])
                .abs()
                .combine((merged["sd_dr_project"] - merged["sd_dr_paper"]).abs(), max)
            ).round(4),
            "paper_se_mean_dr": [round(e, 5) for e in se_mean],
            **_judged(mean_judged, "mean_"),
            "paper_se_sd_dr": [round(e, 5) for e in se_sd],
            **_judged(sd_judged, "sd_"),
        }
    )
