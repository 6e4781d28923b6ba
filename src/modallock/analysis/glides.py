"""Per-glide measures, exclusions and subject qualification (paper, "Data analysis").

Per glide (one trial): fullness and the Duration Ratio from the 200-400 Hz pitch track
(:mod:`modallock.dr`), the exclusion with its reason, and the paper's three failure
patterns measured on a wide-range pitch track (a subject an octave away from the guide
is invisible in a 200-400 Hz track: Praat then reports the subharmonic, which looks
like a good glide):

``static``
    "the glide pattern was missing (static or undulating pitch)": the correlation of
    ``log f0`` with ``log f_ref`` over voiced frames is below ``min_reference_correlation``.
``octave``
    "the glide was one octave away from the guiding glide signal": the median of
    ``log2(f0 / f_ref)`` over voiced frames is at least ``octave_min_offset_octaves``
    away from 0 (tested after ``static``: a pitch held at the onset pitch is half an
    octave from the reference on average).
``narrow``
    "the range of the glide was limited to less than a quarter" (of the octave): the
    spread between the ``range_quantiles`` of ``log2 f0`` is below ``min_range_octaves``.
``silent``
    fewer than ``min_voiced_frames`` voiced frames (no glide to judge).

A subject is disqualified when more than ``max_failed_fraction`` of their glides fail
("most of their productions"); the reason names the most common pattern.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from .. import dr as drmod
from ..design import CONDITIONS
from ..stimuli.sounds import GlideSpec

GLIDE_COLUMNS = (
    "subject",
    "session",
    "trial",
    "vowel",
    "direction",
    "speed",
    "full",
    "excluded",
    "exclusion_reason",
    "qualified",
    "included",
    "t_A",
    "t_B",
    "t_a",
    "t_b",
    "dr",
)
DIAGNOSTIC_COLUMNS = (
    "subject",
    "trial",
    "n_frames",
    "n_voiced",
    "n_octave_error_frames",
    "peak",
    "clipped_fraction",
    "rms_dbfs",
    "wide_n_voiced",
    "octave_offset",
    "reference_correlation",
    "range_octaves",
    "failure",
    "voice_onset_s",
    "voice_duration_s",
    "schedule_flag",
)
FAILURES = ("silent", "static", "octave", "narrow")
#: The paper's words for each failure pattern (subjects.csv reasons).
FAILURE_TEXT = {
    "silent": "no voiced glide",
    "octave": "glide one octave away from the guiding signal",
    "static": "glide pattern missing (static or undulating pitch)",
    "narrow": "range of the glide limited to less than a quarter of the octave",
}
EXCLUSION_REASONS = ("silent", "not_full", "failed_pattern", "clipped", "no_dr", "manual")
SUBJECT_COLUMNS = (
    ("subject", "source", "n_glides", "n_failed", "failed_fraction")
    + tuple(f"n_{f}" for f in FAILURES)
    + ("qualified", "reason")
)


def failure_pattern(time_s: np.ndarray, f0_hz: np.ndarray, ref_hz: np.ndarray, crit: dict) -> tuple[str, dict]:
    """Which failure pattern, if any, a glide shows (measured on a wide-range pitch track).

    Parameters
    ----------
    time_s, f0_hz : numpy.ndarray
        Frames of the glide window (s, Hz; NaN unvoiced).
    ref_hz : numpy.ndarray
        The reference glide's frequency at the same frames (Hz).
    crit : dict
        ``config['analysis']['qualification']``.

    Returns
    -------
    failure : str
        ``''`` (none) or one of :data:`FAILURES` (the first that applies, in that order).
    measures : dict
        ``wide_n_voiced, octave_offset, reference_correlation, range_octaves``.
    """
    voiced = np.isfinite(f0_hz)
    n = int(voiced.sum())
    out = {"wide_n_voiced": n, "octave_offset": np.nan, "reference_correlation": np.nan, "range_octaves": np.nan}
    if n < int(crit["min_voiced_frames"]):
        return "silent", out
    x = np.log2(f0_hz[voiced])
    r = np.log2(ref_hz[voiced])
    out["octave_offset"] = float(np.median(x - r))
    lo, hi = np.quantile(x, crit["range_quantiles"])
    out["range_octaves"] = float(hi - lo)
    if np.std(x) > 0 and np.std(r) > 0:
        out["reference_correlation"] = float(np.corrcoef(x, r)[0, 1])
    else:
        out["reference_correlation"] = 0.0
    if out["reference_correlation"] < float(crit["min_reference_correlation"]):
        return "static", out
    if abs(out["octave_offset"]) >= float(crit["octave_min_offset_octaves"]):
        return "octave", out
    if out["range_octaves"] < float(crit["min_range_octaves"]):
        return "narrow", out
    return "", out


def glide_fullness(
    f0_hz: np.ndarray, f_low_hz: float, gamma: float, n_bands: int, treatment: dict
) -> tuple[bool, np.ndarray]:
    """Whether a glide is full (paper, "Data analysis"), and its octave-error frames.

    Parameters
    ----------
    f0_hz : numpy.ndarray
        f0 of the glide's frames (Hz; NaN unvoiced).
    f_low_hz, gamma : float
        The critical frequencies' ``f_low`` and ``γ`` (:func:`modallock.dr.critical_frequencies`).
    n_bands : int
        Number of log-equal bands of ``[f_A, f_B]`` that must each hold an f0 value.
    treatment : dict
        ``config['analysis']['dr']['treatment']``.

    Returns
    -------
    full : bool
    octave : numpy.ndarray of bool
        The frames taken for octave errors of the pitch tracker (none with ``keep``); they
        are left out of the bands, so that an octave error never fills a band the voice
        did not reach.
    """
    f = np.asarray(f0_hz, float)
    octave = (
        drmod.octave_error_frames(f, **treatment) if treatment["octave_errors"] != "keep" else np.zeros(f.size, bool)
    )
    return drmod.is_full(np.where(octave, np.nan, f), f_low_hz, gamma, n_bands), octave


def measure_glides(
    subject: str,
    trials: pd.DataFrame,
    f0: pd.DataFrame,
    wide_f0: pd.DataFrame,
    audio: pd.DataFrame,
    stimuli_cfg: dict,
    analysis_cfg: dict,
) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Fullness, DR, exclusion and failure pattern of every glide of a subject.

    Parameters
    ----------
    subject : str
    trials : pandas.DataFrame
        ``Recording.trials``.
    f0, wide_f0 : pandas.DataFrame
        ``trial, time_s, f0_hz, voiced`` from the 200-400 Hz and the wide-range analysis.
    audio : pandas.DataFrame
        ``trial, peak, rms_dbfs, clipped_fraction`` (:func:`~modallock.analysis.pitch.extract_f0`).
    stimuli_cfg, analysis_cfg : dict
        ``config['stimuli']`` and ``config['analysis']``.

    Returns
    -------
    glides : pandas.DataFrame
        :data:`GLIDE_COLUMNS`; ``qualified``/``included`` still empty (see :func:`qualify`).
    diagnostics : pandas.DataFrame
        :data:`DIAGNOSTIC_COLUMNS`.
    """
    dcfg = analysis_cfg["dr"]
    xcfg = analysis_cfg["exclusion"]
    qcfg = analysis_cfg["qualification"]
    f_low = float(stimuli_cfg["glide"]["f_low_hz"])
    gamma = float(dcfg["gamma"])
    treatment = dict(dcfg["treatment"])
    by_trial = {t: g for t, g in f0.groupby("trial", sort=False)}
    wide_by_trial = {t: g for t, g in wide_f0.groupby("trial", sort=False)}
    audio_by_trial = audio.set_index("trial")
    rows, diags = [], []
    empty = pd.DataFrame({"time_s": [], "f0_hz": []})
    for tr in trials.itertuples(index=False):
        frames = by_trial.get(tr.trial, empty)
        t = frames["time_s"].to_numpy(float)
        f = frames["f0_hz"].to_numpy(float)
        n_voiced = int(np.isfinite(f).sum())
        if t.size:
            full, octave = glide_fullness(f, f_low, gamma, int(dcfg["n_bands"]), treatment)
            res = drmod.duration_ratio(t, f, f_low, gamma, **treatment)
        else:
            octave = np.zeros(0, bool)
            full = False
            res = drmod.DurationRatio(*(np.nan,) * 5)
        spec = GlideSpec.from_config(stimuli_cfg, tr.direction, tr.speed)
        wide = wide_by_trial.get(tr.trial, empty)
        wt = wide["time_s"].to_numpy(float)
        failure, measures = failure_pattern(wt, wide["f0_hz"].to_numpy(float), spec.f0_hz(wt), qcfg)
        a = audio_by_trial.loc[tr.trial] if tr.trial in audio_by_trial.index else None
        clipped = float(a["clipped_fraction"]) if a is not None else 0.0
        reasons = []
        if n_voiced < int(xcfg["min_voiced_frames"]):
            reasons.append("silent")
        if not full:
            reasons.append("not_full")
        if failure and xcfg["exclude_failed_glides"]:
            reasons.append("failed_pattern")
        if clipped > float(xcfg["max_clipped_fraction"]):
            reasons.append("clipped")
        if not np.isfinite(res.dr):
            reasons.append("no_dr")
        rows.append(
            {
                "subject": subject,
                "session": getattr(tr, "session", ""),
                "trial": tr.trial,
                "vowel": tr.vowel,
                "direction": tr.direction,
                "speed": tr.speed,
                "full": bool(full),
                "excluded": bool(reasons),
                "exclusion_reason": reasons[0] if reasons else "",
                "qualified": pd.NA,
                "included": pd.NA,
                "t_A": res.t_A,
                "t_B": res.t_B,
                "t_a": res.t_a,
                "t_b": res.t_b,
                "dr": res.dr,
            }
        )
        diags.append(
            {
                "subject": subject,
                "trial": tr.trial,
                "n_frames": int(t.size),
                "n_voiced": n_voiced,
                "n_octave_error_frames": int(octave.sum()),
                "peak": float(a["peak"]) if a is not None else np.nan,
                "clipped_fraction": clipped,
                "rms_dbfs": float(a["rms_dbfs"]) if a is not None else np.nan,
                **measures,
                "failure": failure,
            }
        )
    return pd.DataFrame(rows, columns=list(GLIDE_COLUMNS)), pd.DataFrame(diags, columns=list(DIAGNOSTIC_COLUMNS))


