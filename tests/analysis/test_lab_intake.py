"""Intake holes a lab's folder finds: the voice on another channel, a session folder without
its schedule or audio, a recording that is a symbolic link, ids with a trailing newline,
config values inside the schema that make every subject fail, a clipping subject, and the
lock of a killed run whose jobs still run (docs/recordings.md)."""

from __future__ import annotations

import copy
import os
import shutil
import subprocess
import sys
import time

import numpy as np
import pandas as pd
import pytest
import soundfile as sf

from modallock.analysis.layout import (
    RecordingError,
    content_digest,
    discover_subjects,
    recording_inputs,
    session_folders,
    subject_problems,
)
from modallock.analysis.subject import analyse_subject
from modallock.config import ConfigError, check_relations
from modallock.locks import LockHeldError, clear_stale_locks, process_kind
from modallock.sheets import read_subjects, subject_channel

# minutes of their own: in the long set (README, Tests)
pytestmark = pytest.mark.long


def analyse(folder, config, channel=None):
    rec = config["recordings"] if channel is None else {**config["recordings"], "channel": channel}
    return analyse_subject(folder.name, folder, "real", rec, config["stimuli"], config["analysis"])


# --- per-subject channel --------------------------------------------------------------------------


def _to_stereo(folder, voice_channel):
    x, fs = sf.read(folder / "session.wav")
    quiet = 1e-4 * np.random.default_rng(0).standard_normal(x.size)
    both = np.column_stack([x, quiet] if voice_channel == 0 else [quiet, x])
    sf.write(folder / "session.wav", both, fs, subtype="PCM_16")


def test_a_silent_channel_beside_the_voice_names_the_voice_channel(recording, config):
    _to_stereo(recording, voice_channel=1)
    with pytest.raises(
        RecordingError,
        match=r"the voice is on channel 1: set channel 1 for this subject \(R01\) in "
        r"config/subjects.tsv, column channel",
    ):
        analyse(recording, config)
    glides = analyse(recording, config, channel=1)["glides"]
    assert glides["full"].sum() >= 6


def test_the_subjects_sheet_channel_column(tmp_path):
    sheet = tmp_path / "subjects.tsv"
    sheet.write_text(
        "subject_id\tn_blocks\tseed\tsynthetic\tnotes\tchannel\n"
        "L01\t4\t\t\tstereo lab subject\t1\nsyn01\t5\t\tpass\t\t\n"
    )
    subjects = read_subjects(sheet)
    assert subject_channel(subjects, "L01", 0) == 1
    assert subject_channel(subjects, "syn01", 0) == 0  # empty: the config's recordings.channel
    assert subject_channel(subjects, "P99", 0) == 0  # a recordings/ folder not in the sheet
    sheet.write_text("subject_id\tn_blocks\tchannel\nL01\t4\tleft\n")
    with pytest.raises(ValueError, match=r"row 1 \(line 2\): column 'channel' must be an integer, got 'left'"):
        read_subjects(sheet)


@pytest.mark.workflow
def test_a_stereo_lab_subject_and_mono_ones_run_together(workflow_copy, copy_recording):
    """The sheet's channel reaches the job: a dry run plans both subjects, a run analyses them."""
    wf = workflow_copy
    for name, channel in (("L01", 1), ("M01", None)):
        folder = copy_recording(wf.root / "recordings" / name)
        if channel is not None:
            _to_stereo(folder, voice_channel=channel)
    wf.write_subjects([{"subject_id": "L01", "n_blocks": 1, "channel": 1}, {"subject_id": "M01", "n_blocks": 1}])
    wf.run("results/glides/L01.csv", "results/glides/M01.csv")
    for name in ("L01", "M01"):
        glides = pd.read_csv(wf.root / f"results/glides/{name}.csv")
        assert glides["full"].sum() >= 6, name


# --- nothing silently dropped ---------------------------------------------------------------------


def _two_sessions(recording):
    subject = recording.parent / "R02"
    (subject / "ses-1").mkdir(parents=True)
    for f in ("trials.csv", "session.wav"):
        shutil.copy(recording / f, subject / "ses-1" / f)
    return subject


def test_a_session_folder_without_trials_csv_stops_the_subject_naming_it(recording, config):
    subject = _two_sessions(recording)
    (subject / "ses-2").mkdir()
    shutil.copy(recording / "session.wav", subject / "ses-2" / "session.wav")
    with pytest.raises(RecordingError, match=r"R02/ses-2 has no trials.csv: that session would be left out"):
        session_folders(subject)
    with pytest.raises(RecordingError, match=r"ses-2 has no trials.csv"):
        analyse(subject, config)
    notes = subject_problems(subject)
    assert len(notes) == 1 and "ses-2 has no trials.csv" in notes[0] and "subject R02 will stop" in notes[0]
    assert discover_subjects(recording.parent) == ["R01", "R02"]  # still a subject: its job says what is wrong


