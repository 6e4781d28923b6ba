"""The formants stage through real snakemake runs in a temporary copy of the workflow."""

from __future__ import annotations

import json

import pandas as pd
import parselmouth
import pytest

from modallock.formants.locking import GLIDE_F1_COLUMNS
from modallock.formants.subject import FORMANT_COLUMNS

pytestmark = pytest.mark.workflow


def test_one_virtual_subject_from_recording_to_formants_and_a_config_edit_reruns_only_them(workflow_copy):
    wf = workflow_copy
    wf.write_subjects([{"subject_id": "syn01", "n_blocks": 1, "synthetic": "pass", "notes": "tiny"}])
    # (the statistics read dr.csv: with one subject they have no mixed model and stop)
    targets = ("stage_formants", "results/glides/all.csv", "results/glides/dr.csv", "results/textgrids/syn01.TextGrid")
    wf.run(*targets)
    table = pd.read_csv(wf.root / "results/formants/syn01.csv", dtype={"trial": "Int64"})
    assert list(table.columns) == list(FORMANT_COLUMNS)
    assert len(table) == 2 * (24 + 2)  # two methods x (24 glides + 2 pooled rows)
    truth = json.loads((wf.root / "results/synthetic/recordings/syn01/subject.json").read_text())["formants_hz"]
    pooled = table[table["trial"].isna() & (table["method"] == "sweep")].set_index("vowel")["f1_hz"]
    for vowel, f1 in pooled.items():
        assert abs(f1 / truth[vowel][0] - 1) <= 0.03
    both = pd.read_csv(wf.root / "results/formants/all.csv", dtype={"trial": "Int64"})
    pd.testing.assert_frame_equal(both, table)
    assert (wf.root / "logs/formants/syn01.log").is_file()
    assert wf.planned_jobs(*targets) == {}
    # all.csv is the DR's table (what the statistics read) with the F1 columns after its own
    dr = pd.read_csv(wf.root / "results/glides/dr.csv")
    glides = pd.read_csv(wf.root / "results/glides/all.csv")
    assert list(glides.columns) == list(dr.columns) + list(GLIDE_F1_COLUMNS)
    pd.testing.assert_frame_equal(glides[list(dr.columns)], dr)
    assert (glides["f1_hz"] == pooled[glides["vowel"]].to_numpy()).all()
    on_i = glides[glides["vowel"] == "i"]
    assert on_i["t_f1_cross_reference_s"].notna().all() and on_i["lock_at_f1_s"].notna().all()
    # the TextGrid: the DR's tiers and the F1 tier at the crossings, as Praat reads it
    grid = parselmouth.read(str(wf.root / "results/textgrids/syn01.TextGrid"))
    n_tiers = parselmouth.praat.call(grid, "Get number of tiers")
    assert parselmouth.praat.call(grid, "Get tier name", n_tiers) == "F1"
    n_points = parselmouth.praat.call(grid, "Get number of points", n_tiers)
    assert n_points == glides[["t_f1_cross_reference_s", "t_f1_cross_s"]].notna().sum().sum()
    # a formants setting reruns the formants jobs only: not the analysis (dr.csv stays as it is)
    wf.update_config({"formants": {"floor_margin_db": 15.0}})
    assert wf.planned_jobs(*targets) == {
        "formants_subject": 1,
        "formants_figure": 1,
        "formants_aggregate": 1,
        "formants_locking": 1,
        "stage_formants": 1,
    }
    assert (wf.root / "results/figures/formants/syn01.png").stat().st_size > 10_000
    # one subject: the locking table and its Table 1, no mixed model (it needs two subjects)
    glides = pd.read_csv(wf.root / "results/formants/glides.csv")
    assert len(glides) == 24 and glides["lock_at_f1_i_s"].notna().all()
    assert pd.read_csv(wf.root / "results/formants/lock_lme.csv").empty
    assert "needs 2 subjects" in (wf.root / "logs/formants/locking.log").read_text()
