"""Stage 1 through a real Snakemake run in a temporary copy of the workflow."""

import pandas as pd
import pytest
import soundfile as sf

pytestmark = pytest.mark.workflow


@pytest.fixture
def tiny(workflow_copy):
    wf = workflow_copy
    wf.write_subjects([{"subject_id": "T01", "n_blocks": 1}, {"subject_id": "T02", "n_blocks": 2, "seed": 5}])
    wf.update_config({"stimuli": {"sample_rate_hz": 16000}, "session": {"inter_trial_pause_s": 0.5}})
    return wf


def test_stimuli_stage_makes_its_files_then_nothing_then_only_what_changed(tiny):
    wf = tiny
    wf.run("stage_stimuli")
    root = wf.root
    manifest = pd.read_csv(root / "stimuli/manifest.csv")
    assert len(manifest) == 8 and all((root / "stimuli" / f).is_file() for f in manifest.file)
    t01 = pd.read_csv(root / "stimuli/trial_lists/T01.csv")
    t02 = pd.read_csv(root / "stimuli/trial_lists/T02.csv")
    assert list(t01.columns) == ["trial", "block", "vowel", "direction", "speed"]
    assert len(t01) == 24 and len(t02) == 48 and t02.block.max() == 2
    for subject, trials in (("T01", t01), ("T02", t02)):
        schedule = pd.read_csv(root / f"stimuli/sessions/{subject}.csv")
        assert list(schedule.columns) == ["trial", "vowel", "direction", "speed", "glide_onset_s"]
        assert schedule[["trial", "vowel", "direction", "speed"]].equals(
            trials[["trial", "vowel", "direction", "speed"]]
        )
        info = sf.info(root / f"stimuli/sessions/{subject}.wav")
        last = schedule.iloc[-1]
        glide_s = 0.5 + (1.5 if last.speed == "fast" else 3.0)
        assert info.samplerate == 16000
        assert info.frames == round((last.glide_onset_s + glide_s + 0.5) * 16000)
        assert (root / f"logs/stimuli/session_{subject}.log").stat().st_size > 0

    # a completed run leaves nothing to do
    assert "Nothing to be done" in (wf.run("-n", "stage_stimuli").stdout + wf.run("-n", "stage_stimuli").stderr)

    # a stimulus parameter reruns the stimuli and what depends on them, not the trial lists
    wf.update_config({"stimuli": {"glide": {"ramp_s": 0.02}}})
    planned = wf.planned_jobs("stage_stimuli")
    assert planned.get("stimuli") == 1 and planned.get("session_playback") == 2
    assert "trial_list" not in planned

    # a new subject makes only that subject's list and session (and updates the trial-list summary)
    wf.update_config({"stimuli": {"glide": {"ramp_s": 0.01}}})
    wf.write_subjects(
        [
            {"subject_id": "T01", "n_blocks": 1},
            {"subject_id": "T02", "n_blocks": 2, "seed": 5},
            {"subject_id": "T03", "n_blocks": 1},
        ]
    )
    planned = wf.planned_jobs("stage_stimuli")
    assert planned == {"trial_list": 1, "session_playback": 1, "stimuli_figures": 1, "stage_stimuli": 1}


def test_bad_subjects_sheet_stops_the_workflow_naming_file_and_row(workflow_copy):
    wf = workflow_copy
    wf.write_subjects([{"subject_id": "T01", "n_blocks": 1}, {"subject_id": "T01", "n_blocks": 2}])
    proc = wf.run("-n", check=False)
    assert proc.returncode != 0
    assert "config/subjects.tsv, row 2 (line 3): duplicate subject_id 'T01'" in proc.stdout + proc.stderr


def test_out_of_range_config_stops_the_workflow_naming_the_key(workflow_copy):
    wf = workflow_copy
    wf.update_config({"stimuli": {"glide": {"constant_part_s": -1}}})
    proc = wf.run("-n", check=False)
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0
    # the key as it is written in config.yaml (modallock.config.check_config at workflow start)
    assert "stimuli.glide.constant_part_s: -1 is less than the minimum of 0" in out
