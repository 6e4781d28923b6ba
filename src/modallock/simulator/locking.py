"""How f0 meets F1 over a rising and a falling glide: plateau, jump, landing, return, hysteresis.

From the trajectories (:func:`.glides.trajectory`) of a rising and a falling glide through F1:

* **plateau**: on the rise, the longest run of voiced frames with ``lo ≤ f0/F1 ≤ hi``
  (0.9–1.05: f0 held near F1) before the first jump; its command range
  ``plateau_from_hz``–``plateau_to_hz`` (f̃0) and the f0 it holds (``plateau_f0_min/max_hz``);
* **jump** (:func:`.jumps.analyse_glide`): ``jump_hz = jump_to − jump_from`` on the rise, at the
  command ``jump_command_hz``, and its **landing** ``jump_to/F1``;
* **return**: the command of the falling glide's first jump (``return_command_hz``);
* **hysteresis**: ``jump_command − return_command`` (Hz of command).

The same figures for VocalTractLab are in ``docs/simulator-peer.md``.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from .jumps import analyse_glide

#: Columns of :func:`locking_figures`.
LOCKING_COLUMNS = (
    "f1_hz",
    "plateau_from_hz",
    "plateau_to_hz",
    "plateau_hz",
    "plateau_f0_min_hz",
    "plateau_f0_max_hz",
    "jump_command_hz",
    "jump_from_hz",
    "jump_to_hz",
    "jump_hz",
    "landing_over_f1",
    "return_command_hz",
    "hysteresis_hz",
)


def plateau(traj: pd.DataFrame, f1_hz: float, lo: float, hi: float, before_s: float = np.inf) -> tuple[float, ...]:
    """``(command from, command to, f0 min, f0 max)`` (Hz) of the longest run of frames before
    ``before_s`` with ``lo ≤ f0/F1 ≤ hi``; NaNs when there is none."""
    t = traj["time_s"].to_numpy(float)
    f = traj["f0_hz"].to_numpy(float)
    ft = traj["f_tilde_hz"].to_numpy(float)
    inside = (f >= lo * f1_hz) & (f <= hi * f1_hz) & (t < before_s)
    best, start = (0, 0), None
    for k, ok in enumerate(np.append(inside, False)):
        if ok and start is None:
            start = k
        elif not ok and start is not None:
            if k - start > best[1] - best[0]:
                best = (start, k)
            start = None
    if best[1] == best[0]:
        return (np.nan,) * 4
    sl = slice(*best)
    return float(ft[sl].min()), float(ft[sl].max()), float(f[sl].min()), float(f[sl].max())


def locking_figures(
    rise: pd.DataFrame, fall: pd.DataFrame, f1_hz: float, jumps_cfg: dict, lo: float = 0.9, hi: float = 1.05
) -> dict:
    """The figures of the module docstring for one rising and one falling trajectory."""
    up = analyse_glide(rise, f1_hz, jumps_cfg)
    down = analyse_glide(fall, f1_hz, jumps_cfg)
    t_jump = np.inf
    if up["n_jumps"]:
        ft = rise["f_tilde_hz"].to_numpy(float)
        t_jump = float(np.interp(up["jump_f_tilde_hz"], ft, rise["time_s"].to_numpy(float)))
    p_from, p_to, f_min, f_max = plateau(rise, f1_hz, lo, hi, t_jump)
    row = {
        "f1_hz": f1_hz,
        "plateau_from_hz": p_from,
        "plateau_to_hz": p_to,
        "plateau_hz": p_to - p_from,
        "plateau_f0_min_hz": f_min,
        "plateau_f0_max_hz": f_max,
        "jump_command_hz": up["jump_f_tilde_hz"],
        "jump_from_hz": up["jump_from_hz"],
        "jump_to_hz": up["jump_to_hz"],
        "jump_hz": up["jump_to_hz"] - up["jump_from_hz"],
        "landing_over_f1": up["jump_to_hz"] / f1_hz,
        "return_command_hz": down["jump_f_tilde_hz"],
    }
    row["hysteresis_hz"] = row["jump_command_hz"] - row["return_command_hz"]
    return row


def through_f1(sim: dict, vowel: str, f1_hz: float, duration_s: float, reference: str = "oe_rise") -> tuple:
    """A rising and a falling glide over ``vowel`` through its F1, at the paper's ratios to F1.

    The paper's "f0–F1 crossover" glide (``simulator.glides[reference]``: 350 → 810 Hz over
    F1 = 647 Hz) scaled to ``f1_hz``, over ``duration_s``: same ratios to F1, and at the same
    speed relative to F1 when ``duration_s`` is the reference's.
    """
    from .glides import GlideSpec
    from .model import VowelModel

    ref = sim["glides"][reference]
    scale = f1_hz / VowelModel(sim, ref["vowel"]).f1_hz
    lo, hi = float(ref["f_start_hz"]) * scale, float(ref["f_end_hz"]) * scale
    name = f"{vowel}_{duration_s:g}s"
    return (GlideSpec(f"{name}_rise", vowel, lo, hi, duration_s), GlideSpec(f"{name}_fall", vowel, hi, lo, duration_s))
