"""Recordings as labs make them: a virtual subject's session.wav with a DC offset, mains hum
or a noise floor added (in a temporary folder) is analysed, and its DRs agree with the clean
recording's (docs/recordings.md, "Recordings as labs make them").

The subject: a ``pass`` virtual subject of four blocks (96 glides, seed 4242), the same as
``python studies/lab_recordings.py``.
"""

from __future__ import annotations

import shutil

import numpy as np
import pandas as pd
import pytest
import soundfile as sf

from modallock.analysis.alignment import align_subject
from modallock.analysis.layout import RecordingError
from modallock.analysis.schedule import check_subject_schedule
from modallock.analysis.subject import analyse_subject
from modallock.stimuli.trials import make_trial_list
from modallock.synthetic import write_subject
from modallock.synthetic.lab import dr_agreement, lab_cases, voice_rms, with_noise

# minutes of their own: in the long set (README, Tests)
pytestmark = pytest.mark.long

SEED = 4242
BLOCKS = 4


@pytest.fixture(scope="module")
def lab(tmp_path_factory, config):
    """The clean subject, its audio, its analysis, and a cache of the contaminated analyses."""
    root = tmp_path_factory.mktemp("lab")
    clean = root / "clean" / "S"
    write_subject(clean, make_trial_list(BLOCKS, SEED), "pass", SEED, config)
    x, fs = sf.read(clean / "session.wav")
    base = analyse(clean, config)
    return {
        "root": root,
        "clean": clean,
        "x": x,
        "fs": fs,
        "base": base,
        "cases": lab_cases(x, fs, SEED),
        "results": {},
    }


def analyse(folder, config, recordings_cfg=None):
    return analyse_subject(
        "S", folder, "real", recordings_cfg or config["recordings"], config["stimuli"], config["analysis"]
    )


def contaminated(lab, name, y=None):
    folder = lab["root"] / name / "S"
    if not folder.exists():
        folder.mkdir(parents=True)
        shutil.copy(lab["clean"] / "trials.csv", folder / "trials.csv")
        sf.write(folder / "session.wav", lab["cases"][name] if y is None else y, lab["fs"], subtype="PCM_16")
    return folder


def result(lab, config, name):
    if name not in lab["results"]:
        lab["results"][name] = analyse(contaminated(lab, name), config)
    return lab["results"][name]


def test_the_clean_subject_has_full_glides_to_compare(lab):
    assert int(lab["base"]["glides"]["full"].sum()) >= 90


@pytest.mark.parametrize("name", ["dc_0.005", "dc_0.01", "hum_50hz", "hum_60hz", "snr_30db"])
def test_dc_hum_and_a_30_db_floor_keep_the_drs(lab, config, name):
    """Each was rejected whole before (the schedule check read DC, hum or noise as voice)."""
    out = result(lab, config, name)
    share, n = dr_agreement(lab["base"]["glides"], out["glides"])
    assert n >= 90
    assert share >= 0.95, f"{name}: DR within 0.02 on {share:.1%} of {n} full glides"
    assert (out["diagnostics"]["schedule_flag"] != "").sum() <= 2


@pytest.mark.parametrize("name", ["snr_20db", "floor_-40dbfs"])
def test_a_floor_20_db_under_the_voice_no_longer_rejects_the_subject(lab, config, name):
    out = result(lab, config, name)
    assert (out["diagnostics"]["schedule_flag"] != "").mean() <= 0.05


@pytest.mark.xfail(
    strict=True,
    reason="negative finding (docs/recordings.md, 'The 20 dB floor'): no voiced frame "
    "is lost and no octave error made; the quiet trials' f0 scatters by a median 8-12 cents frame "
    "to frame and moves the crossings of f_A, f_a, f_b, f_B; DR within 0.02 on 69.8 % (20 dB SNR) "
    "and 59.4 % (-40 dBFS floor) of 96 full glides; spectral subtraction and a 1200 Hz low-pass "
    "(studies/lab_recordings.py --denoise) reach 95.8 % and 93.8 % at best, not 95 % on both",
)
@pytest.mark.parametrize("name", ["snr_20db", "floor_-40dbfs"])
def test_a_floor_20_db_under_the_voice_keeps_the_drs(lab, config, name):
    share, _ = dr_agreement(lab["base"]["glides"], result(lab, config, name)["glides"])
    assert share >= 0.95


