"""The statistics stage as real Snakemake runs in a temporary copy of the workflow.

``results/glides/dr.csv`` (what the statistics read) is the fixture ``tests/stats/data/glides_fixture.csv`` put
in place by the test; ``--allowed-rules`` keeps Snakemake from trying to remake it
with the analysis stage.
"""

from __future__ import annotations

import shutil
from pathlib import Path

import pandas as pd
import pytest

DATA = Path(__file__).parent / "data"
STATS_RULES = ["stats_table1", "stats_ttests", "stats_lme"]
MC_RULES = ["montecarlo_dr", "montecarlo_sweep"]
TARGETS = [
    "results/stats/table1.csv",
    "results/stats/table1.md",
    "results/stats/ttests.csv",
    "results/stats/lme.csv",
    "results/stats/model_selection.csv",
    "results/stats/lme_fit.csv",
    "results/montecarlo/dr_jump.csv",
    "results/montecarlo/dr_sweep.csv",
    "results/montecarlo/dr_sweep.png",
]
SMALL_MC = {"montecarlo": {"n_tokens": 20000, "sweep": {"n_tokens": 2000, "mu_step_hz": 50.0}}}

pytestmark = pytest.mark.workflow


def test_dry_run_without_all_csv_plans_the_monte_carlo(workflow_copy):
    jobs = workflow_copy.planned_jobs()
    assert jobs.get("montecarlo_dr") == 1 and jobs.get("montecarlo_sweep") == 1


def test_stage_runs_on_the_fixture_and_matches_nlme(workflow_copy):
    workflow_copy.update_config(SMALL_MC)
    glides = workflow_copy.root / "results" / "glides" / "dr.csv"
    glides.parent.mkdir(parents=True)
    shutil.copy(DATA / "glides_fixture.csv", glides)
    assert workflow_copy.planned_jobs("--allowed-rules", *STATS_RULES, *MC_RULES, "--", *TARGETS) == {
        rule: 1 for rule in STATS_RULES + MC_RULES
    }
    workflow_copy.run("--allowed-rules", *STATS_RULES, *MC_RULES, "--", *TARGETS)
    out = workflow_copy.root / "results"
    for target in TARGETS:
        assert (workflow_copy.root / target).stat().st_size > 0, target
    ref = pd.read_csv(DATA / "nlme_reference.csv", keep_default_na=False)
    ref = ref[(ref["model"] == "additive") & (ref["quantity"] == "estimate")].set_index("term")["value"]
    lme = pd.read_csv(out / "stats" / "lme.csv").set_index("term")
    assert list(lme.index) == ["intercept", "vowel", "direction", "speed"]
    for term, value in ref.items():
        assert lme.loc[term, "estimate"] == pytest.approx(value, abs=2e-6)
    selection = pd.read_csv(out / "stats" / "model_selection.csv")
    assert selection["converged"].all() and selection["chosen"].sum() == 1
    fit = pd.read_csv(out / "stats" / "lme_fit.csv").set_index("key")["value"]
    assert fit["converged"] == "True"
    table1 = pd.read_csv(out / "stats" / "table1.csv")
    assert table1["n"].iloc[:8].sum() == 91
    assert "| Condition | Mean | SD | N |" in (out / "stats" / "table1.md").read_text()
    mc = pd.read_csv(out / "montecarlo" / "dr_jump.csv")
    assert list(mc.columns) == ["mu_hz", "sigma_hz", "jump_hz", "n", "mean_dr", "sd_dr"]
    assert (mc["n"] == 20000).all()
    for rule in ("table1", "ttests", "lme", "montecarlo_dr", "montecarlo_sweep"):
        assert (workflow_copy.root / "logs" / "stats" / f"{rule}.log").exists()
    # nothing left to do
    assert workflow_copy.planned_jobs("--allowed-rules", *STATS_RULES, *MC_RULES, "--", *TARGETS) == {}


def test_bad_all_csv_fails_with_the_message(workflow_copy):
    glides = workflow_copy.root / "results" / "glides" / "dr.csv"
    glides.parent.mkdir(parents=True)
    df = pd.read_csv(DATA / "glides_fixture.csv")
    df[df["vowel"] == "a"].to_csv(glides, index=False)
    proc = workflow_copy.run("--allowed-rules", "stats_ttests", "--", "results/stats/ttests.csv", check=False)
    assert proc.returncode != 0
    assert "no included glide of vowel 'i'" in proc.stdout + proc.stderr
