"""Validation of the recordings contract: each failure names the file and the fix."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
import soundfile as sf

from modallock.analysis.recordings import (
    RecordingError,
    discover_subjects,
    load_recording,
    merge_subjects,
)
from modallock.design import CONDITIONS

from .conftest import split_into_trial_files


@pytest.fixture
def recording(tmp_path, copy_recording):
    return copy_recording(tmp_path / "recordings" / "R01")


def load(folder, config, **recordings):
    return load_recording(
        folder.name, folder, {**config["recordings"], **recordings}, config["stimuli"], config["analysis"]["window"]
    )


def test_valid_recording_windows(recording, config):
    rec = load(recording, config)
    trials = rec.trials
    assert len(trials) == 8
    total = np.where(trials["speed"] == "fast", 2.0, 3.5)
    np.testing.assert_allclose(trials["total_s"], total)
    margin = config["analysis"]["window"]["margin_after_s"]
    np.testing.assert_allclose(trials["window_end_s"] - trials["glide_onset_s"], total + margin)
    assert rec.sample_rate_hz[str(recording / "session.wav")] == 16000


def test_discovery_and_clash(tmp_path, make_recording):
    root = tmp_path / "recordings"
    make_recording(root / "R02", conditions=CONDITIONS[:1])
    make_recording(root / "R01", conditions=CONDITIONS[:1])
    (root / "notes").mkdir()  # no trials.csv: not a subject
    assert discover_subjects(root) == ["R01", "R02"]
    assert discover_subjects(tmp_path / "missing") == []
    with pytest.raises(RecordingError, match=r"R01.*both.*recordings/R01 and .*synthetic/R01"):
        merge_subjects(["R01"], ["R01", "syn01"], "recordings", "results/synthetic")
    assert merge_subjects(["R01"], ["syn01"], "recordings", "x") == ["R01", "syn01"]
    make_recording(root / "all", conditions=CONDITIONS[:1])
    with pytest.raises(RecordingError, match=r"recordings/all: 'all' cannot be a subject id.*rename the folder"):
        discover_subjects(root)


def rewrite_trials(folder, edit):
    path = folder / "trials.csv"
    table = pd.read_csv(path, dtype=str)
    edit(table)
    table.to_csv(path, index=False)


@pytest.mark.parametrize(
    "edit, message",
    [
        (lambda t: t.pop("glide_onset_s"), r"trials.csv: missing column\(s\) glide_onset_s"),
        (lambda t: t.insert(0, "take", "1"), r"trials.csv: unknown column\(s\) take"),
        (
            lambda t: t.loc.__setitem__((2, "vowel"), "u"),
            r"trials.csv, row 3 \(line 4\): unknown vowel 'u'; use one of a, i",
        ),
        (lambda t: t.loc.__setitem__((1, "speed"), "medium"), r"row 2 .*unknown speed 'medium'"),
        (lambda t: t.loc.__setitem__((4, "trial"), "1"), r"row 5 .*duplicate trial number 1 \(also in row 1\)"),
        (lambda t: t.loc.__setitem__((0, "glide_onset_s"), "soon"), r"row 1 .*glide_onset_s must be a number"),
        (
            lambda t: t.loc.__setitem__((7, "glide_onset_s"), "1000"),
            r"row 8 \(trial 8\): the glide window .* runs past the end",
        ),
    ],
)
def test_malformed_trials_csv(recording, config, edit, message):
    rewrite_trials(recording, edit)
    with pytest.raises(RecordingError, match=message) as err:
        load(recording, config)
    assert str(recording / "trials.csv") in str(err.value)


def test_empty_trials_csv(recording, config):
    (recording / "trials.csv").write_text("")
    with pytest.raises(RecordingError, match="trials.csv is empty"):
        load(recording, config)


def test_unreadable_wav(recording, config):
    (recording / "session.wav").write_bytes(b"RIFF....WAVEfmt garbage" * 10)
    with pytest.raises(RecordingError, match=r"session.wav cannot be read as audio .*re-export"):
        load(recording, config)


def test_missing_wav(recording, config):
    (recording / "session.wav").unlink()
    with pytest.raises(RecordingError, match=r"session.wav does not exist"):
        load(recording, config)


def test_empty_wav(recording, config):
    sf.write(recording / "session.wav", np.zeros(0), 16000)
    with pytest.raises(RecordingError, match="holds no audio samples"):
        load(recording, config)


def test_low_sample_rate(recording, config):
    sf.write(recording / "session.wav", np.zeros(8000 * 60), 8000)
    with pytest.raises(RecordingError, match=r"sample rate 8000 Hz is below the minimum 16000 Hz"):
        load(recording, config)


def test_missing_channel(recording, config):
    with pytest.raises(RecordingError, match=r"has 1 channel\(s\) but recordings.channel = 1"):
        load(recording, config, channel=1)


def test_stereo_channel_is_selected(recording, config):
    mono, fs = sf.read(recording / "session.wav")
    sf.write(recording / "session.wav", np.c_[np.zeros_like(mono), mono], fs)
    rec = load(recording, config, channel=1)
    x, _ = rec.read_audio(recording / "session.wav")
    np.testing.assert_allclose(x, mono, atol=1e-4)


def test_per_trial_files(tmp_path, recording, config):
    """The `file` layout: one WAV per trial, glide_onset_s measured in that file."""
    folder = split_into_trial_files(recording, tmp_path / "recordings" / "R09")
    rec = load(folder, config)
    assert len(rec.n_frames) == 8
    assert rec.trials["file"].iloc[0].endswith("takes/trial01.wav")
    assert (rec.trials["window_start_s"] == 0.3).all()
