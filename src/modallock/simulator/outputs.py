"""Files of the simulation stage: WAV, per-step signals, spectrogram PNG and its title."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
import pandas as pd

from ..pngfile import save_png_palette
from .model import SimulationResult

if TYPE_CHECKING:
    from .glides import GlideSpec


def write_wav(path: str | Path, res: SimulationResult, peak: float) -> None:
    """Lip pressure as a 16-bit WAV at 1/dt (50 kHz), mean removed, scaled to ``peak``."""
    import soundfile as sf

    x = res.lip_pressure_pa - res.lip_pressure_pa.mean()
    m = np.max(np.abs(x))
    sf.write(
        str(path), (peak * x / m if m > 0 else x).astype(np.float32), int(round(res.sample_rate_hz)), subtype="PCM_16"
    )


def write_signals(path: str | Path, res: SimulationResult, f_tilde: np.ndarray) -> None:
    """Every step's signals in SI units (``.npz``): time_s, p, f_tilde_hz, opening_m,
    glottal_flow_m3_s, lip_pressure_pa, counter_pressure_pa, beta_kg_s."""
    np.savez_compressed(
        path,
        time_s=res.time_s,
        p=res.p,
        f_tilde_hz=f_tilde,
        opening_m=res.opening_m,
        glottal_flow_m3_s=res.glottal_flow_m3_s,
        lip_pressure_pa=res.lip_pressure_pa,
        counter_pressure_pa=res.counter_pressure_pa,
        beta_kg_s=res.beta_kg_s,
    )


def plot_glide(
    path: str | Path, res: SimulationResult, traj: pd.DataFrame, f1_hz: float, title: str, spec_cfg: dict
) -> None:
    """Spectrogram of the lip pressure with f̃0 (line), F1 (dashed) and the tracked f0 (dots),
    and below it the glottal flow -- the paper's Fig. "sweeps1"a."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from scipy import signal

    fs = res.sample_rate_hz
    nper = int(round(spec_cfg["window_s"] * fs))
    f, t, sxx = signal.spectrogram(
        res.lip_pressure_pa - res.lip_pressure_pa.mean(), fs=fs, nperseg=nper, noverlap=int(0.8 * nper), window="hann"
    )
    db = 10 * np.log10(sxx + 1e-30)
    top = db.max()
    fig, (ax, ax2) = plt.subplots(2, 1, figsize=(7, 6), sharex=True, gridspec_kw={"height_ratios": [3, 1]})
    keep = f <= spec_cfg["max_hz"]
    ax.pcolormesh(t, f[keep], db[keep], shading="auto", cmap="Greys", vmin=top - spec_cfg["dynamic_range_db"], vmax=top)
    ax.plot(traj["time_s"], traj["f_tilde_hz"], color="tab:blue", lw=1.2, label=r"$\tilde f_0$")
    ax.axhline(f1_hz, color="tab:red", ls="--", lw=1.0, label=f"$F_1$ = {f1_hz:.0f} Hz")
    ax.plot(traj["time_s"], traj["f0_hz"], ".", color="tab:orange", ms=2, label="$f_0$ (output)")
    ax.set_ylabel("frequency (Hz)")
    ax.set_title(title, fontsize=7)
    ax.legend(loc="upper left", fontsize=8)
    step = max(1, len(res.time_s) // 20000)
    ax2.plot(res.time_s[::step], res.glottal_flow_m3_s[::step] * 1e6, lw=0.3, color="k")
    ax2.set_ylabel("flow (cm³/s)")
    ax2.set_xlabel("time (s)")
    fig.tight_layout()
    # a palette PNG: the report embeds every glide of every source
    save_png_palette(fig, path, 120)
    plt.close(fig)


def glide_title(spec: GlideSpec, source: str, physics: dict) -> str:
    """Figure title: the glide, its variant and its physics verdict."""
    fb = "with" if spec.feedback else "without"
    verdict = "physics limits met" if physics["passes"] else f"breaks: {physics['failed'].replace(';', ', ')}"
    return (
        f"{spec.name} [{source}]: {spec.f_start_hz:.0f} → {spec.f_end_hz:.0f} Hz, {spec.duration_s:g} s, "
        f"{fb} feedback\n{verdict}\n{physics['operating_point']}"
    )
