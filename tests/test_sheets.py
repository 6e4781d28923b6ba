"""A bad subjects sheet stops with a message naming the file, the row and the column."""

import pytest

from modallock.sheets import SheetError, read_subjects

from .conftest import PROJECT

HEADER = "subject_id\tn_blocks\tseed\tsynthetic\tnotes\n"


def test_project_sheet_is_valid():
    subjects = read_subjects(PROJECT / "config" / "subjects.tsv")
    assert subjects.index.is_unique and (subjects["n_blocks"] >= 1).all()
    # the default synthetic cohort: 8 passing (4 x 5 + 4 x 4 blocks = 864 glides) and 3 disqualified
    passing = subjects[subjects.synthetic == "pass"]
    assert len(passing) == 8 and int(passing.n_blocks.sum()) * 24 == 864
    assert len(subjects[(subjects.synthetic != "") & (subjects.synthetic != "pass")]) == 3


@pytest.mark.parametrize(
    "body, pattern",
    [
        ("S1\t2\t\t\t\nS1\t3\t\t\t\n", r"row 2 \(line 3\): duplicate subject_id 'S1'"),
        ("S1\ttwo\t\t\t\n", r"row 1 \(line 2\): column 'n_blocks' must be an integer, got 'two'"),
        ("S1\t2.5\t\t\t\n", r"column 'n_blocks' must be an integer"),
        ("S1\t0\t\t\t\n", r"column 'n_blocks' must be >= 1"),
        ("S 1\t2\t\t\t\n", r"subject_id 'S 1' is not valid"),
        ("S1\t2\tabc\t\t\n", r"column 'seed' must be an integer"),
    ],
)
def test_bad_subjects_sheet_names_file_and_row(tmp_path, body, pattern):
    path = tmp_path / "subjects.tsv"
    path.write_text(HEADER + body)
    with pytest.raises(SheetError, match=pattern) as err:
        read_subjects(path)
    assert str(path) in str(err.value)


def test_missing_and_unknown_columns(tmp_path):
    path = tmp_path / "subjects.tsv"
    path.write_text("subject_id\tseed\nS1\t3\n")
    with pytest.raises(SheetError, match="missing column.*n_blocks"):
        read_subjects(path)
    path.write_text("subject_id\tn_blocks\tage\nS1\t3\t30\n")
    with pytest.raises(SheetError, match="unknown column.*age"):
        read_subjects(path)
