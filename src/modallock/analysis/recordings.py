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
from ..sheets import SUBJECT_ID, check_columns
from ..stimuli import GlideSpec

TRIALS_FILE = "trials.csv"
SESSION_FILE = "session.wav"
REQUIRED_COLUMNS = ("trial", "vowel", "direction", "speed", "glide_onset_s")
OPTIONAL_COLUMNS = ("file",)
#: Ids that name aggregate files or rows (results/glides/all.csv, summary rows).
RESERVED_IDS = ("all", "summary", "qualified", "diagnostics")


class RecordingError(ValueError):
    """A recording or its trials.csv breaks the recordings contract (message: file and fix)."""


def discover_subjects(recordings_dir: str | Path) -> list[str]:
    """Subject ids = the folders of ``recordings_dir`` that hold a ``trials.csv``.

    Parameters
    ----------
    recordings_dir : path
        ``config['recordings']['dir']``; a missing folder means no real subjects.

    Returns
    -------
    list of str
        Sorted folder names.

    Raises
    ------
    RecordingError
        A folder name that cannot be a subject id.
    """
    root = Path(recordings_dir)
    if not root.is_dir():
        return []
    subjects = []
    for trials in sorted(root.glob(f"*/{TRIALS_FILE}")):
        name = trials.parent.name
        if not SUBJECT_ID.match(name):
            raise RecordingError(
                f"{trials.parent}: folder name {name!r} is not a valid subject id; rename the folder "
                f"using letters, digits, '_' and '-' only (it names the result files)"
            )
        if name.lower() in RESERVED_IDS:
            raise RecordingError(
                f"{trials.parent}: {name!r} cannot be a subject id (it names aggregate results: "
                f"{', '.join(RESERVED_IDS)}); rename the folder"
            )
        subjects.append(name)
    return subjects


def merge_subjects(real: list[str], synthetic: list[str], recordings_dir: str | Path,
                   synthetic_dir: str | Path) -> list[str]:
    """Real + synthetic subject ids; an id in both is an error naming both folders."""
    both = sorted(set(real) & set(synthetic))
    if both:
        clashes = "; ".join(f"{Path(recordings_dir, s)} and {Path(synthetic_dir, s)}" for s in both)
        raise RecordingError(
            f"subject id(s) {', '.join(both)} exist both as real recordings and in the synthetic "
            f"cohort ({clashes}); rename the folder under {recordings_dir} or remove the virtual "
            f"subject from the subjects sheet"
        )
    return sorted(real) + [s for s in synthetic if s not in real]


@dataclass
class Recording:
    """A validated recording of one subject.

    Attributes
    ----------
    subject : str
    folder : Path
    trials : pandas.DataFrame
        ``trial, vowel, direction, speed, glide_onset_s, file`` (``file`` = path of the
        WAV holding the trial), plus ``window_start_s, window_end_s`` (s in that file)
        and ``total_s`` (the reference glide's length).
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
        """The analysed channel of one WAV as float64 in [-1, 1] and its sample rate."""
        data, fs = sf.read(str(path), dtype="float64", always_2d=True)
        return data[:, self.channel], int(fs)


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
    check_columns(path, list(raw.columns), REQUIRED_COLUMNS, OPTIONAL_COLUMNS,
                  f"{','.join(REQUIRED_COLUMNS)}[,file]", "comma", error=RecordingError)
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
        row = {"trial": trial, "vowel": rec["vowel"], "direction": rec["direction"], "speed": rec["speed"],
               "glide_onset_s": onset}
        if "file" in rec:
            if not rec["file"]:
                raise RecordingError(f"{where}: empty 'file'; name the trial's WAV or drop the column")
            row["file"] = rec["file"]
        rows.append(row)
    return pd.DataFrame(rows)


def _wav_info(path: Path, recordings_cfg: dict) -> tuple[int, int]:
    if not path.is_file():
        raise RecordingError(f"{path} does not exist; put the recording there (see README, 'Recordings')")
    try:
        info = sf.info(str(path))
    except Exception as exc:  # soundfile raises LibsndfileError / RuntimeError
        raise RecordingError(
            f"{path} cannot be read as audio ({exc}); re-export it as a WAV file (PCM or float)"
        ) from None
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
            f"{path} has {info.channels} channel(s) but recordings.channel = {channel} (0-based) is "
            f"analysed; set recordings.channel to 0..{info.channels - 1} in config/config.yaml"
        )
    # read the end of the file: a truncated file fails here, not in the middle of the analysis
    try:
        with sf.SoundFile(str(path)) as fh:
            fh.seek(max(0, info.frames - 16))
            fh.read(16)
    except Exception as exc:
        raise RecordingError(f"{path} is damaged ({exc}); re-export the recording") from None
    return int(info.samplerate), int(info.frames)


def load_recording(subject: str, folder: str | Path, recordings_cfg: dict, stimuli_cfg: dict,
                   window_cfg: dict) -> Recording:
    """Validate a subject's folder and compute each trial's glide window.

    Parameters
    ----------
    subject : str
    folder : path
        ``recordings/{subject}`` or ``results/synthetic/recordings/{subject}``.
    recordings_cfg : dict
        ``config['recordings']`` (``channel``, ``min_sample_rate_hz``).
    stimuli_cfg : dict
        ``config['stimuli']`` (the reference glides' timing).
    window_cfg : dict
        ``config['analysis']['window']`` (``margin_before_s``, ``margin_after_s``).

    Returns
    -------
    Recording

    Raises
    ------
    RecordingError
        Unreadable or empty WAV, low sample rate, missing channel, malformed
        trials.csv, a glide window that runs past the end of its audio.
    """
    folder = Path(folder)
    trials_path = folder / TRIALS_FILE
    if not trials_path.is_file():
        raise RecordingError(f"{trials_path} does not exist; every recording folder needs a trials.csv")
    trials = read_trials(trials_path)
    if "file" in trials:
        trials["file"] = [str(folder / f) for f in trials["file"]]
    else:
        trials["file"] = str(folder / SESSION_FILE)
    rec = Recording(subject=subject, folder=folder, trials=trials, channel=int(recordings_cfg["channel"]))
    for wav in dict.fromkeys(trials["file"]):
        rec.sample_rate_hz[wav], rec.n_frames[wav] = _wav_info(Path(wav), recordings_cfg)
    before = float(window_cfg["margin_before_s"])
    after = float(window_cfg["margin_after_s"])
    total = [GlideSpec.from_config(stimuli_cfg, d, s).total_s for d, s in zip(trials["direction"], trials["speed"])]
    trials["total_s"] = total
    starts, ends = [], []
    for i, row in enumerate(trials.itertuples(index=False), start=1):
        length_s = rec.n_frames[row.file] / rec.sample_rate_hz[row.file]
        end = row.glide_onset_s + row.total_s
        if end > length_s + 1e-9:
            raise RecordingError(
                f"{trials_path}, row {i} (trial {row.trial}): the glide window "
                f"{row.glide_onset_s:.3f}-{end:.3f} s runs past the end of {row.file} "
                f"({length_s:.3f} s); correct glide_onset_s or supply the complete recording"
            )
        starts.append(max(0.0, row.glide_onset_s - before))
        ends.append(min(length_s, end + after))
    trials["window_start_s"] = starts
    trials["window_end_s"] = ends
    return rec
