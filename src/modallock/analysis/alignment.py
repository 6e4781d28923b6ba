"""Aligning a recording with its schedule: offset and clock drift (``recordings.align``).

A recording rarely starts with the playback. When ``trials.csv`` is a copy of the
session schedule (``stimuli/sessions/{subject}.csv``: onsets in playback time), the
time of a scheduled instant ``t`` in the recording is modelled as

    t_rec = offset_s + (1 + drift_ppm * 1e-6) * t

(the recorder's clock runs ``drift_ppm`` fast against the player's). Two estimates,
per recording file (``config['recordings']['alignment']``):

``loopback``
    the recording has a channel with the playback itself (``recordings.sync_channel``):
    a coarse lag from the correlation of log-spectrograms of that channel and of
    ``stimuli/sessions/{subject}.wav`` (the first ``template_s`` of the scheduled part;
    robust to the drift within it), then each reference glide is found to the sample by
    cross-correlating its waveform near its predicted place (a glide counts as found when
    the normalised correlation reaches ``min_waveform_correlation``: a loopback is the
    glide itself, a voice imitating it is not), and ``offset_s, drift_ppm`` are the
    least-squares line through the found glides' times (at least half must be found).
``voice``
    no loopback: the lag that best fits the voiced stretches of the analysed channel
    (frame levels of a high-passed copy, read in blocks, judged against the loud frames
    and the recording's noise floor: :mod:`~modallock.analysis.conditioning`) to
    the scheduled glide windows (each starting ``voice_lag_s`` after its onset), then each
    trial's voice onset near its predicted place; the offset is the median of the
    per-trial lags and the drift their Theil-Sen slope when the schedule spans at least
    ``voice_min_span_s`` (over a shorter span reaction times of tens of ms swamp any
    clock drift: the drift is then 0).

``confidence`` is ``1 - second / best`` of the coarse correlation's peaks (the second
at least ``exclusion_s`` from the best): a schedule repeats itself trial after trial,
so a lag one trial off scores almost as well when the data are poor. Below
``min_confidence``, or when the glides' residuals from the line exceed
``max_residual_s``, the estimate is ambiguous and the subject stops with a message.
"""

from __future__ import annotations

from fractions import Fraction
from pathlib import Path

import numpy as np
import pandas as pd
import soundfile as sf
from scipy import signal, stats

from ..stimuli.sounds import GlideSpec
from .conditioning import (
    MAINS_HZ,
    frame_levels,
    highpass_sos,
    mains_magnitudes,
    noise_floor_db,
    remove_hum,
    voice_threshold_db,
)
from .layout import RecordingError, session_folders
from .recordings import BLOCK_FRAMES, SESSION_FILE, TRIALS_FILE, Recording, _wav_info, read_trials

ESTIMATE_COLUMNS = ("subject", "file", "offset_s", "drift_ppm", "confidence", "method")
TRIAL_COLUMNS = ("session", "trial", "vowel", "direction", "speed", "glide_onset_s", "scheduled_onset_s", "file")


#: Spectrogram frames computed at once (the STFT of a long stretch is complex128 over every bin).
STFT_CHUNK_FRAMES = 512
#: Feature rows transformed at once in :func:`lag_scores`.
LAG_CHUNK_ROWS = 32


def channel_span(fh: sf.SoundFile, channel: int, start: int, stop: int) -> np.ndarray:
    """Samples ``start:stop`` (clipped to the file) of one channel of an open file (float64):
    only that stretch is read (:meth:`~modallock.analysis.recordings.Recording.read_span`)."""
    rec = Recording(subject="", folder=Path(fh.name).parent, trials=pd.DataFrame(), channel=int(channel))
    return rec.read_span(fh, start, stop)


