"""f0 of every glide of a recording with Praat's "To Pitch (cc)" (paper, "Data analysis").

The paper extracted the vocal pitch "by cross-correlation using Praat (default parameters
with admissible range from 200 Hz to 400 Hz)" and chopped the trajectories by the timing
of the guiding signals. Here each glide window (``Recording.trials``) is read from the
audio (only the windows, of the analysed channel) and analysed on its own with Parselmouth's
``Sound.to_pitch_cc``; every parameter comes from ``config['analysis']['pitch']``.
Analysing the windows rather than the whole session keeps Praat's silence threshold
(relative to the loudest sample of the analysed sound) local to each glide, so a cough
elsewhere does not silence a glide (project choice).
"""

from __future__ import annotations

import numpy as np
import pandas as pd
import parselmouth
import soundfile as sf

from ..smk import progress
from .recordings import Recording

F0_COLUMNS = ("trial", "time_s", "f0_hz", "voiced")


def pitch_kwargs(pitch_cfg: dict) -> dict:
    """Keyword arguments of ``parselmouth.Sound.to_pitch_cc`` from a pitch config section."""
    return {
        "time_step": None if pitch_cfg["time_step_s"] is None else float(pitch_cfg["time_step_s"]),
        "pitch_floor": float(pitch_cfg["pitch_floor_hz"]),
        "max_number_of_candidates": int(pitch_cfg["max_number_of_candidates"]),
        "very_accurate": bool(pitch_cfg["very_accurate"]),
        "silence_threshold": float(pitch_cfg["silence_threshold"]),
        "voicing_threshold": float(pitch_cfg["voicing_threshold"]),
        "octave_cost": float(pitch_cfg["octave_cost"]),
        "octave_jump_cost": float(pitch_cfg["octave_jump_cost"]),
        "voiced_unvoiced_cost": float(pitch_cfg["voiced_unvoiced_cost"]),
        "pitch_ceiling": float(pitch_cfg["pitch_ceiling_hz"]),
    }


def pitch_track(samples: np.ndarray, sample_rate_hz: float, start_s: float, pitch_cfg: dict) -> tuple[np.ndarray, np.ndarray]:
    """Praat's cc pitch of one stretch of audio.

    Parameters
    ----------
    samples : numpy.ndarray
        Mono audio (full scale 1).
    sample_rate_hz : float
    start_s : float
        Time of the first sample (s); frame times are on the same axis.
    pitch_cfg : dict
        ``config['analysis']['pitch']``-like section.

    Returns
    -------
    time_s, f0_hz : numpy.ndarray
        Frame times (s) and f0 (Hz, NaN where unvoiced). Empty if the stretch is
        shorter than Praat's analysis window.
    """
    kwargs = pitch_kwargs(pitch_cfg)
    min_len = 3.0 / kwargs["pitch_floor"] + 2.0 / sample_rate_hz  # cc needs three periods of the floor
    if samples.size / sample_rate_hz < min_len:
        return np.empty(0), np.empty(0)
    sound = parselmouth.Sound(np.ascontiguousarray(samples, dtype=np.float64), float(sample_rate_hz), start_time=start_s)
    pitch = sound.to_pitch_cc(**kwargs)
    f0 = pitch.selected_array["frequency"].astype(np.float64)
    f0[f0 <= 0] = np.nan
    return np.asarray(pitch.xs(), dtype=np.float64), f0


def voice_span(samples: np.ndarray, sample_rate_hz: float, start_s: float, frame_s: float,
               level_db: float) -> tuple[float, float]:
    """Start and end (s, on the axis of ``start_s``) of the stretch louder than the peak minus ``level_db``.

    A level measure, not a pitch one: it is used to check a trial's audio against its
    schedule (does the voice start near ``glide_onset_s``, does it last as long as the
    trial's speed says), where a lead-in before the window must be looked at too.

    Returns
    -------
    (float, float)
        NaN, NaN when the stretch is shorter than one frame or silent.
    """
    n = int(round(frame_s * sample_rate_hz))
    k = samples.size // n if n > 0 else 0
    if k == 0:
        return np.nan, np.nan
    frames = samples[: k * n].reshape(k, n)
    power = np.mean(frames * frames, axis=1)
    if not np.any(power > 0):
        return np.nan, np.nan
    level = 10 * np.log10(np.maximum(power, 1e-20))
    loud = np.flatnonzero(level >= level.max() - level_db)
    return start_s + loud[0] * frame_s, start_s + (loud[-1] + 1) * frame_s