def test_a_session_without_its_wav_is_said_at_parse_time(recording):
    subject = _two_sessions(recording)
    (subject / "ses-2").mkdir()
    shutil.copy(recording / "trials.csv", subject / "ses-2" / "trials.csv")
    notes = subject_problems(subject)
    assert len(notes) == 1 and "ses-2 has a trials.csv but no session.wav" in notes[0]
    assert subject_problems(recording) == []


@pytest.mark.workflow
def test_a_dry_run_names_the_session_that_would_be_dropped(workflow_copy, copy_recording):
    wf = workflow_copy
    folder = copy_recording(wf.root / "recordings" / "R01")
    # the single session becomes ses-1; ses-2 has its audio but no schedule
    (folder / "ses-1").mkdir()
    (folder / "ses-2").mkdir()
    shutil.move(folder / "trials.csv", folder / "ses-1" / "trials.csv")
    shutil.move(folder / "session.wav", folder / "ses-1" / "session.wav")
    shutil.copy(folder / "ses-1" / "session.wav", folder / "ses-2" / "session.wav")
    wf.write_subjects([{"subject_id": "syn01", "n_blocks": 1, "synthetic": "pass"}])
    proc = wf.run("-n", "results/glides/R01.csv")
    assert "ses-2 has no trials.csv" in proc.stdout + proc.stderr
    assert "subject R01 will stop" in proc.stdout + proc.stderr


# --- every file read is an input ------------------------------------------------------------------


def test_a_symlinked_session_wav_is_tracked_with_its_target(tmp_path, recording, make_recording):
    store = tmp_path / "datadrive"
    store.mkdir()
    shutil.move(recording / "session.wav", store / "R01.wav")
    (recording / "session.wav").symlink_to(store / "R01.wav")
    inputs = recording_inputs(recording)
    assert inputs == [str(recording / "trials.csv"), str(recording / "session.wav"), str(store / "R01.wav")]
    cache = tmp_path / "cache.json"
    before = content_digest(inputs, cache)
    make_recording(tmp_path / "other", seed=3)
    shutil.copy2(tmp_path / "other" / "session.wav", store / "R01.wav")  # the target replaced, cp -p
    after = content_digest(recording_inputs(recording), cache)
    assert after[str(store / "R01.wav")] != before[str(store / "R01.wav")]
    assert after[str(recording / "session.wav")] != before[str(recording / "session.wav")]


def test_a_symlinked_trial_file_is_read_and_tracked(tmp_path, recording, config):
    store = tmp_path / "datadrive"
    store.mkdir()
    shutil.copy(recording / "session.wav", store / "take.wav")
    (recording / "take.wav").symlink_to(store / "take.wav")
    table = pd.read_csv(recording / "trials.csv")
    table["file"] = "take.wav"
    table.to_csv(recording / "trials.csv", index=False)
    assert str(store / "take.wav") in recording_inputs(recording)
    assert analyse(recording, config)["glides"]["full"].sum() >= 6


@pytest.mark.workflow
def test_replacing_a_symlinks_target_reruns_the_subject(tmp_path, workflow_copy, copy_recording, make_recording):
    wf = workflow_copy
    folder = copy_recording(wf.root / "recordings" / "R01")
    store = tmp_path / "datadrive"
    store.mkdir()
    shutil.move(folder / "session.wav", store / "R01.wav")
    (folder / "session.wav").symlink_to(store / "R01.wav")
    wf.write_subjects([{"subject_id": "syn01", "n_blocks": 1, "synthetic": "pass"}])
    wf.run("results/glides/R01.csv")
    assert "analyse_subject" not in wf.planned_jobs("results/glides/R01.csv")
    make_recording(tmp_path / "other", seed=3)
    shutil.copy2(tmp_path / "other" / "session.wav", store / "R01.wav")
    assert wf.planned_jobs("results/glides/R01.csv").get("analyse_subject") == 1


# --- ids, config values, clipping -----------------------------------------------------------------


def test_an_id_with_a_trailing_newline_is_refused(tmp_path, copy_recording):
    copy_recording(tmp_path / "recordings" / "P01\n")
    with pytest.raises(RecordingError, match=r"folder name 'P01\\n' is not a valid subject id"):
        discover_subjects(tmp_path / "recordings")


def test_a_session_folder_with_a_trailing_newline_is_not_a_session(tmp_path, recording):
    subject = _two_sessions(recording)
    (subject / "ses-2\n").mkdir()
    shutil.copy(recording / "trials.csv", subject / "ses-2\n" / "trials.csv")
    assert [name for name, _ in session_folders(subject)] == ["ses-1"]


@pytest.mark.parametrize(
    "section, key, value, message",
    [
        ("window", "margin_after_s", 6, r"margin_before_s \+ margin_after_s \(6 s\) must be shorter than the 5 s"),
        ("window", "margin_before_s", 10, r"margin_before_s \+ margin_after_s \(10.25 s\) must be shorter"),
        ("dr", "n_bands", 1000, r"analysis.dr.n_bands \(1000\): bands of 0.72 cents are narrower .* at most 720"),
        ("dr", "gamma", 1.0001, r"analysis.dr.gamma \(1.0001\) puts f_A only 0.2 cents above f_low"),
    ],
)
def test_config_values_that_fail_every_subject_are_refused_naming_the_key(config, section, key, value, message):
    bad = copy.deepcopy(config)
    bad["analysis"][section][key] = value
    with pytest.raises(ConfigError, match=message):
        check_relations(bad)