def test_the_hum_is_measured_and_removed_on_a_copy(lab, config):
    folder = contaminated(lab, "hum_60hz")
    before = (folder / "session.wav").read_bytes()
    from modallock.analysis.pitch import extract_f0
    from modallock.analysis.recordings import load_recording

    a = config["analysis"]
    rec = load_recording("S", folder, config["recordings"], config["stimuli"], a["window"])
    _, audio = extract_f0(rec, {}, voice_cfg=a["schedule_check"], voicing_cfg=a["voicing"])
    found = audio.attrs["recording"][str(folder / "session.wav")]
    assert found["conditioned"] and found["hum_hz"] == 60.0
    assert found["hum_dbfs"] > -35  # the 0.05 full-scale hum (-29 dBFS with harmonics, less the high-passed part)
    assert found["noise_floor_dbfs"] < -60  # the clean recording's -65 dBFS floor once the hum is out
    assert (folder / "session.wav").read_bytes() == before


def test_a_clean_recording_is_analysed_as_recorded(lab, config):
    """No DC or hum above the floor: no high-pass, so the default cohort's outputs do not change."""
    from modallock.analysis.pitch import extract_f0
    from modallock.analysis.recordings import load_recording

    a = config["analysis"]
    rec = load_recording("S", lab["clean"], config["recordings"], config["stimuli"], a["window"])
    _, audio = extract_f0(rec, {}, voice_cfg=a["schedule_check"], voicing_cfg=a["voicing"])
    assert not audio.attrs["recording"][str(lab["clean"] / "session.wav")]["conditioned"]


@pytest.mark.parametrize("name", ["dc_0.01", "hum_60hz", "floor_-40dbfs"])
def test_voice_alignment_finds_the_offset_through_dc_hum_and_noise(lab, config, name):
    """trials.csv holds the recording's own onsets: the voice alignment must find an offset near 0."""
    folder = contaminated(lab, name)
    rec = {**config["recordings"], "align": True, "sync_channel": None}
    est, _ = align_subject("S", folder, None, rec, config["stimuli"], config["analysis"])
    assert abs(float(est["offset_s"].iloc[0])) < 0.05


def test_an_offset_on_a_dc_recording_is_diagnosed_as_an_offset_with_the_dc_measured(lab, config):
    folder = lab["root"] / "dc_shifted" / "S"
    shutil.copytree(contaminated(lab, "dc_0.01"), folder)
    trials = pd.read_csv(folder / "trials.csv")
    trials["glide_onset_s"] += 1.0
    trials.to_csv(folder / "trials.csv", index=False)
    with pytest.raises(
        RecordingError,
        match=r"Likely cause: an offset .* shift every glide_onset_s by about "
        r"-\d\.\d\d s.*Measured: .*DC \+0\.0100",
    ) as err:
        analyse(folder, config)
    assert "noise floor --" not in str(err.value)


def test_a_voice_barely_over_its_floor_is_diagnosed_as_the_noise_floor(config):
    """The check's message names the floor (not an offset) when the voice's peaks stand less than
    level_db over the measured floor and the onsets scatter."""
    trials = pd.DataFrame({"trial": [1, 2, 3, 4], "schedule": "trials.csv"})
    flags = pd.DataFrame(
        {
            "trial": [1, 2, 3, 4],
            "judged": True,
            "schedule_flag": ["onset"] * 3 + [""],
            "voice_onset_s": [0.9, 1.6, 2.4, 0.1],
        }
    )
    audio = pd.DataFrame({"trial": [1, 2, 3, 4], "file": "s.wav", "voice_peak_dbfs": [-30.0, -28.0, -31.0, -29.0]})
    audio.attrs["recording"] = {
        "s.wav": {"noise_floor_dbfs": -42.0, "dc": 0.0, "hum_dbfs": -70.0, "hum_hz": 50.0, "conditioned": False}
    }
    with pytest.raises(
        RecordingError,
        match=r"Likely cause: the noise floor -- .* median 12 dB over .*"
        r"Measured: s\.wav: noise floor -42\.0 dBFS",
    ):
        check_subject_schedule("S", trials, flags, config["analysis"]["schedule_check"], audio)


def test_white_noise_rms_follows_the_voice(lab):
    rng = np.random.default_rng(0)
    v = voice_rms(lab["x"], lab["fs"])
    y = with_noise(np.zeros(100_000), v / 10, rng)
    assert np.sqrt(np.mean(y**2)) == pytest.approx(v / 10, rel=0.02)
