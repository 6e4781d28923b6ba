"""The formants stage on a VocalTractLab glide pair (a synthesiser of others, F1 known from its tract).

Skipped without the optional extra ``peer``. One shape only, JD3's [ø] (F1 318 Hz from VTL's
transfer function, inside the glide's 150-450 Hz): the sweep's pooled F1 within 3 %, Praat's
Burg beside it far off (studies/formants_accuracy.py measures all six vowels; on others the sweep
fails, docs/formants.md).
"""

import importlib.util

import numpy as np
import pytest

pytestmark = pytest.mark.skipif(
    importlib.util.find_spec("vocaltractlab_cython") is None,
    reason="VocalTractLab is not installed (pip install -e '.[peer]')",
)


def test_vtl_oe_pooled_f1_within_3_percent_and_burg_far_off(config):
    from modallock.formants.accuracy import vtl_glides
    from modallock.formants.subject import subject_formants
    from modallock.peer_vtl.glides import run_vtl

    run = run_vtl(
        "formants_2",
        {"tract_shape": "2", "f_low_hz": 150.0, "f_high_hz": 450.0, "duration_s": 2.0},
        config["simulator"]["vtl"],
    )
    tr = run.trajectory
    glides = vtl_glides(
        run.audio,
        run.sample_rate_hz,
        "2",
        tr["run_time_s"].to_numpy(),
        tr["f0_hz"].to_numpy(float),
        tr["direction"].to_numpy(),
        config["analysis"]["exclusion"]["clip_level"],
    )
    assert [g.trial for g in glides] == [1, 2] and all(np.isfinite(g.track_f0).sum() > 100 for g in glides)
    table = subject_formants("vtl", glides, config["formants"], config["seed"])
    pooled = table[table["trial"].isna()].set_index("method")["f1_hz"]
    assert pooled["sweep"] == pytest.approx(run.f1_hz, rel=0.03)
    assert abs(pooled["burg"] / run.f1_hz - 1) > 0.2
