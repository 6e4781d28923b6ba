"""One subject through the analysis with real Praat: f0 accuracy, chopping, DR,
exclusions, failure patterns and qualification, TextGrid and figure."""

from __future__ import annotations

import numpy as np
import pandas as pd
import parselmouth
import pytest

from modallock.analysis import GLIDE_COLUMNS, analyse_subject, failure_pattern
from modallock.analysis.figures import glide_figure
from modallock.analysis.glides import summarise
from modallock.dr import duration_ratio
from modallock.stimuli import GlideSpec

from .conftest import split_into_trial_files, true_f0


def run(folder, config, **analysis):
    cfg = {**config["analysis"], **analysis}
    return analyse_subject(folder.name, folder, "real", config["recordings"], config["stimuli"], cfg)


@pytest.fixture(scope="module")
def passing(passing_recording, config):
    return run(passing_recording, config)


def test_f0_accuracy_and_time_axis(passing, passing_recording, config):
    f0 = passing["f0"]
    assert list(f0.columns) == ["trial", "time_s", "f0_hz", "voiced"]
    trials = pd.read_csv(passing_recording / "trials.csv")
    errors = []
    for tr in trials.itertuples(index=False):
        spec = GlideSpec.from_config(config["stimuli"], tr.direction, tr.speed)
        frames = f0[f0["trial"] == tr.trial]
        # chopped from glide onset to the end of the final constant part + margin
        assert frames["time_s"].min() >= 0.0
        assert frames["time_s"].max() <= spec.total_s + config["analysis"]["window"]["margin_after_s"]
        assert frames["f0_hz"].isna().equals(~frames["voiced"])
        v = frames[frames["voiced"]]
        errors.append(np.abs(v["f0_hz"] / true_f0(spec, v["time_s"].to_numpy()) - 1))
        # the voice is on from 0.1 s to total + 0.2 s: voiced well inside, silent before
        assert frames.loc[frames["time_s"] < 0.08, "voiced"].sum() == 0
    errors = np.concatenate(errors)
    assert np.median(errors) < 0.002
    assert np.quantile(errors, 0.95) < 0.01


def test_dr_from_praat_matches_dr_of_the_true_track(passing, passing_recording, config):
    glides = passing["glides"]
    assert list(glides.columns) == list(GLIDE_COLUMNS)
    for tr, row in zip(
        pd.read_csv(passing_recording / "trials.csv").itertuples(index=False), glides.itertuples(index=False)
    ):
        spec = GlideSpec.from_config(config["stimuli"], tr.direction, tr.speed)
        t = np.arange(0.1, spec.total_s + 0.2, 0.001)
        truth = duration_ratio(t, true_f0(spec, t))
        assert row.dr == pytest.approx(truth.dr, abs=0.01)
        assert row.t_A == pytest.approx(truth.t_A, abs=0.005)
        assert row.t_b == pytest.approx(truth.t_b, abs=0.005)
    assert glides["full"].all() and not glides["excluded"].any()
    assert glides["qualified"].all() and glides["included"].all()
    assert passing["subject"]["qualified"].item()


@pytest.mark.parametrize("behaviour", ["octave", "static", "narrow"])
def test_failure_patterns_disqualify(tmp_path, make_recording, config, behaviour):
    folder = tmp_path / "R05"
    conditions = __import__("modallock.design", fromlist=["CONDITIONS"]).CONDITIONS[::2]
    make_recording(folder, behaviour=behaviour, conditions=conditions)
    result = run(folder, config)
    assert (result["diagnostics"]["failure"] == behaviour).all()
    subject = result["subject"].iloc[0]
    assert not subject["qualified"] and subject["reason"].startswith(f"disqualified ({behaviour})")
    assert subject[f"n_{behaviour}"] == len(conditions)
    assert not result["glides"]["included"].any()
    if behaviour != "octave":
        # in the 200-400 Hz track these are not full
        assert (result["glides"]["exclusion_reason"] == "not_full").all()


