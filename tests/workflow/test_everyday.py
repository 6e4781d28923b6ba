"""Everyday use: code changes rerun their rules, the cluster profile plans the same jobs, provenance."""

import pytest

from ..conftest import PROJECT

pytestmark = pytest.mark.workflow


@pytest.fixture
def stage1(workflow_copy):
    wf = workflow_copy
    wf.write_subjects([{"subject_id": "T01", "n_blocks": 1}])
    wf.update_config({"stimuli": {"sample_rate_hz": 16000}})
    return wf


def test_a_change_to_package_code_reruns_the_rules_that_call_it(stage1):
    wf = stage1
    package = wf.package
    wf.run("stage_stimuli")
    assert wf.planned_jobs("stage_stimuli") == {}
    source = package / "stimuli" / "trials.py"
    source.write_text(source.read_text() + "\n# an edit to the trial-list code\n")
    planned = wf.planned_jobs("stage_stimuli")
    # the trial list (which calls modallock.stimuli.trials), the figures summarising it, and the
    # session playback made from it; not the stimuli, which do not call modallock.stimuli.trials
    assert planned.get("trial_list") == 1 and planned.get("session_playback") == 1
    assert "stimuli" not in planned


def test_slurm_profile_parses_and_plans_the_same_jobs(stage1):
    wf = stage1
    local = wf.planned_jobs("stage_stimuli")
    slurm = wf.planned_jobs("stage_stimuli", "--workflow-profile", "profiles/slurm")
    assert local and slurm == local


def test_provenance_records_versions_config_hash_and_git_state(config):
    from modallock.report.provenance import collect, config_hash

    record = collect(config, directory=PROJECT)
    for name in ("python", "praat", "numpy", "scipy", "pandas", "statsmodels", "numba", "snakemake"):
        assert record["versions"][name], name
    assert record["config_sha256"] == config_hash(config) and len(record["config_sha256"]) == 64
    changed = {**config, "session": {**config["session"], "inter_trial_pause_s": 2.0}}
    assert config_hash(changed) != config_hash(config)
    assert set(record["git"]) == {"commit", "dirty"}
    if record["git"]["commit"] is not None:  # a git checkout (CI's clone is one)
        assert len(record["git"]["commit"]) == 40 and isinstance(record["git"]["dirty"], bool)


def test_provenance_lists_every_installed_version_that_differs_from_the_lock(tmp_path):
    import platform
    from importlib import metadata

    from modallock.report.provenance import lock_differences

    lock = tmp_path / "lock.txt"
    lock.write_text(
        "# a lock\n# python_version == 0.0.1\n"
        f"numpy=={metadata.version('numpy')}\nPraat_Parselmouth=={metadata.version('praat-parselmouth')}\n"
        "scipy==0.0.0\nno-such-package-anywhere==1.0\n"
    )
    diff = lock_differences(lock)
    assert diff["python"] == {"locked": "0.0.1", "installed": platform.python_version()}
    assert diff["packages"] == {
        "no-such-package-anywhere": {"locked": "1.0", "installed": None},
        "scipy": {"locked": "0.0.0", "installed": metadata.version("scipy")},
    }
    lock.write_text(f"# python_version == {platform.python_version()}\nnumpy=={metadata.version('numpy')}\n")
    assert lock_differences(lock) == {"lock": str(lock), "python": None, "packages": {}}
    lock.write_text("numpy>=1.26\n")
    with pytest.raises(ValueError, match=r"lock.txt, line 1: 'numpy>=1.26' is not an exact pin"):
        lock_differences(lock)


def test_the_shipped_lock_pins_python_praat_and_the_report_extra():
    from modallock.report.provenance import read_lock

    python, pins = read_lock(PROJECT / "requirements" / "lock.txt")
    assert python and python.count(".") == 2
    for name in (
        "praat-parselmouth",
        "numpy",
        "scipy",
        "pandas",
        "statsmodels",
        "numba",
        "snakemake",
        "pygments",
        "pytest",
        "snakefmt",
    ):
        assert name in pins, name
    assert "modallock" not in pins
