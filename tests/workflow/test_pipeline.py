"""The whole workflow from stimulus to statistics and the report, on a tiny configuration.

One real run of `snakemake` (all stages) and `snakemake --report` in a temporary copy, then the
three everyday journeys: the HTML report (also opened in headless Chromium), a no-op rerun, and
adding one subject's recording.
"""

import hashlib
import json
import shutil

import numpy as np
import pandas as pd
import pytest
import yaml

from ..conftest import TINY_PIPELINE_GROUP, WorkflowCopy

# the whole pipeline with its report: in the long set (README, Tests); its run is shared with
# the Slurm tests (tiny_run in tests/conftest.py)
pytestmark = [pytest.mark.workflow, pytest.mark.long, pytest.mark.xdist_group(TINY_PIPELINE_GROUP)]

TINY_GLIDES = {
    "short_rise": {"vowel": "oe", "f_start_hz": 500.0, "f_end_hz": 700.0, "duration_s": 0.4, "feedback": True},
    "short_fall": {"vowel": "oe", "f_start_hz": 700.0, "f_end_hz": 500.0, "duration_s": 0.4, "feedback": True},
}


def tiny_pipeline(wf):
    wf.write_subjects(
        [
            {"subject_id": "P01", "n_blocks": 1, "notes": "real subject: playback only"},
            {"subject_id": "v1", "n_blocks": 1, "synthetic": "pass"},
            {"subject_id": "v2", "n_blocks": 1, "synthetic": "pass"},
            {"subject_id": "v3", "n_blocks": 1, "synthetic": "narrow"},
        ]
    )
    wf.update_config(
        {
            "stimuli": {"sample_rate_hz": 16000},
            "simulator": {
                "calibration": {"n_points": 12, "glide_s": 1.0, "settle_s": 0.2},
                "settle_s": 0.2,
                "predicted_vowels": ["a"],
                "population": {"n_draws": 2},
            },
            "montecarlo": {"n_tokens": 20000},
            "report": {"locking_sketch": {"rise": "short_rise", "fall": "short_fall"}},
        }
    )
    cfg = wf.read_config()
    cfg["simulator"]["glides"] = TINY_GLIDES  # replace, not merge
    if "sweep" in cfg["montecarlo"]:
        cfg["montecarlo"]["sweep"]["n_tokens"] = 2000
    wf.config_path.write_text(yaml.safe_dump(cfg, sort_keys=False, allow_unicode=True))


def small_pipeline(wf: WorkflowCopy) -> None:
    """The tiny pipeline of the workflow tests with two synthetic subjects (both qualify)."""
    tiny_pipeline(wf)
    wf.write_subjects(
        [
            {"subject_id": "P01", "n_blocks": 1, "notes": "real subject: playback only"},
            {"subject_id": "v1", "n_blocks": 1, "synthetic": "pass"},
            {"subject_id": "v2", "n_blocks": 1, "synthetic": "pass"},
        ]
    )


def tree_digest(folder):
    return {
        p.relative_to(folder): hashlib.sha256(p.read_bytes()).hexdigest()
        for p in sorted(folder.rglob("*"))
        if p.is_file()
    }


@pytest.fixture(scope="module")
def built(tmp_path_factory, tiny_run):
    """The tiny pipeline's run (cloned: the tests change it), with its report."""
    wf = tiny_run.clone(tmp_path_factory.mktemp("pipeline") / "wf")
    wf.run("--report", "results/report.html")
    return wf


@pytest.mark.browser
def test_the_report_opens_in_a_browser_with_the_headline_table(built, tmp_path):
    from PIL import Image

    from modallock.report import browser

    if browser.find_chromium() is None:
        pytest.skip("needs Chromium (.ci/run installs it from the distribution: apt-get install chromium)")
    report = built.root / "results/report.html"
    expected = pd.read_csv(built.root / "results/report/headline.csv")
    rows = browser.table_rows(browser.dump_dom(report), "headline-table")
    data = [r for r in rows if "data-verdict" in r["attrs"]]
    # the landing page holds the headline as a table: one row per row of headline.csv, in order,
    # each with its verdict, and a section header row before each block
    assert [r["cells"][0] for r in data] == list(expected["quantity"])
    assert [r["attrs"]["data-verdict"] for r in data] == list(expected["verdict"])
    sections = [r for r in rows if r["attrs"].get("class") == "section"]
    assert len(sections) == expected["section"].nunique() and len(rows) == 1 + len(sections) + len(data)
    names = set(expected["quantity"])
    assert {
        "all [i] glides",
        "all [ɑ] glides",
        "vowel effect ([i] − [ɑ])",
        "H2 fast rise [i] (one-sample vs 1/3)",
        "H2 pooled [ɑ] (one-sample vs 1/3)",
        "E[DR], μ = 250 Hz",
    } <= names
    vowel = next(r for r in data if r["cells"][0] == "vowel effect ([i] − [ɑ])")
    assert vowel["cells"][1] == "−0.017" and vowel["cells"][4] in {"within sampling error", "outside sampling error"}
    sources = {s.split("“")[1].split("”")[0] for s in expected["section"] if s.startswith("Simulator")}
    assert sources == set(built.read_config()["simulator"]["sources"])
    # the screenshot of the landing page: not blank (a page still loading is a white screen)
    shot = np.asarray(Image.open(browser.screenshot(report, built.root / "results/report_landing.png")).convert("L"))
    assert shot.shape == (browser.WINDOW[1], browser.WINDOW[0]) and shot.std() > 20