def test_failure_criteria_are_configurable():
    t = np.linspace(0, 2, 200)
    ref = 200 * 2 ** (t / 2)
    crit = {
        "min_voiced_frames": 20,
        "range_quantiles": [0.05, 0.95],
        "octave_min_offset_octaves": 0.5,
        "min_reference_correlation": 0.6,
        "min_range_octaves": 0.25,
    }
    assert failure_pattern(t, ref, ref, crit)[0] == ""
    assert failure_pattern(t, 2 * ref, ref, crit)[0] == "octave"
    assert failure_pattern(t, 0.5 * ref, ref, crit)[0] == "octave"
    assert failure_pattern(t, 0.75 * ref, ref, crit)[0] == ""
    assert failure_pattern(t, 0.75 * ref, ref, {**crit, "octave_min_offset_octaves": 0.4})[0] == "octave"
    squeezed = 280 * (ref / 280) ** 0.2
    assert failure_pattern(t, squeezed, ref, crit)[0] == "narrow"
    assert failure_pattern(t, squeezed, ref, {**crit, "min_range_octaves": 0.1})[0] == ""
    undulating = 290 * 2 ** (0.4 * np.sin(2 * np.pi * 1.5 * t))
    assert failure_pattern(t, undulating, ref, crit)[0] == "static"
    silent = np.full(t.size, np.nan)
    silent[:10] = 200.0
    assert failure_pattern(t, silent, ref, crit)[0] == "silent"
    assert failure_pattern(t, silent, ref, {**crit, "min_voiced_frames": 5})[0] == "static"


def test_silent_and_clipped_glides_are_analysed_and_excluded(copy_recording, tmp_path, config):
    import soundfile as sf

    folder = copy_recording(tmp_path / "R03")
    x, fs = sf.read(folder / "session.wav")
    trials = pd.read_csv(folder / "trials.csv")
    on = trials["glide_onset_s"].to_numpy()
    i0, i1 = int(on[1] * fs), int((on[1] + 2.5) * fs)
    x[i0:i1] = 0.0  # trial 2 silent
    j0, j1 = int(on[2] * fs), int((on[2] + 2.5) * fs)
    x[j0:j1] = np.clip(x[j0:j1] * 20, -1, 1)  # trial 3 heavily clipped
    sf.write(folder / "session.wav", x, fs, subtype="PCM_16")
    result = run(folder, config, exclusion={**config["analysis"]["exclusion"], "max_clipped_fraction": 0.05})
    g = result["glides"].set_index("trial")
    assert g.loc[2, "excluded"] and g.loc[2, "exclusion_reason"] == "silent"
    assert np.isnan(g.loc[2, "dr"])
    assert g.loc[3, "excluded"] and g.loc[3, "exclusion_reason"] == "clipped"
    assert np.isfinite(g.loc[3, "dr"])  # analysed all the same
    assert result["diagnostics"].set_index("trial").loc[3, "clipped_fraction"] > 0.05
    assert result["subject"]["qualified"].item()  # 1 failed glide of 8
    summary = summarise(result["glides"])
    total = summary[(summary["subject"] == "R03") & (summary["vowel"] == "all")].iloc[0]
    assert (total["recorded"], total["excluded_silent"], total["excluded_clipped"], total["included"]) == (8, 1, 1, 6)


def test_textgrid_opens_in_praat(passing, tmp_path):
    path = tmp_path / "R01.TextGrid"
    path.write_text(passing["textgrid"])
    grid = parselmouth.read(str(path))
    tiers = parselmouth.praat.call(grid, "Get number of tiers")
    assert tiers == 3
    g = passing["glides"]
    # the glide tier holds 8 labelled windows; DR_outer 8 intervals at session time
    labels = [
        parselmouth.praat.call(grid, "Get label of interval", 1, i)
        for i in range(1, parselmouth.praat.call(grid, "Get number of intervals", 1) + 1)
    ]
    assert [label for label in labels if label][:2] == ["fast-fall-a #1", "fast-fall-i #2"]
    n_outer = parselmouth.praat.call(grid, "Get number of intervals", 2)
    starts = [parselmouth.praat.call(grid, "Get start time of interval", 2, i) for i in range(1, n_outer + 1)]
    onset1 = 0.5  # LEAD_IN_S of the test recording
    assert starts[1] == pytest.approx(onset1 + g["t_A"].iloc[0], abs=1e-9)


def test_figure_is_written(passing, config, tmp_path):
    path = tmp_path / "fig" / "R01.png"
    glide_figure("R01", passing["f0"], passing["glides"], config["stimuli"], config["analysis"], path)
    assert path.stat().st_size > 10_000


def test_per_trial_files_give_the_same_glides(passing, passing_recording, tmp_path, config):
    folder = split_into_trial_files(passing_recording, tmp_path / "R09")
    result = run(folder, config)
    a, b = passing["glides"], result["glides"]
    np.testing.assert_allclose(b["dr"], a["dr"], atol=0.01)
    np.testing.assert_allclose(b["t_A"], a["t_A"], atol=0.005)
    path = tmp_path / "R09.TextGrid"
    path.write_text(result["textgrid"])
    grid = parselmouth.read(str(path))
    assert parselmouth.praat.call(grid, "Get number of tiers") == 4  # + the file tier
    assert parselmouth.praat.call(grid, "Get label of interval", 4, 1) == "trial01.wav"
    assert parselmouth.praat.call(grid, "Get end time of interval", 4, 1) == pytest.approx(4.2)
