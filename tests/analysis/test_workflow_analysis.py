"""The analysis stage through real snakemake runs in a temporary copy of the workflow."""

from __future__ import annotations

import hashlib
from pathlib import Path

import pandas as pd
import pytest

# minutes of real Snakemake runs: in the long set (README, Tests)
pytestmark = [pytest.mark.workflow, pytest.mark.long]

REAL_ONLY = [{"subject_id": "P01", "n_blocks": 1, "notes": "real, not recorded yet"}]


def tree_hashes(root: Path) -> dict[str, str]:
    return {
        str(p.relative_to(root)): hashlib.sha256(p.read_bytes()).hexdigest()
        for p in sorted(root.rglob("*"))
        if p.is_file()
    }


def test_new_subject_folder_is_analysed_alone_and_recordings_are_untouched(workflow_copy, copy_recording):
    wf = workflow_copy
    wf.write_subjects(REAL_ONLY)
    copy_recording(wf.root / "recordings" / "R01")
    before = tree_hashes(wf.root / "recordings")
    wf.run("stage_analysis")
    glides = pd.read_csv(wf.root / "results/glides/all.csv")
    assert glides["subject"].tolist() == ["R01"] * 8
    for out in (
        "results/f0/R01.csv",
        "results/textgrids/R01.TextGrid",
        "results/figures/glides/R01.png",
        "results/subjects.csv",
        "results/glides/summary.csv",
    ):
        assert (wf.root / out).is_file(), out
    r01_mtime = (wf.root / "results/glides/R01.csv").stat().st_mtime_ns

    # a new subject's folder: only that subject is analysed, the aggregates are updated
    copy_recording(wf.root / "recordings" / "R02")
    before.update({k.replace("R01", "R02", 1): v for k, v in before.items()})
    planned = wf.planned_jobs("stage_analysis")
    # her F1 (the glide pages, all.csv and the TextGrid carry it) and the join to all.csv follow
    assert planned == {
        "analyse_subject": 1,
        "formants_subject": 1,
        "glide_figure": 1,
        "analysis_aggregate": 1,
        "formants_locking": 1,
        "stage_analysis": 1,
    }
    wf.run("stage_analysis")
    glides = pd.read_csv(wf.root / "results/glides/all.csv")
    assert glides.groupby("subject").size().to_dict() == {"R01": 8, "R02": 8}
    assert glides["included"].all()
    subjects = pd.read_csv(wf.root / "results/subjects.csv")
    assert subjects["subject"].tolist() == ["R01", "R02"] and subjects["qualified"].all()
    summary = pd.read_csv(wf.root / "results/glides/summary.csv")
    total = summary[(summary["subject"] == "qualified") & (summary["vowel"] == "all")].iloc[0]
    assert total["recorded"] == 16 and total["included"] == 16
    assert (wf.root / "results/glides/R01.csv").stat().st_mtime_ns == r01_mtime
    # nothing under recordings/ was written, moved or deleted
    assert tree_hashes(wf.root / "recordings") == before
    assert wf.planned_jobs("stage_analysis") == {}


def test_corrupted_wav_stops_with_a_clear_message(workflow_copy, copy_recording):
    wf = workflow_copy
    wf.write_subjects(REAL_ONLY)
    folder = copy_recording(wf.root / "recordings" / "R07")
    (folder / "session.wav").write_bytes(b"RIFF\x00\x10\x00\x00WAVEfmt not a wav file at all" * 50)
    proc = wf.run("results/glides/all.csv", check=False)
    assert proc.returncode != 0
    text = proc.stdout + proc.stderr
    assert "recordings/R07/session.wav cannot be read as audio" in text
    assert "re-export it as a WAV file" in text


def test_malformed_trials_csv_stops_with_a_clear_message(workflow_copy, copy_recording):
    wf = workflow_copy
    wf.write_subjects(REAL_ONLY)
    folder = copy_recording(wf.root / "recordings" / "R08")
    trials = pd.read_csv(folder / "trials.csv")
    trials.loc[3, "vowel"] = "o"
    trials.to_csv(folder / "trials.csv", index=False)
    proc = wf.run("results/glides/all.csv", check=False)
    assert proc.returncode != 0
    assert "recordings/R08/trials.csv, row 4 (line 5): unknown vowel 'o'; use one of a, i" in proc.stdout + proc.stderr


def test_real_folder_with_a_synthetic_subjects_id_is_an_error(workflow_copy, copy_recording):
    wf = workflow_copy
    wf.write_subjects(REAL_ONLY + [{"subject_id": "syn01", "n_blocks": 1, "synthetic": "pass"}])
    copy_recording(wf.root / "recordings" / "syn01")
    proc = wf.run("-n", "results/glides/all.csv", check=False)
    assert proc.returncode != 0
    assert "recordings/syn01 and results/synthetic/recordings/syn01" in proc.stdout + proc.stderr