def qualify(
    subject: str, source: str, glides: pd.DataFrame, diagnostics: pd.DataFrame, qualification_cfg: dict
) -> tuple[pd.DataFrame, dict]:
    """Qualify a subject from their glides' failure patterns; fill ``qualified``/``included``.

    Parameters
    ----------
    subject, source : str
        Id and ``real`` or ``synthetic``.
    glides, diagnostics : pandas.DataFrame
        From :func:`measure_glides`.
    qualification_cfg : dict
        ``config['analysis']['qualification']`` (``max_failed_fraction``).

    Returns
    -------
    glides : pandas.DataFrame
        With ``qualified`` and ``included`` (qualified and not excluded).
    subject_row : dict
        :data:`SUBJECT_COLUMNS`.
    """
    n = len(diagnostics)
    counts = {f: int((diagnostics["failure"] == f).sum()) for f in FAILURES}
    n_failed = sum(counts.values())
    fraction = n_failed / n if n else 1.0
    limit = float(qualification_cfg["max_failed_fraction"])
    qualified = bool(n and fraction <= limit)
    if qualified:
        reason = f"passed: {n_failed} of {n} glides show a failure pattern (limit {limit:.0%})"
    else:
        main = max(FAILURES, key=lambda f: counts[f])
        detail = ", ".join(f"{f} {counts[f]}" for f in FAILURES if counts[f])
        reason = (
            (
                f"disqualified ({main}): {n_failed} of {n} glides fail (limit {limit:.0%}); mostly "
                f"{FAILURE_TEXT[main]} ({detail})"
            )
            if n
            else "disqualified: no glides"
        )
    out = glides.copy()
    out["qualified"] = qualified
    out["included"] = qualified & ~out["excluded"].astype(bool)
    row = {
        "subject": subject,
        "source": source,
        "n_glides": n,
        "n_failed": n_failed,
        "failed_fraction": round(fraction, 4),
        **{f"n_{f}": counts[f] for f in FAILURES},
        "qualified": qualified,
        "reason": reason,
    }
    return out, row


