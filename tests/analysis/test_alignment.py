"""Alignment of a recording with its schedule: known offsets (0.3-20 s) and clock drifts
(+-100 ppm), with a loopback channel of the playback and from the voice alone."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
import soundfile as sf

from modallock.analysis.alignment import align_subject
from modallock.analysis.layout import RecordingError
from modallock.analysis.subject import analyse_subject
from modallock.design import CONDITIONS
from modallock.stimuli.session import schedule, session_playback
from modallock.stimuli.sounds import GlideSpec, cue, reference_glide

from ..conftest import PROJECT, deep_update
from .conftest import true_f0, voice

FS = 16000
#: 12 trials: every condition once, then four more (a schedule that repeats itself)
ORDER = list(CONDITIONS) + [CONDITIONS[k] for k in (5, 2, 7, 0)]


@pytest.fixture(scope="module")
def session(config):
    """Playback (16 kHz) and schedule of a 12-trial session."""
    stimuli_cfg = deep_update(config["stimuli"], {"sample_rate_hz": FS})
    trial_list = pd.DataFrame(
        [
            {"trial": i, "block": 1, "vowel": c.vowel, "direction": c.direction, "speed": c.speed}
            for i, c in enumerate(ORDER, start=1)
        ]
    )
    cues = {(v, d): cue(v, d, stimuli_cfg, PROJECT) for v in ("a", "i") for d in ("rise", "fall")}
    glides = {
        (d, s): reference_glide(
            GlideSpec.from_config(stimuli_cfg, d, s), FS, stimuli_cfg["amplitude"], stimuli_cfg["glide"]["ramp_s"]
        )
        for d in ("rise", "fall")
        for s in ("fast", "slow")
    }
    play = session_playback(trial_list, cues, glides, stimuli_cfg, config["session"]).astype(np.float64)
    return play, schedule(trial_list, stimuli_cfg, config["session"]), stimuli_cfg


def make_recording(folder, session, offset_s, drift_ppm, loopback=True, seed=0, voiced=True):
    """``folder/session.wav`` (voice on channel 0, the playback's loopback on channel 1 if
    ``loopback``) started ``offset_s`` before the playback on a clock ``drift_ppm`` fast;
    ``folder/trials.csv`` = the session schedule. Returns the true onsets in the recording."""
    play, sched, stimuli_cfg = session
    rng = np.random.default_rng(seed)
    scale = 1.0 + drift_ppm * 1e-6
    n = int((offset_s + scale * len(play) / FS + 1.0) * FS)
    tau = np.arange(n) / FS
    ch_voice = rng.normal(0.0, 0.001, n)
    true_onsets = offset_s + scale * sched["glide_onset_s"].to_numpy()
    if voiced:
        for row, onset in zip(sched.itertuples(index=False), true_onsets):
            spec = GlideSpec.from_config(stimuli_cfg, row.direction, row.speed)
            lag = rng.uniform(0.06, 0.2)
            t = np.arange(int((spec.total_s + 0.2 - lag) * FS)) / FS + lag
            i0 = int(round((onset) * FS)) + int(round(lag * FS))
            ch_voice[i0 : i0 + t.size] += voice(true_f0(spec, t), FS, rng=rng)
    channels = [ch_voice]
    if loopback:
        channels.append(
            0.3 * np.interp((tau - offset_s) / scale, np.arange(len(play)) / FS, play, left=0, right=0)
            + rng.normal(0.0, 0.001, n)
        )
    folder.mkdir(parents=True, exist_ok=True)
    sf.write(folder / "session.wav", np.column_stack(channels), FS, subtype="PCM_16")
    sched.to_csv(folder / "trials.csv", index=False)
    return true_onsets


def align(folder, session, config, sync_channel, playback_wav=None):
    _, _, stimuli_cfg = session
    rec = {**config["recordings"], "align": True, "sync_channel": sync_channel}
    return align_subject(folder.name, folder, playback_wav, rec, stimuli_cfg, config["analysis"])


@pytest.fixture(scope="module")
def playback_wav(session, tmp_path_factory):
    path = tmp_path_factory.mktemp("playback") / "P01.wav"
    sf.write(path, session[0], FS, subtype="PCM_16")
    return path


@pytest.mark.parametrize("offset_s, drift_ppm", [(0.3, 100.0), (7.25, -100.0), (20.0, 0.0), (13.4, 55.0)])
def test_loopback_finds_offset_and_drift(tmp_path, session, config, playback_wav, offset_s, drift_ppm):
    folder = tmp_path / "P01"
    true_onsets = make_recording(folder, session, offset_s, drift_ppm)
    est, trials = align(folder, session, config, 1, playback_wav)
    row = est.iloc[0]
    assert row.method == "loopback" and row.file == str(folder / "session.wav")
    assert abs(row.offset_s - offset_s) < 0.0001, row.offset_s
    assert abs(row.drift_ppm - drift_ppm) < 1.0, row.drift_ppm
    assert row.confidence >= config["recordings"]["alignment"]["min_confidence"]
    np.testing.assert_allclose(trials["glide_onset_s"], true_onsets, atol=0.001)
    assert list(trials.columns) == [
        "session",
        "trial",
        "vowel",
        "direction",
        "speed",
        "glide_onset_s",
        "scheduled_onset_s",
        "file",
    ]


@pytest.mark.parametrize("offset_s, drift_ppm", [(0.3, 0.0), (4.6, 100.0), (20.0, -100.0)])
def test_voice_finds_the_offset_without_a_loopback(tmp_path, session, config, offset_s, drift_ppm):
    folder = tmp_path / "P02"
    true_onsets = make_recording(folder, session, offset_s, drift_ppm, loopback=False, seed=4)
    est, trials = align(folder, session, config, None)
    row = est.iloc[0]
    assert row.method == "voice"
    # reaction times scatter by tens of ms; over a 100 s schedule no drift is fitted
    assert abs(row.offset_s - offset_s) < 0.05, row.offset_s
    assert row.drift_ppm == 0.0
    np.testing.assert_allclose(trials["glide_onset_s"], true_onsets, atol=0.06)


def test_aligned_schedule_gives_the_glides_of_a_correct_schedule(tmp_path, session, config, playback_wav):
    folder = tmp_path / "P03"
    true_onsets = make_recording(folder, session, 9.7, 80.0)
    _, trials = align(folder, session, config, 1, playback_wav)
    _, _, stimuli_cfg = session
    aligned = analyse_subject(
        "P03",
        folder,
        "real",
        config["recordings"],
        stimuli_cfg,
        config["analysis"],
        aligned_onsets=dict(zip(trials["trial"], trials["glide_onset_s"])),
    )["glides"]
    exact = analyse_subject(
        "P03",
        folder,
        "real",
        config["recordings"],
        stimuli_cfg,
        config["analysis"],
        aligned_onsets=dict(zip(trials["trial"], true_onsets)),
    )["glides"]
    assert aligned["included"].all()
    np.testing.assert_allclose(aligned["dr"], exact["dr"], atol=0.01)
    # without the alignment the schedule is 9.7 s off: the schedule check stops the subject
    with pytest.raises(RecordingError, match="disagree with the schedule"):
        analyse_subject("P03", folder, "real", config["recordings"], stimuli_cfg, config["analysis"])


def test_no_voice_is_an_ambiguous_estimate(tmp_path, session, config):
    folder = tmp_path / "P04"
    make_recording(folder, session, 5.0, 0.0, loopback=False, voiced=False)
    with pytest.raises(
        RecordingError,
        match=r"session.wav: the voice alignment is ambiguous \(confidence .*record a "
        r"loopback channel",
    ):
        align(folder, session, config, None)


def test_wrong_loopback_channel_is_an_ambiguous_estimate(tmp_path, session, config, playback_wav):
    folder = tmp_path / "P05"
    make_recording(folder, session, 5.0, 0.0)
    with pytest.raises(
        RecordingError,
        match=r"the loopback alignment is ambiguous .*Check that "
        r"recordings.sync_channel is the loopback",
    ):
        align(folder, session, config, 0, playback_wav)  # channel 0 is the voice


def test_alignment_needs_the_playback_and_a_session_wav(tmp_path, session, config, playback_wav):
    folder = tmp_path / "P06"
    make_recording(folder, session, 1.0, 0.0)
    with pytest.raises(RecordingError, match=r"sync_channel is set but the playback .* is not there"):
        align(folder, session, config, 1, None)
    t = pd.read_csv(folder / "trials.csv")
    t["file"] = "session.wav"
    t.to_csv(folder / "trials.csv", index=False)
    with pytest.raises(RecordingError, match=r"alignment .* needs one session.wav per session"):
        align(folder, session, config, 1, playback_wav)