def resampled_span(fh: sf.SoundFile, fs_out: int, start: int, stop: int) -> np.ndarray:
    """Samples ``start:stop`` at ``fs_out`` of channel 0 of an open file, resampled from its rate.

    Only the stretch and a margin of the resampling filter's half-length either side are read;
    the stretch starts on a sample where the input and output grids meet, so the samples are
    those of resampling the whole file (``scipy.signal.resample_poly``, zero-padded at the
    file's ends) and memory does not grow with the file's length.
    """
    fs_in = int(fh.samplerate)
    start, stop = max(0, int(start)), int(stop)
    if fs_in == int(fs_out):
        return channel_span(fh, 0, start, stop)
    ratio = Fraction(int(fs_out), fs_in).limit_denominator(10000)
    up, down = ratio.numerator, ratio.denominator
    # resample_poly's filter reaches 10 * max(up, down) upsampled samples either side
    margin = int(np.ceil(10 * max(up, down) / up / down)) + 1
    b0 = max(0, start // up - margin)
    b1 = stop // up + 1 + margin
    x = channel_span(fh, 0, b0 * down, b1 * down)
    y = signal.resample_poly(x, up, down)
    return y[start - b0 * up : stop - b0 * up]


def log_spectrogram(x: np.ndarray, fs: int, hop_s: float, max_hz: float) -> np.ndarray:
    """Standardised log-magnitude spectrogram (bins up to ``max_hz``) x frames at ``hop_s``.

    Computed :data:`STFT_CHUNK_FRAMES` frames at a time (the same frames as one STFT of the
    whole stretch), keeping only the bins up to ``max_hz``.
    """
    hop = max(1, int(round(hop_s * fs)))
    nper = 4 * hop
    scale = 10.0 / (np.std(x) + 1e-12)
    n_frames = (x.size - nper) // hop + 1 if x.size >= nper else 0
    keep = np.fft.rfftfreq(nper, 1.0 / fs) <= max_hz
    mag = np.empty((int(keep.sum()), n_frames))
    for f0 in range(0, n_frames, STFT_CHUNK_FRAMES):
        f1 = min(n_frames, f0 + STFT_CHUNK_FRAMES)
        _, _, z = signal.stft(
            x[f0 * hop : (f1 - 1) * hop + nper], fs, nperseg=nper, noverlap=nper - hop, boundary=None, padded=False
        )
        mag[:, f0:f1] = np.log1p(np.abs(z[keep]) * scale)
    mag -= mag.mean(axis=1, keepdims=True)
    return mag


def lag_scores(ref: np.ndarray, rec: np.ndarray) -> np.ndarray:
    """Correlation of ``rec`` with ``ref`` at every lag ``k`` (``ref`` frame 0 at ``rec`` frame ``k``),
    ``k`` from ``-(len(ref) - 1)`` to ``len(rec) - 1``, summed over rows (features)."""
    ref = np.atleast_2d(ref)
    rec = np.atleast_2d(rec)
    n = ref.shape[1] + rec.shape[1] - 1
    nfft = 1 << (n - 1).bit_length()
    # a few rows at a time: the transforms of every row at once would cost 16 bytes per row and lag
    spec = np.zeros(nfft // 2 + 1, dtype=complex)
    for r0 in range(0, ref.shape[0], LAG_CHUNK_ROWS):
        spec += np.sum(
            np.fft.rfft(rec[r0 : r0 + LAG_CHUNK_ROWS], nfft, axis=1)
            * np.conj(np.fft.rfft(ref[r0 : r0 + LAG_CHUNK_ROWS], nfft, axis=1)),
            axis=0,
        )
    full = np.fft.irfft(spec, nfft)
    # lags 0..len(rec)-1 then the negative ones
    return np.concatenate([full[nfft - (ref.shape[1] - 1) :], full[: rec.shape[1]]])


def best_lag(scores: np.ndarray, lags: np.ndarray, exclusion: int) -> tuple[int, float]:
    """Lag of the best score and ``1 - second / best`` (second peak at least ``exclusion`` away)."""
    i = int(np.argmax(scores))
    best = float(scores[i])
    far = np.abs(lags - lags[i]) >= exclusion
    second = float(np.max(scores[far])) if far.any() else 0.0
    confidence = 1.0 - max(second, 0.0) / best if best > 0 else 0.0
    return int(lags[i]), confidence


def _coarse(
    ref_feat: np.ndarray, rec_feat: np.ndarray, ref_start: int, hop_s: float, max_offset_s: float, exclusion_s: float
) -> tuple[float, float]:
    """Coarse offset (s; recording time of scheduled time 0) from two feature arrays."""
    scores = lag_scores(ref_feat, rec_feat)
    lags = np.arange(-(ref_feat.shape[-1] - 1), rec_feat.shape[-1])
    offsets = (lags - ref_start) * hop_s
    keep = np.abs(offsets) <= max_offset_s
    if not keep.any():
        return np.nan, 0.0
    lag, confidence = best_lag(scores[keep], lags[keep], int(round(exclusion_s / hop_s)))
    return (lag - ref_start) * hop_s, confidence


def _fit_line(t_sched: np.ndarray, t_rec: np.ndarray) -> tuple[float, float, float]:
    """Least-squares ``t_rec = offset + scale * t_sched``; returns offset, drift (ppm), max |residual| (s)."""
    if len(t_sched) < 2 or np.ptp(t_sched) == 0:
        offset = float(np.median(t_rec - t_sched))
        return offset, 0.0, float(np.max(np.abs(t_rec - t_sched - offset))) if len(t_rec) else 0.0
    scale, offset = np.polyfit(t_sched, t_rec, 1)
    resid = t_rec - (offset + scale * t_sched)
    return float(offset), float((scale - 1.0) * 1e6), float(np.max(np.abs(resid)))


def loopback_estimate(
    loop: sf.SoundFile, channel: int, playback: sf.SoundFile, trials: pd.DataFrame, stimuli_cfg: dict, align_cfg: dict
) -> tuple[float, float, float, float]:
    """Offset (s), drift (ppm), confidence and max residual (s) from a loopback channel.

    Only stretches are read, so memory does not grow with the recording's length
    (``perf/alignment_memory.py``): for the coarse lag the playback's template and the
    recording around it as far as ``max_offset_s`` either side, then each glide of the
    playback and the stretch of the loopback where it is looked for.

    Parameters
    ----------
    loop : soundfile.SoundFile
        The recording, open.
    channel : int
        Its loopback channel (``recordings.sync_channel``, 0-based).
    playback : soundfile.SoundFile
        ``stimuli/sessions/{subject}.wav``, open (resampled to the recording's rate as read).
    trials : pandas.DataFrame
        ``trial, direction, speed, glide_onset_s`` (s of playback time).
    stimuli_cfg, align_cfg : dict
        ``config['stimuli']``, ``config['recordings']['alignment']``.
    """
    fs = int(loop.samplerate)
    hop = float(align_cfg["hop_s"])
    max_hz = float(align_cfg["max_hz"])
    max_offset = float(align_cfg["max_offset_s"])
    onsets = trials["glide_onset_s"].to_numpy(float)
    totals = np.array(
        [GlideSpec.from_config(stimuli_cfg, d, s).total_s for d, s in zip(trials["direction"], trials["speed"])]
    )
    first = max(0.0, onsets.min() - float(align_cfg["template_lead_s"]))
    last = min(playback.frames / playback.samplerate, first + float(align_cfg["template_s"]))
    ref = resampled_span(playback, fs, int(first * fs), int(last * fs))
    ref_feat = log_spectrogram(ref, fs, hop, max_hz)
    # the template lies within max_offset_s of its scheduled place: only that stretch of the
    # recording is read, from a whole spectrogram frame k0 on
    hop_n = max(1, int(round(hop * fs)))
    k0 = max(0, int(np.floor((first - max_offset) / hop)) - 1)
    stop = int(np.ceil((last + max_offset) * fs)) + 5 * hop_n
    rec_feat = log_spectrogram(channel_span(loop, channel, k0 * hop_n, stop), fs, hop, max_hz)
    coarse, confidence = _coarse(
        ref_feat, rec_feat, int(round(first / hop)) - k0, hop, max_offset, float(align_cfg["exclusion_s"])
    )
    if not np.isfinite(coarse):
        return np.nan, np.nan, 0.0, np.inf
    search = float(align_cfg["search_s"])
    # a coarse drift guess as the glides are found in order keeps the search window small
    offset, scale = coarse, 1.0
    found_s, found_r = [], []
    for onset, total in sorted(zip(onsets, totals)):
        glide = resampled_span(playback, fs, int(round(onset * fs)), int(round((onset + total) * fs)))
        centre = offset + scale * onset
        r0 = int(round((centre - search) * fs))
        r1 = r0 + len(glide) + int(round(2 * search * fs))
        if r0 < 0 or r1 > loop.frames or not len(glide):
            continue
        seg = channel_span(loop, channel, r0, r1)
        c = signal.correlate(seg, glide, mode="valid", method="fft")
        k = int(np.argmax(c))
        # a loopback is the glide itself (normalised correlation near 1); a voice imitating it is not
        norm = np.sqrt(np.sum(glide**2) * np.sum(seg[k : k + len(glide)] ** 2))
        if norm <= 0 or c[k] / norm < float(align_cfg["min_waveform_correlation"]):
            continue
        frac = 0.0
        if 0 < k < len(c) - 1:
            den = c[k - 1] - 2 * c[k] + c[k + 1]
            frac = 0.5 * (c[k - 1] - c[k + 1]) / den if den != 0 else 0.0
        # the best match of a glide stretched by the drift lines up its middle: fit the middles
        found_s.append(onset + 0.5 * len(glide) / fs)
        found_r.append((r0 + k + frac) / fs + 0.5 * len(glide) / fs)
        if len(found_s) >= 2:
            offset, drift, _ = _fit_line(np.array(found_s), np.array(found_r))
            scale = 1.0 + drift * 1e-6
    if len(found_s) < max(2, int(np.ceil(0.5 * len(onsets)))):
        return coarse, 0.0, 0.0, np.inf
    offset, drift, resid = _fit_line(np.array(found_s), np.array(found_r))
    return offset, drift, confidence, resid


def voice_levels(path: str | Path, channel: int, hop_s: float, voicing_cfg: dict) -> np.ndarray:
    """Frame levels (dB re full scale) at ``hop_s`` of one channel of a whole recording, high-passed.

    The file is read in blocks of :data:`~modallock.analysis.recordings.BLOCK_FRAMES` frames
    (float32), each block's mains hum subtracted
    (:func:`~modallock.analysis.conditioning.remove_hum`), high-passed as it streams (causal
    Butterworth, its state carried from block to block: a frame's power does not depend on
    the filter's phase), and only the frame levels are kept: memory is a few MB whatever the
    recording's length (``perf/alignment_memory.py``).
    """
    with sf.SoundFile(str(path)) as fh:
        fs = int(fh.samplerate)
        n = max(1, int(round(hop_s * fs)))
        sos = highpass_sos(fs, voicing_cfg)
        zi = None
        carry = np.zeros(0)
        out = []
        for block in fh.blocks(blocksize=BLOCK_FRAMES, dtype="float32", always_2d=True):
            x = block[:, channel].astype(np.float64)
            if x.size > 1:
                # the hum's harmonics under the voice's range pass the high-pass: subtract them, block by
                # block (the hum is stationary over a block of seconds)
                x = x.mean() + remove_hum(
                    x - x.mean(), fs, MAINS_HZ[int(np.argmax(mains_magnitudes(x, fs)))], voicing_cfg
                )
            if zi is None:
                # start the filter in the steady state of the first sample: a DC offset rings otherwise
                zi = signal.sosfilt_zi(sos) * x[0]
            y, zi = signal.sosfilt(sos, x, zi=zi)
            y = np.concatenate([carry, y])
            k = y.size // n
            out.append(frame_levels(y[: k * n], fs, n / fs))
            carry = y[k * n :]
    return np.concatenate(out) if out else np.empty(0)


def voice_estimate(
    levels: np.ndarray, hop_s: float, trials: pd.DataFrame, stimuli_cfg: dict, align_cfg: dict, voicing_cfg: dict
) -> tuple[float, float, float, float]:
    """Offset (s), drift (ppm), confidence and max residual (s) from the voice itself.

    Parameters
    ----------
    levels : numpy.ndarray
        Frame levels of the analysed channel at ``hop_s`` (:func:`voice_levels`).
    hop_s : float
    trials : pandas.DataFrame
        ``trial, direction, speed, glide_onset_s`` (s of playback time).
    stimuli_cfg, align_cfg, voicing_cfg : dict
        ``config['stimuli']``, ``config['recordings']['alignment']``, ``config['analysis']['voicing']``.
    """
    hop = float(hop_s)
    if levels.size == 0:
        return np.nan, np.nan, 0.0, np.inf
    # voice: near the loud frames and clear of the recording's own noise floor
    threshold = voice_threshold_db(
        float(np.percentile(levels, 99)),
        noise_floor_db(levels, voicing_cfg),
        float(align_cfg["voice_level_db"]),
        voicing_cfg,
    )
    voiced = (levels >= threshold).astype(float)
    onsets = trials["glide_onset_s"].to_numpy(float)
    totals = np.array(
        [GlideSpec.from_config(stimuli_cfg, d, s).total_s for d, s in zip(trials["direction"], trials["speed"])]
    )
    lag = float(align_cfg["voice_lag_s"])
    span = int(np.ceil((onsets.max() + totals.max()) / hop)) + 1
    template = np.zeros(span)
    for onset, total in zip(onsets, totals):
        template[int(round((onset + lag) / hop)) : int(round((onset + total) / hop))] = 1.0
    coarse, confidence = _coarse(
        template - template.mean(),
        voiced - voiced.mean(),
        0,
        hop,
        float(align_cfg["max_offset_s"]),
        float(align_cfg["exclusion_s"]),
    )
    if not np.isfinite(coarse):
        return np.nan, np.nan, 0.0, np.inf
    search = float(align_cfg["voice_search_s"])
    t_s, t_r = [], []
    for onset in onsets:
        centre = coarse + onset + lag
        i0, i1 = int(round((centre - search) / hop)), int(round((centre + search) / hop))
        if i0 < 0 or i1 > len(voiced):
            continue
        hits = np.flatnonzero(voiced[i0:i1])
        if hits.size:
            t_s.append(onset)
            t_r.append((i0 + hits[0]) * hop - lag)
    if len(t_s) < max(2, int(np.ceil(0.5 * len(onsets)))):
        return coarse, 0.0, 0.0, np.inf
    t_s, t_r = np.array(t_s), np.array(t_r)
    if np.ptp(t_s) >= float(align_cfg["voice_min_span_s"]):
        slope, intercept, _, _ = stats.theilslopes(t_r, t_s)
        offset, drift = float(intercept), float((slope - 1.0) * 1e6)
    else:
        offset, drift = float(np.median(t_r - t_s)), 0.0
    resid = t_r - (offset + (1 + drift * 1e-6) * t_s)
    # reaction times scatter: the residual that matters is that of the typical trial
    return offset, drift, confidence, float(np.median(np.abs(resid - np.median(resid))))


def align_subject(
    subject: str, folder, playback_wav, recordings_cfg: dict, stimuli_cfg: dict, analysis_cfg: dict
) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Estimate the alignment of each of a subject's session recordings.

    Parameters
    ----------
    subject : str
    folder : path
        ``recordings/{subject}`` (session.wav layout, one folder or ``ses-*`` folders).
    playback_wav : path or None
        ``stimuli/sessions/{subject}.wav``; needed with ``recordings.sync_channel``.
    recordings_cfg, stimuli_cfg, analysis_cfg : dict
        ``config['recordings']``, ``config['stimuli']``, ``config['analysis']``.

    Returns
    -------
    estimates : pandas.DataFrame
        :data:`ESTIMATE_COLUMNS`, one row per recording file.
    trials : pandas.DataFrame
        :data:`TRIAL_COLUMNS`: the shifted schedule (``glide_onset_s`` in the recording).

    Raises
    ------
    RecordingError
        A ``file`` column (alignment needs one session.wav per session), a missing
        playback, or an ambiguous estimate (naming the file, the confidence and the fix).
    """
    align_cfg = recordings_cfg["alignment"]
    sync = recordings_cfg["sync_channel"]
    channel = int(recordings_cfg["channel"])
    if sync is not None and (playback_wav is None or not Path(playback_wav).is_file()):
        raise RecordingError(
            f"{subject}: recordings.sync_channel is set but the playback stimuli/sessions/{subject}.wav is not "
            f"there; list {subject} in the subjects sheet (a real subject) so that its playback is made, or set "
            f"recordings.sync_channel: null to align on the voice"
        )
    estimates, shifted = [], []
    for session, ses in session_folders(folder):
        trials = read_trials(ses / TRIALS_FILE)
        if "file" in trials:
            raise RecordingError(
                f"{ses / TRIALS_FILE}: alignment (recordings.align: true) needs one {SESSION_FILE} per session "
                f"with onsets from the session schedule; a 'file' column names per-trial files whose onsets are "
                f"already local: set recordings.align: false"
            )
        wav = ses / SESSION_FILE
        _wav_info(wav, {**recordings_cfg, "channel": max(channel, sync if sync is not None else 0)})
        if sync is not None:
            with sf.SoundFile(str(wav)) as loop, sf.SoundFile(str(playback_wav)) as play:
                offset, drift, confidence, resid = loopback_estimate(
                    loop, int(sync), play, trials, stimuli_cfg, align_cfg
                )
            method, limit = "loopback", float(align_cfg["max_residual_s"])
        else:
            hop = float(align_cfg["hop_s"])
            levels = voice_levels(wav, channel, hop, analysis_cfg["voicing"])
            offset, drift, confidence, resid = voice_estimate(
                levels, hop, trials, stimuli_cfg, align_cfg, analysis_cfg["voicing"]
            )
            method, limit = "voice", float(align_cfg["voice_max_residual_s"])
        if not np.isfinite(offset) or confidence < float(align_cfg["min_confidence"]) or resid > limit:
            raise RecordingError(
                f"{wav}: the {method} alignment is ambiguous (confidence {confidence:.2f}, minimum "
                f"{float(align_cfg['min_confidence']):.2f}; glides off the fitted line by up to {resid:.3f} s, "
                f"limit {limit:.3f} s; best offset {offset:.3f} s). "
                + (
                    "Check that recordings.sync_channel is the loopback of the playback and that trials.csv is "
                    "the session schedule; "
                    if sync is not None
                    else "The voice alone does not pin the offset down (few or irregular glides); record a loopback "
                    "channel (recordings.sync_channel), or "
                )
                + "correct glide_onset_s by hand and set recordings.align: false"
            )
        estimates.append(
            {
                "subject": subject,
                "file": str(wav),
                "offset_s": offset,
                "drift_ppm": drift,
                "confidence": confidence,
                "method": method,
            }
        )
        out = trials.copy()
        out.insert(0, "session", session)
        out["scheduled_onset_s"] = out["glide_onset_s"]
        out["glide_onset_s"] = offset + (1 + drift * 1e-6) * out["scheduled_onset_s"]
        out["file"] = str(wav)
        shifted.append(out)
    return (
        pd.DataFrame(estimates, columns=list(ESTIMATE_COLUMNS)),
        pd.concat(shifted, ignore_index=True)[list(TRIAL_COLUMNS)],
    )


def read_aligned_onsets(path) -> dict:
    """Trial -> aligned glide onset (s in its file) from ``results/alignment/{subject}_trials.csv``."""
    table = pd.read_csv(path)
    return dict(zip(table["trial"].astype(int), table["glide_onset_s"].astype(float)))
