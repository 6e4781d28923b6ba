"""Jumps and locking of f0 in a simulated glide (the columns of ``jumps.csv``).

Paper, "f0–F1 crossover": f0 follows ``f̃0``, jumps, locks at F1 for a while and is
released. On the analysis frames of a trajectory:

* a *jump* is a change of f0 by more than ``jump_min_hz`` within ``jump_window_s``
  (consecutive detections merge into one); ``jump_from_hz`` / ``jump_to_hz`` are the
  median f0 over ``jump_context_s`` before / after it. A detection whose two medians
  differ by less than ``jump_min_hz`` is a one-frame excursion of the pitch track
  (f0 returns to where it was), not a jump, and is not counted;
* f0 has *left* ``f̃0`` where ``|f0/f̃0 − 1| > leave_tolerance``; the *lock* is the
  maximal run of such frames on the upper side of the first jump -- after an upward
  jump, before a downward one: ``lock_f0_hz`` is its median f0, ``lock_duration_s``
  its length and ``release_f_tilde_hz`` the ``f̃0`` at which it ends (where f0 rejoins
  ``f̃0`` after an upward jump, at the jump itself for a downward one);
* ``phi_hz`` is the paper's φ: ``|lock_f0 − f̃0|`` at the jump, i.e. the range of
  ``f̃0`` over which f0 stays locked (φ_u for a rising, φ_d for a falling glide);
* ``jump_f_tilde_hz`` is the command ``f̃0`` at the jump (the mean of its first and last frame).

:func:`jump_robustness` compares the jump figures of a glide with those of the same glide
at ``dt/2`` and from a perturbed initial state: a glide whose jump command or size moves
by more than the limit is *irregular* (``jumps.csv``; left out of the predictions).
"""

from __future__ import annotations

import numpy as np
import pandas as pd

JUMP_COLUMNS = (
    "glide",
    "vowel",
    "direction",
    "feedback",
    "f_tilde_start_hz",
    "f_tilde_end_hz",
    "duration_s",
    "f1_hz",
    "n_jumps",
    "jump_from_hz",
    "jump_to_hz",
    "phi_hz",
    "lock_f0_hz",
    "lock_duration_s",
    "release_f_tilde_hz",
    "jump_f_tilde_hz",
)
#: Columns of a glide's robustness row (:func:`jump_robustness`).
ROBUSTNESS_COLUMNS = ("glide", "source", "step_jump_diff_hz", "perturbation_jump_diff_hz", "irregular")

#: Columns of the stage's ``jumps.csv``: those of :data:`JUMP_COLUMNS`, the variant and
#: ``irregular`` (the jump moved by dt/2 or the perturbation, :func:`jump_robustness`).
JUMPS_CSV_COLUMNS = ("glide", "source") + JUMP_COLUMNS[1:] + ("irregular",)


def find_jumps(
    time_s: np.ndarray, f0_hz: np.ndarray, jump_min_hz: float, jump_window_s: float
) -> list[tuple[int, int]]:
    """Frame index pairs ``(start, end)`` of the jumps of f0 (NaN frames are skipped)."""
    t = np.asarray(time_s, float)
    f = np.asarray(f0_hz, float)
    ok = np.flatnonzero(np.isfinite(f))
    hits = []
    for a_pos, a in enumerate(ok):
        b_pos = a_pos + 1
        while b_pos < len(ok) and t[ok[b_pos]] - t[a] <= jump_window_s + 1e-9:
            if abs(f[ok[b_pos]] - f[a]) > jump_min_hz:
                hits.append((a, ok[b_pos]))
                break
            b_pos += 1
    merged: list[list[int]] = []
    for a, b in hits:
        if merged and a <= merged[-1][1]:
            merged[-1][1] = max(merged[-1][1], b)
        else:
            merged.append([a, b])
    return [(a, b) for a, b in merged]


