"""One virtual subject's F1 table against her drawn formants, and the rows of bad glides."""

import copy
import dataclasses
import json

import numpy as np
import pandas as pd
import pytest
import soundfile as sf
from scipy.stats import norm

from modallock.analysis.pitch import pitch_track
from modallock.formants.accuracy import f1_profile
from modallock.formants.stage import (
    run_formants_aggregate,
    run_formants_figure,
    run_formants_subject,
    subject_glides,
)
from modallock.formants.subject import FORMANT_COLUMNS, model_sd, subject_formants, widened
from modallock.stimuli.sounds import GlideSpec
from modallock.stimuli.trials import make_trial_list
from modallock.synthetic import write_subject


@pytest.fixture(scope="module")
def recorded(tmp_path_factory, config):
    """A passing virtual subject of 16 trials (8 per vowel) and her Praat f0 track (analysis format)."""
    folder = tmp_path_factory.mktemp("formants") / "syn98"
    write_subject(folder, make_trial_list(1, 7).head(16), "pass", 9898, config)
    x, fs = sf.read(folder / "session.wav")
    trials = pd.read_csv(folder / "trials.csv")
    parts = []
    for row in trials.itertuples(index=False):
        spec = GlideSpec.from_config(config["stimuli"], row.direction, row.speed)
        i0 = int(round(row.glide_onset_s * fs))
        i1 = int(round((row.glide_onset_s + spec.total_s + config["analysis"]["window"]["margin_after_s"]) * fs))
        t, f0 = pitch_track(x[i0:i1], fs, i0 / fs, config["analysis"]["pitch"])
        parts.append(
            pd.DataFrame({"trial": row.trial, "time_s": t - row.glide_onset_s, "f0_hz": f0, "voiced": np.isfinite(f0)})
        )
    f0_csv = folder.parent / "syn98_f0.csv"
    pd.concat(parts).to_csv(f0_csv, index=False)
    truth = json.loads((folder / "subject.json").read_text())["formants_hz"]
    return folder, f0_csv, {v: f[0] for v, f in truth.items()}


def glides_of(recorded, config):
    folder, f0_csv, _ = recorded
    return subject_glides(
        "syn98",
        folder,
        config["recordings"],
        config["stimuli"],
        config["analysis"]["window"],
        config["analysis"]["exclusion"]["clip_level"],
        f0_csv,
    )


@pytest.fixture(scope="module")
def table(recorded, config):
    return subject_formants("syn98", glides_of(recorded, config), config["formants"], config["seed"])


def test_pooled_and_per_glide_f1_against_the_drawn_formants(table, recorded):
    truth = recorded[2]
    err = (table["f1_hz"] / table["vowel"].map(truth) - 1).abs()
    pooled = table["trial"].isna() & (table["method"] == "sweep")
    glide = table["trial"].notna() & (table["method"] == "sweep")
    assert pooled.sum() == 2 and glide.sum() == 16
    assert (err[pooled] <= 0.03).all(), table[pooled]
    assert err[glide].median() <= 0.06
    assert (table.loc[glide, "reason"].fillna("") == "").all()
    # the interval brackets its estimate and is narrower than the per-glide tolerance
    g = table[glide]
    assert ((g["f1_ci_low_hz"] <= g["f1_hz"]) & (g["f1_hz"] <= g["f1_ci_high_hz"])).all()
    assert ((g["f1_ci_high_hz"] - g["f1_ci_low_hz"]) / g["f1_hz"]).median() < 0.06