def test_a_clipping_subject_is_flagged_with_the_figure(recording, config):
    x, fs = sf.read(recording / "session.wav")
    sf.write(recording / "session.wav", np.clip(x * 4.0, -1.0, 1.0), fs, subtype="PCM_16")
    out = analyse(recording, config)
    reason = out["subject"]["reason"].iloc[0]
    share = float(out["diagnostics"]["clipped_fraction"].mean())
    assert share > 0.01
    assert "clipped: " in reason and "analysis.exclusion.max_subject_clipped_fraction" in reason


def test_an_unclipped_subject_is_not_flagged(recording, config):
    assert "clipped" not in analyse(recording, config)["subject"]["reason"].iloc[0]


# --- locks after kill -9 --------------------------------------------------------------------------


@pytest.mark.parametrize(
    "argv, kind",
    [
        (["/usr/bin/python3", "/usr/local/bin/snakemake", "--cores", "2"], "run"),
        (["snakemake", "-n"], "run"),
        (["python3", "-m", "snakemake", "--cores", "2"], "run"),
        (["python3", "-u", "-m", "snakemake", "--mode", "subprocess", "--cores", "1"], "job"),
        (["python", "/w/.snakemake/scripts/tmpab12.analyse_subject.py"], "job"),
        (["tail", "-f", ".snakemake/log/2026-01-01T000000.snakemake.log"], ""),
        (["vim", "snakemake_notes.txt"], ""),
        (["python3", "tools/check_snakemake.py"], ""),
    ],
)
def test_which_processes_are_snakemake_runs_or_jobs(argv, kind):
    assert process_kind(argv) == kind


def _locked(tmp_path):
    locks = tmp_path / ".snakemake" / "locks"
    locks.mkdir(parents=True)
    (locks / "0.input.lock").write_text("x")
    (locks / "0.output.lock").write_text("x")
    return locks


@pytest.mark.skipif(not os.path.exists("/proc/self/cwd"), reason="needs Linux /proc")
def test_a_killed_runs_job_still_running_is_named_and_keeps_the_lock(tmp_path):
    locks = _locked(tmp_path)
    scripts = tmp_path / ".snakemake" / "scripts"
    scripts.mkdir()
    (scripts / "tmpab12.analyse_subject.py").write_text("import time\ntime.sleep(60)\n")
    job = subprocess.Popen([sys.executable, str(scripts / "tmpab12.analyse_subject.py")], cwd=tmp_path)
    try:
        time.sleep(0.3)
        with pytest.raises(LockHeldError, match=rf"pid {job.pid}: .*analyse_subject.py\)\. Wait for them"):
            clear_stale_locks(tmp_path)
        assert len(list(locks.glob("*.lock"))) == 2
    finally:
        job.kill()
        job.wait()
    assert len(clear_stale_locks(tmp_path)) == 2


@pytest.mark.skipif(not os.path.exists("/proc/self/cwd"), reason="needs Linux /proc")
def test_a_tail_of_the_log_does_not_keep_a_stale_lock(tmp_path):
    _locked(tmp_path)
    log = tmp_path / ".snakemake" / "log" / "2026-01-01T000000.snakemake.log"
    log.parent.mkdir(parents=True)
    log.write_text("")
    tail = subprocess.Popen(["tail", "-f", str(log)], cwd=tmp_path, stdout=subprocess.DEVNULL)
    try:
        time.sleep(0.3)
        assert len(clear_stale_locks(tmp_path)) == 2
    finally:
        tail.kill()
        tail.wait()


@pytest.mark.workflow
@pytest.mark.skipif(not os.path.exists("/proc/self/cwd"), reason="needs Linux /proc")
def test_snakemake_after_a_kill_names_the_jobs_still_running(workflow_copy):
    """The main process gone, a job of its still running: the next snakemake names it, not --unlock."""
    wf = workflow_copy
    _locked(wf.root)
    scripts = wf.root / ".snakemake" / "scripts"
    scripts.mkdir(parents=True)
    (scripts / "tmpab12.analyse_subject.py").write_text("import time\ntime.sleep(120)\n")
    job = subprocess.Popen([sys.executable, str(scripts / "tmpab12.analyse_subject.py")], cwd=wf.root)
    try:
        time.sleep(0.3)
        proc = wf.run("-n", check=False)
        out = proc.stdout + proc.stderr
        assert proc.returncode != 0
        assert f"pid {job.pid}" in out and "Wait for them to finish" in out
        assert "--unlock" not in out
    finally:
        job.kill()
        job.wait()
    proc = wf.run("-n", check=False)
    assert "removed the lock left by an interrupted run" in proc.stdout + proc.stderr