def summarise(glides: pd.DataFrame) -> pd.DataFrame:
    """Glide counts per subject and condition (recorded, full, excluded by reason, included).

    Rows: every subject x the eight conditions (paper's Table 1 order), then for each
    subject and for the groups ``all`` (every subject) and ``qualified`` (qualified subjects
    only) a row per condition and a row ``all`` over conditions.
    """

    def counts(g: pd.DataFrame) -> dict:
        row = {"recorded": len(g), "full": int(g["full"].sum()), "excluded": int(g["excluded"].sum())}
        for r in EXCLUSION_REASONS:
            row[f"excluded_{r}"] = int(g["exclusion_reason"].str.split(":").str[0].eq(r).sum())
        row["included"] = int(g["included"].astype(bool).sum())
        return row

    rows = []
    groups = [(s, g, bool(g["qualified"].iloc[0])) for s, g in glides.groupby("subject", sort=False)]
    groups += [("all", glides, pd.NA), ("qualified", glides[glides["qualified"].astype(bool)], True)]
    for name, g, qualified in groups:
        for c in CONDITIONS:
            sel = g[(g["vowel"] == c.vowel) & (g["direction"] == c.direction) & (g["speed"] == c.speed)]
            rows.append(
                {
                    "subject": name,
                    "qualified": qualified,
                    "vowel": c.vowel,
                    "direction": c.direction,
                    "speed": c.speed,
                    **counts(sel),
                }
            )
        rows.append(
            {"subject": name, "qualified": qualified, "vowel": "all", "direction": "all", "speed": "all", **counts(g)}
        )
    return pd.DataFrame(rows)
