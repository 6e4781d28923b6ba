"""Per-subject figures: each glide's f0 with its reference, the critical frequencies and the
DR intervals, as the paper's Fig. "i_glide": an overview of all glides (thumbnails) and one
legible page per condition."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pandas as pd

from ..design import IPA
from ..dr import critical_frequencies
from ..pngfile import save_png_palette
from ..stimuli.sounds import GlideSpec


def glide_figure(
    subject: str, f0: pd.DataFrame, glides: pd.DataFrame, stimuli_cfg: dict, analysis_cfg: dict, path: str | Path
) -> None:
    """Write a grid of panels, one per glide, to ``path`` (PNG).

    Each panel: f0 (dots; s from the glide onset), the reference glide (grey), the four
    critical frequencies (dashed), ``[t_A, t_B]`` and ``[t_a, t_b]`` as thick horizontal
    bars at the bottom; the title gives trial, condition and DR (red when excluded).
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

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
        _draw_glide(
            ax,
            row,
            by_trial.get(row.trial),
            stimuli_cfg,
            crit,
            (y_lo, y_hi),
            f_low,
            f_high,
            title_size=6.5,
            tick_size=6,
        )
    for ax in list(axes.flat)[len(glides) :]:
        ax.axis("off")
    qualified = bool(glides["qualified"].iloc[0]) if len(glides) else False
    fig.suptitle(
        f"{subject}: f0 (Hz) against time from glide onset (s); "
        f"{'qualified' if qualified else 'disqualified'}; bars: [t_A, t_B] (orange), [t_a, t_b] (red)",
        fontsize=9,
    )
    # fixed margins instead of tight_layout, which measures every tick label of every panel
    fig.subplots_adjust(left=0.03, right=0.995, bottom=0.02, top=1 - 1.0 / fig.get_figheight(), wspace=0.12, hspace=0.6)
    save_png_palette(fig, path, int(fcfg["dpi"]))
    plt.close(fig)


def _draw_glide(
    ax,
    row,
    track,
    stimuli_cfg: dict,
    crit,
    ylim: tuple[float, float],
    f_low: float,
    f_high: float,
    title_size: float,
    tick_size: float,
    title: str | None = None,
) -> None:
    """One glide's panel: reference (grey), critical frequencies (dashed), f0 (dots), the DR
    intervals as bars, F1 (green, where the glide table gives ``f1_hz``) with the reference's
    and the produced f0's first crossings of it (open and filled green circles, where it gives
    ``t_f1_cross_reference_s``, ``t_f1_cross_s``), title with its DR."""
    from matplotlib.ticker import FixedLocator, MultipleLocator

    y_lo, y_hi = ylim
    spec = GlideSpec.from_config(stimuli_cfg, row.direction, row.speed)
    tt = np.linspace(0, spec.total_s, 200)
    ax.plot(tt, spec.f0_hz(tt), color="0.6", lw=1)
    ax.hlines(crit, 0.0, spec.total_s, color="0.4", lw=0.6, ls="--")
    f1 = float(getattr(row, "f1_hz", np.nan))
    if np.isfinite(f1) and y_lo <= f1 <= y_hi:
        ax.axhline(f1, color="tab:green", lw=1.0)
    if track is not None:
        ax.plot(track["time_s"], track["f0_hz"], ".", ms=1.2 if title is None else 2.0, color="C0")
    ms = 3.0 if title is None else 6.0
    for column, face in (("t_f1_cross_reference_s", "none"), ("t_f1_cross_s", "tab:green")):
        t = float(getattr(row, column, np.nan))
        if np.isfinite(t) and np.isfinite(f1):
            ax.plot([t], [f1], "o", ms=ms, mfc=face, mec="tab:green", mew=1.0, zorder=5)
    if np.isfinite(row.t_A):
        ax.plot([row.t_A, row.t_B], [y_lo * 1.04] * 2, color="C1", lw=2.5, solid_capstyle="butt")
    if np.isfinite(row.t_a):
        ax.plot([row.t_a, row.t_b], [y_lo * 1.08] * 2, color="C3", lw=2.5, solid_capstyle="butt")
    dr = f"{row.dr:.3f}" if np.isfinite(row.dr) else "NaN"
    excluded = f" [{row.exclusion_reason}]" if row.excluded else ""
    if title is None:
        title = f"#{row.trial} {row.speed} {row.direction} [{IPA[row.vowel]}] DR={dr}"
    else:
        title = f"{title} DR={dr}"
    if np.isfinite(f1) and not (y_lo <= f1 <= y_hi):
        title += f", F1 {f1:.0f} Hz {'above' if f1 > y_hi else 'below'}"
    ax.set_title(title + excluded, fontsize=title_size, color="C3" if row.excluded else "black")
    ax.set_ylim(y_lo, y_hi)
    # fixed ticks: with ~100 panels, automatic tick placement dominates the run time
    ax.yaxis.set_major_locator(FixedLocator([f_low, 0.5 * (f_low + f_high), f_high]))
    if title_size < 8:
        ax.xaxis.set_major_locator(MultipleLocator(1.0))
    else:  # every half second, not at the right edge (its label would run into the next panel)
        ax.xaxis.set_major_locator(FixedLocator(np.arange(0.0, spec.total_s - 0.25, 0.5)))
    ax.tick_params(labelsize=tick_size, length=2)
    ax.set_xlim(0.0, spec.total_s)


