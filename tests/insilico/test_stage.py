"""The in-silico stage's own functions: statistics that cannot be made, jumps, gain labels."""

from pathlib import Path

import numpy as np
import pandas as pd

from modallock.insilico.compensation import jumps_per_glide
from modallock.insilico.labels import gain_label
from modallock.insilico.stage import run_stats

FIXTURE = Path(__file__).parents[1] / "stats" / "data" / "glides_fixture.csv"


def test_gain_labels_as_written_in_config():
    assert [gain_label(g) for g in (0, 2, 5.0, 2.5, 20)] == ["0", "2", "5", "2.5", "20"]


def test_a_cohort_without_included_glides_gets_empty_tables_with_the_reason(tmp_path, config):
    glides = pd.read_csv(FIXTURE)
    glides["included"] = False
    path = tmp_path / "all.csv"
    glides.to_csv(path, index=False)
    out = {k: tmp_path / "stats" / f"{k}.csv" for k in ("table1", "ttests", "lme", "selection", "fit")}
    out["table1_md"] = tmp_path / "stats" / "table1.md"
    run_stats(glides=path, **out, stats=config["stats"])
    assert len(pd.read_csv(out["lme"])) == 0
    note = out["lme"].with_suffix(".note.txt").read_text()
    assert "no included glide" in note and str(path) in note


def test_jumps_counted_per_glide_and_vowel():
    t = np.arange(0, 1, 0.005)
    smooth = 200 + 100 * t
    jump = np.where(t < 0.5, 200.0, 300.0)  # one step of 100 Hz
    truth = pd.concat(
        [
            pd.DataFrame({"trial": 1, "time_s": t, "f0_hz": smooth}),
            pd.DataFrame({"trial": 2, "time_s": t, "f0_hz": jump}),
        ]
    )
    trials = pd.DataFrame({"trial": [1, 2], "vowel": ["i", "a"]})
    got = jumps_per_glide(truth, trials, {"jump_min_hz": 40.0, "jump_window_s": 0.03})
    assert got == {"i": 0.0, "a": 1.0}
