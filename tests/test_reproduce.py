"""Comparing two runs' outputs: byte for byte, bar provenance.json's creation time."""

import json

from modallock.reproduce import differing_outputs, output_files


def write(folder, files):
    for name, content in files.items():
        path = folder / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_bytes(content if isinstance(content, bytes) else content.encode())


def provenance(created, commit="abc"):
    return json.dumps({"created_utc": created, "git": {"commit": commit}, "versions": {"numpy": "2"}}, indent=2)


def test_identical_runs_differ_only_in_the_creation_time(tmp_path):
    a, b = tmp_path / "a", tmp_path / "b"
    write(a, {"stats/table1.csv": "n,dr\n1,0.5\n", "provenance.json": provenance("2026-01-01T00:00:00")})
    write(b, {"stats/table1.csv": "n,dr\n1,0.5\n", "provenance.json": provenance("2026-01-02T09:30:00")})
    assert differing_outputs(a, b) == []
    assert output_files(a) == ["provenance.json", "stats/table1.csv"]


def test_a_changed_byte_a_missing_file_and_other_provenance_are_reported(tmp_path):
    a, b = tmp_path / "a", tmp_path / "b"
    write(a, {"x.wav": b"\x00\x01", "only_a.csv": "1", "provenance.json": provenance("t1", commit="abc")})
    write(b, {"x.wav": b"\x00\x02", "only_b.csv": "1", "provenance.json": provenance("t2", commit="def")})
    assert differing_outputs(a, b) == [
        f"only in {a}: only_a.csv",
        f"only in {b}: only_b.csv",
        "differs: provenance.json",
        "differs: x.wav",
    ]
