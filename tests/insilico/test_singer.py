"""The virtual singer: her voice draws, the simulator run in control intervals, her session."""

import numpy as np
import pandas as pd
import pytest

from modallock.insilico.singer import TRUTH_COLUMNS, draw_voice, sing_session
from modallock.simulator.glides import calibrate
from modallock.simulator.model import VowelModel, variant_config
from modallock.stimuli.session import schedule


@pytest.fixture(scope="module")
def calibration(config):
    return calibrate(variant_config(config["simulator"], config["insilico"]["source"]))


TRIALS = pd.DataFrame(
    {
        "trial": [1, 2, 3],
        "block": [1, 1, 1],
        "vowel": ["i", "a", "i"],
        "direction": ["rise", "fall", "fall"],
        "speed": ["fast", "fast", "slow"],
    }
)


def test_voice_draws_in_the_configured_ranges(config):
    sim = variant_config(config["simulator"], "interactive")
    vc = config["insilico"]["voice"]
    for seed in range(4):
        v = draw_voice(seed, sim, vc)
        for vowel in ("i", "a"):
            lo, hi = vc["f1_range_hz"][vowel]
            assert lo <= v.f1_hz[vowel] <= hi
            assert v.f1_hz[vowel] == pytest.approx(v.f1_target_hz[vowel], rel=1e-6)
        assert vc["p_sub_range_pa"][0] <= v.p_sub_pa <= vc["p_sub_range_pa"][1]
    assert draw_voice(1, sim, vc) == draw_voice(1, sim, vc)
    assert draw_voice(1, sim, vc) != draw_voice(2, sim, vc)


def test_intervals_reproduce_one_uninterrupted_run(config):
    """The interactive simulator run in 5 ms intervals with its state carried over is the same
    run as one call of VowelModel.simulate over the same P(t) (to rounding; 0.1 s, no chaos yet).
    (The paper variant's amplitude controller restarts its window at each interval: not the same
    run, see docs/insilico.md.)"""
    sim = variant_config(config["simulator"], "interactive")
    model = VowelModel(sim, "oe")
    n_c, n_int = 250, 20
    n_pre = 5000
    p = np.concatenate([np.full(n_pre, 3.0), np.linspace(3.0, 4.0, n_c * n_int + 1)])
    whole = model.simulate(p, feedback=True)
    run = model.start()
    run.advance(p[: n_pre + 1])
    parts = [run.advance(p[n_pre + k * n_c : n_pre + (k + 1) * n_c + 1])[:, 0] for k in range(n_int)]
    seg = np.concatenate(parts)
    ref = whole.opening_m[n_pre:]
    scale = np.max(np.abs(ref))
    assert scale > 1e-5  # it oscillates
    assert np.max(np.abs(seg - ref)) / scale < 1e-9


def test_session_in_the_recordings_contract_and_deterministic(config, calibration):
    a = sing_session(TRIALS, 7, 5.0, config, calibration)
    b = sing_session(TRIALS, 7, 5.0, config, calibration)
    assert a["sample_rate_hz"] == 16000 and a["audio"].dtype == np.int16
    np.testing.assert_array_equal(a["audio"], b["audio"])
    pd.testing.assert_frame_equal(a["truth"], b["truth"])
    pd.testing.assert_frame_equal(a["trials"], schedule(TRIALS, config["stimuli"], config["session"]))
    truth = a["truth"]
    assert tuple(truth.columns) == TRUTH_COLUMNS
    assert sorted(truth["trial"].unique()) == [1, 2, 3]
    steps = truth.groupby("trial")["time_s"].diff().dropna()
    np.testing.assert_allclose(steps, 0.005, atol=1e-9)
    voiced = truth["intention_hz"].notna()
    assert truth.loc[~voiced, ["f_tilde_hz", "f0_hz"]].isna().all().all()  # silent outside the voice
    assert truth.loc[voiced, "f_tilde_hz"].notna().mean() > 0.99
    # the truth's voice: a cycle of the folds and the clean signal within Praat's silence
    # threshold (0.03, -30.5 dB) of the glide's loudest 10 ms
    own = truth["f0_hz"].notna()
    assert own.sum() > 100
    assert (truth.loc[own, "lip_level_db"] >= 20 * np.log10(0.03)).all()
    assert (truth.loc[own, "f0_hz"] == truth.loc[own, "cycle_f0_hz"]).all()
    quiet = truth["cycle_f0_hz"].notna() & (truth["lip_level_db"] < 20 * np.log10(0.03))
    assert truth.loc[quiet, "f0_hz"].isna().all()
    assert truth.groupby("trial")["lip_level_db"].max().abs().max() < 1.0  # each glide's loudest is 0 dB
    # cues and pauses silent: before the first onset only the noise floor (-65 dBFS)
    first = int(a["trials"]["glide_onset_s"].min() * 16000)
    floor = np.sqrt(np.mean((a["audio"][:first] / 32767.0) ** 2))
    assert floor < 10 ** (-60 / 20)
    s = a["subject"]
    assert s["gain_per_s"] == 5.0 and s["delay_s"] == config["insilico"]["delay_s"]
    assert {"f1_hz", "p_sub_pa", "length_scale", "seed"} <= set(s["voice"])


def test_gain_changes_the_voice_not_the_intention(config, calibration):
    g0 = sing_session(TRIALS.head(1), 7, 0.0, config, calibration)["truth"]
    g20 = sing_session(TRIALS.head(1), 7, 20.0, config, calibration)["truth"]
    pd.testing.assert_series_equal(g0["intention_hz"], g20["intention_hz"])
    assert not np.allclose(g0["f_tilde_hz"].fillna(0), g20["f_tilde_hz"].fillna(0))


def test_at_g_0_she_does_not_listen(config, calibration):
    """g = 0: her session does not depend on insilico.heard, so the workflow leaves it out of
    those jobs' params (a change of what she hears reruns only the singers who listen)."""
    import copy

    deaf = copy.deepcopy(config)
    del deaf["insilico"]["heard"]
    a = sing_session(TRIALS.head(1), 7, 0.0, config, calibration)
    b = sing_session(TRIALS.head(1), 7, 0.0, deaf, calibration)
    np.testing.assert_array_equal(a["audio"], b["audio"])
    pd.testing.assert_frame_equal(a["truth"], b["truth"])
    with pytest.raises(KeyError, match="insilico.heard"):
        sing_session(TRIALS.head(1), 7, 5.0, deaf, calibration)  # g > 0 needs what she hears
