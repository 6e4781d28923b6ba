"""The paper's published numbers beside the project's (for the report).

The numbers live in ``modallock/data/paper/*.csv`` with their source (see the README
there); nothing here or in any figure hard-codes them.
"""

from __future__ import annotations

from pathlib import Path

import pandas as pd

PAPER_DIR = Path(__file__).resolve().parents[1] / "data" / "paper"


def paper_values(name: str) -> pd.DataFrame:
    """One of the paper's tables: ``table1``, ``table2``, ``ttests``, ``montecarlo``, ``simulation``."""
    path = PAPER_DIR / f"{name}.csv"
    if not path.is_file():
        raise FileNotFoundError(f"no paper values {path}; available: {sorted(p.stem for p in PAPER_DIR.glob('*.csv'))}")
    return pd.read_csv(path, keep_default_na=False, na_values=[""])


def compare_table1(project: pd.DataFrame) -> pd.DataFrame:
    """Table 1 (mean, SD, N of DR per condition) of the paper beside the project's.

    Parameters
    ----------
    project : pandas.DataFrame
        ``results/stats/table1.csv`` (``condition, speed, direction, vowel, mean, sd, n``).

    Returns
    -------
    pandas.DataFrame
        ``condition, paper_mean, project_mean, diff_mean, paper_sd, project_sd, paper_n, project_n``
        in the paper's row order.
    """
    paper = paper_values("table1")
    merged = paper.merge(project, on=["speed", "direction", "vowel"], how="left", validate="one_to_one")
    return pd.DataFrame(
        {
            "condition": merged["condition"],
            "paper_mean": merged["mean_dr"],
            "project_mean": merged["mean"].round(3),
            "diff_mean": (merged["mean"] - merged["mean_dr"]).round(3),
            "paper_sd": merged["sd_dr"],
            "project_sd": merged["sd"].round(3),
            "paper_n": merged["n_x"],
            "project_n": merged["n_y"],
        }
    )


def compare_table2(project: pd.DataFrame) -> pd.DataFrame:
    """Table 2 (mixed model) of the paper beside the project's ``results/stats/lme.csv``."""
    paper = paper_values("table2")
    merged = paper.merge(project, on="term", how="left", suffixes=("_paper", "_project"), validate="one_to_one")
    out = pd.DataFrame({"term": merged["term"]})
    for column in ("estimate", "std_error", "df", "t_value", "p_value"):
        out[f"paper_{column}"] = merged[f"{column}_paper"]
        out[f"project_{column}"] = merged[f"{column}_project"].round(4 if column != "df" else 0)
    return out


def compare_ttests(project: pd.DataFrame) -> pd.DataFrame:
    """The t-tests the paper reports beside the project's rows of the same name."""
    paper = paper_values("ttests")
    merged = paper.merge(project, on="test", how="left", suffixes=("_paper", "_project"), validate="one_to_one")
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
        }
    )


def compare_montecarlo(project: pd.DataFrame) -> pd.DataFrame:
    """The Monte Carlo's (E[DR], SD[DR]) per μ of the paper beside ``results/montecarlo/dr_jump.csv``."""
    paper = paper_values("montecarlo")
    merged = paper.merge(project, on=["mu_hz", "sigma_hz", "jump_hz"], how="left", suffixes=("_paper", "_project"))
    return pd.DataFrame(
        {
            "mu_hz": merged["mu_hz"],
            "paper_mean_dr": merged["mean_dr_paper"],
            "project_mean_dr": merged["mean_dr_project"].round(4),
            "paper_sd_dr": merged["sd_dr_paper"],
            "project_sd_dr": merged["sd_dr_project"].round(4),
            "max_abs_diff": (
                (merged["mean_dr_project"] - merged["mean_dr_paper"]).abs().combine(
                    (merged["sd_dr_project"] - merged["sd_dr_paper"]).abs(), max
                )
            ).round(4),
        }
    )