def test_whole_pipeline_report_noop_and_new_subject(built):
    wf = built
    root = wf.root
    glides = pd.read_csv(root / "results/glides/all.csv")
    assert sorted(glides.subject.unique()) == ["v1", "v2", "v3"] and len(glides) == 72
    subjects = pd.read_csv(root / "results/subjects.csv").set_index("subject")
    assert subjects.loc["v3", "qualified"] == False and subjects.loc[["v1", "v2"], "qualified"].all()  # noqa: E712
    table1 = pd.read_csv(root / "results/stats/table1.csv")
    assert table1["n"].iloc[:8].sum() == glides["included"].sum()
    lme = pd.read_csv(root / "results/stats/lme.csv")
    assert list(lme.term) == ["intercept", "vowel", "direction", "speed"]
    # nlme's denominator df: included glides - subjects - 3 within-subject terms
    assert (lme.df == glides["included"].sum() - 2 - 3).all()
    comparison = pd.read_csv(root / "results/report/table1_vs_paper.csv")
    assert comparison["paper_n"].iloc[0] == 106 and comparison["project_n"].iloc[:8].sum() == glides["included"].sum()
    assert (root / "results/figures/report/locking_sketch.png").stat().st_size > 10_000
    provenance = json.loads((root / "results/provenance.json").read_text())
    assert (
        provenance["versions"]["praat"] and provenance["versions"]["numba"] and len(provenance["config_sha256"]) == 64
    )
    assert set(provenance["differs_from_lock"]) == {"lock", "python", "packages"}

    # the report: one self-contained HTML file with every stage's category
    html = (root / "results/report.html").read_text(errors="replace")
    for category in ("0. Headline", "1. Stimuli", "2. Subjects", "3. Statistics", "4. Monte Carlo", "5. Simulation"):
        assert category in html, category
    # the landing text holds the headline table, and every CSV of the report has its HTML table
    assert "headline-table" in html and "The data are NOT the paper" in html
    for name in (
        "table1_vs_paper",
        "ttests_vs_paper",
        "montecarlo_vs_paper",
        "physics",
        "subjects",
        "lock_table1",
        "lock_lme",
    ):
        assert (root / f"results/report/tables/{name}.html").stat().st_size > 500, name
    # one legible page per subject and condition (8 conditions), and her F1 from the glides
    assert len(list((root / "results/figures/glides/v1").glob("*.png"))) == 8
    assert "F1 from the glides" in html and (root / "results/figures/formants/v1.png").stat().st_size > 10_000
    assert glides.loc[glides["vowel"] == "i", "f1_hz"].notna().all()

    # a completed run leaves nothing to do, in another folder too (built is a copy of tiny_run's)
    assert wf.planned_jobs() == {}
    # a formants setting reruns the formants jobs and what shows them, never the DR or its statistics
    config_before = wf.config_path.read_text()
    wf.update_config({"formants": {"floor_margin_db": 15.0}})
    planned = set(wf.planned_jobs())
    assert {"formants_subject", "formants_locking", "glide_figure", "report_tables"} <= planned
    assert (
        not {
            "analyse_subject",
            "analysis_aggregate",
            "stats_table1",
            "stats_lme",
            "stats_ttests",
            "paper_comparison",
            "report_headline",
            "report_figures",
        }
        & planned
    )
    wf.config_path.write_text(config_before)

    # a new subject: her recording dropped into recordings/ is analysed alone, the aggregates follow
    shutil.copytree(
        root / "results/synthetic/recordings/v1",
        root / "recordings/new1",
        ignore=shutil.ignore_patterns("truth*", "subject.json"),
    )
    before = tree_digest(root / "recordings")
    planned = wf.planned_jobs()
    assert planned.get("analyse_subject") == 1 and planned.get("formants_subject") == 1
    assert not {"synthesize_subject", "simulate_glide", "simulate_predicted", "trial_list", "stimuli"} & set(planned)
    assert {"analysis_aggregate", "stats_table1", "stats_lme", "paper_comparison"} <= set(planned)
    wf.run()
    assert "new1" in set(pd.read_csv(root / "results/glides/all.csv").subject)
    assert tree_digest(root / "recordings") == before  # nothing under recordings/ is written
