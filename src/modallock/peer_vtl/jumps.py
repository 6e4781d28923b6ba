"""The jump criteria of the peer: ``vtl/jumps.csv`` by the simulator's own jump analysis,
and ``vtl/summary.csv``, the hysteresis and the F1 plateau of each run."""

from __future__ import annotations

import numpy as np
import pandas as pd

from modallock.simulator.jumps import JUMP_COLUMNS, analyse_glide

#: Columns of ``vtl/summary.csv`` (one row per run); see :func:`run_summary`.
SUMMARY_COLUMNS = (
    "run",
    "vowel",
    "duration_s",
    "f1_hz",
    "rise_switch_f_tilde_hz",
    "fall_switch_f_tilde_hz",
    "hysteresis_hz",
    "plateau_f0_min_hz",
    "plateau_f0_max_hz",
    "plateau_f0_over_f1",
    "plateau_f_tilde_low_hz",
    "plateau_f_tilde_high_hz",
    "phi_u_hz",
    "phi_d_hz",
    "rise_gap_low_hz",
    "rise_gap_high_hz",
    "subharmonic_s",
)
#: Columns of ``vtl/jumps.csv``: those of ``jumps.csv`` and ``source`` (once, should
#: ``jumps.csv`` itself gain it).
VTL_JUMP_COLUMNS = (*JUMP_COLUMNS, *(() if "source" in JUMP_COLUMNS else ("source",)))


def jump_rows(traj: pd.DataFrame, jumps_cfg: dict) -> list[dict]:
    """Rows of ``jumps.csv`` (its columns plus ``source`` = ``vtl``), one per glide of the trajectory."""
    rows = []
    for _, glide in traj.groupby("glide", sort=False):
        row = analyse_glide(glide.reset_index(drop=True), float(glide["f1_hz"].iloc[0]), jumps_cfg)
        row["source"] = "vtl"
        rows.append(row)
    return rows


def jumps_table(rows: list[dict]) -> pd.DataFrame:
    """``vtl/jumps.csv``: the columns of ``jumps.csv`` and ``source``."""
    return pd.DataFrame(rows, columns=list(VTL_JUMP_COLUMNS))


def run_summary(traj: pd.DataFrame, jumps: pd.DataFrame, lock_tolerance: float) -> dict:
    """One row of ``vtl/summary.csv``: the hysteresis and the F1 plateau of a run.

    The branches are told apart by ``split`` = the midpoint of the falling glide's first
    jump (of the rising glide's where the fall has none); on the run's voiced frames in
    time order, from the start of the rise:

    * ``rise_switch_f_tilde_hz``: the command at the last frame below ``split`` before f0
      first exceeds it -- the end of the lower branch (on a fast glide f0 may reach the
      upper branch only after the top of the command, on the way down);
    * ``fall_switch_f_tilde_hz``: the command at the last frame of the falling glide above
      ``split`` -- the end of the upper branch; ``hysteresis_hz`` = rise − fall switch;
    * the plateau: the frames back from the end of the lower branch with
      ``|f0/F1 − 1| <= lock_tolerance`` -- their f0 range, median f0 over F1 and the
      commands they span;
    * ``phi_u_hz``, ``phi_d_hz``: the paper's φ read literally, the range of the command
      over which f0 stays locked (within ``lock_tolerance`` of F1): the plateau's span on
      the rise; on the fall the span of the frames from the first one within the
      tolerance after the end of the upper branch (f0 may slide through the gap first)
      for as long as f0 stays within it;
    * ``rise_gap_*``: the widest interval of f0 between F1·(1 − lock_tolerance) and the
      first frame above ``split`` that no frame up to that one visits;
    * ``subharmonic_s``: the time on frames flagged subharmonic, both glides.

    Everything but ``f1_hz``, ``duration_s`` and ``subharmonic_s`` is NaN for a run
    without a jump.
    """
    run = traj["run"].iloc[0]
    f1 = float(traj["f1_hz"].iloc[0])
    traj = traj.sort_values("run_time_s", kind="stable").reset_index(drop=True)
    row = {k: np.nan for k in SUMMARY_COLUMNS}
    rise = traj[traj["direction"] == "rise"]
    row.update(
        run=run,
        vowel=traj["vowel"].iloc[0],
        f1_hz=f1,
        duration_s=float(rise["time_s"].iloc[-1] - rise["time_s"].iloc[0]),
    )
    step = float(np.median(np.diff(traj["run_time_s"])))
    row["subharmonic_s"] = float(traj["subharmonic"].sum() * step)
    j = jumps.set_index("glide")
    jumped = [j.loc[g] for g in (f"{run}_fall", f"{run}_rise") if j.loc[g, "n_jumps"] > 0]
    if not jumped:
        return row
    split = 0.5 * (jumped[0]["jump_from_hz"] + jumped[0]["jump_to_hz"])
    v = traj[np.isfinite(traj["f0_hz"])]
    f, ft, falling = v["f0_hz"].to_numpy(), v["f_tilde_hz"].to_numpy(), (v["direction"] == "fall").to_numpy()
    up = np.flatnonzero(f > split)
    if len(up) and up[0] > 0:
        end = up[0] - 1
        row["rise_switch_f_tilde_hz"] = float(ft[end])
        lo = end
        while lo > 0 and abs(f[lo - 1] / f1 - 1.0) <= lock_tolerance:
            lo -= 1
        if abs(f[end] / f1 - 1.0) <= lock_tolerance:
            on = f[lo : end + 1]
            row.update(
                plateau_f0_min_hz=float(on.min()),
                plateau_f0_max_hz=float(on.max()),
                plateau_f0_over_f1=float(np.median(on) / f1),
                plateau_f_tilde_low_hz=float(ft[lo]),
                plateau_f_tilde_high_hz=float(ft[end]),
                phi_u_hz=float(ft[end] - ft[lo]),
            )
        seen = f[: up[0] + 1]
        band = np.sort(seen[seen >= f1 * (1 - lock_tolerance)])
        if len(band) > 1:
            k = int(np.argmax(np.diff(band)))
            row.update(rise_gap_low_hz=float(band[k]), rise_gap_high_hz=float(band[k + 1]))
    upper_fall = np.flatnonzero((f > split) & falling)
    if len(upper_fall) and upper_fall[-1] < len(f) - 1:
        row["fall_switch_f_tilde_hz"] = float(ft[upper_fall[-1]])
        near = np.abs(f / f1 - 1.0) <= lock_tolerance
        arrive = np.flatnonzero(near[upper_fall[-1] + 1 :])
        if len(arrive):  # f0 slides through the gap in some frames, then stays near F1
            first = hi = upper_fall[-1] + 1 + int(arrive[0])
            while hi < len(f) - 1 and near[hi + 1]:
                hi += 1
            row["phi_d_hz"] = float(ft[first] - ft[hi])
    row["hysteresis_hz"] = row["rise_switch_f_tilde_hz"] - row["fall_switch_f_tilde_hz"]
    return row
