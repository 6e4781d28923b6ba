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
from .conditioning import (
    SILENCE_DB,
    combine_contamination,
    contamination,
    frame_levels,
    highpassed,
    noise_floor_db,
    voice_span_of,
    voice_threshold_db,
)
from .recordings import Recording

F0_COLUMNS = ("trial", "time_s", "f0_hz", "voiced")
#: Voicing judged against the trial's loudest frame only (no high-pass, no noise floor).
NO_CONDITIONING = {"floor_margin_db": -np.inf}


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


def pitch_track(
    samples: np.ndarray, sample_rate_hz: float, start_s: float, pitch_cfg: dict
) -> tuple[np.ndarray, np.ndarray]:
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
    sound = parselmouth.Sound(
        np.ascontiguousarray(samples, dtype=np.float64), float(sample_rate_hz), start_time=start_s
    )
    pitch = sound.to_pitch_cc(**kwargs)
    f0 = pitch.selected_array["frequency"].astype(np.float64)
    f0[f0 <= 0] = np.nan
    return np.asarray(pitch.xs(), dtype=np.float64), f0


def extract_f0(
    rec: Recording,
    pitch_cfgs: dict[str, dict],
    clip_level: float = 0.999,
    log=None,
    voice_cfg: dict | None = None,
    voicing_cfg: dict | None = None,
) -> tuple[dict[str, pd.DataFrame], pd.DataFrame]:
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
    voicing_cfg : dict, optional
        ``config['analysis']['voicing']``: with ``voice_cfg``, the voice is judged on a
        high-passed copy of the audio and against each file's noise floor as well as the
        trial's loudest frame (:mod:`~modallock.analysis.conditioning`).

    Returns
    -------
    tracks : dict of pandas.DataFrame
        Per track name: ``trial, time_s, f0_hz, voiced``; ``time_s`` from the trial's
        ``glide_onset_s``, ``f0_hz`` NaN on unvoiced frames.
    audio : pandas.DataFrame
        Per trial: ``trial, peak, rms_dbfs, clipped_fraction`` of the window, and with
        ``voice_cfg`` ``file, voice_peak_dbfs`` (the loudest frame of the lead-in and
        window, dB re full scale), ``voice_onset_s, voice_end_s`` (s from ``glide_onset_s``).
        ``audio.attrs['recording']``: per file, the noise floor (dB re full scale) and
        what :func:`~modallock.analysis.conditioning.contamination` measured (DC, hum).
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
                    yield span[i0 - e0 :], span, fs, i0, e0, row

    frame_s = float(voice_cfg["frame_s"]) if voice_cfg else 0.0
    # first pass: each file's noise floor and what lies below the pitch range (DC, hum)
    survey = _survey(windows(), frame_s, voicing_cfg) if voice_cfg and voicing_cfg else {}
    levels = []
    glides = windows() if log is None else progress(windows(), log, "glides", total=len(rec.trials))
    for x, span, fs, i0, e0, row in glides:
        found = survey.get(row.file, {})
        clean = highpassed(span, fs, voicing_cfg, found["hum_hz"]) if found.get("conditioned") else span
        for name, cfg in pitch_cfgs.items():
            t, f0 = pitch_track(clean[i0 - e0 :], fs, i0 / fs, cfg)
            parts[name].append(
                pd.DataFrame(
                    {"trial": row.trial, "time_s": t - row.glide_onset_s, "f0_hz": f0, "voiced": np.isfinite(f0)}
                )
            )
        peak = float(np.max(np.abs(x))) if x.size else 0.0
        rms = float(np.sqrt(np.mean(x**2))) if x.size else 0.0
        entry = {
            "trial": row.trial,
            "peak": peak,
            "rms_dbfs": 20 * np.log10(rms) if rms > 0 else -np.inf,
            "clipped_fraction": float(np.mean(np.abs(x) >= clip_level)) if x.size else 0.0,
        }
        if voice_cfg:
            levels.append((row.file, frame_levels(clean, fs, frame_s), e0 / fs - row.glide_onset_s))
        stats.append(entry)
    audio = pd.DataFrame(stats)
    if voice_cfg:
        audio["file"] = [f for f, _, _ in levels]
        audio["voice_peak_dbfs"] = [float(lv.max()) if lv.size else SILENCE_DB for _, lv, _ in levels]
        audio["voice_onset_s"], audio["voice_end_s"] = _voice_spans(
            levels, frame_s, float(voice_cfg["level_db"]), voicing_cfg, survey
        )
    audio.attrs["recording"] = survey
    order = {t: i for i, t in enumerate(rec.trials["trial"])}
    tracks = {}
    for name, chunks in parts.items():
        f0 = pd.concat(chunks, ignore_index=True) if chunks else pd.DataFrame(columns=F0_COLUMNS)
        f0 = f0.sort_values(
            ["trial", "time_s"], key=lambda s: s.map(order) if s.name == "trial" else s, kind="stable"
        ).reset_index(drop=True)
        tracks[name] = f0[list(F0_COLUMNS)]
    return tracks, audio


def _survey(windows, frame_s: float, voicing_cfg: dict) -> dict:
    """Per file: its noise floor (the glide windows' frame levels after the high-pass), its DC
    and hum (:func:`~modallock.analysis.conditioning.combine_contamination`), and whether
    the analysis works on the high-passed copy (``conditioned``: the DC or the hum stands
    above the noise floor; otherwise the high-pass would remove nothing but the floor's own
    low end, and the audio is analysed as recorded)."""
    levels: dict[str, list] = {}
    parts: dict[str, list] = {}
    for _x, span, fs, _i0, _e0, row in windows:
        levels.setdefault(row.file, []).append(frame_levels(highpassed(span, fs, voicing_cfg), fs, frame_s))
        parts.setdefault(row.file, []).append(contamination(span, fs, voicing_cfg))
    out = {}
    for wav in levels:
        floor = noise_floor_db(np.concatenate(levels[wav]), voicing_cfg)
        found = combine_contamination(parts[wav])
        dc_db = 20 * np.log10(abs(found["dc"])) if found["dc"] else SILENCE_DB
        out[wav] = {"noise_floor_dbfs": floor, **found, "conditioned": bool(max(dc_db, found["hum_dbfs"]) > floor)}
    return out


def _voice_spans(
    levels: list, frame_s: float, level_db: float, voicing_cfg: dict | None, survey: dict
) -> tuple[list, list]:
    """Each trial's voice onset and end (s from its glide onset) from its frame levels (of the
    audio the pitch was measured on), judged against the trial's loudest frame and, with
    ``voicing_cfg``, its file's noise floor in that audio (written into ``survey``)."""
    floors = {}
    for wav in dict.fromkeys(f for f, _, _ in levels):
        floors[wav] = (
            noise_floor_db(np.concatenate([lv for f, lv, _ in levels if f == wav]), voicing_cfg)
            if voicing_cfg
            else SILENCE_DB
        )
        if wav in survey:
            survey[wav]["noise_floor_dbfs"] = floors[wav]
    onsets, ends = [], []
    for wav, lv, start_s in levels:
        peak = float(lv.max()) if lv.size else SILENCE_DB
        threshold = voice_threshold_db(peak, floors[wav], level_db, voicing_cfg or NO_CONDITIONING)
        on, end = voice_span_of(lv, start_s, frame_s, threshold)
        onsets.append(on)
        ends.append(end)
    return onsets, ends
