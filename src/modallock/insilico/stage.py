"""File-to-file steps of the in-silico stage (called by ``workflow/scripts/insilico_*.py``).

The singers' recordings (:func:`run_sing`) go through the analysis stage's and the
statistics stage's own rule functions (:mod:`modallock.analysis.stage`,
:mod:`modallock.stats.stage`); :func:`run_stats` wraps the latter so that a gain whose
cohort cannot be analysed statistically (too few qualified singers) writes empty tables
with the reason instead of stopping the other gains. :func:`run_compensation` collects
the gains into ``compensation.csv`` and its figure.
"""

from __future__ import annotations

import logging
from pathlib import Path

import numpy as np
import pandas as pd

from .labels import gain_label

log = logging.getLogger(__name__)

COMPENSATION_COLUMNS = ("gain_per_s", "delay_s", "n_singers", "n_included", "mean_dr_i", "mean_dr_a",
                        "vowel_effect", "vowel_effect_se", "vowel_effect_p", "jumps_per_glide_i",
                        "jumps_per_glide_a", "note")


def run_sing(folder, trial_list_csv, seed: int, gain_per_s: float, config: dict, calibration_csv,
             logger: logging.Logger = log) -> None:
    """Rule ``insilico_sing``: one singer's session at one gain, in the recordings contract."""
    from .singer import write_singer

    paths = write_singer(folder, trial_list_csv, seed, gain_per_s, config, calibration_csv, logger)
    logger.info("wrote %s", ", ".join(str(p) for p in paths.values()))


def _empty(path, columns, reason) -> None:
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    pd.DataFrame(columns=list(columns) + ["note"]).to_csv(path, index=False)
    Path(path).with_suffix(".note.txt").write_text(reason + "\n")


def run_stats(glides_csv, out: dict, stats_cfg: dict, logger: logging.Logger = log) -> None:
    """Rule ``insilico_stats``: Table 1, t-tests, Table 2 and model selection of one gain's
    cohort by the statistics stage's functions; a cohort without enough qualified singers
    gets empty tables (header only) and a ``.note.txt`` beside each with the reason."""
    from ..stats.data import StatsInputError
    from ..stats.descriptives import TABLE1_COLUMNS
    from ..stats.mixed import LME_COLUMNS, FitError
    from ..stats.stage import run_mixed, run_table1, run_ttests

    try:
        run_table1(glides_csv, out["table1"], out["table1_md"], stats_cfg)
    except StatsInputError as exc:
        logger.warning("no Table 1 for %s: %s", glides_csv, exc)
        _empty(out["table1"], TABLE1_COLUMNS, str(exc))
        Path(out["table1_md"]).write_text(f"No Table 1: {exc}\n")
    try:
        run_ttests(glides_csv, out["ttests"], stats_cfg)
    except StatsInputError as exc:
        _empty(out["ttests"], ("test",), str(exc))
    try:
        run_mixed(glides_csv, out["lme"], out["selection"], out["fit"], stats_cfg)
    except (StatsInputError, FitError, ValueError, np.linalg.LinAlgError) as exc:
        logger.warning("no mixed model for %s: %s", glides_csv, exc)
        for key in ("lme", "selection", "fit"):
            _empty(out[key], LME_COLUMNS if key == "lme" else ("term",), str(exc))


def jumps_per_glide(truth: pd.DataFrame, trials: pd.DataFrame, jumps_cfg: dict) -> dict[str, float]:
    """Mean number of jumps of the simulator's own f0 per glide, by vowel
    (:func:`modallock.simulator.jumps.find_jumps` with ``simulator.jumps``'s thresholds)."""
    from ..simulator.jumps import find_jumps

    vowel_of = trials.set_index("trial")["vowel"]
    counts: dict[str, list[int]] = {"i": [], "a": []}
    for trial, g in truth.groupby("trial"):
        n = len(find_jumps(g["time_s"].to_numpy(float), g["f0_hz"].to_numpy(float), float(jumps_cfg["jump_min_hz"]),
                           float(jumps_cfg["jump_window_s"])))
        counts[vowel_of[trial]].append(n)
    return {v: (float(np.mean(c)) if c else np.nan) for v, c in counts.items()}


