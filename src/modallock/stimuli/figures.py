"""Figures of stage 1 for the report: spectrogram and instantaneous frequency of each glide."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from .sounds import GlideSpec, zero_crossing_frequency


def plot_reference_glides(manifest_path: str | Path, stimuli_cfg: dict, out_path: str | Path) -> pd.DataFrame:
    """Spectrogram (top) and measured vs. intended instantaneous frequency (bottom) of each glide.

    The frequency is measured from the WAV file (zero crossings), the intended one is the
    paper's formula (:meth:`GlideSpec.f0_hz`).

    Returns
    -------
    pandas.DataFrame
        ``file, direction, speed, max_relative_error`` of the measured frequency.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import soundfile as sf

    manifest_path = Path(manifest_path)
    manifest = pd.read_csv(manifest_path, keep_default_na=False)
    glides = manifest[manifest["kind"] == "glide"].reset_index(drop=True)
    fig, axes = plt.subplots(2, len(glides), figsize=(3.2 * len(glides), 5.5), sharey="row", squeeze=False)
    errors = []
    for k, row in glides.iterrows():
        x, fs = sf.read(manifest_path.parent / row.file)
        spec = GlideSpec.from_config(stimuli_cfg, row.direction, row.speed)
        ax = axes[0, k]
        ax.specgram(x, NFFT=2048, Fs=fs, noverlap=1536, cmap="magma", vmin=-120)
        ax.set_ylim(0, 2500)
        ax.set_title(f"{row.speed} {row.direction}")
        t_mid, f = zero_crossing_frequency(x, fs)
        rel = np.abs(f / spec.f0_hz(t_mid) - 1.0)
        errors.append((row.file, row.direction, row.speed, float(rel.max())))
        ax = axes[1, k]
        ax.plot(t_mid, f, ".", ms=1.5, label="measured (zero crossings)")
        t = np.linspace(0, spec.total_s, 500)
        ax.plot(t, spec.f0_hz(t), "k-", lw=0.8, label="formula")
        ax.set_xlabel("time (s)")
        ax.text(0.03, 0.95, f"max error {100 * rel.max():.3f} %", transform=ax.transAxes, va="top", fontsize=8)
    axes[0, 0].set_ylabel("frequency (Hz)")
    axes[1, 0].set_ylabel("instantaneous frequency (Hz)")
    axes[1, 0].legend(fontsize=7, loc="lower left")
    fig.tight_layout()
    fig.savefig(out_path, dpi=110)
    plt.close(fig)
    return pd.DataFrame(errors, columns=["file", "direction", "speed", "max_relative_error"])
