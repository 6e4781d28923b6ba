"""Figures of the report that combine stages: DR per subject and condition, predicted vs observed DR.

Each function reads files the workflow made and writes one PNG; the paper's numbers come
from :mod:`modallock.report.paper`.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from ..design import CONDITIONS, IPA
from .paper import paper_values

NOMINAL_DR = 1.0 / 3.0  # the DR of a logarithmically linear full glide (paper, "Quantification ...")


def _pyplot():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def condition_label(speed: str, direction: str, vowel: str) -> str:
    """``fast rise [i]``-style label."""
    return f"{speed} {direction} [{IPA[vowel]}]"


def plot_dr_by_condition(glides_csv: str | Path, out_png: str | Path, ncols: int = 4) -> pd.DataFrame:
    """Box plots of DR per condition, one panel per subject (included glides only).

    Returns
    -------
    pandas.DataFrame
        ``subject, condition, n, median_dr`` as plotted.
    """
    plt = _pyplot()
    glides = pd.read_csv(glides_csv)
    used = glides[glides["included"].astype(str).str.lower() == "true"]
    subjects = sorted(used["subject"].unique())
    if not subjects:
        raise ValueError(f"{glides_csv}: no included glides to plot")
    nrows = int(np.ceil(len(subjects) / ncols))
    fig, axes = plt.subplots(nrows, ncols, figsize=(3.4 * ncols, 2.9 * nrows), sharey=True, squeeze=False)
    labels = [condition_label(c.speed, c.direction, c.vowel) for c in CONDITIONS]
    rows = []
    for ax, subject in zip(axes.flat, subjects):
        mine = used[used["subject"] == subject]
        data = []
        for c, label in zip(CONDITIONS, labels):
            dr = mine[(mine.vowel == c.vowel) & (mine.direction == c.direction) & (mine.speed == c.speed)][
                "dr"
            ].dropna()
            data.append(dr.to_numpy())
            rows.append((subject, label, len(dr), float(dr.median()) if len(dr) else np.nan))
        ax.boxplot(data, widths=0.6, showfliers=True, flierprops={"markersize": 2})
        for k, d in enumerate(data, start=1):
            ax.plot(
                np.full(len(d), k) + np.linspace(-0.15, 0.15, len(d)),
                d,
                ".",
                ms=2,
                color="tab:red" if CONDITIONS[k - 1].vowel == "i" else "tab:blue",
                alpha=0.6,
            )
        ax.axhline(NOMINAL_DR, color="0.5", lw=0.7, ls="--")
        ax.set_title(subject, fontsize=9)
        ax.set_xticks(range(1, len(labels) + 1), labels, rotation=70, fontsize=6)
    for ax in list(axes.flat)[len(subjects) :]:
        ax.axis("off")
    for ax in axes[:, 0]:
        ax.set_ylabel("DR")
    fig.suptitle("Duration Ratio per condition and subject (dashed: nominal 1/3; red [i], blue [ɑ])", fontsize=10)
    fig.tight_layout()
    fig.savefig(out_png, dpi=110)
    plt.close(fig)
    return pd.DataFrame(rows, columns=["subject", "condition", "n", "median_dr"])


def plot_predicted_vs_observed(predicted_csv: str | Path, table1_csv: str | Path, out_png: str | Path) -> pd.DataFrame:
    """DR per condition: the simulator's predictions (one marker per glottal source), the
    project's observed mean ± SD, the paper's.

    Returns
    -------
    pandas.DataFrame
        ``speed, direction, vowel, observed_mean, observed_sd, paper_mean`` and one
        ``predicted_dr_<source>`` column per source of ``predicted_csv`` (``predicted_dr``
        when it has no ``source`` column).
    """
    plt = _pyplot()
    predicted = pd.read_csv(predicted_csv)
    if "source" not in predicted:
        predicted = predicted.assign(source="")
    observed = pd.read_csv(table1_csv)
    paper = paper_values("table1")
    keys = ["speed", "direction", "vowel"]
    table = pd.DataFrame([c._asdict() for c in CONDITIONS])[keys]
    sources = list(dict.fromkeys(predicted["source"]))
    for source in sources:
        name = f"predicted_dr_{source}" if source else "predicted_dr"
        part = predicted[predicted["source"] == source][keys + ["dr"]].rename(columns={"dr": name})
        table = table.merge(part, on=keys, how="left")
    table = table.merge(
        observed[keys + ["mean", "sd"]].rename(columns={"mean": "observed_mean", "sd": "observed_sd"}),
        on=keys,
        how="left",
    ).merge(paper[keys + ["mean_dr"]].rename(columns={"mean_dr": "paper_mean"}), on=keys, how="left")
    x = np.arange(len(table))
    fig, ax = plt.subplots(figsize=(8, 3.8))
    ax.errorbar(
        x - 0.15,
        table["observed_mean"],
        yerr=table["observed_sd"],
        fmt="o",
        capsize=3,
        label="observed (this run), mean ± SD",
    )
    ax.plot(x, table["paper_mean"], "s", color="k", label="paper, Table 1 mean")
    for k, source in enumerate(sources):
        name = f"predicted_dr_{source}" if source else "predicted_dr"
        ax.plot(
            x + 0.15 + 0.1 * k,
            table[name],
            "D^v"[k % 3],
            color=("tab:red", "tab:green", "tab:purple")[k % 3],
            label=f"simulator prediction ({source})" if source else "simulator prediction",
        )
    ax.axhline(NOMINAL_DR, color="0.5", lw=0.7, ls="--")
    ax.set_xticks(x, [condition_label(*r) for r in table[keys].itertuples(index=False)], rotation=30, fontsize=8)
    ax.set_ylabel("DR")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out_png, dpi=110)
    plt.close(fig)
    return table


def plot_locking_sketch(rise_csv: str | Path, fall_csv: str | Path, jumps_csv: str | Path, out_png: str | Path) -> None:
    """The paper's Fig. "sweeps1"b drawn from the simulated data.

    The rising glide followed by the falling glide (with feedback): f0 of the output
    (thick) and the latent frequency f̃0 (thin), with F1; the jump and lock of each
    glide from ``jumps.csv`` are marked.
    """
    plt = _pyplot()
    rise, fall = pd.read_csv(rise_csv), pd.read_csv(fall_csv)
    jumps = pd.read_csv(jumps_csv)
    if "source" in jumps:  # the sketch draws the paper's variant (the glides it reads)
        jumps = jumps[jumps["source"] == "paper"]
    jumps = jumps.set_index("glide")
    offset = rise["time_s"].max()
    fig, ax = plt.subplots(figsize=(7.5, 3.8))
    for k, (part, shift) in enumerate(((rise, 0.0), (fall, offset))):
        t = part["time_s"] + shift
        ax.plot(t, part["f_tilde_hz"], color="0.3", lw=0.8, label=r"$\tilde f_0$" if k == 0 else None)
        ax.plot(t, part["f0_hz"], color="tab:red", lw=2.2, label="$f_0$ (simulated output)" if k == 0 else None)
        glide = part["glide"].iloc[0]
        if glide in jumps.index and np.isfinite(jumps.loc[glide, "phi_hz"]):
            ax.text(
                shift + 0.05,
                0.93,
                f"{glide}: φ = {jumps.loc[glide, 'phi_hz']:.0f} Hz, locked {jumps.loc[glide, 'lock_duration_s']:.2f} s",
                transform=ax.get_xaxis_transform(),
                fontsize=7,
            )
    f1 = float(jumps.loc[rise["glide"].iloc[0], "f1_hz"])
    ax.axhline(f1, color="tab:blue", ls="--", lw=0.8, label=f"$F_1$ = {f1:.0f} Hz")
    ax.axvline(offset, color="0.7", lw=0.5)
    ax.set_xlabel("time (s): rising glide, then falling glide")
    ax.set_ylabel("frequency (Hz)")
    ax.legend(fontsize=7, loc="lower center")
    fig.tight_layout()
    fig.savefig(out_png, dpi=110)
    plt.close(fig)


def plot_f0_vs_command(
    simulated_csvs: list, jumps_csv: str | Path, peer_csvs: list, out_path: str | Path, ncols: int = 3
) -> pd.DataFrame:
    """f0 against the command for every simulator source and every peer run, F1 marked.

    One panel per ``source`` found in the simulated trajectories (``glide, source, f_tilde_hz,
    f0_hz``; their F1 from ``jumps.csv``) and one per ``run`` of the peer trajectories (``glide,
    run, f_tilde_hz, f0_hz, f1_hz``; VocalTractLab's, whose command is its nominal F0). Rising
    glides in red, falling in blue; the dashed diagonal is f0 = command, the dotted line F1.
    Written as SVG (text kept as text) or PNG after the suffix of ``out_path``.

    Returns
    -------
    pandas.DataFrame
        ``panel, glide, direction, frames, voiced_fraction, f1_hz`` as drawn.
    """
    plt = _pyplot()
    import matplotlib

    matplotlib.rcParams["svg.fonttype"] = "none"  # text as text: small and searchable
    # two runs give the same file: element ids from a fixed salt, and no date in the metadata
    matplotlib.rcParams["svg.hashsalt"] = "modallock"
    panels: dict[str, list[tuple[pd.DataFrame, float]]] = {}
    jumps = pd.read_csv(jumps_csv)
    for path in simulated_csvs:
        traj = pd.read_csv(path)
        source = str(traj["source"].iloc[0]) if "source" in traj else "paper"
        glide = str(traj["glide"].iloc[0])
        sel = jumps[(jumps["glide"] == glide) & ((jumps["source"] == source) if "source" in jumps else True)]
        f1 = float(sel["f1_hz"].iloc[0]) if len(sel) else np.nan
        panels.setdefault(f"simulator, source “{source}”", []).append((traj, f1))
    for path in peer_csvs:
        traj = pd.read_csv(path)
        for _, glide in traj.groupby("glide", sort=False):
            panels.setdefault(f"VocalTractLab, run “{glide['run'].iloc[0]}”", []).append(
                (glide, float(glide["f1_hz"].iloc[0]))
            )
    if not panels:
        raise ValueError("no simulated trajectories to draw")
    n = len(panels)
    cols = min(ncols, n)
    rows_n = int(np.ceil(n / cols))
    fig, axes = plt.subplots(rows_n, cols, figsize=(4.6 * cols, 4.2 * rows_n), squeeze=False)
    drawn = []
    for ax, (title, glides) in zip(axes.flat, panels.items()):
        lo = min(float(g["f_tilde_hz"].min()) for g, _ in glides)
        hi = max(float(g["f_tilde_hz"].max()) for g, _ in glides)
        ax.plot([lo, hi], [lo, hi], color="0.6", lw=0.8, ls="--", label="f0 = command")
        f1s = sorted({f1 for _, f1 in glides if np.isfinite(f1)})
        for f1 in f1s:
            ax.axhline(f1, color="tab:green", lw=1.0, ls=":", label=f"F1 = {f1:.0f} Hz")
        silent = []
        for g, f1 in glides:
            direction = str(g["direction"].iloc[0])
            color = "tab:red" if direction == "rise" else "tab:blue"
            voiced = float(np.isfinite(g["f0_hz"].to_numpy(float)).mean())
            ax.plot(
                g["f_tilde_hz"],
                g["f0_hz"],
                color=color,
                lw=1.3,
                label=f"{direction} ({g['glide'].iloc[0]}), voiced {100 * voiced:.0f} %",
            )
            if voiced == 0:
                silent.append(str(g["glide"].iloc[0]))
            drawn.append((title, g["glide"].iloc[0], direction, len(g), voiced, f1))
        if silent:  # an empty panel would read as a drawing error
            ax.text(
                0.5,
                0.3,
                "no phonation on " + ", ".join(silent) + "\n(f0 undefined on every frame)",
                transform=ax.transAxes,
                ha="center",
                fontsize=10,
                color="0.3",
            )
        ax.set_title(title, fontsize=11)
        ax.set_xlabel(r"command $\tilde{f}_0$ (Hz)", fontsize=10)
        ax.set_ylabel("f0 of the output (Hz)", fontsize=10)
        ax.tick_params(labelsize=9)
        ax.legend(fontsize=8, loc="upper left")
        ax.grid(alpha=0.3)
    for ax in list(axes.flat)[n:]:
        ax.axis("off")
    fig.tight_layout()
    Path(out_path).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out_path, dpi=100, metadata={"Date": None} if Path(out_path).suffix == ".svg" else None)
    plt.close(fig)
    return pd.DataFrame(drawn, columns=["panel", "glide", "direction", "frames", "voiced_fraction", "f1_hz"])
