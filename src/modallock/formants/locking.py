"""What f0 does where it meets F1: crossing times and locking measures per glide.

With the subject's pooled F1 of the glide's vowel (the sweep estimate, :mod:`~modallock.formants.subject`):

``t_f1_cross_reference_s``, ``t_f1_cross_s``
    When the reference glide and when the produced f0 first cross F1 (s from the glide
    onset, linear between frames); empty where they do not.
``lock_at_f1_s``
    The longest stretch (voiced frames, gaps up to ``max_gap_s`` bridged) in which f0
    stays within ``lock_tolerance`` (±3 %) of F1; empty where the reference never moves
    through that band (F1 outside the reference's range: the [ɑ] of the paper's design).
    The reference takes ``log2((1 + tol) / (1 - tol)) / 1 octave × T`` to cross the band
    (0.13 s on a fast glide): a voice that follows it spends as long there, a locked one longer.
``jump_at_f1_hz``
    The largest f0 change over ``jump_window_s`` between voiced frames that are both within
    ``jump_band`` (±10 %) of F1 (a modal-locking jump is a fast move of tens of Hz).

The same two measures at the subject's F1 of [i] (``lock_at_f1_i_s``, ``jump_at_f1_i_hz``)
for every glide of both vowels: on [ɑ] that frequency is no resonance, so it is the
control that lets a mixed model read a vowel effect on lingering at F1.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from ..stimuli.sounds import GlideSpec

#: One subject's measures per glide (``results/formants/glides/{subject}.csv``).
SUBJECT_LOCK_COLUMNS = (
    "subject",
    "trial",
    "vowel",
    "direction",
    "speed",
    "f1_hz",
    "f1_i_hz",
    "t_f1_cross_reference_s",
    "t_f1_cross_s",
    "lock_at_f1_s",
    "jump_at_f1_hz",
    "lock_at_f1_i_s",
    "jump_at_f1_i_hz",
)
#: All subjects' with the glide's ``included`` (``results/formants/glides.csv``).
LOCK_COLUMNS = SUBJECT_LOCK_COLUMNS[:5] + ("included",) + SUBJECT_LOCK_COLUMNS[5:]
#: The columns ``results/glides/all.csv`` gains beside the DR's (:func:`join_glides`).
GLIDE_F1_COLUMNS = ("f1_hz", "t_f1_cross_reference_s", "t_f1_cross_s", "lock_at_f1_s", "jump_at_f1_hz")


def first_crossing(time_s: np.ndarray, f_hz: np.ndarray, level_hz: float) -> float:
    """First time (s) a track crosses ``level_hz`` between consecutive finite frames (NaN: never)."""
    ok = np.isfinite(f_hz)
    t, f = time_s[ok], f_hz[ok] - level_hz
    if t.size < 2 or not np.isfinite(level_hz):
        return np.nan
    idx = np.flatnonzero((f[:-1] <= 0) != (f[1:] <= 0))
    if not idx.size:
        return np.nan
    i = idx[0]
    return float(t[i] + (t[i + 1] - t[i]) * (-f[i]) / (f[i + 1] - f[i]))


def longest_stay(time_s: np.ndarray, f0_hz: np.ndarray, centre_hz: float, tolerance: float, max_gap_s: float) -> float:
    """Longest stretch (s) of voiced frames within ``centre_hz × (1 ± tolerance)``; gaps ≤ ``max_gap_s`` bridged."""
    ok = np.isfinite(f0_hz)
    t = time_s[ok][np.abs(f0_hz[ok] / centre_hz - 1.0) <= tolerance] if np.isfinite(centre_hz) else np.empty(0)
    if not t.size:
        return 0.0
    step = float(np.median(np.diff(time_s))) if time_s.size > 1 else 0.0
    breaks = np.flatnonzero(np.diff(t) > max_gap_s + step)
    starts = np.r_[0, breaks + 1]
    ends = np.r_[breaks, t.size - 1]
    return float(np.max(t[ends] - t[starts]) + step)


def largest_jump(time_s: np.ndarray, f0_hz: np.ndarray, centre_hz: float, band: float, window_s: float) -> float:
    """Largest |f0(t + window_s) − f0(t)| (Hz) over voiced frame pairs both within ``centre_hz × (1 ± band)``."""
    ok = np.isfinite(f0_hz)
    t, f = time_s[ok], f0_hz[ok]
    if t.size < 2 or not np.isfinite(centre_hz):
        return np.nan
    j = np.searchsorted(t, t + window_s)
    valid = j < t.size
    i, j = np.flatnonzero(valid), j[valid]
    near = (
        (np.abs(f[i] / centre_hz - 1.0) <= band)
        & (np.abs(f[j] / centre_hz - 1.0) <= band)
        & (t[j] - t[i] <= 2.0 * window_s)
    )
    return float(np.max(np.abs(f[j] - f[i])[near])) if near.any() else 0.0


def glide_locking(
    time_s: np.ndarray, f0_hz: np.ndarray, spec: GlideSpec, f1_hz: float, f1_i_hz: float, cfg: dict
) -> dict:
    """The measures of the module docstring for one glide (``time_s`` from its onset).

    ``cfg`` is ``config['formants']['locking']`` (``lock_tolerance``, ``jump_band``,
    ``jump_window_s``, ``max_gap_s``).
    """
    tol, band = float(cfg["lock_tolerance"]), float(cfg["jump_band"])
    window, gap = float(cfg["jump_window_s"]), float(cfg["max_gap_s"])
    ref_t = np.linspace(0.0, spec.total_s, int(round(spec.total_s / 0.001)) + 1)
    ref = spec.f0_hz(ref_t)

    def passes(f):  # the reference moves through the whole band
        return np.isfinite(f) and spec.f_low_hz <= f * (1 - tol) and f * (1 + tol) <= spec.f_high_hz

    return {
        "t_f1_cross_reference_s": first_crossing(ref_t, ref, f1_hz),
        "t_f1_cross_s": first_crossing(time_s, f0_hz, f1_hz),
        "lock_at_f1_s": longest_stay(time_s, f0_hz, f1_hz, tol, gap) if passes(f1_hz) else np.nan,
        "jump_at_f1_hz": largest_jump(time_s, f0_hz, f1_hz, band, window) if passes(f1_hz) else np.nan,
        "lock_at_f1_i_s": longest_stay(time_s, f0_hz, f1_i_hz, tol, gap) if passes(f1_i_hz) else np.nan,
        "jump_at_f1_i_hz": largest_jump(time_s, f0_hz, f1_i_hz, band, window) if passes(f1_i_hz) else np.nan,
    }


def pooled_f1(formants: pd.DataFrame) -> dict:
    """``(subject, vowel) -> F1 (Hz)`` of the pooled sweep rows of a formants table (NaN where empty)."""
    pooled = formants[formants["trial"].isna() & (formants["method"] == "sweep")]
    return {(r.subject, r.vowel): float(r.f1_hz) for r in pooled.itertuples(index=False)}


def subject_locking(
    subject: str, trials: pd.DataFrame, f0: pd.DataFrame, f1: dict, stimuli_cfg: dict, cfg: dict
) -> pd.DataFrame:
    """One row per glide of one subject (:data:`SUBJECT_LOCK_COLUMNS`).

    Parameters
    ----------
    subject : str
    trials : pandas.DataFrame
        Her glides (``trial, vowel, direction, speed``), in the order of the rows wanted.
    f0 : pandas.DataFrame
        Her f0 track (``results/f0/{subject}.csv``: ``trial, time_s`` from the glide onset, ``f0_hz``).
    f1 : dict
        ``(subject, vowel) -> F1 (Hz)``, her pooled sweep estimates (:func:`pooled_f1`).
    stimuli_cfg, cfg : dict
        ``config['stimuli']``, ``config['formants']['locking']``.
    """
    tracks = {t: tr for t, tr in f0.groupby("trial")}
    f1_i = f1.get((subject, "i"), np.nan)
    rows = []
    for r in trials.itertuples(index=False):
        f1_hz = f1.get((subject, r.vowel), np.nan)
        row = {
            "subject": subject,
            "trial": int(r.trial),
            "vowel": r.vowel,
            "direction": r.direction,
            "speed": r.speed,
            "f1_hz": f1_hz,
            "f1_i_hz": f1_i,
        }
        tr = tracks.get(r.trial)
        if tr is None:
            row.update(dict.fromkeys(SUBJECT_LOCK_COLUMNS[7:], np.nan))
        else:
            spec = GlideSpec.from_config(stimuli_cfg, r.direction, r.speed)
            row.update(glide_locking(tr["time_s"].to_numpy(float), tr["f0_hz"].to_numpy(float), spec, f1_hz, f1_i, cfg))
        rows.append(row)
    return pd.DataFrame(rows, columns=list(SUBJECT_LOCK_COLUMNS))


def join_glides(dr: pd.DataFrame, subject_tables: list[pd.DataFrame]) -> tuple[pd.DataFrame, pd.DataFrame]:
    """``results/glides/all.csv`` and ``results/formants/glides.csv`` from the DR's table and the subjects' measures.

    Parameters
    ----------
    dr : pandas.DataFrame
        ``results/glides/dr.csv`` (the analysis stage's glide table, exclusions applied).
    subject_tables : list of pandas.DataFrame
        :func:`subject_locking` of each subject (``results/formants/glides/{subject}.csv``).

    Returns
    -------
    (glides, locks)
        ``dr`` with :data:`GLIDE_F1_COLUMNS` after its own columns, its rows in its order
        (empty for a glide no subject table has); and the measures of ``dr``'s glides with
        their ``included`` (:data:`LOCK_COLUMNS`), for the statistics.
    """
    measures = pd.concat([pd.DataFrame(columns=list(SUBJECT_LOCK_COLUMNS))] + list(subject_tables), ignore_index=True)
    numbers = {c: float for c in SUBJECT_LOCK_COLUMNS[5:]}  # the empty frame's object columns would stay objects
    measures = measures.astype({"trial": int, **numbers}).drop_duplicates(["subject", "trial"], keep="last")
    keys = dr[["subject", "trial"]].astype({"trial": int})
    joined = keys.merge(measures.drop(columns=["vowel", "direction", "speed"]), on=["subject", "trial"], how="left")
    glides = pd.concat([dr.reset_index(drop=True), joined[list(GLIDE_F1_COLUMNS)]], axis=1)
    locks = pd.concat(
        [
            dr[["subject", "trial", "vowel", "direction", "speed", "included"]].reset_index(drop=True),
            joined[list(SUBJECT_LOCK_COLUMNS[5:])],
        ],
        axis=1,
    )
    return glides, locks[list(LOCK_COLUMNS)]


def locking_statistics(
    table: pd.DataFrame, optimizers: list, tolerance: float, min_subjects: int = 2
) -> tuple[pd.DataFrame, pd.DataFrame, str]:
    """Table 1 and the mixed model (the DR's code, :mod:`modallock.stats`) on ``lock_at_f1_i_s``.

    The included glides of both vowels; the measure takes the place of the DR.

    Returns
    -------
    (table1, lme, note)
        As ``results/stats/table1.csv`` and ``lme.csv`` with the lock duration (s) for DR;
        ``lme`` has no rows, and ``note`` says why, with fewer than ``min_subjects``
        subjects or a vowel without glides (as the statistics stage requires).
    """
    from ..stats.descriptives import table1
    from ..stats.mixed import LME_COLUMNS, lme_table

    rows = table[table["included"].astype(bool) & np.isfinite(table["lock_at_f1_i_s"])].reset_index(drop=True)
    rows = rows.assign(dr=rows["lock_at_f1_i_s"])
    n_subjects = rows["subject"].nunique()
    if n_subjects < int(min_subjects) or rows["vowel"].nunique() < 2:
        note = (
            f"no mixed model: {n_subjects} subject(s) and vowels {sorted(rows['vowel'].unique())} with included "
            f"glides; it needs {min_subjects} subjects (stats.min_subjects) and both vowels"
        )
        return table1(rows), pd.DataFrame(columns=list(LME_COLUMNS)), note
    lme, _ = lme_table(rows, list(optimizers), float(tolerance))
    return table1(rows), lme, ""
