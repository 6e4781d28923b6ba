"""Real recordings brought in through real snakemake runs: content-checked inputs, one bad
subject beside a good one, interrupted runs, the exclusions sheet, alignment, what the
run says about folders it does not analyse, and config errors at workflow start."""

from __future__ import annotations

import hashlib
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import soundfile as sf
import yaml

from ..conftest import WorkflowCopy
from .conftest import write_recording

# minutes of real Snakemake runs: in the long set (README, Tests)
pytestmark = [pytest.mark.workflow, pytest.mark.long]

REAL_ONLY = [{"subject_id": "P01", "n_blocks": 1, "notes": "real, not recorded yet"}]


def digest(root: Path, folders=("results",)) -> dict[str, str]:
    return {
        str(p.relative_to(root)): hashlib.sha256(p.read_bytes()).hexdigest()
        for f in folders
        for p in sorted((root / f).rglob("*"))
        if p.is_file() and p.suffix not in (".png", ".svg") and p.name != "provenance.json"
    }


@pytest.fixture(scope="module")
def analysed(tmp_path_factory, passing_recording) -> WorkflowCopy:
    """One real subject, R01 (the passing prototype), through ``stage_analysis`` (shared: the
    tests clone it before they change anything)."""
    wf = WorkflowCopy(tmp_path_factory.mktemp("analysed") / "wf")
    wf.write_subjects(REAL_ONLY)
    shutil.copytree(passing_recording, wf.root / "recordings" / "R01")
    wf.run("stage_analysis")
    return wf


def test_replaced_recording_with_an_older_time_stamp_is_analysed_again(analysed, config, tmp_path):
    wf = analysed.clone(tmp_path / "wf")
    folder = wf.root / "recordings" / "R01"
    before = pd.read_csv(wf.root / "results/glides/R01.csv")
    assert pd.read_csv(wf.root / "results/subjects/R01.csv")["qualified"].iloc[0]
    # another take, exported earlier: cp -p keeps its older time stamp
    other = tmp_path / "other"
    write_recording(other, config["stimuli"], seed=7, behaviour="narrow")
    old = time.time() - 86400
    os.utime(other / "session.wav", (old, old))
    subprocess.run(["cp", "-p", str(other / "session.wav"), str(folder / "session.wav")], check=True)
    assert (folder / "session.wav").stat().st_mtime < (wf.root / "results/glides/R01.csv").stat().st_mtime
    proc = wf.run("-n", "stage_analysis")
    assert "analyse_subject" in proc.stdout and "Params have changed" in proc.stdout + proc.stderr
    wf.run("stage_analysis")
    after = pd.read_csv(wf.root / "results/subjects/R01.csv")
    assert not after["qualified"].iloc[0]  # the new verdict, not the old one
    assert not pd.read_csv(wf.root / "results/glides/R01.csv")["dr"].equals(before["dr"])


def test_a_file_outside_the_folder_is_refused_and_named_files_are_inputs(workflow_copy, copy_recording, tmp_path):
    wf = workflow_copy
    wf.write_subjects(REAL_ONLY)
    folder = copy_recording(wf.root / "recordings" / "NEW2")
    outside = tmp_path / "elsewhere.wav"
    shutil.copy(folder / "session.wav", outside)
    trials = pd.read_csv(folder / "trials.csv")
    trials["file"] = str(outside)
    trials.to_csv(folder / "trials.csv", index=False)
    proc = wf.run("results/glides/all.csv", check=False)
    assert proc.returncode != 0
    assert f"file '{outside}' is not inside recordings/NEW2; name the WAV by its path relative" in proc.stderr
    # named inside the folder: the WAV is an input of the job (a change to it reruns the subject)
    (folder / "takes").mkdir()
    shutil.move(outside, folder / "takes" / "all.wav")
    trials["file"] = "takes/all.wav"
    trials.to_csv(folder / "trials.csv", index=False)
    wf.run("results/glides/all.csv")
    assert wf.planned_jobs("results/glides/all.csv") == {}
    x, fs = sf.read(folder / "takes" / "all.wav")
    sf.write(folder / "takes" / "all.wav", 0.5 * x, fs)
    assert wf.planned_jobs("results/glides/all.csv").get("analyse_subject") == 1


