"""Praat TextGrids of a subject's glides, to open beside the session WAV.

Tiers (interval tiers): ``glide`` -- each analysed glide window labelled with its
condition and trial (``fast-fall-i #12``); ``DR_outer`` -- ``[t_A, t_B]``; ``DR_inner`` --
``[t_a, t_b]`` (both labelled with the trial and DR). Times are on the session WAV's axis.
With per-trial files (a ``file`` column in trials.csv) the files are laid end to end in
the order of trials.csv and a ``file`` tier names each one, so the grid opens beside the
files concatenated in that order.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd


def _escape(text: str) -> str:
    return str(text).replace('"', '""')


def _fill(intervals: list[tuple[float, float, str]], xmax: float) -> list[tuple[float, float, str]]:
    """Sorted, non-overlapping intervals covering [0, xmax] (gaps get empty labels)."""
    out: list[tuple[float, float, str]] = []
    pos = 0.0
    for start, end, label in sorted(intervals):
        start, end = max(start, pos), min(end, xmax)
        if end - start <= 1e-9:
            continue
        if start - pos > 1e-9:
            out.append((pos, start, ""))
        out.append((start, end, label))
        pos = end
    if xmax - pos > 1e-9 or not out:
        out.append((pos, xmax, ""))
    return out


def textgrid_text(tiers: dict[str, list[tuple[float, float, str]]], xmax: float) -> str:
    """A TextGrid (Praat's long text format) with the given interval tiers."""
    lines = ['File type = "ooTextFile"', 'Object class = "TextGrid"', "", "xmin = 0", f"xmax = {float(xmax)!r}",
             "tiers? <exists>", f"size = {len(tiers)}", "item []:"]
    for i, (name, intervals) in enumerate(tiers.items(), start=1):
        filled = _fill(intervals, xmax)
        lines += [f"    item [{i}]:", '        class = "IntervalTier"', f'        name = "{_escape(name)}"',
                  "        xmin = 0", f"        xmax = {float(xmax)!r}", f"        intervals: size = {len(filled)}"]
        for j, (start, end, label) in enumerate(filled, start=1):
            lines += [f"        intervals [{j}]:", f"            xmin = {float(start)!r}", f"            xmax = {float(end)!r}",
                      f'            text = "{_escape(label)}"']
    return "\n".join(lines) + "\n"


def glide_textgrid(trials: pd.DataFrame, glides: pd.DataFrame, file_lengths_s: dict[str, float]) -> str:
    """The TextGrid of one subject.

    Parameters
    ----------
    trials : pandas.DataFrame
        ``Recording.trials`` (``file, glide_onset_s, window_start_s, window_end_s`` ...).
    glides : pandas.DataFrame
        The subject's glide table (``trial, t_A, t_B, t_a, t_b, dr``; s from glide onset).
    file_lengths_s : dict
        WAV path -> duration (s).

    Returns
    -------
    str
    """
    files = list(dict.fromkeys(trials["file"]))
    offset, pos = {}, 0.0
    for f in files:
        offset[f] = pos
        pos += file_lengths_s[f]
    xmax = pos
    g = glides.set_index("trial")
    tiers: dict[str, list] = {"glide": [], "DR_outer": [], "DR_inner": []}
    for tr in trials.itertuples(index=False):
        base = offset[tr.file]
        label = f"{tr.speed}-{tr.direction}-{tr.vowel} #{tr.trial}"
        tiers["glide"].append((base + tr.window_start_s, base + tr.window_end_s, label))
        row = g.loc[tr.trial]
        zero = base + tr.glide_onset_s
        dr = f"{row['dr']:.3f}" if np.isfinite(row["dr"]) else "NaN"
        if np.isfinite(row["t_A"]) and np.isfinite(row["t_B"]):
            tiers["DR_outer"].append((zero + row["t_A"], zero + row["t_B"], f"#{tr.trial} A-B DR={dr}"))
        if np.isfinite(row["t_a"]) and np.isfinite(row["t_b"]):
            tiers["DR_inner"].append((zero + row["t_a"], zero + row["t_b"], f"#{tr.trial} a-b"))
    if len(files) > 1:
        tiers["file"] = [(offset[f], offset[f] + file_lengths_s[f], Path(f).name) for f in files]
    return textgrid_text(tiers, xmax)
