"""Each trial's audio checked against its schedule row (trials.csv).

A schedule that is well formed can still be wrong: every onset shifted (the recording
did not start with the playback), two rows swapped, the list of another subject. Per
trial (``config['analysis']['schedule_check']``):

``onset``
    the voice (level within ``level_db`` of the trial's loudest frame, looked for from
    ``lead_s`` before ``glide_onset_s``) starts outside ``voice_onset_s`` (s from the
    onset);
``direction``
    the measured f0 runs the other way than ``direction``: its correlation with the
    reference glide (wide-range track) is at most ``-direction_correlation``;
``speed``
    the voiced stretch lasts closer to the other speed's glide than to its own.

Trials with too little voicing to judge (``silent``) are not counted. A subject where
more than ``max_disagreeing_fraction`` of the judged trials disagree stops with the
likely cause and the fix.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from ..stimuli.sounds import GlideSpec
from .layout import RecordingError

SCHEDULE_FLAGS = ("onset", "direction", "speed")


def schedule_flags(
    trials: pd.DataFrame,
    audio: pd.DataFrame,
    measures: pd.DataFrame,
    stimuli_cfg: dict,
    check_cfg: dict,
    min_voiced_frames: int,
) -> pd.DataFrame:
    """Per trial: ``voice_onset_s, voice_duration_s, schedule_flag`` ('' or one of :data:`SCHEDULE_FLAGS`)
    and ``judged`` (enough voicing to judge the trial).

    Parameters
    ----------
    trials : pandas.DataFrame
        ``Recording.trials``.
    audio : pandas.DataFrame
        ``trial, voice_onset_s, voice_end_s`` (:func:`~modallock.analysis.pitch.extract_f0`).
    measures : pandas.DataFrame
        ``trial, wide_n_voiced, reference_correlation`` (the failure-pattern measures).
    stimuli_cfg, check_cfg : dict
        ``config['stimuli']``, ``config['analysis']['schedule_check']``.
    min_voiced_frames : int
        Fewer voiced frames in the wide-range track: not judged.
    """
    lo, hi = (float(v) for v in check_cfg["voice_onset_s"])
    corr = float(check_cfg["direction_correlation"])
    a = audio.set_index("trial")
    m = measures.set_index("trial")
    rows = []
    for tr in trials.itertuples(index=False):
        onset = float(a.loc[tr.trial, "voice_onset_s"])
        duration = float(a.loc[tr.trial, "voice_end_s"]) - onset
        flag = ""
        judged = bool(int(m.loc[tr.trial, "wide_n_voiced"]) >= min_voiced_frames and np.isfinite(onset))
        if judged:
            own = GlideSpec.from_config(stimuli_cfg, tr.direction, tr.speed).total_s
            other = GlideSpec.from_config(stimuli_cfg, tr.direction, "slow" if tr.speed == "fast" else "fast").total_s
            r = float(m.loc[tr.trial, "reference_correlation"])
            if not lo <= onset <= hi:
                flag = "onset"
            elif np.isfinite(r) and r <= -corr:
                flag = "direction"
            elif abs(duration - other) < abs(duration - own):
                flag = "speed"
        rows.append(
            {
                "trial": tr.trial,
                "voice_onset_s": onset,
                "voice_duration_s": duration,
                "schedule_flag": flag,
                "judged": judged,
            }
        )
    return pd.DataFrame(rows)


def recording_measures(recording: dict, audio: pd.DataFrame) -> str:
    """What was measured in the recording(s), for a message: noise floor, the voice's margin over
    it, DC and hum (``recording``: :func:`~modallock.analysis.pitch.extract_f0`'s
    ``audio.attrs['recording']``)."""
    parts = []
    for wav, m in recording.items():
        dc, hum = m.get("dc", 0.0), m.get("hum_dbfs", -np.inf)
        text = f"{wav}: noise floor {m['noise_floor_dbfs']:.1f} dBFS, DC {dc:+.4f}, hum {hum:.1f} dBFS"
        if np.isfinite(m.get("hum_hz", np.nan)):
            text += f" (near {m['hum_hz']:.0f} Hz)"
        parts.append(text + ("; analysed high-passed, DC and hum removed" if m.get("conditioned") else ""))
    return "; ".join(parts)


def voice_margin_db(audio: pd.DataFrame, recording: dict) -> float:
    """Median over trials of the loudest frame's level above its file's noise floor (dB); NaN unknown."""
    if "voice_peak_dbfs" not in audio or not recording:
        return np.nan
    floors = audio["file"].map({w: m["noise_floor_dbfs"] for w, m in recording.items()})
    return float(np.nanmedian(audio["voice_peak_dbfs"] - floors))


def check_subject_schedule(
    subject: str, trials: pd.DataFrame, flags: pd.DataFrame, check_cfg: dict, audio: pd.DataFrame | None = None
) -> None:
    """Stop when more than ``max_disagreeing_fraction`` of the judged trials disagree with the schedule.

    Parameters
    ----------
    audio : pandas.DataFrame, optional
        :func:`~modallock.analysis.pitch.extract_f0`'s per-trial measures, whose
        ``attrs['recording']`` (noise floor, DC, hum per file) the message reports and
        uses to tell a noise floor from an offset.

    Raises
    ------
    RecordingError
        Naming the subject, the trials, the likely cause (the noise floor, an offset,
        swapped rows or the wrong list) with what was measured, and the fix.
    """
    judged = flags[flags["judged"]]
    bad = flags[flags["schedule_flag"] != ""]
    limit = float(check_cfg["max_disagreeing_fraction"])
    if not len(judged) or len(bad) / len(judged) <= limit:
        return
    counts = {f: int((bad["schedule_flag"] == f).sum()) for f in SCHEDULE_FLAGS}
    main = max(SCHEDULE_FLAGS, key=lambda f: counts[f])
    listed = ", ".join(f"{t} ({f})" for t, f in zip(bad["trial"].head(12), bad["schedule_flag"].head(12)))
    schedules = sorted({str(p) for p in trials.get("schedule", [])}) or ["trials.csv"]
    head = (
        f"{subject}: {len(bad)} of {len(judged)} judged trials disagree with the schedule "
        f"({', '.join(schedules)}; limit {limit:.0%}, analysis.schedule_check.max_disagreeing_fraction): "
        f"trials {listed}{' ...' if len(bad) > 12 else ''}. "
    )
    recording = audio.attrs.get("recording", {}) if audio is not None else {}
    measured = f" Measured: {recording_measures(recording, audio)}." if recording else ""
    margin = voice_margin_db(audio, recording) if audio is not None else np.nan
    lags = bad.loc[bad["schedule_flag"] == "onset", "voice_onset_s"].to_numpy(float)
    spread = float(np.subtract(*np.percentile(lags, [75, 25]))) if lags.size else np.nan
    if main == "onset" and np.isfinite(margin) and margin < float(check_cfg["level_db"]):
        cause = (
            f"Likely cause: the noise floor -- the voice's loudest frames stand a median {margin:.0f} dB over "
            f"the recording's noise floor, less than the {float(check_cfg['level_db']):.0f} dB "
            f"(analysis.schedule_check.level_db) over which a voice's start is seen; the onsets found scatter "
            f"(interquartile range {spread:.2f} s), as they do where a voice fades in below the floor, not as "
            f"one offset would. Fix: listen to the flagged trials; if their onsets are right, record (or "
            f"re-export) with the voice further above the floor (microphone closer, gain up, noise sources "
            f"off); the f0 of a voice this close to the floor is unreliable at the glide's ends."
        )
    elif main == "onset":
        lag = float(np.median(lags))
        cause = (
            f"Likely cause: an offset -- the voice starts a median {abs(lag):.2f} s "
            f"{'before' if lag < 0 else 'after'} glide_onset_s (the recording did not start with the "
            f"playback). Fix: shift every glide_onset_s by about {lag:+.2f} s, or set recordings.align: "
            f"true to estimate the offset (docs/recordings.md, 'Alignment')."
        )
    else:
        cause = (
            f"Likely cause: swapped rows or the wrong list -- the glides run the other way or last as long "
            f"as another speed than their rows say ({counts['direction']} direction, {counts['speed']} "
            f"speed). Fix: compare trials.csv with the subject's schedule stimuli/sessions/{subject}.csv "
            f"(or trial list stimuli/trial_lists/{subject}.csv) and correct the rows."
        )
    raise RecordingError(head + cause + measured + " The per-trial measures are in the job's log.")
