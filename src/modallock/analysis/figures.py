"""Per-subject figure: each glide's f0 with its reference, the critical frequencies and the
DR intervals, as the paper's Fig. "i_glide"."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pandas as pd

from ..design import IPA
from ..dr import critical_frequencies
from ..stimuli.sounds import GlideSpec


def glide_figure(subject: str, f0: pd.DataFrame, glides: pd.DataFrame, stimuli_cfg: dict, analysis_cfg: dict,
                 path: str | Path) -> None:
    """Write a grid of panels, one per glide, to ``path`` (PNG).

    Each panel: f0 (dots; s from the glide onset), the reference glide (grey), the four
    critical frequencies (dashed), ``[t_A, t_B]`` and ``[t_a, t_b]`` as thick horizontal
    bars at the bottom; the title gives trial, condition and DR (red when excluded).
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.ticker import FixedLocator, MultipleLocator

    fcfg = analysis_cfg["figures"]
    f_low = float(stimuli_cfg["glide"]["f_low_hz"])
    f_high = float(stimuli_cfg["glide"]["f_high_hz"])
    crit = critical_frequencies(f_low, float(analysis_cfg["dr"]["gamma"]))
    n = max(1, len(glides))
    cols = min(int(fcfg["columns"]), n)
    rows = math.ceil(n / cols)
    # not sharey: with ~100 panels every set_ylim would walk all shared siblings (quadratic)
    fig, axes = plt.subplots(rows, cols, figsize=(2.4 * cols, 1.9 * rows), squeeze=False)
    for ax in axes[:, 1:].flat:  # the same y range everywhere: labels on the left column only
        ax.tick_params(left=False, labelleft=False)
    by_trial = {t: g for t, g in f0.groupby("trial", sort=False)}
    y_lo, y_hi = 0.85 * f_low, 1.1 * f_high
    for ax, row in zip(axes.flat, glides.itertuples(index=False)):
        spec = GlideSpec.from_config(stimuli_cfg, row.direction, row.speed)
        tt = np.linspace(0, spec.total_s, 200)
        ax.plot(tt, spec.f0_hz(tt), color="0.6", lw=1)
        ax.hlines(crit, 0.0, spec.total_s, color="0.4", lw=0.6, ls="--")
        g = by_trial.get(row.trial)
        if g is not None:
            ax.plot(g["time_s"], g["f0_hz"], ".", ms=1.2, color="C0")
        if np.isfinite(row.t_A):
            ax.plot([row.t_A, row.t_B], [y_lo * 1.04] * 2, color="C1", lw=2.5, solid_capstyle="butt")
        if np.isfinite(row.t_a):
            ax.plot([row.t_a, row.t_b], [y_lo * 1.08] * 2, color="C3", lw=2.5, solid_capstyle="butt")
        dr = f"{row.dr:.3f}" if np.isfinite(row.dr) else "NaN"
        excluded = f" [{row.exclusion_reason}]" if row.excluded else ""
        ax.set_title(f"#{row.trial} {row.speed} {row.direction} [{IPA[row.vowel]}] DR={dr}{excluded}",
                     fontsize=6.5, color="C3" if row.excluded else "black")
        ax.set_ylim(y_lo, y_hi)
        # fixed ticks: with ~100 panels, automatic tick placement dominates the run time
        ax.yaxis.set_major_locator(FixedLocator([f_low, 0.5 * (f_low + f_high), f_high]))
        ax.xaxis.set_major_locator(MultipleLocator(1.0))
        ax.tick_params(labelsize=6, length=2)
        ax.set_xlim(0.0, spec.total_s)
    for ax in list(axes.flat)[len(glides):]:
        ax.axis("off")
    qualified = bool(glides["qualified"].iloc[0]) if len(glides) else False
    fig.suptitle(f"{subject}: f0 (Hz) against time from glide onset (s); "
                 f"{'qualified' if qualified else 'disqualified'}; bars: [t_A, t_B] (orange), [t_a, t_b] (red)",
                 fontsize=9)
    # fixed margins instead of tight_layout, which measures every tick label of every panel
    fig.subplots_adjust(left=0.03, right=0.995, bottom=0.02, top=1 - 1.0 / fig.get_figheight(),
                        wspace=0.12, hspace=0.6)
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=int(fcfg["dpi"]))
    plt.close(fig)
