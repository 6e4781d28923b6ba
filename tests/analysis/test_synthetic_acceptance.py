"""Acceptance of the analysis on a small synthetic cohort, through a real snakemake run
(trial lists -> synthetic recordings -> analysis), against the cohort's truth.csv:

* median absolute f0 error on voiced frames < 1 %;
* DR from the extracted f0 within 0.02 of the DR of the true trajectory for >= 95 % of
  the full glides;
* the disqualified virtual subjects are found, and no passing one.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from modallock.analysis.accuracy import dr_errors, f0_errors

# minutes of real Snakemake runs: in the long set (README, Tests)
pytestmark = [pytest.mark.workflow, pytest.mark.long]

COHORT = [
    {"subject_id": "syn01", "n_blocks": 1, "synthetic": "pass"},
    {"subject_id": "syn02", "n_blocks": 1, "synthetic": "pass"},
    {"subject_id": "syn09", "n_blocks": 1, "synthetic": "octave"},
    {"subject_id": "syn10", "n_blocks": 1, "synthetic": "static"},
    {"subject_id": "syn11", "n_blocks": 1, "synthetic": "narrow"},
]


@pytest.fixture(scope="module")
def cohort(tmp_path_factory):
    from tests.conftest import WorkflowCopy

    wf = WorkflowCopy(tmp_path_factory.mktemp("acceptance") / "wf")
    wf.write_subjects(COHORT)
    wf.run("results/glides/all.csv", "results/subjects.csv", "results/glides/summary.csv")
    return wf


def test_f0_and_dr_accuracy_against_truth(cohort, config):
    glides = pd.read_csv(cohort.root / "results/glides/all.csv")
    dcfg = config["analysis"]["dr"]
    errors, drs = [], []
    for subject in ("syn01", "syn02"):
        truth = pd.read_csv(cohort.root / f"results/synthetic/recordings/{subject}/truth.csv")
        f0 = pd.read_csv(cohort.root / f"results/f0/{subject}.csv")
        errors.append(f0_errors(f0, truth)["rel_error"])
        drs.append(
            dr_errors(
                glides[glides["subject"] == subject],
                truth,
                config["stimuli"]["glide"]["f_low_hz"],
                dcfg["gamma"],
                dcfg["treatment"],
            )
        )
    errors = pd.concat(errors)
    assert len(errors) > 20_000
    assert errors.median() < 0.01
    drs = pd.concat(drs)
    full = drs[drs["full"]]
    assert len(full) >= 40
    assert (full["abs_error"] <= 0.02).mean() >= 0.95


def test_disqualified_subjects_are_found(cohort):
    subjects = pd.read_csv(cohort.root / "results/subjects.csv").set_index("subject")
    assert subjects["qualified"].to_dict() == {
        "syn01": True,
        "syn02": True,
        "syn09": False,
        "syn10": False,
        "syn11": False,
    }
    for subject, pattern in (("syn09", "octave"), ("syn10", "static"), ("syn11", "narrow")):
        assert subjects.loc[subject, "reason"].startswith(f"disqualified ({pattern})")
    glides = pd.read_csv(cohort.root / "results/glides/all.csv")
    assert not glides.loc[glides["subject"].isin(["syn09", "syn10", "syn11"]), "included"].any()
    passing = glides[glides["subject"].isin(["syn01", "syn02"])]
    assert passing["included"].mean() > 0.9
    summary = pd.read_csv(cohort.root / "results/glides/summary.csv")
    total = summary[(summary["subject"] == "qualified") & (summary["vowel"] == "all")].iloc[0]
    assert total["recorded"] == 48 and total["included"] == int(passing["included"].sum())
    assert np.isfinite(passing.loc[passing["included"], "dr"]).all()
