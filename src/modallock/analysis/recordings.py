"""Discovering subjects' recordings and validating them before any analysis.

The recordings contract (README, "Recordings"): a folder per subject holding
``trials.csv`` (``trial, vowel, direction, speed, glide_onset_s`` and optionally
``file``) and either ``session.wav`` or, with a ``file`` column, one WAV per trial
(paths relative to the folder; ``glide_onset_s`` then counts in that file). Real
subjects live under ``recordings/`` (``config['recordings']['dir']``), the virtual
subjects of the synthetic cohort under ``results/synthetic/recordings/``.

Every problem is a :class:`RecordingError` whose message names the file (and row) and
says how to fix it. Nothing here writes anything.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd
import soundfile as sf

from ..design import LEVELS
from ..sheets import check_columns
from ..stimuli.sounds import GlideSpec
from .layout import (  # noqa: F401 (re-exported: the contract's names live in one place)
    RESERVED_IDS,
    SESSION_FILE,
    TRIALS_FILE,
    RecordingError,
    discover_subjects,
    inside,
    merge_subjects,
    session_folders,
)

REQUIRED_COLUMNS = ("trial", "vowel", "direction", "speed", "glide_onset_s")
OPTIONAL_COLUMNS = ("file",)
#: What libsndfile may report for an accepted recording: WAV-family containers (and FLAC)
#: holding linear PCM of at least 16 bits or floating-point samples.
ACCEPTED_FORMATS = ("WAV", "WAVEX", "RF64", "W64", "FLAC")
ACCEPTED_SUBTYPES = ("PCM_16", "PCM_24", "PCM_32", "FLOAT", "DOUBLE")
#: Samples per block when a whole file is scanned (non-finite samples, alignment).
BLOCK_FRAMES = 1 << 18


@dataclass
class Recording:
    """A validated recording of one subject (one or several sessions).

    Attributes
    ----------
    subject : str
    folder : Path
    trials : pandas.DataFrame
        ``session, trial, vowel, direction, speed, glide_onset_s, file`` (``session`` =
        ``''`` or the ``ses-*`` folder; ``file`` = path of the WAV holding the trial),
        plus ``window_start_s, window_end_s`` (s in that file) and ``total_s`` (the
        reference glide's length).
    sample_rate_hz : dict
        WAV path -> sample rate.
    n_frames : dict
        WAV path -> number of samples.
    """

    subject: str
    folder: Path
    trials: pd.DataFrame
    sample_rate_hz: dict = field(default_factory=dict)
    n_frames: dict = field(default_factory=dict)
    channel: int = 0

    def read_audio(self, path: str | Path) -> tuple[np.ndarray, int]:
        """The analysed channel of one whole WAV (float64, full scale 1) and its sample rate."""
        with sf.SoundFile(str(path)) as fh:
            return self.read_span(fh, 0, fh.frames), int(fh.samplerate)

    def read_span(self, fh: sf.SoundFile, start: int, stop: int) -> np.ndarray:
        """Samples ``start:stop`` of the analysed channel of an open file (float64).

        Only that stretch of that channel is kept in memory: a long multichannel session
        costs what its glide windows cost, not its full size.
        """
        start = max(0, int(start))
        stop = min(fh.frames, int(stop))
        if stop <= start:
            return np.zeros(0)
        fh.seek(start)
        out = np.empty(stop - start)
        pos = 0
        while pos < out.size:
            block = fh.read(min(BLOCK_FRAMES, out.size - pos), dtype="float64", always_2d=True)
            if not len(block):
                break
            out[pos : pos + len(block)] = block[:, self.channel]
            pos += len(block)
        return out[:pos]


def channel_levels_dbfs(rec: Recording, wav: str | Path) -> np.ndarray:
    """RMS level (dB re full scale, DC removed) of every channel of ``wav`` over the glide windows it holds."""
    rows = rec.trials[rec.trials["file"] == str(wav)]
    with sf.SoundFile(str(wav)) as fh:
        fs = fh.samplerate
        power, n = np.zeros(fh.channels), 0
        for row in rows.itertuples(index=False):
            fh.seek(int(round(row.window_start_s * fs)))
            block = fh.read(
                int(round((row.window_end_s - row.window_start_s) * fs)), dtype="float32", always_2d=True
            ).astype(np.float64)
            block -= block.mean(axis=0) if len(block) else 0.0
            power += np.sum(block * block, axis=0)
            n += len(block)
    power = power / max(n, 1)
    return 10 * np.log10(np.maximum(power, 1e-20))


def check_voiced_channel(rec: Recording, judged: pd.Series, margin_db: float) -> None:
    """Stop when the analysed channel holds no voice but another channel of the same file does.

    Parameters
    ----------
    rec : Recording
    judged : pandas.Series
        Per trial (index ``trial``): enough voicing to judge the trial.
    margin_db : float
        How much louder (dB) another channel must be to be named as the voice's.

    Raises
    ------
    RecordingError
        ``the voice is on channel k: set channel k for this subject``.
    """
    for wav, rows in rec.trials.groupby("file", sort=False):
        if judged.reindex(rows["trial"]).fillna(False).any():
            continue
        with sf.SoundFile(str(wav)) as fh:
            if fh.channels < 2:
                continue
        levels = channel_levels_dbfs(rec, wav)
        best = int(np.argmax(levels))
        if best != rec.channel and levels[best] >= levels[rec.channel] + float(margin_db):
            raise RecordingError(
                f"{wav}: the analysed channel {rec.channel} holds no voice in any glide window "
                f"({levels[rec.channel]:.1f} dBFS) while channel {best} holds {levels[best]:.1f} dBFS: the voice is on "
                f"channel {best}: set channel {best} for this subject ({rec.subject}) in config/subjects.tsv, "
                f"column channel (add a row for {rec.subject} if it has none)"
            )


def read_trials(path: str | Path) -> pd.DataFrame:
    """Read and check a ``trials.csv`` (columns, labels, trial numbers, onsets).

    Raises
    ------
    RecordingError
        Naming the file, the row and the fix.
    """
    path = Path(path)
    try:
        raw = pd.read_csv(path, dtype=str, keep_default_na=False, skipinitialspace=True)
    except pd.errors.EmptyDataError:
        raise RecordingError(
            f"{path} is empty; it needs a header '{','.join(REQUIRED_COLUMNS)}' and one row per trial"
        ) from None
    except (pd.errors.ParserError, UnicodeDecodeError) as exc:
        raise RecordingError(f"{path} is not a readable CSV ({exc}); write it comma-separated, UTF-8") from None
    raw.columns = [str(c).strip() for c in raw.columns]
    check_columns(
        path,
        list(raw.columns),
        REQUIRED_COLUMNS,
        OPTIONAL_COLUMNS,
        f"{','.join(REQUIRED_COLUMNS)}[,file]",
        "comma",
        error=RecordingError,
    )
    if raw.empty:
        raise RecordingError(f"{path}: no trials listed; add one row per recorded trial")
    for col in raw.columns:
        raw[col] = raw[col].str.strip()
    rows = []
    seen: dict[int, int] = {}
    for i, rec in enumerate(raw.to_dict("records"), start=1):
        where = f"{path}, row {i} (line {i + 1})"
        if not re.fullmatch(r"\d+", rec["trial"]):
            raise RecordingError(f"{where}: trial must be a whole number >= 0, got {rec['trial']!r}")
        trial = int(rec["trial"])
        if trial in seen:
            raise RecordingError(
                f"{where}: duplicate trial number {trial} (also in row {seen[trial]}); number every trial once"
            )
        seen[trial] = i
        for factor in ("vowel", "direction", "speed"):
            if rec[factor] not in LEVELS[factor]:
                raise RecordingError(
                    f"{where}: unknown {factor} {rec[factor]!r}; use one of {', '.join(LEVELS[factor])}"
                )
        try:
            onset = float(rec["glide_onset_s"])
        except ValueError:
            onset = float("nan")
        if not np.isfinite(onset) or onset < 0:
            raise RecordingError(
                f"{where}: glide_onset_s must be a number of seconds >= 0, got {rec['glide_onset_s']!r}"
            )
        row = {
            "trial": trial,
            "vowel": rec["vowel"],
            "direction": rec["direction"],
            "speed": rec["speed"],
            "glide_onset_s": onset,
        }
        if "file" in rec:
            if not rec["file"]:
                raise RecordingError(f"{where}: empty 'file'; name the trial's WAV or drop the column")
            row["file"] = rec["file"]
        rows.append(row)
    return pd.DataFrame(rows)


def _check_finite(path: Path, channel: int) -> None:
    """Refuse NaN or infinite samples (only floating-point files can hold them)."""
    with sf.SoundFile(str(path)) as fh:
        fs = fh.samplerate
        pos = 0
        for block in fh.blocks(blocksize=BLOCK_FRAMES, dtype="float32", always_2d=True):
            bad = ~np.isfinite(block)
            if bad.any():
                rows, cols = np.nonzero(bad)
                n = int(bad.sum())
                raise RecordingError(
                    f"{path}: {n}{'+' if n == BLOCK_FRAMES else ''} sample(s) are not numbers (NaN or "
                    f"infinite), the first at {(pos + rows[0]) / fs:.3f} s (channel {cols[0]}); the export is "
                    f"damaged: re-export the recording (16/24-bit PCM avoids this)"
                )
            pos += len(block)


def _wav_info(path: Path, recordings_cfg: dict) -> tuple[int, int]:
    if not path.is_file():
        raise RecordingError(f"{path} does not exist; put the recording there (see docs/recordings.md)")
    try:
        info = sf.info(str(path))
    except Exception as exc:  # soundfile raises LibsndfileError / RuntimeError
        raise RecordingError(
            f"{path} cannot be read as audio ({exc}); re-export it as a WAV file (PCM or float)"
        ) from None
    if info.format not in ACCEPTED_FORMATS:
        raise RecordingError(
            f"{path} is {info.format_info} audio, not a WAV file (libsndfile reads its content, whatever "
            f"the name); lossy formats change the pitch detail the analysis measures: export the original "
            f"recording as WAV, 16/24-bit PCM or float"
        )
    if info.subtype not in ACCEPTED_SUBTYPES:
        raise RecordingError(
            f"{path} holds {info.subtype_info} samples; below 16-bit PCM (or compressed) the quantisation "
            f"noise changes the measured f0: export the recording as 16/24-bit PCM or float WAV"
        )
    if info.frames == 0:
        raise RecordingError(f"{path} holds no audio samples; re-export the recording")
    if info.samplerate < int(recordings_cfg["min_sample_rate_hz"]):
        raise RecordingError(
            f"{path}: sample rate {info.samplerate} Hz is below the minimum "
            f"{recordings_cfg['min_sample_rate_hz']} Hz (recordings.min_sample_rate_hz); record or export "
            f"at a higher rate"
        )
    channel = int(recordings_cfg["channel"])
    if channel >= info.channels:
        raise RecordingError(
            f"{path} has {info.channels} channel(s) but recordings.channel = {channel} (0-based; or the "
            f"subject's channel in config/subjects.tsv) is analysed; set the subject's channel (column "
            f"channel) or recordings.channel in config/config.yaml to 0..{info.channels - 1}"
        )
    # read the end of the file: a truncated file fails here, not in the middle of the analysis
    try:
        with sf.SoundFile(str(path)) as fh:
            fh.seek(max(0, info.frames - 16))
            fh.read(16)
    except Exception as exc:
        raise RecordingError(f"{path} is damaged ({exc}); re-export the recording") from None
    if info.subtype in ("FLOAT", "DOUBLE"):
        _check_finite(path, channel)
    return int(info.samplerate), int(info.frames)


def _session_trials(folder: Path, session: str) -> pd.DataFrame:
    """One session's trials.csv with ``file`` resolved inside the session folder."""
    trials_path = folder / TRIALS_FILE
    trials = read_trials(trials_path)
    if "file" in trials:
        paths = []
        for i, name in enumerate(trials["file"], start=1):
            path = inside(folder, name)
            if path is None:
                raise RecordingError(
                    f"{trials_path}, row {i} (line {i + 1}): file {name!r} is not inside {folder}; name the "
                    f"WAV by its path relative to the folder of trials.csv (copy it into the folder: the "
                    f"workflow then sees when it changes)"
                )
            paths.append(str(path))
        trials["file"] = paths
    else:
        trials["file"] = str(folder / SESSION_FILE)
    trials.insert(0, "session", session)
    trials["schedule"] = str(trials_path)
    trials["row"] = np.arange(1, len(trials) + 1)
    return trials


def check_schedule(trials: pd.DataFrame) -> None:
    """Refuse onsets that do not increase with the trial number, and overlapping glides, per file.

    Parameters
    ----------
    trials : pandas.DataFrame
        ``trial, file, glide_onset_s, total_s, schedule, row``.

    Raises
    ------
    RecordingError
        Naming the file and both rows: the same audio would be counted twice, or two
        trials' rows were swapped.
    """
    for _, rows in trials.groupby("file", sort=False):
        prev = None
        for row in rows.sort_values("trial", kind="stable").itertuples(index=False):
            if prev is not None:
                where = f"{row.schedule}, row {row.row} (trial {row.trial}) and row {prev.row} (trial {prev.trial})"
                if row.glide_onset_s <= prev.glide_onset_s:
                    raise RecordingError(
                        f"{where}: glide_onset_s {row.glide_onset_s:.3f} s is not after {prev.glide_onset_s:.3f} s "
                        f"in {row.file}; onsets must increase with the trial number (a duplicated onset counts "
                        f"the same audio twice, swapped onsets put a glide in the wrong condition): correct "
                        f"the onsets from the session schedule stimuli/sessions/<subject>.csv"
                    )
                if row.glide_onset_s < prev.glide_onset_s + prev.total_s:
                    raise RecordingError(
                        f"{where}: the glide {row.glide_onset_s:.3f}-{row.glide_onset_s + row.total_s:.3f} s "
                        f"overlaps the previous one ({prev.glide_onset_s:.3f}-"
                        f"{prev.glide_onset_s + prev.total_s:.3f} s) in {row.file}; correct glide_onset_s"
                    )
            prev = row


def load_recording(
    subject: str,
    folder: str | Path,
    recordings_cfg: dict,
    stimuli_cfg: dict,
    window_cfg: dict,
    aligned_onsets: dict | None = None,
) -> Recording:
    """Validate a subject's folder and compute each trial's glide window.

    Parameters
    ----------
    subject : str
    folder : path
        ``recordings/{subject}`` or ``results/synthetic/recordings/{subject}``; either a
        recording folder or one ``ses-*`` folder per session.
    recordings_cfg : dict
        ``config['recordings']`` (``channel``, ``min_sample_rate_hz``).
    stimuli_cfg : dict
        ``config['stimuli']`` (the reference glides' timing).
    window_cfg : dict
        ``config['analysis']['window']`` (``margin_before_s``, ``margin_after_s``).
    aligned_onsets : dict, optional
        Trial -> glide onset (s in its file) estimated by the alignment
        (:mod:`modallock.analysis.alignment`); replaces trials.csv's ``glide_onset_s``.

    Returns
    -------
    Recording

    Raises
    ------
    RecordingError
        Unreadable, lossy, 8-bit or empty audio, NaN samples, low sample rate, missing
        channel, malformed trials.csv, a ``file`` outside the folder, a trial number used
        in two sessions, onsets out of order or overlapping, a glide window that runs
        past the end of its audio.
    """
    folder = Path(folder)
    parts = [_session_trials(ses, name) for name, ses in session_folders(folder)]
    trials = pd.concat(parts, ignore_index=True)
    dup = trials[trials.duplicated("trial", keep=False)]
    if len(dup):
        first = dup[dup["trial"] == dup["trial"].iloc[0]]
        a, b = first.iloc[0], first.iloc[1]
        raise RecordingError(
            f"trial {a.trial} is in {a.schedule} (row {a.row}) and in {b.schedule} (row {b.row}); number the "
            f"trials of a subject once across all sessions (as in the subject's trial list)"
        )
    if aligned_onsets is not None:
        trials["glide_onset_s"] = [float(aligned_onsets[t]) for t in trials["trial"]]
    rec = Recording(subject=subject, folder=folder, trials=trials, channel=int(recordings_cfg["channel"]))
    for wav in dict.fromkeys(trials["file"]):
        rec.sample_rate_hz[wav], rec.n_frames[wav] = _wav_info(Path(wav), recordings_cfg)
    before = float(window_cfg["margin_before_s"])
    after = float(window_cfg["margin_after_s"])
    total = [GlideSpec.from_config(stimuli_cfg, d, s).total_s for d, s in zip(trials["direction"], trials["speed"])]
    trials["total_s"] = total
    check_schedule(trials)
    starts, ends = [], []
    for row in trials.itertuples(index=False):
        length_s = rec.n_frames[row.file] / rec.sample_rate_hz[row.file]
        end = row.glide_onset_s + row.total_s
        if end > length_s + 1e-9:
            raise RecordingError(
                f"{row.schedule}, row {row.row} (trial {row.trial}): the glide window "
                f"{row.glide_onset_s:.3f}-{end:.3f} s runs past the end of {row.file} "
                f"({length_s:.3f} s); correct glide_onset_s or supply the complete recording"
            )
        starts.append(max(0.0, row.glide_onset_s - before))
        ends.append(min(length_s, end + after))
    trials["window_start_s"] = starts
    trials["window_end_s"] = ends
    rec.trials = trials
    return rec
