"""The Slurm profile on a real (local, one-node) Slurm: end to end, outputs as a local run's.

Needs the cluster of ``tests/cluster/setup_local_slurm.sh`` (.ci/run sets it up; as root on
Debian 12). The tests never install anything: where that cluster is not set up they are
skipped with the reason. Two kinds of cluster are covered:

1. with job accounting (slurmdbd): the profile as shipped (status by ``sacct``), with its
   ``slurm_account`` line set, on the tiny whole pipeline of tests/workflow/test_pipeline.py (three synthetic subjects);
   every file of ``results/`` byte-identical to its local ``--cores 2`` run (``tiny_run``);
2. without accounting (``sacct`` fails there): the same profile with ``squeue`` as the status
   command, on the synthetic cohort's stage of two of them; again identical to the local run;
3. a wrong ``slurm_account``: the run stops at its start, naming the valid accounts.

Every Snakemake run is under ``timeout -k`` (plain SIGTERM makes Snakemake wait for its running
jobs), so a run that never ends, the failure of the executor's sacct on a cluster without
accounting, fails the test instead of hanging CI.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from modallock.reproduce import comparable_bytes, differing_outputs, output_files

from ..conftest import PROJECT, TINY_PIPELINE_GROUP, WorkflowCopy
from ..workflow.test_pipeline import small_pipeline, tiny_pipeline

# the tiny pipeline on a real Slurm: in the long set (README, Tests); its local reference is the
# pipeline tests' run (tiny_run in tests/conftest.py)
pytestmark = [pytest.mark.cluster, pytest.mark.workflow, pytest.mark.long, pytest.mark.xdist_group(TINY_PIPELINE_GROUP)]

SETUP = PROJECT / "tests" / "cluster" / "setup_local_slurm.sh"
SLURM_CONF = Path("/etc/slurm/slurm.conf")
ACCOUNT = "modallock"  # made by the setup script
#: the executor's log folder of a group job: the group's name and its rules
SUBJECT_CHAIN = "group_subject_analyse_subject_formants_subject_glide_figure_synthesize_subject"
#: seconds a Snakemake run under the Slurm profile may take before it is killed
RUN_TIMEOUT_S = 420


def setup_cluster(accounting: str) -> None:
    """(Re)configure the local Slurm with ``accounting`` ('slurmdbd' or 'none'); fail if it cannot."""
    proc = subprocess.run([str(SETUP), "--accounting", accounting], capture_output=True, text=True, timeout=300)
    if proc.returncode != 0:
        pytest.fail(f"{SETUP.name} --accounting {accounting} failed ({proc.returncode}):\n{proc.stderr[-3000:]}")


@pytest.fixture(scope="module")
def local_slurm():
    """The local Slurm with accounting, or a skip saying why there is none."""
    if os.geteuid() != 0:
        pytest.skip("the local Slurm tests run as root (tests/cluster/setup_local_slurm.sh starts its daemons)")
    if shutil.which("sbatch") is None or not SLURM_CONF.exists():
        pytest.skip("no local Slurm: run `sudo tests/cluster/setup_local_slurm.sh` first (.ci/run does)")
    if "setup_local_slurm.sh" not in SLURM_CONF.read_text().splitlines()[0]:
        pytest.skip(f"{SLURM_CONF} is not the local test cluster's (a real cluster's is left alone)")
    setup_cluster("slurmdbd")
    yield
    setup_cluster("slurmdbd")


def run_snakemake(wf: WorkflowCopy, *args: str) -> subprocess.CompletedProcess:
    cmd = ["timeout", "-k", "20", str(RUN_TIMEOUT_S), sys.executable, "-m", "snakemake", *args]
    return subprocess.run(cmd, cwd=wf.root, env=wf.env, capture_output=True, text=True)


def assert_ok(proc: subprocess.CompletedProcess, what: str) -> None:
    if proc.returncode != 0:
        timed_out = " (killed by timeout: the run did not end)" if proc.returncode in (124, 137) else ""
        pytest.fail(f"{what} exited {proc.returncode}{timed_out}:\n{proc.stderr[-5000:]}")


def slurm_jobs(wf: WorkflowCopy) -> dict[str, int]:
    """Slurm jobs of a run by rule or group: the job logs kept under logs/slurm/."""
    logs = wf.root / "logs" / "slurm"
    counts: dict[str, int] = {}
    for log in logs.rglob("*.log") if logs.is_dir() else []:
        kind = log.relative_to(logs).parts[0]
        counts[kind] = counts.get(kind, 0) + 1
    return counts


@pytest.fixture(scope="module")
def local_run(local_slurm, tiny_run):
    """The tiny pipeline run locally with --cores 2 (the reference; shared, never changed)."""
    return tiny_run


def test_profile_with_accounting_runs_the_tiny_pipeline_as_locally(tmp_path, local_run):
    wf = WorkflowCopy(tmp_path / "wf")
    tiny_pipeline(wf)
    # what docs/cluster.md tells a user to do: set the account in the profile
    profile = wf.root / "profiles" / "slurm" / "config.yaml"
    text = profile.read_text()
    assert '# slurm_account: "my_project"' in text
    profile.write_text(text.replace('# slurm_account: "my_project"', f'slurm_account: "{ACCOUNT}"'))

    proc = run_snakemake(wf, "--workflow-profile", "profiles/slurm")
    assert_ok(proc, "the run under profiles/slurm (accounting on, sacct)")

    assert differing_outputs(local_run.root / "results", wf.root / "results") == []
    assert len(output_files(wf.root / "results")) > 50
    jobs = slurm_jobs(wf)
    # one Slurm job per synthetic subject for its chain (synthesis, analysis, figure); the
    # trial lists are local
    assert jobs.get(SUBJECT_CHAIN) == 3, jobs  # v1, v2, v3 of tiny_pipeline
    assert not any(k.startswith(("rule_synthesize", "rule_analyse", "rule_glide")) for k in jobs), jobs
    # the simulator's glides and predicted trajectories are Slurm jobs of their own, one per
    # glide (or vowel) and variant
    sim = wf.read_config()["simulator"]
    n_sources = len(sim["sources"])
    assert jobs.get("rule_simulate_glide") == len(sim["glides"]) * n_sources, jobs
    assert jobs.get("rule_simulate_predicted") == len(sim["predicted_vowels"]) * n_sources, jobs
    # the short rules ran in the main process
    for local_rule in (
        "analysis_aggregate",
        "stats_table1",
        "provenance",
        "session_playback",
        "stimuli_figures",
        "trial_list",
        "stimuli",
        "simulation_kernels",
        "simulation_calibrate",
        "simulation_physics",
    ):
        assert f"rule_{local_rule}" not in jobs, jobs
    # Slurm's accounting saw the jobs, charged to the profile's account, all completed
    sacct = subprocess.run(
        ["sacct", "-X", "-n", "-P", "--starttime", "now-1hour", "--format=JobName,Account,State"],
        capture_output=True,
        text=True,
        check=True,
    ).stdout
    run_id = next(
        line.split("SLURM run ID: ")[1].split()[0] for line in proc.stderr.splitlines() if "SLURM run ID: " in line
    )
    ours = [line.split("|") for line in sacct.splitlines() if line.startswith(run_id)]
    assert len(ours) == sum(jobs.values()), (ours, jobs)
    assert {(account, state) for _, account, state in ours} == {(ACCOUNT, "COMPLETED")}

    # nothing left to do: the second invocation submits nothing
    again = run_snakemake(wf, "--workflow-profile", "profiles/slurm", "-n")
    assert_ok(again, "the dry rerun")
    assert "Nothing to be done" in again.stdout + again.stderr


def test_without_accounting_the_squeue_status_command_finishes(tmp_path, local_run):
    wf = WorkflowCopy(tmp_path / "wf")
    small_pipeline(wf)
    setup_cluster("none")
    try:
        config = subprocess.run(["scontrol", "show", "config"], capture_output=True, text=True, check=True).stdout
        assert "accounting_storage/none" in config
        proc = run_snakemake(
            wf, "--workflow-profile", "profiles/slurm", "--slurm-status-command", "squeue", "stage_synthetic"
        )
    finally:
        setup_cluster("slurmdbd")
    assert_ok(proc, "the run under profiles/slurm without accounting (squeue)")
    made = output_files(wf.root / "results")
    assert "synthetic/recordings/v2/session.wav" in made and len(made) == 10
    differing = [
        f for f in made if comparable_bytes(wf.root / "results" / f) != comparable_bytes(local_run.root / "results" / f)
    ]
    assert differing == []
    # one job per synthetic subject: its session (the trial lists are local; P01's is not needed)
    assert slurm_jobs(wf) == {"group_subject_synthesize_subject": 2}


def test_a_wrong_account_stops_the_run_before_any_job_with_the_valid_accounts(tmp_path, local_slurm):
    wf = WorkflowCopy(tmp_path / "wf")
    small_pipeline(wf)
    profile = wf.root / "profiles" / "slurm" / "config.yaml"
    profile.write_text(profile.read_text().replace('# slurm_account: "my_project"', 'slurm_account: "no_such_account"'))
    # a subject's chain is a group job, whose submission error the plugin loses (the run would hang)
    proc = run_snakemake(wf, "--workflow-profile", "profiles/slurm", "stage_synthetic")
    assert proc.returncode == 1, proc.stderr[-3000:]
    assert "slurm_account 'no_such_account' (asked for by synthesize_subject)" in proc.stderr
    assert f"Your accounts: {ACCOUNT}" in proc.stderr and "profiles/slurm/config.yaml" in proc.stderr
    assert slurm_jobs(wf) == {} and output_files(wf.root / "results") == []
