"""File-to-file steps of the VocalTractLab peer (called by ``workflow/scripts/simulate_vtl_glide.py``
and ``workflow/scripts/simulation_vtl.py``); ``vtl_cfg`` is ``config['simulator']['vtl']``."""

from __future__ import annotations

import logging
from pathlib import Path

import numpy as np
import pandas as pd

from modallock.simulator import peer_vtl

log = logging.getLogger(__name__)


def _mkdirs(*paths) -> None:
    for path in paths:
        Path(path).parent.mkdir(parents=True, exist_ok=True)


def run_vtl_glide(run: str, vtl_cfg: dict, trajectory_csv, wav, png) -> pd.DataFrame:
    """Synthesise one run with VTL: its f0 trajectory (both glides), its sound and its figure."""
    import soundfile as sf

    if run not in vtl_cfg["runs"]:
        raise KeyError(f"simulator.vtl.runs has no run {run!r} (it has {sorted(vtl_cfg['runs'])})")
    res = peer_vtl.run_vtl(run, vtl_cfg["runs"][run], vtl_cfg)
    _mkdirs(trajectory_csv, wav, png)
    res.trajectory.to_csv(trajectory_csv, index=False)
    peak = np.max(np.abs(res.audio))
    sf.write(
        str(wav),
        (vtl_cfg["wav_peak"] * res.audio / peak if peak > 0 else res.audio).astype(np.float32),
        res.sample_rate_hz,
        subtype="PCM_16",
    )
    plot_run(png, res, vtl_cfg["runs"][run], run)
    log.info(
        "VTL run %s: F1 = %.1f Hz, %.2f s of sound, synthesis %.1f s CPU (real-time factor %.2f), "
        "%d subharmonic frames",
        run,
        res.f1_hz,
        res.audio.size / res.sample_rate_hz,
        res.synthesis_cpu_s,
        res.real_time_factor,
        int(res.trajectory["subharmonic"].sum()),
    )
    return res.trajectory


def run_vtl_jumps(trajectory_csvs, jumps_csv, summary_csv, vtl_cfg: dict) -> tuple[pd.DataFrame, pd.DataFrame]:
    """``vtl/jumps.csv`` (the columns of ``jumps.csv`` and ``source``) and ``vtl/summary.csv`` from the runs."""
    rows, summaries = [], []
    for path in trajectory_csvs:
        traj = pd.read_csv(path, dtype={"vowel": str})
        missing = set(peer_vtl.TRAJECTORY_COLUMNS) - set(traj.columns)
        if missing:
            raise ValueError(
                f"{path}: not a VTL trajectory (missing columns {sorted(missing)}); rerun the simulate_vtl_glide rule"
            )
        run_rows = peer_vtl.jump_rows(traj, vtl_cfg["jumps"])
        rows += run_rows
        summaries.append(peer_vtl.run_summary(traj, peer_vtl.jumps_table(run_rows), vtl_cfg["lock_tolerance"]))
    jumps = peer_vtl.jumps_table(rows)
    summary = pd.DataFrame(summaries, columns=list(peer_vtl.SUMMARY_COLUMNS))
    _mkdirs(jumps_csv, summary_csv)
    jumps.to_csv(jumps_csv, index=False)
    summary.to_csv(summary_csv, index=False)
    log.info("VTL jumps:\n%s\nVTL runs:\n%s", jumps.to_string(), summary.T.to_string())
    return jumps, summary


def plot_run(path, res: peer_vtl.VtlRun, run_cfg: dict, run: str) -> None:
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