def analyse_glide(traj: pd.DataFrame, f1_hz: float, cfg: dict) -> dict:
    """One row of ``jumps.csv`` for the trajectory of one glide.

    Parameters
    ----------
    traj : pandas.DataFrame
        Columns ``glide, vowel, direction, feedback, time_s, f_tilde_hz, f0_hz``.
    f1_hz : float
        F1 of the tract (Hz).
    cfg : dict
        ``config['simulator']['jumps']``.
    """
    t = traj["time_s"].to_numpy(float)
    f = traj["f0_hz"].to_numpy(float)
    ft = traj["f_tilde_hz"].to_numpy(float)
    row = {
        "glide": traj["glide"].iloc[0],
        "vowel": traj["vowel"].iloc[0],
        "direction": traj["direction"].iloc[0],
        "feedback": bool(traj["feedback"].iloc[0]),
        "f_tilde_start_hz": ft[0],
        "f_tilde_end_hz": ft[-1],
        "duration_s": t[-1] - t[0],
        "f1_hz": f1_hz,
    }
    ctx = cfg["jump_context_s"]

    def context(a, b):
        before = (t >= t[a] - ctx) & (t <= t[a])
        after = (t >= t[b]) & (t <= t[b] + ctx)
        return float(np.nanmedian(f[before])), float(np.nanmedian(f[after]))

    jumps = [
        (a, b)
        for a, b in find_jumps(t, f, cfg["jump_min_hz"], cfg["jump_window_s"])
        if abs(np.subtract(*context(a, b))) > cfg["jump_min_hz"]
    ]
    row["n_jumps"] = len(jumps)
    for key in JUMP_COLUMNS[9:]:
        row[key] = np.nan
    if not jumps:
        return row
    a, b = jumps[0]
    row["jump_from_hz"], row["jump_to_hz"] = context(a, b)
    row["jump_f_tilde_hz"] = float(0.5 * (ft[a] + ft[b]))
    left = np.abs(f / ft - 1.0) > cfg["leave_tolerance"]
    left &= np.isfinite(f)
    # the lock is on the upper side of the jump: the run of "left" frames after an
    # upward jump (until f0 rejoins f̃0), or before a downward jump (the release)
    up = row["jump_to_hz"] > row["jump_from_hz"]
    if up:
        if not left[b]:
            return row
        lo = hi = b
        while hi < len(t) - 1 and (left[hi + 1] or not np.isfinite(f[hi + 1])):
            hi += 1
    else:
        if not left[a]:
            return row
        lo = hi = a
        while lo > 0 and (left[lo - 1] or not np.isfinite(f[lo - 1])):
            lo -= 1
    lock = slice(lo, hi + 1)
    row["lock_f0_hz"] = float(np.nanmedian(f[lock]))
    row["lock_duration_s"] = float(t[hi] - t[lo])
    row["release_f_tilde_hz"] = float(ft[min(hi + 1, len(t) - 1)] if up else ft[b])
    jump_ft = ft[b] if up else ft[a]
    row["phi_hz"] = float(abs(row["lock_f0_hz"] - jump_ft))
    return row


def jumps_table(rows: list[dict]) -> pd.DataFrame:
    """``jumps.csv`` from the rows of :func:`analyse_glide`."""
    return pd.DataFrame(rows, columns=list(JUMP_COLUMNS))


def jumps_csv_table(rows: list[dict], robustness: pd.DataFrame) -> pd.DataFrame:
    """The stage's ``jumps.csv``: the rows of :func:`analyse_glide` (each with its ``source``)
    and ``irregular`` from the robustness rows of the same (glide, source)."""
    robust = robustness[["glide", "source", "irregular"]]
    table = (
        pd.DataFrame(rows).drop(columns="irregular", errors="ignore").merge(robust, on=["glide", "source"], how="left")
    )
    return table.reindex(columns=list(JUMPS_CSV_COLUMNS))


def jump_difference(row_a: dict, row_b: dict) -> float:
    """Largest difference (Hz) of the jump command and the jump size between two rows of
    :func:`analyse_glide`: 0 when neither jumps, ``inf`` when only one does."""
    if (row_a["n_jumps"] > 0) != (row_b["n_jumps"] > 0):
        return float("inf")
    if row_a["n_jumps"] == 0:
        return 0.0
    size_a = row_a["jump_to_hz"] - row_a["jump_from_hz"]
    size_b = row_b["jump_to_hz"] - row_b["jump_from_hz"]
    return float(max(abs(row_a["jump_f_tilde_hz"] - row_b["jump_f_tilde_hz"]), abs(size_a - size_b)))


def jump_robustness(row: dict, row_half_step: dict, row_perturbed: dict, limit_hz: float, source: str) -> dict:
    """The robustness row of a glide: how far ``dt/2`` and the perturbed start move its jump
    (:func:`jump_difference`), and ``irregular`` when either moves it by more than ``limit_hz``."""
    step = jump_difference(row, row_half_step)
    perturbed = jump_difference(row, row_perturbed)
    return {
        "glide": row["glide"],
        "source": source,
        "step_jump_diff_hz": step,
        "perturbation_jump_diff_hz": perturbed,
        "irregular": bool(max(step, perturbed) > limit_hz),
    }
