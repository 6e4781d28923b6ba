"""Figures of the in-silico stage: the vowel effect against the gain, one singer's glides.

Both are drawn from the stage's files (``compensation.csv``; a singer's ``f0/``,
``truth.csv``, ``trials.csv``, ``subject.json``) by :mod:`.stage`.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd


def plot_compensation(table: pd.DataFrame, paper_effect: float, paper_se: float, png) -> None:
    """The mixed model's vowel effect against the gain with its 95 % interval
    (``vowel_effect_ci_low``..``high``), and the paper's effect ± its SE as a band."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.0, 3.6))
    ax.axhspan(
        paper_effect - paper_se,
        paper_effect + paper_se,
        color="tab:orange",
        alpha=0.25,
        label=f"paper {paper_effect:+.3f} ± SE {paper_se:.3f}",
    )
    ax.axhline(0.0, color="0.6", lw=0.8)
    ok = table["vowel_effect"].notna()
    x = table["gain_per_s"].to_numpy(float)
    est = table.loc[ok, "vowel_effect"].to_numpy(float)
    yerr = np.vstack(
        [
            est - table.loc[ok, "vowel_effect_ci_low"].to_numpy(float),
            table.loc[ok, "vowel_effect_ci_high"].to_numpy(float) - est,
        ]
    )
    ax.errorbar(
        x[ok], est, yerr=yerr, fmt="o-", color="tab:blue", capsize=3, label="in silico, mixed model (95 % interval)"
    )
    for xi, nq in zip(x[~ok], table.loc[~ok, "n_qualified"]):
        ax.annotate(
            f"no model\n({int(nq)} qualified)", (xi, 0.0), ha="center", va="bottom", fontsize=7, color="tab:red"
        )
    ax.set_xlim(x.min() - 0.05 * np.ptp(x) - 0.5, x.max() + 0.05 * np.ptp(x) + 0.5)  # gains without a model too
    ax.set_xlabel("auditory feedback gain g (1/s)")
    ax.set_ylabel("vowel effect on DR ([i] − [ɑ])")
    ax.set_title(f"in-silico singers, τ = {table['delay_s'].iloc[0]:g} s", fontsize=9)
    ax.legend(fontsize=7)
    fig.tight_layout()
    Path(png).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(png, dpi=110)
    plt.close(fig)


def plot_singer(singer: str, f0_csv, truth_csv, trials_csv, subject_json, png, n_max: int = 8) -> None:
    """One singer's glides: Praat's f0 (the analysis) against her intention and the
    simulator's own f0, F1 of the vowel marked."""
    import json

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    f0 = pd.read_csv(f0_csv)
    truth = pd.read_csv(truth_csv)
    trials = pd.read_csv(trials_csv)
    meta = json.loads(Path(subject_json).read_text())
    f1 = meta["voice"]["f1_hz"]
    picks = trials.drop_duplicates(["vowel", "direction", "speed"]).head(n_max)
    n = len(picks)
    fig, axes = plt.subplots((n + 1) // 2, 2, figsize=(9, 1.9 * ((n + 1) // 2)), sharey=True, squeeze=False)
    tcol = "time_s" if "time_s" in f0 else f0.columns[1]
    fcol = "f0_hz" if "f0_hz" in f0 else f0.columns[2]
    for ax, row in zip(axes.ravel(), picks.itertuples(index=False)):
        tr = truth[truth["trial"] == row.trial]
        ax.plot(tr["time_s"], tr["intention_hz"], color="0.5", lw=1, label="intention")
        ax.plot(tr["time_s"], tr["f0_hz"], color="tab:green", lw=0.8, label="simulator f0")
        fr = f0[f0["trial"] == row.trial]
        ax.plot(fr[tcol], fr[fcol], ".", ms=2, color="tab:blue", label="Praat f0")
        ax.axhline(f1[row.vowel], color="tab:red", ls="--", lw=0.8, label="F1")
        ax.set_title(f"trial {row.trial}: [{row.vowel}] {row.direction} {row.speed}", fontsize=8)
        ax.set_ylim(150, 1000 if row.vowel == "a" else 600)
    axes.ravel()[0].legend(fontsize=6)
    for ax in axes.ravel()[n:]:
        ax.axis("off")
    fig.suptitle(f"{singer} (g = {meta['gain_per_s']:g}/s, p_sub {meta['voice']['p_sub_pa']:.0f} Pa)", fontsize=9)
    fig.tight_layout()
    Path(png).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(png, dpi=100)
    plt.close(fig)