def test_model_error_widens_the_bootstrap_interval(table, recorded, config):
    """The sweep rows carry the alternative models' spread and the misfit shared across glides,
    and their interval is the bootstrap's widened by both in quadrature (Burg rows have neither)."""
    sweep = table[table["method"] == "sweep"]
    for column in ("f1_model_sd_hz", "f1_misfit_sd_hz"):
        assert np.isfinite(sweep[column]).all() and (sweep[column] >= 0).all(), column
        assert table.loc[table["method"] == "burg", column].isna().all(), column
        # a glide carries its vowel's pooled term relative to F1
        rel = sweep[column] / sweep["f1_hz"]
        pooled_rel = rel[sweep["trial"].isna()].set_axis(sweep.loc[sweep["trial"].isna(), "vowel"])
        np.testing.assert_allclose(
            rel[sweep["trial"].notna()], sweep.loc[sweep["trial"].notna(), "vowel"].map(pooled_rel)
        )
    assert (sweep["f1_model_sd_hz"] > 0).all()
    # without either term the interval is the bootstrap's alone, and narrower on every row
    cfg = copy.deepcopy(config["formants"])
    cfg["model_spread"].update(source_degrees=[], max_hz=[])
    cfg["misfit"]["bands_per_octave"] = 0
    plain = subject_formants("syn98", glides_of(recorded, config), cfg, config["seed"], ("sweep",))
    assert plain["f1_model_sd_hz"].isna().all() and plain["f1_misfit_sd_hz"].isna().all()
    pd.testing.assert_series_equal(plain["f1_hz"], sweep["f1_hz"].reset_index(drop=True))
    z = norm.ppf(0.5 + 0.5 * config["formants"]["bootstrap"]["level"])
    s = sweep.reset_index(drop=True)
    sd = np.hypot(s["f1_model_sd_hz"], s["f1_misfit_sd_hz"])
    np.testing.assert_allclose(
        s["f1_ci_low_hz"], s["f1_hz"] - np.hypot(s["f1_hz"] - plain["f1_ci_low_hz"], z * sd), rtol=1e-12
    )
    np.testing.assert_allclose(
        s["f1_ci_high_hz"], s["f1_hz"] + np.hypot(plain["f1_ci_high_hz"] - s["f1_hz"], z * sd), rtol=1e-12
    )
    assert (s["f1_ci_high_hz"] - s["f1_ci_low_hz"] > plain["f1_ci_high_hz"] - plain["f1_ci_low_hz"]).all()


def test_the_f1_profile_is_sharp_where_the_glides_sample_f1(recorded, config):
    """Held three semitones off the drawn F1 of [i], the fit's residual rises well above its own;
    held at it, hardly (``studies/formants_accuracy.py --profile``)."""
    truth = recorded[2]["i"]
    held = [truth, truth * 2 ** (-3 / 12), truth * 2 ** (3 / 12)]
    est, at, below, above = f1_profile(glides_of(recorded, config), "i", config["formants"], held)
    assert est["estimate"] and not (at["estimate"] or below["estimate"] or above["estimate"])
    assert est["f1_hz"] == pytest.approx(truth, rel=0.03) and [r["f1_hz"] for r in (at, below, above)] == held
    assert 0 <= at["rms_db"] - est["rms_db"] < 0.02  # measured: +0.002, +0.97 and +0.69 dB
    assert below["rms_db"] - est["rms_db"] > 0.3 and above["rms_db"] - est["rms_db"] > 0.3
    assert f1_profile(glides_of(recorded, config), "u", config["formants"], held) == []  # no glide of [u]


def test_widened_and_model_sd():
    assert model_sd(500.0, [505.0, 495.0, np.nan]) == pytest.approx(5.0)
    assert np.isnan(model_sd(500.0, []))
    lo, hi = widened((490.0, 520.0), 500.0, 10.0, 0.95)
    assert lo == pytest.approx(500.0 - np.hypot(10.0, 19.599640), rel=1e-6)
    assert hi == pytest.approx(500.0 + np.hypot(20.0, 19.599640), rel=1e-6)
    assert widened((490.0, 520.0), 500.0, np.nan, 0.95) == (490.0, 520.0)
    # the misfit term beside the spread, in quadrature; either alone where the other is NaN
    both = widened((490.0, 520.0), 500.0, 6.0, 0.95, 8.0)
    assert both == pytest.approx(widened((490.0, 520.0), 500.0, 10.0, 0.95), rel=1e-12)
    assert widened((490.0, 520.0), 500.0, np.nan, 0.95, 10.0) == widened((490.0, 520.0), 500.0, 10.0, 0.95)