def glide_pages(
    subject: str, f0: pd.DataFrame, glides: pd.DataFrame, stimuli_cfg: dict, analysis_cfg: dict, paths: dict
) -> dict:
    """One legible page per condition: that condition's glides of ``subject``, one panel each.

    Parameters
    ----------
    paths : dict
        ``Condition.label`` (``fast-rise-i``) -> the PNG to write; a condition without glides
        gets a page that says so.

    Returns
    -------
    dict
        ``Condition.label`` -> number of glides drawn.

    Each panel as in :func:`glide_figure` (f0 in Hz against s from the glide onset, the reference,
    f_A, f_a, f_b, f_B, the DR intervals), at ``analysis.figures.page_columns`` panels per row and
    ``page_dpi``; F1 is drawn where the glide table has an ``f1_hz`` value.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from ..design import CONDITIONS

    fcfg = analysis_cfg["figures"]
    f_low = float(stimuli_cfg["glide"]["f_low_hz"])
    f_high = float(stimuli_cfg["glide"]["f_high_hz"])
    crit = critical_frequencies(f_low, float(analysis_cfg["dr"]["gamma"]))
    ylim = (0.85 * f_low, 1.1 * f_high)
    by_trial = {t: g for t, g in f0.groupby("trial", sort=False)}
    qualified = bool(glides["qualified"].iloc[0]) if len(glides) else False
    chosen = [c for c in CONDITIONS if c.label in paths]
    of = {
        c.label: glides[
            (glides["vowel"] == c.vowel) & (glides["direction"] == c.direction) & (glides["speed"] == c.speed)
        ]
        for c in chosen
    }
    cols = int(fcfg["page_columns"])
    rows = max([1] + [math.ceil(len(g) / cols) for g in of.values()])
    width, height = 2.25 * cols, 2.2 * rows + 0.9
    # One figure for every page, its panels emptied between pages: creating the axes and their
    # ticks costs more than drawing them.
    fig, axes = plt.subplots(rows, cols, figsize=(width, height), squeeze=False)
    for ax in axes[:, 1:].flat:  # one y range: tick labels on the left column only
        ax.tick_params(labelleft=False)
    for ax in axes[:, 0]:
        ax.set_ylabel("f0 (Hz)", fontsize=9)
    for ax in axes[-1, :]:
        ax.set_xlabel("time from glide onset (s)", fontsize=9)
    # fixed margins (inches): tight_layout would measure every tick label of every panel
    fig.subplots_adjust(
        left=0.6 / width, right=1 - 0.1 / width, bottom=0.55 / height, top=1 - 0.75 / height, wspace=0.08, hspace=0.35
    )
    drawn = {}
    for c in chosen:
        mine = of[c.label]
        for ax in axes.flat:
            for artist in list(ax.lines) + list(ax.collections) + list(ax.texts):
                artist.remove()
            ax.set_title("")
        for k, ax in enumerate(axes.flat):
            ax.set_visible(k < max(1, len(mine)))
        for ax, row in zip(axes.flat, mine.itertuples(index=False)):
            _draw_glide(
                ax,
                row,
                by_trial.get(row.trial),
                stimuli_cfg,
                crit,
                ylim,
                f_low,
                f_high,
                title_size=9,
                tick_size=8,
                title=f"trial {row.trial}",
            )
        if mine.empty:
            axes[0, 0].text(0.05, 0.5, "no glide of this condition", fontsize=11, transform=axes[0, 0].transAxes)
        has_f1 = "f1_hz" in mine and np.isfinite(pd.to_numeric(mine["f1_hz"], errors="coerce")).any()
        f1_line = "\ngreen: F1, where the reference (open circle) and f0 (filled) first cross it" if has_f1 else ""
        fig.suptitle(
            f"{subject} ({'qualified' if qualified else 'disqualified'}): {c.speed} {c.direction} "
            f"[{IPA[c.vowel]}], {len(mine)} glides. Grey: reference; dashed: f_A, f_a, f_b, f_B; bars: "
            f"[t_A, t_B] (orange), [t_a, t_b] (red){f1_line}",
            fontsize=10,
        )
        save_png_palette(fig, paths[c.label], int(fcfg["page_dpi"]))
        drawn[c.label] = len(mine)
    plt.close(fig)
    return drawn
