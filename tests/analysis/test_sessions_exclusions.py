"""Several sessions per subject, and the researcher's exclusions sheet."""

from __future__ import annotations

import shutil

import numpy as np
import pandas as pd
import pytest

from modallock.analysis.exclusions import apply_exclusions
from modallock.analysis.layout import RecordingError, discover_subjects, recording_inputs
from modallock.analysis.subject import aggregate, analyse_subject
from modallock.design import CONDITIONS
from modallock.sheets import SheetError


def analyse(folder, config):
    return analyse_subject(folder.name, folder, "real", config["recordings"], config["stimuli"], config["analysis"])


@pytest.fixture
def two_sessions(tmp_path, make_recording):
    """R03 recorded on two days: ses-1 holds trials 1-4, ses-2 trials 5-8 (numbered as in the list)."""
    folder = tmp_path / "recordings" / "R03"
    make_recording(folder / "ses-1", conditions=CONDITIONS[:4], seed=1)
    make_recording(folder / "ses-2", conditions=CONDITIONS[4:], seed=2)
    t2 = pd.read_csv(folder / "ses-2" / "trials.csv")
    t2["trial"] += 4
    t2.to_csv(folder / "ses-2" / "trials.csv", index=False)
    return folder


def test_two_sessions_are_one_subject_with_a_session_column(two_sessions, config, copy_recording, tmp_path):
    assert discover_subjects(two_sessions.parent) == ["R03"]
    assert recording_inputs(two_sessions) == [
        str(two_sessions / s / f) for s in ("ses-1", "ses-2") for f in ("trials.csv", "session.wav")
    ]
    out = analyse(two_sessions, config)
    g = out["glides"]
    assert g["trial"].tolist() == list(range(1, 9))
    assert g["session"].tolist() == ["ses-1"] * 4 + ["ses-2"] * 4
    assert g["full"].all() and out["subject"]["qualified"].iloc[0]
    # the same glides analysed as one session give the same DRs (per condition)
    single = analyse(copy_recording(tmp_path / "single" / "R04"), config)["glides"]
    key = ["vowel", "direction", "speed"]
    both = g.merge(single, on=key, suffixes=("", "_single"))
    np.testing.assert_allclose(both["dr"], both["dr_single"], atol=0.03)
    assert "file" in out["textgrid"]  # two files: a tier names each


def test_a_trial_number_in_two_sessions_is_an_error(two_sessions, config):
    t2 = pd.read_csv(two_sessions / "ses-2" / "trials.csv")
    t2["trial"] -= 4
    t2.to_csv(two_sessions / "ses-2" / "trials.csv", index=False)
    with pytest.raises(
        RecordingError,
        match=r"trial 1 is in .*ses-1/trials.csv \(row 1\) and in .*ses-2/trials.csv "
        r"\(row 1\); number the trials of a subject once",
    ):
        analyse(two_sessions, config)


def test_sessions_beside_a_trials_csv_is_an_error(two_sessions, config):
    shutil.copy(two_sessions / "ses-1" / "trials.csv", two_sessions / "trials.csv")
    with pytest.raises(RecordingError, match=r"holds both a trials.csv and session folders \(ses-1, ses-2\)"):
        analyse(two_sessions, config)


def _glides():
    rows = [
        {
            "subject": s,
            "session": "",
            "trial": t,
            "vowel": "a",
            "direction": "rise",
            "speed": "fast",
            "full": True,
            "excluded": False,
            "exclusion_reason": "",
            "qualified": True,
            "included": True,
            "t_A": 0.1,
            "t_B": 1.0,
            "t_a": 0.4,
            "t_b": 0.7,
            "dr": 1 / 3,
        }
        for s in ("P01", "P02")
        for t in (1, 2, 3)
    ]
    return pd.DataFrame(rows)


def test_exclusions_keep_the_row_with_a_manual_reason(tmp_path):
    path = tmp_path / "exclusions.tsv"
    path.write_text("# listened on Monday\nsubject\ttrial\treason\nP02\t2\tlaughed during the glide\n")
    out = apply_exclusions(_glides(), path)
    row = out[(out.subject == "P02") & (out.trial == 2)].iloc[0]
    assert row.excluded and not row.included and row.exclusion_reason == "manual: laughed during the glide"
    assert out.drop(index=row.name)["included"].all() and len(out) == 6


@pytest.mark.parametrize(
    "body, message",
    [
        ("P09\t2\tcough\n", r"exclusions.tsv, line 2: unknown subject 'P09' \(analysed: P01, P02\)"),
        ("P01\t7\tcough\n", r"exclusions.tsv, line 2: subject P01 has no trial 7"),
        ("P01\tx\tcough\n", r"line 2: trial must be a whole number"),
        ("P01\t2\t\n", r"line 2: give a reason"),
        ("P01\t2\tcough\nP01\t2\tagain\n", r"line 3: subject P01 trial 2 is already excluded on line 2"),
        ("P01\t2\tcough\tand more\n", r"line 2: 4 field\(s\), the header has 3"),
    ],
)
def test_bad_exclusions_name_the_row(tmp_path, body, message):
    path = tmp_path / "exclusions.tsv"
    path.write_text("subject\ttrial\treason\n" + body)
    with pytest.raises(SheetError, match=message) as err:
        apply_exclusions(_glides(), path)
    assert str(path) in str(err.value)


def test_aggregate_counts_manual_exclusions(tmp_path, config, copy_recording):
    out = analyse(copy_recording(tmp_path / "R01"), config)
    out["glides"].to_csv(tmp_path / "g.csv", index=False)
    out["subject"].to_csv(tmp_path / "s.csv", index=False)
    path = tmp_path / "exclusions.tsv"
    path.write_text("subject\ttrial\treason\nR01\t3\tclipped by the preamp\nR01\t5\tsubject coughed\n")
    tables = aggregate([tmp_path / "g.csv"], [tmp_path / "s.csv"], path)
    total = tables["summary"].query("subject == 'R01' and vowel == 'all'").iloc[0]
    assert total["excluded_manual"] == 2 and total["included"] == 6 and total["recorded"] == 8
    assert tables["glides"]["included"].sum() == 6
