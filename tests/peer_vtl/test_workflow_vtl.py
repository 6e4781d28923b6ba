"""A real snakemake run of the VocalTractLab peer (rule simulation_vtl) on short glides.

Skipped, with the reason, where the optional extra ``peer`` (vocaltractlab-cython) is not
installed. Two runs of 0.8 s each way (about 4 s of VTL CPU each): JD3's shape "2"
(F1 = 318 Hz) over 300 -> 450 -> 300 Hz, which locks at F1 and jumps with hysteresis, and
shape "a" (F1 = 668 Hz, above the glide), which does neither.
"""

from __future__ import annotations

import importlib.util

import numpy as np
import pandas as pd
import pytest
import yaml

from modallock.peer_vtl.glides import TRAJECTORY_COLUMNS
from modallock.peer_vtl.jumps import SUMMARY_COLUMNS, VTL_JUMP_COLUMNS
from modallock.simulator.jumps import JUMP_COLUMNS

# a real VocalTractLab run: in the long set (README, Tests)
pytestmark = [
    pytest.mark.workflow,
    pytest.mark.long,
    pytest.mark.skipif(
        importlib.util.find_spec("vocaltractlab_cython") is None,
        reason="VocalTractLab is not installed (optional extra: pip install -e '.[peer]')",
    ),
]


def test_simulation_vtl_writes_jumps_in_the_simulators_columns(workflow_copy):
    cfg = workflow_copy.read_config()
    cfg["simulator"]["vtl"]["settle_s"] = 0.2
    cfg["simulator"]["vtl"]["runs"] = {  # replace (not merge) the runs
        "short2": {"tract_shape": "2", "f_low_hz": 300.0, "f_high_hz": 450.0, "duration_s": 0.8},
        "shorta": {"tract_shape": "a", "f_low_hz": 300.0, "f_high_hz": 450.0, "duration_s": 0.8},
    }
    workflow_copy.config_path.write_text(yaml.safe_dump(cfg, sort_keys=False, allow_unicode=True))
    assert workflow_copy.planned_jobs("simulation_vtl") == {"simulate_vtl_glide": 2, "simulation_vtl": 1}
    assert "simulate_vtl_glide" not in workflow_copy.planned_jobs()  # not part of `all`
    workflow_copy.run("simulation_vtl")
    out = workflow_copy.root / "results" / "simulation" / "vtl"
    jumps = pd.read_csv(out / "jumps.csv", dtype={"vowel": str}).set_index("glide")
    assert list(jumps.reset_index().columns) == list(VTL_JUMP_COLUMNS)
    assert set(VTL_JUMP_COLUMNS) == {*JUMP_COLUMNS, "source"}
    assert (jumps["source"] == "vtl").all() and sorted(jumps.index) == [
        "short2_fall",
        "short2_rise",
        "shorta_fall",
        "shorta_rise",
    ]
    assert jumps.loc["short2_rise", "f1_hz"] == pytest.approx(318.0, abs=1.5)
    assert jumps.loc["shorta_rise", "f1_hz"] == pytest.approx(668.0, abs=1.5)
    # shape "2": the fall leaves the upper branch (> 400 Hz) and drops to F1
    fall = jumps.loc["short2_fall"]
    assert fall["n_jumps"] == 1 and fall["jump_from_hz"] > 400.0
    assert abs(fall["jump_to_hz"] / fall["f1_hz"] - 1) < 0.04
    # shape "a": f0 follows the command, no jump either way
    assert (jumps.loc[["shorta_rise", "shorta_fall"], "n_jumps"] == 0).all()
    summary = pd.read_csv(out / "summary.csv", dtype={"vowel": str}).set_index("run")
    assert list(summary.reset_index().columns) == list(SUMMARY_COLUMNS)
    s2 = summary.loc["short2"]
    # locked at F1 while the command rises well above it, then hysteresis of tens of Hz
    assert abs(s2["plateau_f0_over_f1"] - 1) < 0.02
    assert s2["plateau_f_tilde_high_hz"] - s2["plateau_f_tilde_low_hz"] > 40.0
    assert 15.0 < s2["hysteresis_hz"] < 60.0
    assert s2["rise_gap_high_hz"] - s2["rise_gap_low_hz"] > 60.0
    assert np.isnan(summary.loc["shorta", "hysteresis_hz"])
    for run in ("short2", "shorta"):
        traj = pd.read_csv(out / "glides" / f"{run}.csv")
        assert list(traj.columns) == list(TRAJECTORY_COLUMNS)
        assert traj["f0_hz"].notna().mean() > 0.8
        for ext in ("wav", "png"):
            assert (out / "glides" / f"{run}.{ext}").stat().st_size > 0
        assert (workflow_copy.root / "logs" / "peer_vtl" / f"glide_{run}.log").is_file()
        assert (workflow_copy.root / "benchmarks" / "simulate_vtl_glide" / f"{run}.tsv").is_file()
    assert (workflow_copy.root / "logs" / "peer_vtl" / "jumps.log").is_file()

    # narrow params: a value of simulator.vtl reruns only the VTL jobs that read it
    def plan_after(overrides: dict) -> dict:
        before = workflow_copy.config_path.read_text()
        workflow_copy.update_config(overrides)
        try:
            return workflow_copy.planned_jobs("simulation_vtl")
        finally:
            workflow_copy.config_path.write_text(before)

    assert plan_after({}) == {}
    every_run = {"simulate_vtl_glide": 2, "simulation_vtl": 1}
    assert plan_after({"simulator": {"vtl": {"settle_s": 0.25}}}) == every_run
    assert plan_after({"simulator": {"vtl": {"pitch": {"octave_cost": 0.02}}}}) == every_run
    one_run = plan_after({"simulator": {"vtl": {"runs": {"shorta": {"duration_s": 0.7}}}}})
    assert one_run == {"simulate_vtl_glide": 1, "simulation_vtl": 1}
    assert plan_after({"simulator": {"vtl": {"lock_tolerance": 0.05}}}) == {"simulation_vtl": 1}
    assert plan_after({"simulator": {"vtl": {"jumps": {"jump_min_hz": 50.0}}}}) == {"simulation_vtl": 1}
