# Shared by every stage: the subjects sheet, subject discovery, the targets of `all`,
# and the package sources each rule depends on (so a change to the package code that
# a rule calls reruns that rule; Snakemake alone only watches the script file).
import os
from pathlib import Path

import modallock
from modallock.sheets import read_subjects

# Jobs run in parallel, one per core: each job's numpy/scipy should use one thread (idle
# BLAS worker threads otherwise spin and take CPU from the job beside them).
for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

# Stages after stimuli, included in this order when their rule file exists.
STAGES = [
    s for s in ("synthetic", "analysis", "stats", "simulation", "report")
    if Path(workflow.basedir, "workflow", "rules", f"{s}.smk").exists()
]

SUBJECTS = read_subjects(config["subjects_sheet"])
# Real subjects listed in the sheet: trial list + session playback to record with.
PLAYBACK_SUBJECTS = list(SUBJECTS.index[SUBJECTS["synthetic"] == ""])
# Virtual subjects of the synthetic cohort: trial list + synthetic recording.
SYNTHETIC_SUBJECTS = list(SUBJECTS.index[SUBJECTS["synthetic"] != ""])
TRIAL_LIST_SUBJECTS = list(SUBJECTS.index)

# Every stage appends the files it makes for the default target.
ALL_TARGETS = []

_PACKAGE_DIR = Path(modallock.__file__).resolve().parent


def package_sources(*modules):
    """Source files of package modules (``"stimuli"``, ``"simulator"`` = whole subpackage).

    Listed as a rule's ``code`` input so that editing them reruns the rule.
    """
    files = []
    for name in modules:
        path = _PACKAGE_DIR.joinpath(*name.split("."))
        if path.is_dir():
            files.extend(sorted(str(p) for p in path.rglob("*.py")))
        else:
            files.append(str(path.with_suffix(".py")))
    return files


def subject_seed_of(subject):
    """The seed of a subject's trial list: from the sheet, else derived from the id."""
    import pandas as pd
    from modallock.trials import subject_seed

    given = SUBJECTS.loc[subject, "seed"]
    return subject_seed(subject, config["seed"]) if pd.isna(given) else int(given)
