"""The synthetic stage through real Snakemake runs on a tiny subjects sheet."""

import hashlib

import pandas as pd
import pytest
import soundfile as sf

from modallock.stimuli.session import schedule

SHEET = [
    {"subject_id": "synA", "n_blocks": 1, "synthetic": "pass", "notes": "passes"},
    {"subject_id": "synB", "n_blocks": 1, "seed": 77, "synthetic": "narrow", "notes": "narrow range"},
]
FILES = ("session.wav", "trials.csv", "truth.csv", "truth_trials.csv", "subject.json")

pytestmark = pytest.mark.workflow


def test_stage_synthetic_makes_every_virtual_subject_and_reruns_only_on_change(workflow_copy, config):
    wf = workflow_copy
    wf.write_subjects(SHEET + [{"subject_id": "R01", "n_blocks": 1, "notes": "real: no synthesis"}])
    assert wf.planned_jobs("stage_synthetic").get("synthesize_subject") == 2
    wf.run("stage_synthetic")
    out = wf.root / "results" / "synthetic" / "recordings"
    assert sorted(p.name for p in out.iterdir()) == ["synA", "synB"]
    for subject in ("synA", "synB"):
        folder = out / subject
        assert sorted(p.name for p in folder.iterdir()) == sorted(FILES)
        trial_list = pd.read_csv(wf.root / "stimuli" / "trial_lists" / f"{subject}.csv")
        pd.testing.assert_frame_equal(
            pd.read_csv(folder / "trials.csv"), schedule(trial_list, config["stimuli"], config["session"])
        )
        info = sf.info(folder / "session.wav")
        assert (info.samplerate, info.channels, info.subtype) == (config["synthetic"]["sample_rate_hz"], 1, "PCM_16")
        assert (wf.root / "logs" / "synthetic" / f"{subject}.log").read_text().count("profile") == 1
    kinds = pd.read_csv(out / "synB" / "truth_trials.csv")["kind"]
    assert (kinds == "narrow").sum() > 0.6 * len(kinds)  # the sheet's profile reached the job
    assert not (pd.read_csv(out / "synA" / "truth_trials.csv")["kind"] == "narrow").any()

    # up to date: nothing to do; a changed synthetic setting reruns both, nothing else
    before = hashlib.sha256((out / "synA" / "session.wav").read_bytes()).hexdigest()
    assert wf.planned_jobs("stage_synthetic") == {}
    wf.update_config({"synthetic": {"locking": {"probability": 0.5}}})
    assert wf.planned_jobs("stage_synthetic") == {"synthesize_subject": 2, "stage_synthetic": 1}
    wf.update_config({"synthetic": {"locking": {"probability": config["synthetic"]["locking"]["probability"]}}})
    wf.run("stage_synthetic", "--forcerun", "synthesize_subject")
    assert hashlib.sha256((out / "synA" / "session.wav").read_bytes()).hexdigest() == before


def test_an_unknown_profile_stops_the_job_with_a_clear_message(workflow_copy):
    wf = workflow_copy
    wf.write_subjects([{"subject_id": "synX", "n_blocks": 1, "synthetic": "singer"}])
    proc = wf.run("stage_synthetic", check=False)
    assert proc.returncode != 0
    text = proc.stdout + proc.stderr
    assert "unknown synthetic profile 'singer'" in text and "pass" in text