def test_burg_is_beside_it_and_worse_on_i(table, recorded):
    truth = recorded[2]
    pooled = table[table["trial"].isna()].set_index(["vowel", "method"])["f1_hz"]
    err = {(v, m): abs(pooled[(v, m)] / truth[v] - 1) for v, m in pooled.index}
    assert {m for _, m in pooled.index} == {"sweep", "burg"}
    assert err[("i", "sweep")] < err[("i", "burg")]


def test_table_shape_and_determinism(table, recorded, config):
    assert list(table.columns) == list(FORMANT_COLUMNS)
    again = subject_formants("syn98", glides_of(recorded, config), config["formants"], config["seed"])
    pd.testing.assert_frame_equal(table, again)


def test_bad_glides_get_a_reason_and_the_others_go_on(recorded, config):
    glides = glides_of(recorded, config)
    rng = np.random.default_rng(0)
    silent = dataclasses.replace(glides[0], track_f0=np.full(glides[0].track_f0.shape, np.nan))
    loud = np.clip(glides[1].samples * 20, -1, 1)
    clipped = dataclasses.replace(glides[1], samples=loud, clipped_fraction=float(np.mean(np.abs(loud) >= 0.999)))
    noise = dataclasses.replace(glides[2], samples=0.05 * rng.standard_normal(glides[2].samples.size))
    table = subject_formants("syn98", [silent, clipped, noise] + glides[3:], config["formants"], config["seed"])
    sweep = table[(table["method"] == "sweep") & table["trial"].notna()].set_index("trial")
    assert sweep.loc[glides[0].trial, "reason"].startswith("too few voiced frames")
    assert sweep.loc[glides[1].trial, "reason"].startswith("clipped")
    assert sweep.loc[glides[2].trial, "reason"].startswith("no harmonics above the noise floor")
    assert sweep.loc[[g.trial for g in glides[:3]], "f1_hz"].isna().all()
    assert sweep.loc[[g.trial for g in glides[3:]], "f1_hz"].notna().all()
    assert table.loc[table["trial"].isna() & (table["method"] == "sweep"), "f1_hz"].notna().all()


def test_a_vowel_without_usable_glides_has_an_empty_pooled_row(recorded, config):
    glides = [
        dataclasses.replace(g, track_f0=np.full(g.track_f0.shape, np.nan))
        for g in glides_of(recorded, config)
        if g.vowel == "a"
    ]
    table = subject_formants("syn98", glides, config["formants"], config["seed"])
    pooled = table[table["trial"].isna()]
    assert len(pooled) == 2 and pooled["f1_hz"].isna().all()
    assert (pooled["reason"] == "no glide of this vowel could be used").all()


