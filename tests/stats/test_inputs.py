"""Bad all.csv input stops with a message that says what is missing."""

from __future__ import annotations

from pathlib import Path

import pandas as pd
import pytest

from modallock.stats.data import StatsInputError, read_glides
from modallock.stats.stage import run_mixed, run_table1, run_ttests

FIXTURE = Path(__file__).parent / "data" / "glides_fixture.csv"


@pytest.fixture
def glides():
    return pd.read_csv(FIXTURE, dtype={"subject": str})


def _write(df: pd.DataFrame, tmp_path: Path) -> Path:
    path = tmp_path / "all.csv"
    df.to_csv(path, index=False)
    return path


def test_fixture_reads_and_keeps_included_rows_only(glides, tmp_path):
    rows = read_glides(_write(glides, tmp_path))
    assert len(rows) == int(glides["included"].sum()) == 91
    assert rows["qualified"].all() and rows["full"].all()
    assert "S7" not in set(rows["subject"])  # the disqualified subject


def test_no_qualified_subject(glides, tmp_path):
    glides["qualified"] = False
    glides["included"] = False
    with pytest.raises(StatsInputError, match=r"no qualified subject .* 7 subject\(s\)"):
        read_glides(_write(glides, tmp_path))


def test_one_vowel_missing(glides, tmp_path):
    path = _write(glides[glides["vowel"] == "a"], tmp_path)
    with pytest.raises(StatsInputError, match="no included glide of vowel 'i'"):
        read_glides(path)


def test_vowel_present_only_in_excluded_rows(glides, tmp_path):
    glides.loc[glides["vowel"] == "a", "included"] = False
    with pytest.raises(StatsInputError, match="no included glide of vowel 'a'"):
        read_glides(_write(glides, tmp_path))


def test_fewer_than_two_subjects(glides, tmp_path):
    path = _write(glides[glides["subject"].isin(["S1", "S7"])], tmp_path)
    with pytest.raises(StatsInputError, match=r"1 subject\(s\) \(S1\).*at least 2 subjects"):
        read_glides(path)


@pytest.mark.parametrize("run", ["table1", "ttests", "lme"])
def test_every_step_stops_with_the_same_message(glides, tmp_path, config, run):
    path = _write(glides[glides["subject"] == "S2"], tmp_path)
    out = tmp_path / "out"
    steps = {
        "table1": lambda: run_table1(path, out / "t.csv", out / "t.md", config["stats"]),
        "ttests": lambda: run_ttests(path, out / "tt.csv", config["stats"]),
        "lme": lambda: run_mixed(path, out / "l.csv", out / "m.csv", out / "f.csv", config["stats"]),
    }
    with pytest.raises(StatsInputError, match="at least 2 subjects"):
        steps[run]()
    assert not out.exists()


def test_missing_column_is_named(glides, tmp_path):
    with pytest.raises(StatsInputError, match="lacks the column\\(s\\) dr"):
        read_glides(_write(glides.drop(columns=["dr"]), tmp_path))


def test_unknown_level_names_the_row(glides, tmp_path):
    glides.loc[4, "vowel"] = "u"
    with pytest.raises(StatsInputError, match="data row 5: vowel 'u'"):
        read_glides(_write(glides, tmp_path))


def test_included_row_without_dr(glides, tmp_path):
    glides.loc[0, "dr"] = None
    with pytest.raises(StatsInputError, match="subject=S1 trial=1 is included but has no DR"):
        read_glides(_write(glides, tmp_path))


def test_header_only(glides, tmp_path):
    with pytest.raises(StatsInputError, match="has no glide rows"):
        read_glides(_write(glides.iloc[:0], tmp_path))


def test_missing_file(tmp_path):
    with pytest.raises(StatsInputError, match="does not exist; it is made by the analysis stage"):
        read_glides(tmp_path / "all.csv")
