"""Session playback and schedule: the schedule locates every stimulus in the WAV to the sample."""

import numpy as np
import pytest

from modallock.stimuli.session import SCHEDULE_COLUMNS, cue_duration_s, schedule, session_playback
from modallock.stimuli.sounds import GlideSpec, cue, n_samples, reference_glide
from modallock.stimuli.trials import make_trial_list


@pytest.fixture(scope="module")
def parts(config):
    stim = {**config["stimuli"], "sample_rate_hz": 16000}
    fs = stim["sample_rate_hz"]
    cues = {(v, d): cue(v, d, stim).astype(np.float32) for v in ("a", "i") for d in ("rise", "fall")}
    glides = {
        (d, s): reference_glide(
            GlideSpec.from_config(stim, d, s), fs, stim["amplitude"], stim["glide"]["ramp_s"]
        ).astype(np.float32)
        for d in ("rise", "fall")
        for s in ("fast", "slow")
    }
    return stim, cues, glides


def test_schedule_places_every_glide_where_the_playback_has_it(parts, config):
    stim, cues, glides = parts
    fs, session_cfg = stim["sample_rate_hz"], config["session"]
    trials = make_trial_list(1, 3)
    plan = schedule(trials, stim, session_cfg)
    audio = session_playback(trials, cues, glides, stim, session_cfg)
    assert tuple(plan.columns) == SCHEDULE_COLUMNS
    assert plan[["trial", "vowel", "direction", "speed"]].equals(trials[["trial", "vowel", "direction", "speed"]])
    cue_s = cue_duration_s(stim["cue"])
    expected = session_cfg["lead_in_s"] + cue_s
    for row in plan.itertuples():
        assert row.glide_onset_s == pytest.approx(expected, abs=0.5 / fs)
        start = round(row.glide_onset_s * fs)
        glide = glides[(row.direction, row.speed)]
        np.testing.assert_array_equal(audio[start : start + len(glide)], glide)
        cue_start = start - n_samples(cue_s, fs)
        np.testing.assert_array_equal(audio[cue_start:start], cues[(row.vowel, row.direction)])
        expected += (
            GlideSpec.from_config(stim, row.direction, row.speed).total_s + session_cfg["inter_trial_pause_s"] + cue_s
        )
    last = plan.iloc[-1]
    end = round(last.glide_onset_s * fs) + n_samples(
        GlideSpec.from_config(stim, last.direction, last.speed).total_s, fs
    )
    assert len(audio) == end + n_samples(session_cfg["inter_trial_pause_s"], fs)


def test_playback_refuses_stimuli_that_do_not_match_the_timing(parts, config):
    stim, cues, glides = parts
    short = {k: v[:-10] for k, v in glides.items()}
    with pytest.raises(ValueError, match="regenerate the stimuli"):
        session_playback(make_trial_list(1, 3), cues, short, stim, config["session"])


def test_progress_logs_sparsely(caplog):
    import logging

    from modallock.smk import progress

    log = logging.getLogger("test.progress")
    with caplog.at_level(logging.INFO, logger="test.progress"):
        assert list(progress(range(1000), log, "glides", every_s=3600)) == list(range(1000))
    assert [r.getMessage() for r in caplog.records] == ["glides: done, 1000 item(s)"]
