"""File-to-file steps of the VocalTractLab peer, one function per rule of ``workflow/rules/peer_vtl.smk``
(called by ``workflow/scripts/simulate_vtl_glide.py`` and ``workflow/scripts/simulation_vtl.py``);
``vtl`` is ``config['simulator']['vtl']``. Each function imports what its rule needs inside it, so
that a module's edit reruns only the rules that use it (``docs/development.md``)."""

from __future__ import annotations

import logging
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    import pandas as pd

log = logging.getLogger(__name__)


def _mkdirs(*paths) -> None:
    for path in paths:
        Path(path).parent.mkdir(parents=True, exist_ok=True)


def run_vtl_glide(run: str, vtl: dict, trajectory, wav, png) -> pd.DataFrame:
    """Rule ``simulate_vtl_glide``: one run synthesised with VTL, its f0 trajectory (both glides,
    CSV ``trajectory``), its sound (``wav``) and its figure (``png``)."""
    import numpy as np
    import soundfile as sf

    from .figures import plot_run
    from .glides import run_vtl

    if run not in vtl["runs"]:
        raise KeyError(f"simulator.vtl.runs has no run {run!r} (it has {sorted(vtl['runs'])})")
    res = run_vtl(run, vtl["runs"][run], vtl)
    _mkdirs(trajectory, wav, png)
    res.trajectory.to_csv(trajectory, index=False)
    peak = np.max(np.abs(res.audio))
    sf.write(
        str(wav),
        (vtl["wav_peak"] * res.audio / peak if peak > 0 else res.audio).astype(np.float32),
        res.sample_rate_hz,
        subtype="PCM_16",
    )
    plot_run(png, res, vtl["runs"][run], run)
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


def run_vtl_jumps(trajectories, jumps, summary, vtl: dict) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Rule ``simulation_vtl``: ``vtl/jumps.csv`` (``jumps``: the columns of ``jumps.csv`` and
    ``source``) and ``vtl/summary.csv`` (``summary``) from the runs' ``trajectories``."""
    import pandas as pd

    from .glides import TRAJECTORY_COLUMNS
    from .jumps import SUMMARY_COLUMNS, jump_rows, jumps_table, run_summary

    rows, summaries = [], []
    for path in trajectories:
        traj = pd.read_csv(path, dtype={"vowel": str})
        missing = set(TRAJECTORY_COLUMNS) - set(traj.columns)
        if missing:
            raise ValueError(
                f"{path}: not a VTL trajectory (missing columns {sorted(missing)}); rerun the simulate_vtl_glide rule"
            )
        run_rows = jump_rows(traj, vtl["jumps"])
        rows += run_rows
        summaries.append(run_summary(traj, jumps_table(run_rows), vtl["lock_tolerance"]))
    table = jumps_table(rows)
    runs = pd.DataFrame(summaries, columns=list(SUMMARY_COLUMNS))
    _mkdirs(jumps, summary)
    table.to_csv(jumps, index=False)
    runs.to_csv(summary, index=False)
    log.info("VTL jumps:\n%s\nVTL runs:\n%s", table.to_string(), runs.T.to_string())
    return table, runs
