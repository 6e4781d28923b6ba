"""Predicted DR over a population of tracts and voices, and the predicted vowel effect.

Each draw is one virtual speaker: the length of both area functions scaled by one factor
so that F1 of [i] falls at a value drawn uniformly from ``f1_i_range_hz`` (F1 ∝ 1/length;
the same factor for [ɑ], the same speaker's tract), and a subglottal pressure drawn
uniformly from ``p_sub_range_pa``. The experiment's eight glides are simulated for the
draw, and DR computed as for the recordings. The vowel effect of a draw is the mean DR of
its [i] glides minus that of its [ɑ] glides (the paper's fixed vowel effect, Table 2:
−0.017); its population mean gets a seeded bootstrap 95 % interval.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

POPULATION_COLUMNS = ("draw", "vowel", "direction", "speed", "f1_hz", "p_sub_pa", "dr")
EFFECT_COLUMNS = ("source", "vowel_effect", "ci_low", "ci_high", "n_draws")


def draws(pop_cfg: dict, f1_i_nominal_hz: float) -> pd.DataFrame:
    """The seeded draws: ``draw, f1_i_hz, length_scale, p_sub_pa``."""
    rng = np.random.default_rng(int(pop_cfg["seed"]))
    n = int(pop_cfg["n_draws"])
    f1 = rng.uniform(*pop_cfg["f1_i_range_hz"], size=n)
    p_sub = rng.uniform(*pop_cfg["p_sub_range_pa"], size=n)
    return pd.DataFrame({"draw": np.arange(n), "f1_i_hz": f1, "length_scale": f1_i_nominal_hz / f1, "p_sub_pa": p_sub})


def vowel_effects(population: pd.DataFrame) -> pd.Series:
    """Per draw: mean DR of its [i] glides minus mean DR of its [ɑ] glides (NaN DR skipped)."""
    means = population.groupby(["draw", "vowel"])["dr"].mean().unstack("vowel")
    return (means["i"] - means["a"]).rename("vowel_effect")


def effect_table(population: pd.DataFrame, source: str, seed: int, n_boot: int) -> pd.DataFrame:
    """``predicted_effect.csv``: the mean vowel effect over draws and its bootstrap 95 % interval."""
    eff = vowel_effects(population).dropna().to_numpy(float)
    if eff.size == 0:
        return pd.DataFrame(
            [{"source": source, "vowel_effect": np.nan, "ci_low": np.nan, "ci_high": np.nan, "n_draws": 0}],
            columns=list(EFFECT_COLUMNS),
        )
    rng = np.random.default_rng(seed)
    boot = rng.choice(eff, size=(n_boot, eff.size), replace=True).mean(axis=1)
    lo, hi = np.percentile(boot, [2.5, 97.5])
    return pd.DataFrame(
        [
            {
                "source": source,
                "vowel_effect": float(eff.mean()),
                "ci_low": float(lo),
                "ci_high": float(hi),
                "n_draws": int(eff.size),
            }
        ],
        columns=list(EFFECT_COLUMNS),
    )


def simulate_population(
    sim: dict, stimuli_cfg: dict, dr_cfg: dict, calibration: pd.DataFrame, pop_cfg: dict
) -> pd.DataFrame:
    """``predicted_population.csv`` rows for the variant ``sim`` (see the module docstring)."""
    from ..dr import duration_ratio
    from .glides import experiment_glides, run_glide, trajectory
    from .model import VowelModel, deep_merge, load_vowel

    f1_nominal = VowelModel(sim, "i").f1_hz
    rows = []
    for d in draws(pop_cfg, f1_nominal).itertuples(index=False):
        s = deep_merge(sim, {"flow": {"subglottal_pressure_pa": float(d.p_sub_pa)}})
        for vowel in ("i", "a"):
            model = VowelModel(s, vowel, area=load_vowel(s, vowel).scaled(float(d.length_scale)))
            for spec in experiment_glides(stimuli_cfg, vowel).values():
                res, f_tilde = run_glide(s, spec, calibration, model)
                traj = trajectory(s, spec, res, f_tilde)
                r = duration_ratio(
                    traj["time_s"].to_numpy(float),
                    traj["f0_hz"].to_numpy(float),
                    f_low_hz=float(stimuli_cfg["glide"]["f_low_hz"]),
                    gamma=dr_cfg["gamma"],
                    **dr_cfg.get("treatment", {}),
                )
                cond = spec.name.split("-")
                rows.append(
                    {
                        "draw": int(d.draw),
                        "vowel": vowel,
                        "direction": cond[1],
                        "speed": cond[0],
                        "f1_hz": model.f1_hz,
                        "p_sub_pa": float(d.p_sub_pa),
                        "dr": r.dr,
                    }
                )
    return pd.DataFrame(rows, columns=list(POPULATION_COLUMNS))


def plot_effect(population: pd.DataFrame, effect: pd.DataFrame, paper_effect: float, out_png) -> None:
    """Predicted vowel effects of the draws (histogram), their mean and 95 % interval, and
    the paper's measured effect placed on them."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    eff = vowel_effects(population).dropna()
    fig, ax = plt.subplots(figsize=(6.5, 3.4))
    if len(eff):
        ax.hist(eff, bins=max(5, len(eff) // 3), color="0.7", label=f"predicted, per draw (n = {len(eff)})")
        row = effect.iloc[0]
        ax.axvline(row["vowel_effect"], color="tab:red", label=f"predicted mean {row['vowel_effect']:.3f}")
        ax.axvspan(row["ci_low"], row["ci_high"], color="tab:red", alpha=0.15, label="its 95 % interval")
        share = float(np.mean(eff <= paper_effect))
        title = f"paper's {paper_effect:+.3f} at the {100 * share:.0f}th percentile of the predicted draws"
    else:
        title = "no draw gave a DR for both vowels (the model did not voice through the glides)"
    ax.axvline(paper_effect, color="k", ls="--", label=f"paper, measured {paper_effect:+.3f}")
    ax.set_xlabel("vowel effect: mean DR[i] − mean DR[ɑ]")
    ax.set_ylabel("draws")
    ax.set_title(title, fontsize=9)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out_png, dpi=110)
    plt.close(fig)
