"""The in-silico experiment as a real Snakemake run on a small cohort."""

import json

import numpy as np
import pandas as pd
import pytest
from scipy import stats

from modallock.analysis.glides import GLIDE_COLUMNS
from modallock.config import load_config
from modallock.insilico.accuracy import fading_ends, gain_accuracy
from modallock.insilico.compensation import COMPENSATION_COLUMNS
from modallock.insilico.singer import TRUTH_COLUMNS

# minutes of real Snakemake runs: in the long set (README, Tests)
pytestmark = [pytest.mark.workflow, pytest.mark.long]


def test_no_feedback_no_counter_pressure_gives_no_vowel_effect(workflow_copy):
    """g = 0 and p_c = 0 (the tract only listens): the vowels' DRs do not differ, i.e. the
    mixed model's 95 % interval of the vowel effect contains 0 (4 singers x 24 glides on the
    two-mass folds, the singers' default source)."""
    wf = workflow_copy
    wf.update_config({"insilico": {"singers": 4, "n_blocks": [1], "gains": [0], "counter_pressure": False}})
    assert wf.read_config()["insilico"]["source"] == "twomass"
    assert "insilico_sing" not in wf.planned_jobs()  # not part of `all`
    wf.run("insilico")
    out = wf.root / "results" / "insilico"
    glides = pd.read_csv(out / "g0" / "glides" / "all.csv")
    assert tuple(glides.columns) == GLIDE_COLUMNS
    assert glides["subject"].nunique() == 4 and len(glides) == 96
    assert glides["included"].mean() > 0.8
    comp = pd.read_csv(out / "compensation.csv")
    assert tuple(comp.columns) == COMPENSATION_COLUMNS
    row = comp.iloc[0]
    lme = pd.read_csv(out / "g0" / "stats" / "lme.csv").set_index("term")
    assert row["vowel_effect"] == pytest.approx(lme.loc["vowel", "estimate"], abs=1e-6)  # written to 6 decimals
    z = stats.t.ppf(0.975, lme.loc["vowel", "df"])
    lo, hi = row["vowel_effect"] - z * row["vowel_effect_se"], row["vowel_effect"] + z * row["vowel_effect_se"]
    assert lo < 0.0 < hi, (lo, hi)
    assert (row["vowel_effect_ci_low"], row["vowel_effect_ci_high"]) == pytest.approx((lo, hi), abs=2e-6)
    assert row["n_qualified"] == pd.read_csv(out / "g0" / "subjects.csv")["qualified"].sum()
    assert row["jumps_per_glide_i"] == 0 and row["jumps_per_glide_a"] == 0  # no tract, no jump
    # the recordings contract and the truth beside it
    folder = out / "g0" / "recordings" / "vs01"
    truth = pd.read_csv(folder / "truth.csv")
    assert tuple(truth.columns) == TRUTH_COLUMNS
    meta = json.loads((folder / "subject.json").read_text())
    assert meta["counter_pressure"] is False and meta["gain_per_s"] == 0.0
    # the simulator's own f0 follows f̃0 without the counter pressure, in proportion: f̃0 is
    # calibrated at the variant's p_sub (1000 Pa) and the two-mass folds' f0 falls with p_sub
    ratio, p_sub = {}, {}
    for rec in sorted((out / "g0" / "recordings").iterdir()):
        t = pd.read_csv(rec / "truth.csv").dropna(subset=["f0_hz", "f_tilde_hz"])
        r = t["f0_hz"] / t["f_tilde_hz"]
        ratio[rec.name], p_sub[rec.name] = (
            r.median(),
            json.loads((rec / "subject.json").read_text())["voice"]["p_sub_pa"],
        )
        assert r.quantile(0.75) - r.quantile(0.25) < 0.04, rec.name
        if p_sub[rec.name] >= 950.0:
            assert abs(ratio[rec.name] - 1) < 0.01, (rec.name, ratio[rec.name])
    order = sorted(ratio, key=p_sub.get)
    assert [ratio[s] for s in order] == sorted(ratio.values()), (ratio, p_sub)
    for name in ("table1.csv", "ttests.csv", "model_selection.csv"):
        assert (out / "g0" / "stats" / name).stat().st_size > 0
    assert (out / "compensation.png").stat().st_size > 0 and (out / "g0" / "figures" / "vs01.png").exists()
    t1 = pd.read_csv(out / "table1_vs_paper.csv")
    assert len(t1) == 10 and {"paper_mean", "project_mean"} <= set(t1.columns)
    # where the voice is regular from end to end the analysis recovers the simulator's own f0
    # and DR (the accuracy requirement; docs/insilico.md)
    acc = gain_accuracy(out / "g0", load_config(wf.config_path))
    assert acc["median_f0_err_%"] < 0.5
    assert acc["full_glides"] >= 80 and acc["dr_within_0.02_%"] >= 95.0, acc
    # and the simulator's own f0 covers the DR band on both vowels where the tract cannot act
    assert acc["sim_full_i"] >= 40 and acc["sim_full_a"] >= 40, acc
    # there the simulator's voice and Praat's track end together (within one 5 ms truth frame
    # in the median), except where the voice sinks to Praat's pitch floor (200 Hz): a singer with a
    # low p_sub ends her falling glides at 0.93-0.97 f̃0, about 200 Hz, and there Praat's track
    # stops early (docs/insilico.md); every end more than 50 ms early is one of those
    ends = fading_ends(out / "g0", load_config(wf.config_path))
    assert len(ends) == acc["full_glides"]
    floor = float(load_config(wf.config_path)["analysis"]["pitch"]["pitch_floor_hz"])
    at_end = []
    for e in ends.itertuples(index=False):
        t = pd.read_csv(out / "g0" / "recordings" / e.subject / "truth.csv")
        t = t[t["trial"] == e.trial]
        at_end.append(float(t.loc[(t["time_s"] - e.praat_end_s).abs().idxmin(), "f0_hz"]))
    near_floor = np.asarray(at_end) < 1.05 * floor
    early = (ends["praat_later_ms"] < -50).to_numpy()
    assert near_floor[early].all(), ends[early & ~near_floor]
    assert (~near_floor).sum() >= 40
    assert abs(ends.loc[~near_floor, "praat_later_ms"].median()) <= 5.0, ends["praat_later_ms"].describe()
    # at g = 0 she does not listen: what she hears reruns nothing of this cohort
    before = wf.config_path.read_text()
    wf.update_config({"insilico": {"heard": {"min_amplitude_mm": 0.01}}})
    assert wf.planned_jobs("insilico") == {}
    wf.config_path.write_text(before)
    # at g > 0 she listens: the same edit reruns that cohort's singers, and only theirs
    wf.update_config({"insilico": {"gains": [0, 2]}})
    wf.run("insilico")
    listening = wf.config_path.read_text()
    wf.update_config({"insilico": {"heard": {"min_amplitude_mm": 0.01}}})
    plan = wf.planned_jobs("insilico")
    assert plan.get("insilico_sing") == 4 and plan.get("insilico_trial_list", 0) == 0, plan
    wf.config_path.write_text(listening)
