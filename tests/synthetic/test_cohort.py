"""A virtual subject's session on disk: determinism, the recordings contract, truth vs audio."""

import hashlib

import numpy as np
import pandas as pd
import parselmouth
import pytest
import soundfile as sf

from modallock.stimuli.session import SCHEDULE_COLUMNS, cue_duration_s, schedule, schedule_samples
from modallock.stimuli.sounds import GlideSpec
from modallock.stimuli.trials import make_trial_list
from modallock.synthetic import write_subject

FILES = ("session.wav", "trials.csv", "truth.csv", "truth_trials.csv", "subject.json")


@pytest.fixture(scope="module")
def trial_list():
    return make_trial_list(1, 5).head(10)  # ten trials: every speed, direction and vowel


@pytest.fixture(scope="module")
def written(tmp_path_factory, trial_list, config):
    folder = tmp_path_factory.mktemp("syn") / "syn99"
    paths = write_subject(folder, trial_list, "pass", 4242, config)
    return folder, paths


def digest(path):
    return hashlib.sha256(path.read_bytes()).hexdigest()


def test_two_runs_give_byte_identical_files(written, trial_list, config, tmp_path):
    folder, paths = written
    again = write_subject(tmp_path / "again", trial_list, "pass", 4242, config)
    assert sorted(p.name for p in folder.iterdir()) == sorted(FILES)
    for name in FILES:
        assert digest(paths[name]) == digest(again[name]), name
    other = write_subject(tmp_path / "other", trial_list, "pass", 4243, config)
    assert digest(paths["session.wav"]) != digest(other["session.wav"])  # the seed matters


def test_a_trials_production_does_not_depend_on_the_other_trials(written, trial_list, config, tmp_path):
    _, paths = written
    alone = write_subject(tmp_path / "alone", trial_list.iloc[[3]], "pass", 4242, config)
    full = pd.read_csv(paths["truth.csv"])
    one = pd.read_csv(alone["truth.csv"])
    trial = int(trial_list.iloc[3]["trial"])
    np.testing.assert_array_equal(full[full.trial == trial]["f0_hz"].to_numpy(), one["f0_hz"].to_numpy())


def test_the_recordings_contract_holds(written, trial_list, config):
    _, paths = written
    fs = config["synthetic"]["sample_rate_hz"]
    info = sf.info(paths["session.wav"])
    assert (info.samplerate, info.channels, info.subtype, info.format) == (fs, 1, "PCM_16", "WAV")
    assert info.samplerate >= config["recordings"]["min_sample_rate_hz"]
    plan = schedule_samples(trial_list, config["stimuli"], config["session"])
    assert info.frames == round(plan.attrs["n_samples"] * fs / config["stimuli"]["sample_rate_hz"])
    trials = pd.read_csv(paths["trials.csv"])
    assert tuple(trials.columns) == SCHEDULE_COLUMNS
    pd.testing.assert_frame_equal(trials, schedule(trial_list, config["stimuli"], config["session"]))


def test_silent_during_cues_and_pauses_voiced_in_each_glide_window(written, config):
    _, paths = written
    audio, fs = sf.read(paths["session.wav"])
    trials = pd.read_csv(paths["trials.csv"])
    truth = pd.read_csv(paths["truth.csv"])
    cue_s = cue_duration_s(config["stimuli"]["cue"])
    floor = 10 ** (config["synthetic"]["noise_floor_dbfs"] / 20)
    for row in trials.itertuples():
        spec = GlideSpec.from_config(config["stimuli"], row.direction, row.speed)
        cue = audio[int((row.glide_onset_s - cue_s) * fs) : int(row.glide_onset_s * fs)]
        assert np.sqrt(np.mean(cue**2)) < 2 * floor  # the subject is silent while the cue plays
        tr = truth[truth.trial == row.trial]
        voiced = tr[tr.f0_hz.notna()]
        start, end = voiced.time_s.min(), voiced.time_s.max()
        assert 0 < start < 0.3 and spec.total_s < end <= spec.total_s + config["synthetic"]["voice"]["tail_s"][1]
        inside = audio[int((row.glide_onset_s + start + 0.05) * fs) : int((row.glide_onset_s + end - 0.05) * fs)]
        assert np.sqrt(np.mean(inside**2)) > 20 * floor
        before = audio[int(row.glide_onset_s * fs) : int((row.glide_onset_s + start) * fs) - 1]
        after = audio[int((row.glide_onset_s + end) * fs) + 2 : int((row.glide_onset_s + end + 0.2) * fs)]
        assert np.sqrt(np.mean(before**2)) < 2 * floor and np.sqrt(np.mean(after**2)) < 2 * floor


