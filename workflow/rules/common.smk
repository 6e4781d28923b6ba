# Shared by every stage: the subjects sheet, subject discovery, the targets of `all`,
# and the package sources each rule depends on (so a change to the package code that
# a rule's script imports reruns that rule; Snakemake alone only watches the script file).
import os
from pathlib import Path

import modallock
from snakemake.logging import logger
from modallock.codeinputs import ClosureCache
from modallock.config import pick
from modallock.locks import LockHeldError, clear_stale_locks
from modallock.sheets import read_subjects, subject_channel

# A run killed with kill -9 leaves its lock: remove it when no other Snakemake works here,
# so that the next run simply carries on (the profile's rerun-incomplete redoes the job).
# Only the main process decides: a cluster job parses the workflow too, on a node that
# cannot see the main run's process.
# If jobs of the killed run still write their outputs, say which and to wait for them.
if workflow.is_main_process:
    try:
        _removed = clear_stale_locks()
    except LockHeldError as _exc:
        from snakemake.exceptions import WorkflowError

        raise WorkflowError(str(_exc))
    if _removed:
        logger.warning(
            "removed the lock left by an interrupted run (no other Snakemake process works in this "
            "directory); its unfinished jobs are run again"
        )

# Jobs run in parallel, one per core: each job's numpy/scipy should use one thread (idle
# BLAS worker threads otherwise spin and take CPU from the job beside them).
for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")


# The report's categories (`snakemake --report`), one per stage; every rule file names
# its category through this table, so the report's sections are defined once.
REPORT = {
    "headline": "0. Headline",
    "provenance": "0. Provenance",
    "stimuli": "1. Stimuli",
    "subjects": "2. Subjects",
    "stats": "3. Statistics",
    "montecarlo": "4. Monte Carlo",
    "simulation": "5. Simulation",
    "insilico": "6. In silico",
}

# The software environment of every step, for `snakemake --software-deployment-method conda`
# (each rule's conda directive names it; the path is relative to the rule files' folder).
CONDA_ENV = "../envs/modallock.yaml"

# The exact versions the documented figures were measured with (requirements/make_lock.py);
# results/provenance.json lists every installed version that differs from it.
LOCK_FILE = "requirements/lock.txt"

SUBJECTS = read_subjects(config["subjects_sheet"])
# Real subjects listed in the sheet: trial list + session playback to record with.
PLAYBACK_SUBJECTS = list(SUBJECTS.index[SUBJECTS["synthetic"] == ""])
# Virtual subjects of the synthetic cohort: trial list + synthetic recording.
SYNTHETIC_SUBJECTS = list(SUBJECTS.index[SUBJECTS["synthetic"] != ""])
TRIAL_LIST_SUBJECTS = list(SUBJECTS.index)

# Every stage appends the files it makes for the default target.
ALL_TARGETS = []

# The package sources of this checkout (not of wherever modallock happens to be installed),
# relative to the working directory: the rules' code inputs name them so, and a project folder
# moved or copied with its results has nothing to redo.
SRC_DIR = Path(os.path.relpath(Path(workflow.basedir, "src")))
if Path(modallock.__file__).resolve().parent != (SRC_DIR / "modallock").resolve():
    logger.warning(
        f"modallock is imported from {Path(modallock.__file__).parent}, not from this workflow's "
        f"{SRC_DIR / 'modallock'}: jobs run that copy's code. Install from this checkout: "
        f"python3 -m pip install -e {workflow.basedir}"
    )


_CLOSURES = ClosureCache(
    str(Path(workflow.basedir, "workflow", "scripts")), str(SRC_DIR), ".snakemake/modallock/code_inputs.json"
)


def script_code(script):
    """A rule's ``code`` input: the package modules its script imports, transitively."""
    return _CLOSURES(script)


def pick_config(*keys, under=None):
    """Exactly the named config values, nested as in the config (``modallock.config.pick``).

    Every rule's ``params`` name only what its script reads: Snakemake's ``params`` trigger
    then reruns a job when a value it reads changes, and only then (docs/development.md,
    "Narrow params"; tests/workflow/test_narrow_params.py).
    """
    return pick(config, *keys, under=under, source=" + ".join(map(str, workflow.configfiles)))


def recordings_config(subject, drop=()):
    """``config['recordings']`` less the keys ``drop``, with the subject's channel (the subjects
    sheet's, else recordings.channel)."""
    out = {k: v for k, v in config["recordings"].items() if k not in drop}
    out["channel"] = subject_channel(SUBJECTS, subject, config["recordings"]["channel"])
    return out


def subject_seed_of(subject):
    """The seed of a subject's trial list: from the sheet, else derived from the id."""
    import pandas as pd
    from modallock.stimuli.trials import subject_seed

    given = SUBJECTS.loc[subject, "seed"]
    return subject_seed(subject, config["seed"]) if pd.isna(given) else int(given)


onstart:
    # Under the Slurm profile: a slurm_account that is not the user's stops the run here, with
    # the valid accounts, instead of at submission (where a subject's group job hangs for ever).
    if workflow.is_main_process and getattr(workflow.executor_plugin, "name", None) == "slurm":
        from snakemake.exceptions import WorkflowError
        from modallock.cluster import account_error, invalid_accounts, user_slurm_accounts

        # the accounts the jobs of this run will be submitted with (resources evaluated per job)
        _requested = {
            job.rule.name: str(job.resources.get("slurm_account"))
            for job in workflow.dag.needrun_jobs()
            if not job.is_local and job.resources.get("slurm_account")
        }
        _valid = user_slurm_accounts() if _requested else None
        if _valid is not None and invalid_accounts(_requested, _valid):
            raise WorkflowError(account_error(invalid_accounts(_requested, _valid), _valid))
