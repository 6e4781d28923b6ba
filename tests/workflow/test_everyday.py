"""Everyday use: code changes rerun their rules, the cluster profile plans the same jobs, provenance."""

import json
import pytest

pytestmark = pytest.mark.workflow


@pytest.fixture
def stage1(workflow_copy):
    wf = workflow_copy
    wf.write_subjects([{"subject_id": "T01", "n_blocks": 1}])
    wf.update_config({"stimuli": {"sample_rate_hz": 16000}})
    return wf


def test_a_change_to_package_code_reruns_the_rules_that_call_it(stage1):
    wf = stage1
    package = wf.copy_package()
    wf.run("stage_stimuli")
    assert wf.planned_jobs("stage_stimuli") == {}
    source = package / "trials.py"
    source.write_text(source.read_text() + "\n# an edit to the trial-list code\n")
    planned = wf.planned_jobs("stage_stimuli")
    # the trial list (which calls modallock.trials), the figures summarising it, and the
    # session playback made from it; not the stimuli, which do not call modallock.trials
    assert planned.get("trial_list") == 1 and planned.get("session_playback") == 1
    assert "stimuli" not in planned


def test_slurm_profile_parses_and_plans_the_same_jobs(stage1):
    wf = stage1
    local = wf.planned_jobs("stage_stimuli")
    slurm = wf.planned_jobs("stage_stimuli", "--workflow-profile", "workflow/profiles/slurm")
    assert local and slurm == local


def test_provenance_records_versions_and_config_hash(stage1):
    wf = stage1
    wf.run("results/provenance.json")
    record = json.loads((wf.root / "results/provenance.json").read_text())
    versions = record["versions"]
    for name in ("python", "praat", "numpy", "scipy", "pandas", "statsmodels", "numba", "snakemake"):
        assert versions[name], name
    assert len(record["config_sha256"]) == 64
    assert set(record["git"]) == {"commit", "dirty"}
    # a config change gives a new hash and reruns provenance
    wf.update_config({"session": {"inter_trial_pause_s": 2.0}})
    assert "provenance" in wf.planned_jobs("results/provenance.json")