def test_truth_is_a_fine_grid_from_each_glide_onset(written, config):
    _, paths = written
    truth = pd.read_csv(paths["truth.csv"])
    trials = pd.read_csv(paths["trials.csv"])
    step = config["synthetic"]["truth_step_s"]
    assert tuple(truth.columns) == ("trial", "time_s", "f0_hz")
    assert list(truth.trial.unique()) == list(trials.trial)
    for row in trials.itertuples():
        t = truth[truth.trial == row.trial].time_s.to_numpy()
        spec = GlideSpec.from_config(config["stimuli"], row.direction, row.speed)
        assert t[0] == 0.0 and np.allclose(np.diff(t), step, atol=1e-6)
        assert t[-1] == pytest.approx(spec.total_s + config["synthetic"]["truth_extent_s"], abs=1e-6)
    # voiced frames form one run per trial; f0 positive where given
    for _, g in truth.groupby("trial"):
        v = g.f0_hz.notna().to_numpy().astype(int)
        assert np.count_nonzero(np.diff(v) == 1) == 1 and np.count_nonzero(np.diff(v) == -1) == 1
        assert (g.f0_hz.dropna() > 150).all()


def test_praat_cc_pitch_follows_the_truth_within_one_percent(written, config):
    """Praat "To Pitch (cc)" in the paper's range 200-400 Hz, Praat defaults otherwise."""
    _, paths = written
    pitch = parselmouth.Sound(str(paths["session.wav"])).to_pitch_cc(pitch_floor=200.0, pitch_ceiling=400.0)
    times = pitch.xs()
    f0 = pitch.selected_array["frequency"]
    trials = pd.read_csv(paths["trials.csv"])
    truth = pd.read_csv(paths["truth.csv"])
    for row in trials.itertuples():
        tr = truth[truth.trial == row.trial]
        in_window = (times >= row.glide_onset_s) & (times <= row.glide_onset_s + tr.time_s.max())
        rel = times[in_window] - row.glide_onset_s
        measured = f0[in_window]
        true = np.interp(rel, tr.time_s, tr.f0_hz.fillna(0.0))
        voiced_true = np.interp(rel, tr.time_s, tr.f0_hz.notna().astype(float)) == 1.0
        # compare where both are voiced and the truth is inside the analysis range
        both = (measured > 0) & voiced_true & (true > 200) & (true < 400)
        assert both.sum() > 0.8 * (voiced_true & (true > 205) & (true < 395)).sum()
        error = np.abs(measured[both] / true[both] - 1)
        assert np.median(error) < 0.005, row.trial
        assert np.mean(error < 0.01) > 0.95, row.trial


def test_truth_trials_and_subject_json_describe_the_draws(written, config):
    import json

    _, paths = written
    info = pd.read_csv(paths["truth_trials.csv"])
    meta = json.loads(paths["subject.json"].read_text())
    assert meta["profile"] == "pass" and meta["seed"] == 4242
    assert 270 <= meta["formants_hz"]["i"][0] <= 350 and meta["formants_hz"]["a"][0] >= 600
    locked = info[info.locked]
    assert (locked.vowel == "i").all()  # [ɑ]'s F1 is far above the glide
    assert locked.F_tilde_hz.between(200, 400).all()
    assert set(info.kind) <= {"glide", "short"}