def extract_f0(rec: Recording, pitch_cfgs: dict[str, dict], clip_level: float = 0.999, log=None,
               voice_cfg: dict | None = None) -> tuple[dict[str, pd.DataFrame], pd.DataFrame]:
    """f0 tracks of every glide window of a recording, each WAV opened once for all tracks.

    Parameters
    ----------
    rec : Recording
        A validated recording (:func:`~modallock.analysis.recordings.load_recording`).
    pitch_cfgs : dict
        Track name -> pitch parameters (``config['analysis']['pitch']``-like); e.g. the
        analysis track and the wide-range qualification track.
    clip_level : float
        ``|sample| >= clip_level`` (full scale 1) counts as clipped.
    log : logging.Logger, optional
        Progress of the glides, at most every few seconds.
    voice_cfg : dict, optional
        ``config['analysis']['schedule_check']`` (``lead_s, frame_s, level_db``): also
        measure where the voice starts and ends, from ``lead_s`` before the onset (but not
        before the end of the previous glide's window in the file) to the window's end.

    Returns
    -------
    tracks : dict of pandas.DataFrame
        Per track name: ``trial, time_s, f0_hz, voiced``; ``time_s`` from the trial's
        ``glide_onset_s``, ``f0_hz`` NaN on unvoiced frames.
    audio : pandas.DataFrame
        Per trial: ``trial, peak, rms_dbfs, clipped_fraction`` of the window, and with
        ``voice_cfg`` ``voice_onset_s, voice_end_s`` (s from ``glide_onset_s``).
    """
    parts: dict[str, list] = {name: [] for name in pitch_cfgs}
    stats = []
    lead = float(voice_cfg["lead_s"]) if voice_cfg else 0.0

    def windows():
        for wav, rows in rec.trials.groupby("file", sort=False):
            with sf.SoundFile(str(wav)) as fh:  # each file opened once, only the windows read
                fs = int(fh.samplerate)
                # the lead-in never reaches back into the previous glide's window in the file
                ends = rows["window_end_s"].to_numpy()
                onsets = rows["glide_onset_s"].to_numpy()
                for row in rows.itertuples(index=False):
                    before = ends[onsets < row.glide_onset_s]
                    start_s = max(row.glide_onset_s - lead, before.max() if before.size else 0.0)
                    i0 = int(round(row.window_start_s * fs))
                    i1 = min(fh.frames, int(round(row.window_end_s * fs)))
                    e0 = min(i0, max(0, int(round(start_s * fs))))
                    span = rec.read_span(fh, e0, i1)
                    yield span[i0 - e0:], span, fs, i0, e0, row

    glides = windows() if log is None else progress(windows(), log, "glides", total=len(rec.trials))
    for x, span, fs, i0, e0, row in glides:
        for name, cfg in pitch_cfgs.items():
            t, f0 = pitch_track(x, fs, i0 / fs, cfg)
            parts[name].append(pd.DataFrame({"trial": row.trial, "time_s": t - row.glide_onset_s, "f0_hz": f0,
                                             "voiced": np.isfinite(f0)}))
        peak = float(np.max(np.abs(x))) if x.size else 0.0
        rms = float(np.sqrt(np.mean(x**2))) if x.size else 0.0
        entry = {"trial": row.trial, "peak": peak, "rms_dbfs": 20 * np.log10(rms) if rms > 0 else -np.inf,
                 "clipped_fraction": float(np.mean(np.abs(x) >= clip_level)) if x.size else 0.0}
        if voice_cfg:
            on, end = voice_span(span, fs, e0 / fs - row.glide_onset_s, float(voice_cfg["frame_s"]),
                                 float(voice_cfg["level_db"]))
            entry.update(voice_onset_s=on, voice_end_s=end)
        stats.append(entry)
    order = {t: i for i, t in enumerate(rec.trials["trial"])}
    tracks = {}
    for name, chunks in parts.items():
        f0 = pd.concat(chunks, ignore_index=True) if chunks else pd.DataFrame(columns=F0_COLUMNS)
        f0 = f0.sort_values(["trial", "time_s"], key=lambda s: s.map(order) if s.name == "trial" else s,
                            kind="stable").reset_index(drop=True)
        tracks[name] = f0[list(F0_COLUMNS)]
    return tracks, pd.DataFrame(stats)
