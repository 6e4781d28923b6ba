"""A real snakemake run of the simulation stage on a tiny configuration."""

from __future__ import annotations

import pandas as pd
import pytest
import yaml

from modallock.simulator.comparison import COMPARISON_COLUMNS
from modallock.simulator.diagnostics import PHYSICS_COLUMNS
from modallock.simulator.jumps import JUMPS_CSV_COLUMNS

# minutes of real Snakemake runs: in the long set (README, Tests)
pytestmark = [pytest.mark.workflow, pytest.mark.long]


def test_simulation_stage_runs_and_writes_its_tables(workflow_copy):
    workflow_copy.update_config(
        {
            "simulator": {
                "calibration": {"n_points": 12, "glide_s": 1.0, "settle_s": 0.2},
                "settle_s": 0.2,
                "predicted_vowels": ["a"],
            },
            "stimuli": {"glide": {"duration_s": {"fast": 0.4, "slow": 0.6}, "constant_part_s": 0.1}},
        }
    )
    cfg = workflow_copy.read_config()  # replace (not merge) the glides
    cfg["simulator"]["glides"] = {
        "short_rise": {"vowel": "oe", "f_start_hz": 500.0, "f_end_hz": 700.0, "duration_s": 0.4, "feedback": True},
        "short_fall_nofb": {
            "vowel": "oe",
            "f_start_hz": 700.0,
            "f_end_hz": 500.0,
            "duration_s": 0.4,
            "feedback": False,
        },
    }
    workflow_copy.config_path.write_text(yaml.safe_dump(cfg, sort_keys=False, allow_unicode=True))
    targets = [
        "results/simulation/jumps.csv",
        "results/simulation/predicted_dr.csv",
        "results/simulation/physics.csv",
        "results/simulation/comparison.csv",
    ]
    jobs = workflow_copy.planned_jobs(*targets)
    # two glides and one vowel, for each of the three variants; the paper's calibration (which also
    # drives the interactive variant) and the two-mass source's own
    assert jobs["simulate_glide"] == 6 and jobs["simulate_predicted"] == 3 and jobs["simulation_calibrate"] == 2
    workflow_copy.run(*targets)
    out = workflow_copy.root / "results" / "simulation"
    jumps = pd.read_csv(out / "jumps.csv")
    assert list(jumps.columns) == list(JUMPS_CSV_COLUMNS)
    assert sorted(zip(jumps["source"], jumps["glide"])) == [
        ("interactive", "short_fall_nofb"),
        ("interactive", "short_rise"),
        ("paper", "short_fall_nofb"),
        ("paper", "short_rise"),
        ("twomass", "short_fall_nofb"),
        ("twomass", "short_rise"),
    ]
    assert (jumps["f1_hz"].round() == 647).all()
    physics = pd.read_csv(out / "physics.csv")
    assert list(physics.columns) == list(PHYSICS_COLUMNS)
    # 2 glides + 4 predicted glides per variant
    assert len(physics) == 18 and physics.groupby("source").size().to_dict() == {
        "interactive": 6,
        "paper": 6,
        "twomass": 6,
    }
    paper_rise = physics[(physics["source"] == "paper") & (physics["glide"] == "short_rise")].iloc[0]
    assert paper_rise["power_ratio"] > 1.05 and not paper_rise["passes"]  # the stiff source creates energy
    assert (physics.loc[physics["source"] != "paper", "power_ratio"] <= 1.05).all()
    comparison = pd.read_csv(out / "comparison.csv")
    assert list(comparison.columns) == list(COMPARISON_COLUMNS) and len(comparison) == 6
    dr = pd.read_csv(out / "predicted_dr.csv")
    assert list(dr.columns) == ["vowel", "direction", "speed", "f1_hz", "t_A", "t_B", "t_a", "t_b", "dr", "source"]
    assert len(dr) == 8 and set(dr["vowel"]) == {"a"} and set(dr["source"]) == {"interactive", "twomass"}
    for glide in ("short_rise", "short_fall_nofb"):
        for ext in ("wav", "csv", "png"):
            assert (out / "glides" / f"{glide}.{ext}").stat().st_size > 0
        traj = pd.read_csv(out / "glides" / f"{glide}.csv")
        assert {"time_s", "f_tilde_hz", "f0_hz", "glottal_flow_cm3_s", "opening_amplitude_mm"} <= set(traj.columns)
    for log in (
        "calibrate",
        "glide_short_rise",
        "jumps",
        "physics",
        "predicted_a",
        "predicted_dr",
        "comparison",
        "interactive/glide_short_rise",
        "interactive/predicted_a",
        "twomass/calibrate",
        "twomass/glide_short_rise",
    ):
        assert (workflow_copy.root / "logs" / "simulation" / f"{log}.log").is_file()
    assert (out / "interactive" / "glides" / "short_rise.png").stat().st_size > 0

    # narrow params: a value reruns only the jobs that read it
    def plan_after(overrides: dict) -> dict:
        before = workflow_copy.config_path.read_text()
        workflow_copy.update_config(overrides)
        try:
            return workflow_copy.planned_jobs(*targets)
        finally:
            workflow_copy.config_path.write_text(before)

    assert plan_after({}) == {}
    assert plan_after({"simulator": {"vtl": {"settle_s": 0.5}}}) == {}  # VocalTractLab's only
    assert plan_after({"simulator": {"population": {"n_draws": 3}}}) == {}  # the population's only
    one_glide = plan_after({"simulator": {"glides": {"short_rise": {"f_end_hz": 710.0}}}})
    assert one_glide["simulate_glide"] == 3 and "simulate_predicted" not in one_glide  # that glide, 3 sources
    assert "simulation_calibrate" not in one_glide
    interactive = plan_after({"simulator": {"variants": {"interactive": {"damping": {"damping_ratio": 0.12}}}}})
    assert interactive["simulate_glide"] == 2 and interactive["simulate_predicted"] == 1  # its own jobs only
    assert "simulation_calibrate" not in interactive  # it is driven by the paper's calibration
