"""Per-subject figure: the tract's response as the glides sampled it, the fit, F1 and Praat's F1."""

from __future__ import annotations

from pathlib import Path

import pandas as pd

from ..design import IPA
from ..pngfile import save_png_palette

#: Frequency ticks of the log axis (Hz).
TICKS_HZ = (100, 200, 300, 500, 1000, 2000, 3000, 5000)


def formants_figure(
    subject: str, levels: pd.DataFrame, table: pd.DataFrame, figure_cfg: dict, path: str | Path
) -> None:
    """Write one panel per vowel to ``path`` (PNG).

    Each panel: every pooled harmonic's level with its frame's level and the source term
    removed (dots, dB against frequency on a log axis), the fitted resonances (line), the
    sweep's F1 with its 95 % interval (red line and band) and Praat's Burg pooled F1 (dashed).
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.ticker import FixedFormatter, FixedLocator, NullFormatter

    vowels = list(dict.fromkeys(table["vowel"]))
    fig, axes = plt.subplots(1, max(1, len(vowels)), figsize=(5.0 * max(1, len(vowels)), 3.6), squeeze=False)
    pooled = table[table["trial"].isna()].set_index(["vowel", "method"])
    for ax, vowel in zip(axes[0], vowels):
        lv = levels[levels["vowel"] == vowel].sort_values("f_hz")
        ax.plot(lv["f_hz"], lv["tract_db"], ".", ms=1.5, color="0.55", alpha=0.5, rasterized=True)
        ax.plot(lv["f_hz"], lv["fit_db"], "-", color="k", lw=1.2, label="fit")
        sweep = pooled.loc[(vowel, "sweep")] if (vowel, "sweep") in pooled.index else None
        burg = pooled.loc[(vowel, "burg")] if (vowel, "burg") in pooled.index else None
        title = f"{subject} [{IPA.get(vowel, vowel)}]"
        if sweep is not None and pd.notna(sweep["f1_hz"]):
            ax.axvspan(sweep["f1_ci_low_hz"], sweep["f1_ci_high_hz"], color="tab:red", alpha=0.25, lw=0)
            ax.axvline(sweep["f1_hz"], color="tab:red", lw=1.0, label=f"F1 {sweep['f1_hz']:.0f} Hz")
            title += f"  F1 {sweep['f1_hz']:.0f} [{sweep['f1_ci_low_hz']:.0f}, {sweep['f1_ci_high_hz']:.0f}] Hz"
        elif sweep is not None:
            title += f"  no F1: {sweep['reason']}"
        if burg is not None and pd.notna(burg["f1_hz"]):
            ax.axvline(burg["f1_hz"], color="tab:blue", lw=1.0, ls="--", label=f"Burg {burg['f1_hz']:.0f} Hz")
        ax.set_xscale("log")
        ax.xaxis.set_major_locator(FixedLocator(TICKS_HZ))
        ax.xaxis.set_major_formatter(FixedFormatter([f"{t:g}" for t in TICKS_HZ]))
        ax.xaxis.set_minor_formatter(NullFormatter())
        ax.set_xlabel("k·f0 (Hz)")
        ax.set_ylabel("level − frame − source (dB)")
        ax.set_title(title, fontsize=9)
        ax.legend(fontsize=7, loc="lower left")
    fig.tight_layout()
    # a palette PNG, as the glide pages: the report embeds one per subject
    save_png_palette(fig, path, int(figure_cfg["dpi"]))
    plt.close(fig)
