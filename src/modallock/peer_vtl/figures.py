"""A VocalTractLab run's figure: spectrogram with the command, F1 and f0; f0 against the command."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from .glides import VtlRun


def plot_run(path, res: VtlRun, run_cfg: dict, run: str) -> None:
    """Spectrogram with the command, F1 and the tracked f0 over time; below, f0 against the
    command for the rise and the fall (the hysteresis loop)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from scipy import signal

    fs = res.sample_rate_hz
    nper = int(round(0.03 * fs))
    f, t, sxx = signal.spectrogram(res.audio, fs=fs, nperseg=nper, noverlap=int(0.8 * nper), window="hann")
    db = 10 * np.log10(sxx + 1e-30)
    keep = f <= 2500
    traj = res.trajectory
    fig, (ax, ax2) = plt.subplots(2, 1, figsize=(7, 8), gridspec_kw={"height_ratios": [1, 1]})
    ax.pcolormesh(t, f[keep], db[keep], shading="auto", cmap="Greys", vmin=db.max() - 60, vmax=db.max())
    ax.plot(res.commands["time_s"], res.commands["f_tilde_hz"], color="tab:blue", lw=1.2, label="commanded F0")
    ax.axhline(res.f1_hz, color="tab:red", ls="--", lw=1.0, label=f"$F_1$ = {res.f1_hz:.0f} Hz")
    ax.plot(traj["run_time_s"], traj["f0_hz"], ".", color="tab:orange", ms=2, label="$f_0$ (Praat cc)")
    sub = traj["subharmonic"].to_numpy(bool)
    ax.plot(
        traj["run_time_s"][sub],
        traj["f0_praat_hz"][sub],
        "x",
        color="tab:purple",
        ms=3,
        label="subharmonic frames (Praat)",
    )
    ax.set_ylim(0, 1.6 * max(run_cfg["f_high_hz"], res.f1_hz))
    ax.set_xlabel("time (s)")
    ax.set_ylabel("frequency (Hz)")
    ax.set_title(
        f"VocalTractLab {run}: shape {run_cfg['tract_shape']}, {run_cfg['f_low_hz']:.0f} → "
        f"{run_cfg['f_high_hz']:.0f} → {run_cfg['f_low_hz']:.0f} Hz, {run_cfg['duration_s']:g} s each way"
    )
    ax.legend(loc="upper left", fontsize=7)
    for direction, colour in (("rise", "tab:green"), ("fall", "tab:purple")):
        g = traj[traj["direction"] == direction]
        ax2.plot(g["f_tilde_hz"], g["f0_hz"], ".", ms=2, color=colour, label=direction)
    lo, hi = run_cfg["f_low_hz"], run_cfg["f_high_hz"]
    ax2.plot([lo, hi], [lo, hi], color="0.6", lw=0.8, label="$f_0$ = command")
    ax2.axhline(res.f1_hz, color="tab:red", ls="--", lw=1.0, label="$F_1$")
    ax2.set_xlabel("commanded F0 (Hz)")
    ax2.set_ylabel("$f_0$ (Hz)")
    ax2.legend(loc="upper left", fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
