"""Praat TextGrids of a subject's glides, to open beside the session WAV.

Tiers (interval tiers): ``glide`` -- each analysed glide window labelled with its
condition and trial (``fast-fall-i #12``); ``DR_outer`` -- ``[t_A, t_B]``; ``DR_inner`` --
``[t_a, t_b]`` (both labelled with the trial and DR). Times are on the session WAV's axis.
The formants stage adds a point tier ``F1`` (:func:`with_point_tier`): where the reference
glide and the produced f0 cross the subject's F1 of the glide's vowel.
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
    lines = [
        'File type = "ooTextFile"',
        'Object class = "TextGrid"',
        "",
        "xmin = 0",
        f"xmax = {float(xmax)!r}",
        "tiers? <exists>",
        f"size = {len(tiers)}",
        "item []:",
    ]
    for i, (name, intervals) in enumerate(tiers.items(), start=1):
        filled = _fill(intervals, xmax)
        lines += [
            f"    item [{i}]:",
            '        class = "IntervalTier"',
            f'        name = "{_escape(name)}"',
            "        xmin = 0",
            f"        xmax = {float(xmax)!r}",
            f"        intervals: size = {len(filled)}",
        ]
        for j, (start, end, label) in enumerate(filled, start=1):
            lines += [
                f"        intervals [{j}]:",
                f"            xmin = {float(start)!r}",
                f"            xmax = {float(end)!r}",
                f'            text = "{_escape(label)}"',
            ]
    return "\n".join(lines) + "\n"


def point_tier_lines(index: int, name: str, points: list[tuple[float, str]], xmax: float) -> list[str]:
    """The lines of a point tier (Praat's ``TextTier``) as item ``index`` of a long-format TextGrid."""
    points = sorted(points)
    lines = [
        f"    item [{index}]:",
        '        class = "TextTier"',
        f'        name = "{_escape(name)}"',
        "        xmin = 0",
        f"        xmax = {float(xmax)!r}",
        f"        points: size = {len(points)}",
    ]
    for j, (time, mark) in enumerate(points, start=1):
        lines += [
            f"        points [{j}]:",
            f"            number = {float(time)!r}",
            f'            mark = "{_escape(mark)}"',
        ]
    return lines


def with_point_tier(text: str, name: str, points: list[tuple[float, str]]) -> str:
    """A TextGrid written by :func:`textgrid_text` with one point tier more, appended as the last tier.

    ``points`` are ``(time_s, mark)`` on the grid's axis; those outside ``[0, xmax]`` are left out.
    """
    lines = text.rstrip("\n").split("\n")
    head = {key: i for i, line in enumerate(lines[:8]) for key in ("xmax", "size") if line.startswith(f"{key} = ")}
    if set(head) != {"xmax", "size"}:
        raise ValueError(
            "not a TextGrid in Praat's long text format as textgrid_text writes it (no top-level "
            "'xmax =' and 'size =' lines); remake it with the analysis stage"
        )
    xmax = float(lines[head["xmax"]].split("=", 1)[1])
    size = int(lines[head["size"]].split("=", 1)[1]) + 1
    lines[head["size"]] = f"size = {size}"
    inside = [(t, m) for t, m in points if np.isfinite(t) and 0.0 <= t <= xmax]
    return "\n".join(lines + point_tier_lines(size, name, inside, xmax)) + "\n"


def _file_offsets(trials: pd.DataFrame, file_lengths_s: dict[str, float]) -> tuple[dict, float]:
    """Where each file starts on the grid's axis (laid end to end in the order of ``trials``), and its length."""
    offset, pos = {}, 0.0
    for f in dict.fromkeys(trials["file"]):
        offset[f] = pos
        pos += file_lengths_s[f]
    return offset, pos


def grid_onsets(trials: pd.DataFrame, file_lengths_s: dict[str, float]) -> dict[int, float]:
    """Each trial's glide onset (s) on the axis of :func:`glide_textgrid`'s grid."""
    offset, _ = _file_offsets(trials, file_lengths_s)
    return {int(tr.trial): offset[tr.file] + float(tr.glide_onset_s) for tr in trials.itertuples(index=False)}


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
    offset, xmax = _file_offsets(trials, file_lengths_s)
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