def test_one_bad_subject_never_stops_the_others(workflow_copy, copy_recording):
    wf = workflow_copy
    wf.write_subjects(REAL_ONLY)
    copy_recording(wf.root / "recordings" / "GOOD1")
    bad = copy_recording(wf.root / "recordings" / "BAD1")
    x, fs = sf.read(bad / "session.wav")
    sf.write(bad / "session.wav", x[::2], fs // 2)  # 8 kHz
    # a plain run, as a user types it: the workflow profile supplies keep-going
    cmd = [sys.executable, "-m", "snakemake", "stage_analysis"]
    proc = subprocess.run(cmd, cwd=wf.root, capture_output=True, text=True, env=wf.env, timeout=900)
    text = proc.stdout + proc.stderr
    assert proc.returncode != 0
    assert "Using workflow specific profile" in text
    assert "recordings/BAD1/session.wav: sample rate 8000 Hz is below the minimum 16000 Hz" in text
    for out in ("results/glides/GOOD1.csv", "results/subjects/GOOD1.csv", "results/figures/glides/GOOD1.png"):
        assert (wf.root / out).is_file(), out
    assert not (wf.root / "results/glides/BAD1.csv").exists()


def _kill_during(wf: object, target: str, log: Path, ready: str, *args: str, delay_s: float = 0.3) -> None:
    """Start ``snakemake --cores 1 target``, kill -9 its whole process group ``delay_s``
    after ``log`` holds ``ready`` (the job is working), and wait for it to die."""
    cmd = [sys.executable, "-m", "snakemake", "--cores", "1", target, *args]
    proc = subprocess.Popen(
        cmd, cwd=wf.root, env=wf.env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True
    )
    try:
        deadline = time.monotonic() + 600
        while time.monotonic() < deadline:
            if log.is_file() and ready in log.read_text(errors="replace"):
                break
            if proc.poll() is not None:
                pytest.fail(f"snakemake ended (rc {proc.returncode}) before {log} showed {ready!r}")
            time.sleep(0.05)
        else:
            pytest.fail(f"{log} never showed {ready!r}")
        time.sleep(delay_s)
        os.killpg(proc.pid, signal.SIGKILL)
    finally:
        proc.wait(timeout=60)


def test_kill_9_during_an_analysis_job_recovers_to_identical_outputs(analysed, tmp_path):
    wf = analysed.clone(tmp_path / "wf")
    reference = digest(wf.root)
    shutil.rmtree(wf.root / "results")
    _kill_during(wf, "stage_analysis", wf.root / "logs/analysis/analyse_R01.log", "validated")
    assert digest(wf.root) != reference  # the run was cut short
    wf.run("stage_analysis")  # --cores 2, the profile's rerun-incomplete
    assert digest(wf.root) == reference


TINY_SIM = {
    "simulator": {"calibration": {"n_points": 12, "glide_s": 1.0, "settle_s": 0.2}, "settle_s": 0.2},
}
TINY_GLIDES = {
    "short_rise": {"vowel": "oe", "f_start_hz": 500.0, "f_end_hz": 700.0, "duration_s": 12.0, "feedback": True}
}


def test_kill_9_during_a_simulator_job_recovers_to_identical_outputs(workflow_copy):
    wf = workflow_copy
    wf.write_subjects(REAL_ONLY)
    wf.update_config(TINY_SIM)
    cfg = wf.read_config()
    cfg["simulator"]["glides"] = TINY_GLIDES
    cfg["report"]["locking_sketch"] = {"rise": "short_rise", "fall": "short_rise"}
    wf.config_path.write_text(yaml.safe_dump(cfg, sort_keys=False, allow_unicode=True))
    target = "results/simulation/glides/short_rise.csv"
    wf.run(target)
    reference = digest(wf.root)
    glides = wf.root / "results/simulation/glides"
    shutil.rmtree(glides)
    log = wf.root / "logs/simulation/glide_short_rise.log"
    log.unlink()
    # the job's log opens when it starts (its one line is written at the end): kill 0.5 s in
    _kill_during(wf, target, log, "", delay_s=0.5)
    assert not (glides / "short_rise.csv").exists()  # the run was cut short
    wf.run(target)
    assert digest(wf.root) == reference


def test_exclusions_rerun_only_the_aggregate_and_the_statistics(analysed, copy_recording, tmp_path):
    wf = analysed.clone(tmp_path / "wf")
    copy_recording(wf.root / "recordings" / "R02")
    targets = ("results/glides/all.csv", "results/stats/table1.csv", "results/figures/glides/R01.png")
    wf.run(*targets)
    sheet = wf.root / "config" / "exclusions.tsv"
    sheet.write_text(sheet.read_text() + "R02\t3\tsubject laughed\n")
    # (formants_locking joins the F1 columns to the new dr.csv: all.csv)
    assert wf.planned_jobs(*targets) == {"analysis_aggregate": 1, "stats_table1": 1, "formants_locking": 1}
    wf.run(*targets)
    glides = pd.read_csv(wf.root / "results/glides/all.csv").set_index(["subject", "trial"])
    assert glides.loc[("R02", 3), "exclusion_reason"] == "manual: subject laughed"
    assert not glides.loc[("R02", 3), "included"] and glides["included"].sum() == 15
    assert pd.read_csv(wf.root / "results/stats/table1.csv")["n"].iloc[:8].sum() == 15
    # an unknown trial: the aggregate stops naming the row
    sheet.write_text(sheet.read_text() + "R01\t99\ttypo\n")
    proc = wf.run(*targets, check=False)
    assert proc.returncode != 0
    assert "exclusions.tsv, line 4: subject R01 has no trial 99" in proc.stdout + proc.stderr


def test_folders_not_analysed_are_named_in_the_dry_run(workflow_copy, copy_recording):
    wf = workflow_copy
    wf.write_subjects(REAL_ONLY)
    copy_recording(wf.root / "recordings" / "NEW2")
    (wf.root / "recordings/NEW2/trials.csv").rename(wf.root / "recordings/NEW2/Trials.csv")
    copy_recording(wf.root / "recordings" / "batch1" / "NEW3")
    proc = wf.run("-n", "stage_analysis")
    text = proc.stdout + proc.stderr
    assert "recordings/NEW2 is not analysed: it has 'Trials.csv'" in text
    assert "recordings/batch1 is not analysed: it holds subject folders one level down" in text


@pytest.mark.parametrize(
    "edit, message",
    [
        (
            lambda t: t.replace("    pitch_floor_hz: 200.0\n", "    pitch_floor_hz: 500.0\n", 1),
            "analysis.pitch.pitch_floor_hz (500) must be below analysis.pitch.pitch_ceiling_hz (400)",
        ),
        (
            lambda t: t.replace("    margin_after_s: 0.25\n", "    margin_after_s: 0.25\n    margin_after_s: 0.5\n"),
            "key 'margin_after_s' is written twice",
        ),
        (lambda t: t.replace("  gamma: 1.148698354997035\n", "  gamma: 1.9\n", 1), "analysis.dr.gamma (1.9)"),
    ],
    ids=["floor_above_ceiling", "key_twice", "gamma"],
)
def test_config_errors_stop_the_workflow_at_start(workflow_copy, edit, message):
    wf = workflow_copy
    text = wf.config_path.read_text()
    changed = edit(text)
    assert changed != text
    wf.config_path.write_text(changed)
    proc = wf.run("-n", check=False)
    assert proc.returncode != 0 and message in proc.stdout + proc.stderr


def test_alignment_in_the_workflow(workflow_copy, config):
    """recordings.align with a loopback channel: the playback the workflow made, a recording
    started 6.5 s before it on a clock 60 ppm fast; the analysis uses the aligned onsets."""
    from .test_alignment import FS

    wf = workflow_copy
    wf.write_subjects([{"subject_id": "P01", "n_blocks": 1}])
    wf.update_config({"stimuli": {"sample_rate_hz": FS}, "recordings": {"align": True, "sync_channel": 1}})
    wf.run("stimuli/sessions/P01.wav")
    play, fs = sf.read(wf.root / "stimuli/sessions/P01.wav")
    sched = pd.read_csv(wf.root / "stimuli/sessions/P01.csv")
    from .test_alignment import make_recording

    stimuli_cfg = {**config["stimuli"], "sample_rate_hz": FS}
    true_onsets = make_recording(wf.root / "recordings/P01", (play, sched, stimuli_cfg), 6.5, 60.0)
    wf.run("stage_analysis")
    est = pd.read_csv(wf.root / "results/alignment/P01.csv")
    assert list(est.columns) == ["subject", "file", "offset_s", "drift_ppm", "confidence", "method"]
    assert abs(est["offset_s"].iloc[0] - 6.5) < 0.001 and abs(est["drift_ppm"].iloc[0] - 60.0) < 5
    aligned = pd.read_csv(wf.root / "results/alignment/P01_trials.csv")
    np.testing.assert_allclose(aligned["glide_onset_s"], true_onsets, atol=0.001)
    glides = pd.read_csv(wf.root / "results/glides/P01.csv")
    assert len(glides) == 24 and glides["full"].mean() > 0.9
    assert pd.read_csv(wf.root / "results/subjects/P01.csv")["qualified"].iloc[0]


def test_parsing_the_workflow_loads_neither_praat_nor_numba(workflow_copy):
    wf = workflow_copy
    cmd = [sys.executable, "-X", "importtime", "-m", "snakemake", "-n", "-q"]
    proc = subprocess.run(cmd, cwd=wf.root, capture_output=True, text=True, env=wf.env, timeout=300)
    assert proc.returncode == 0, proc.stderr[-3000:]
    imported = {line.rsplit("|", 1)[-1].strip() for line in proc.stderr.splitlines() if line.startswith("import time")}
    assert "modallock.analysis.layout" in imported
    assert not {"parselmouth", "numba"} & imported