def test_stage_files(recorded, config, tmp_path):
    import parselmouth

    from modallock.analysis.textgrid import textgrid_text
    from modallock.formants.locking import SUBJECT_LOCK_COLUMNS

    folder, f0_csv, truth = recorded
    out = tmp_path / "formants" / "syn98.csv"
    levels = tmp_path / "formants" / "levels" / "syn98.csv"
    locks_csv = tmp_path / "formants" / "glides" / "syn98.csv"
    grid_in, grid_out = tmp_path / "dr.TextGrid", tmp_path / "textgrids" / "syn98.TextGrid"
    grid_in.write_text(textgrid_text({"glide": []}, sf.info(str(folder / "session.wav")).duration))
    run_formants_subject(
        "syn98",
        folder,
        config["recordings"],
        config["stimuli"],
        config["analysis"]["window"],
        config["analysis"]["exclusion"]["clip_level"],
        config["formants"],
        config["seed"],
        f0_csv,
        out,
        levels,
        glides_csv=locks_csv,
        textgrid_in=grid_in,
        textgrid_out=grid_out,
    )
    locks = pd.read_csv(locks_csv)
    assert list(locks.columns) == list(SUBJECT_LOCK_COLUMNS) and len(locks) == 16
    assert (locks.groupby("vowel")["f1_hz"].first() / pd.Series(truth) - 1).abs().max() < 0.03
    # the reference and the produced f0 cross F1 of [i] (inside every glide); F1 of [a] is above them
    on_i = locks[locks["vowel"] == "i"]
    assert on_i["t_f1_cross_reference_s"].notna().all() and on_i["t_f1_cross_s"].notna().all()
    assert locks.loc[locks["vowel"] == "a", "t_f1_cross_s"].isna().all()
    grid = parselmouth.read(str(grid_out))
    assert parselmouth.praat.call(grid, "Get tier name", 2) == "F1"
    assert parselmouth.praat.call(grid, "Get number of points", 2) == 2 * len(on_i)
    first = on_i.iloc[0]
    onset = pd.read_csv(folder / "trials.csv").set_index("trial").loc[first["trial"], "glide_onset_s"]
    times = [parselmouth.praat.call(grid, "Get time of point", 2, k + 1) for k in range(2 * len(on_i))]
    assert min(abs(np.array(times) - onset - first["t_f1_cross_s"])) < 1e-6
    run_formants_aggregate([out], tmp_path / "formants" / "all.csv")
    back = pd.read_csv(tmp_path / "formants" / "all.csv")
    assert list(back.columns) == list(FORMANT_COLUMNS) and len(back) == 2 * (16 + 2)
    lv = pd.read_csv(levels)
    assert set(lv["vowel"]) == {"a", "i"}
    assert lv.groupby("vowel").size().max() <= config["formants"]["figure"]["max_points"]
    # what is left once the frame and source terms are removed follows the fitted resonances
    assert (lv["tract_db"] - lv["fit_db"]).abs().median() < 1.5
    png = tmp_path / "fig.png"
    run_formants_figure("syn98", levels, out, config["formants"]["figure"], png)
    assert png.stat().st_size > 10_000


def test_missing_f0_frames_name_the_file_and_the_fix(recorded, config, tmp_path):
    folder, f0_csv, _ = recorded
    short = tmp_path / "f0.csv"
    f0 = pd.read_csv(f0_csv)
    f0[f0["trial"] != f0["trial"].iloc[0]].to_csv(short, index=False)
    with pytest.raises(ValueError, match="rerun the analysis"):
        subject_glides(
            "syn98", folder, config["recordings"], config["stimuli"], config["analysis"]["window"], 0.999, short
        )


def test_one_wav_per_trial_gives_the_same_table_as_the_session(recorded, config, tmp_path):
    """The recordings contract's `file` layout: each glide cut into its own WAV, onsets in that file."""
    folder, f0_csv, _ = recorded
    x, fs = sf.read(folder / "session.wav", dtype="int16")
    trials = pd.read_csv(folder / "trials.csv")
    split = tmp_path / "syn98"
    (split / "takes").mkdir(parents=True)
    rows = []
    for row in trials.itertuples(index=False):
        i0 = int(round((row.glide_onset_s - 0.3) * fs))
        name = f"takes/trial{row.trial:02d}.wav"
        sf.write(split / name, x[i0 : i0 + int(4.5 * fs)], fs, subtype="PCM_16")
        rows.append({**row._asdict(), "glide_onset_s": 0.3, "file": name})
    pd.DataFrame(rows).to_csv(split / "trials.csv", index=False)
    args = (
        config["recordings"],
        config["stimuli"],
        config["analysis"]["window"],
        config["analysis"]["exclusion"]["clip_level"],
        f0_csv,
    )
    a = subject_formants("syn98", subject_glides("syn98", folder, *args), config["formants"], config["seed"])
    b = subject_formants("syn98", subject_glides("syn98", split, *args), config["formants"], config["seed"])
    # the same samples; only the frames' absolute times differ (rounding, Praat's frame grid,
    # so a bootstrap block may gain or lose a frame)
    same = ["subject", "vowel", "trial", "method", "f1_hz", "b1_hz", "n_frames", "reason"]
    pd.testing.assert_frame_equal(a[same], b[same], check_exact=False, rtol=1e-3)
    ci = ["f1_ci_low_hz", "f1_ci_high_hz"]
    pd.testing.assert_frame_equal(a[ci], b[ci], check_exact=False, rtol=1e-2)