def compensation_row(gain: float, delay_s: float, glides_csv, lme_csv, truth_csvs, trials_csvs,
                     jumps_cfg: dict) -> dict:
    """One row of ``compensation.csv`` (see :data:`COMPENSATION_COLUMNS`)."""
    glides = pd.read_csv(glides_csv)
    inc = glides[glides["included"].astype(bool)]
    lme = pd.read_csv(lme_csv)
    vowel = lme[lme["term"] == "vowel"] if "term" in lme else lme.iloc[0:0]
    note_path = Path(lme_csv).with_suffix(".note.txt")
    jumps = {"i": [], "a": []}
    for truth_csv, trials_csv in zip(truth_csvs, trials_csvs):
        j = jumps_per_glide(pd.read_csv(truth_csv), pd.read_csv(trials_csv), jumps_cfg)
        for v in jumps:
            jumps[v].append(j[v])
    return {
        "gain_per_s": float(gain), "delay_s": float(delay_s), "n_singers": int(glides["subject"].nunique()),
        "n_included": int(len(inc)),
        "mean_dr_i": float(inc.loc[inc["vowel"] == "i", "dr"].mean()) if len(inc) else np.nan,
        "mean_dr_a": float(inc.loc[inc["vowel"] == "a", "dr"].mean()) if len(inc) else np.nan,
        "vowel_effect": float(vowel["estimate"].iloc[0]) if len(vowel) else np.nan,
        "vowel_effect_se": float(vowel["std_error"].iloc[0]) if len(vowel) else np.nan,
        "vowel_effect_p": float(vowel["p_value"].iloc[0]) if len(vowel) else np.nan,
        "jumps_per_glide_i": float(np.nanmean(jumps["i"])) if jumps["i"] else np.nan,
        "jumps_per_glide_a": float(np.nanmean(jumps["a"])) if jumps["a"] else np.nan,
        "note": note_path.read_text().strip() if note_path.exists() else "",
    }


def plot_compensation(table: pd.DataFrame, paper_effect: float, paper_se: float, png) -> None:
    """The mixed model's vowel effect against the gain, 95 % intervals (± 1.96 SE), and the
    paper's effect ± its SE as a band."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.0, 3.6))
    ax.axhspan(paper_effect - paper_se, paper_effect + paper_se, color="tab:orange", alpha=0.25,
               label=f"paper {paper_effect:+.3f} ± SE {paper_se:.3f}")
    ax.axhline(0.0, color="0.6", lw=0.8)
    ok = table["vowel_effect"].notna()
    x = table["gain_per_s"].to_numpy(float)
    ax.errorbar(x[ok], table.loc[ok, "vowel_effect"], yerr=1.96 * table.loc[ok, "vowel_effect_se"], fmt="o-",
                color="tab:blue", capsize=3, label="in silico, mixed model (95 % interval)")
    for xi in x[~ok]:
        ax.annotate("no model", (xi, 0.0), ha="center", va="bottom", fontsize=7, color="tab:red")
    ax.set_xlabel("auditory feedback gain g (1/s)")
    ax.set_ylabel("vowel effect on DR ([i] − [ɑ])")
    ax.set_title(f"in-silico singers, τ = {table['delay_s'].iloc[0]:g} s", fontsize=9)
    ax.legend(fontsize=7)
    fig.tight_layout()
    Path(png).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(png, dpi=110)
    plt.close(fig)


def run_compensation(gains: list, delay_s: float, glides_csvs: list, lme_csvs: list, truth_csvs: dict,
                     trials_csvs: dict, jumps_cfg: dict, paper_effect: float, paper_se: float, out_csv, out_png,
                     logger: logging.Logger = log) -> pd.DataFrame:
    """Rule ``insilico_compensation``: ``compensation.csv`` and its figure from every gain's
    ``glides/all.csv``, ``stats/lme.csv`` and the singers' ``truth.csv`` (``truth_csvs`` and
    ``trials_csvs``: gain label -> list of paths)."""
    rows = [compensation_row(g, delay_s, gc, lc, truth_csvs[gain_label(g)], trials_csvs[gain_label(g)], jumps_cfg)
            for g, gc, lc in zip(gains, glides_csvs, lme_csvs)]
    table = pd.DataFrame(rows, columns=list(COMPENSATION_COLUMNS))
    Path(out_csv).parent.mkdir(parents=True, exist_ok=True)
    table.to_csv(out_csv, index=False, float_format="%.6f")
    plot_compensation(table, paper_effect, paper_se, out_png)
    logger.info("compensation:\n%s", table.drop(columns=["note"]).to_string(index=False))
    return table


def run_table1_vs_paper(table1_csvs: list, gains: list, out_csv) -> pd.DataFrame:
    """Rule ``insilico_table1``: the paper's Table 1 beside each gain's in-silico Table 1
    (:func:`modallock.report.paper.compare_table1`, one block of rows per gain)."""
    from ..report.paper import compare_table1

    parts = []
    for g, path in zip(gains, table1_csvs):
        t = pd.read_csv(path)
        if len(t) == 0:
            continue
        c = compare_table1(t.drop(columns=[k for k in ("note",) if k in t]))
        c.insert(0, "gain_per_s", float(g))
        parts.append(c)
    out = pd.concat(parts, ignore_index=True) if parts else pd.DataFrame(columns=["gain_per_s", "condition"])
    Path(out_csv).parent.mkdir(parents=True, exist_ok=True)
    out.to_csv(out_csv, index=False)
    return out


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
