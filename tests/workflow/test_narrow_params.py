"""Narrow params: a config edit reruns exactly the rules that read the key, and what follows them.

One small complete run in a workflow copy; then, for each (key, new value, rules) of the table,
the key is edited in the copy's config, ``snakemake -n`` plans the default target, and the
planned rule set must EQUAL the expected one; the config file is then restored byte for byte.

Each expected set is derived by hand from the DAG (rule files of the stages): the rules whose
params hold the key, and every rule downstream of them through its inputs. ``provenance`` is in
every set: it records the whole config's hash (``config_sha256``), so it reruns on every edit,
and reads every product. The simulator's, VocalTractLab's, the population's and the in-silico
keys are tested in tests/simulator/ and tests/insilico/.
"""

from __future__ import annotations

import pytest
import yaml

from ..conftest import WorkflowCopy
from .test_pipeline import small_pipeline

pytestmark = pytest.mark.workflow

STIMULI = {"stimuli", "session_playback", "stimuli_figures"}
SUBJECT = {"synthesize_subject"}
# a subject's analysis and everything made from it (its formants, the statistics, the report)
ANALYSIS = {
    "analyse_subject",
    "glide_figure",
    "analysis_aggregate",
    "formants_subject",
    "formants_figure",
    "formants_aggregate",
    "formants_locking",
    "stats_table1",
    "stats_ttests",
    "stats_lme",
    "paper_comparison",
    "report_headline",
    "report_tables",
    "report_figures",
}
# F1 of every glide, its figures and lock tables (report_tables shows the lock tables);
# the glide figures draw F1
FORMANTS = {"formants_subject", "formants_figure", "formants_aggregate", "formants_locking", "glide_figure"}
# paper_comparison's tables reach the headline and the table pages
COMPARISON = {"paper_comparison", "report_headline", "report_tables"}
# the simulator's predicted glides read the experiment's glides (stimuli.glide), and the
# predicted DR its lowest frequency; physics and comparison tables follow the predicted glides
SIM_PREDICTED = {
    "simulate_predicted",
    "simulation_physics",
    "simulation_predicted_dr",
    "simulation_comparison",
    "simulation_population",
}

#: (dotted config key, new value, the rules `snakemake -n` must plan), provenance aside.
TABLE = [
    # the analysis reads the pitch floor; the formants read the subject's f0; stats and report follow
    ("analysis.pitch.pitch_floor_hz", 190.0, ANALYSIS),
    # the glide figures only: the analysis does not read its figures' settings
    ("analysis.figures.dpi", 72, {"glide_figure"}),
    # Table 1's Markdown digits: table1.csv is read by the comparison and the DR figure
    ("stats.table_digits", 2, {"stats_table1", "report_figures"} | COMPARISON),
    ("stats.nominal_dr", 0.3, {"stats_ttests"} | COMPARISON),
    ("stats.ttests.power_alpha", 0.01, {"stats_ttests"} | COMPARISON),
    # the mixed model's tolerance: the DR's model and the lock duration's (formants_locking)
    ("stats.lme.loglik_tolerance", 1e-5, {"stats_lme", "formants_locking"} | COMPARISON),
    ("stats.model_selection.alpha", 0.01, {"stats_lme"} | COMPARISON),
    # every statistic reads it
    (
        "stats.min_subjects",
        3,
        {"stats_table1", "stats_ttests", "stats_lme", "formants_locking", "report_figures"} | COMPARISON,
    ),
    # both Monte Carlo tables (the sweep reads sigma and plots the paper's table)
    ("montecarlo.sigma_hz", 45.0, {"montecarlo_dr", "montecarlo_sweep"} | COMPARISON),
    # the paper's table's token count; the sweep plots that table
    ("montecarlo.n_tokens", 30000, {"montecarlo_dr", "montecarlo_sweep"} | COMPARISON),
    # the sweep's own token count: the sweep only (nothing reads its table)
    ("montecarlo.sweep.n_tokens", 3000, {"montecarlo_sweep"}),
    # the headline's and the table pages' rounding; nothing else
    ("report.decimals.dr", 4, {"report_headline", "report_tables"}),
    ("report.phi_bound_glides", ["short_rise", "short_fall"], {"report_headline"}),
    ("report.agreement.z_within", 2.5, COMPARISON),
    # the F1 figure's resolution: the figure only
    ("formants.figure.dpi", 72, {"formants_figure"}),
    # how many harmonic levels a subject's job keeps for the figure: written by formants_subject
    ("formants.figure.max_points", 3000, FORMANTS | {"report_tables"}),
    ("formants.locking.jump_band", 0.12, FORMANTS | {"report_tables"}),
    # the trial lists' search budget: the lists, and all that is made from them
    ("trials.max_search_nodes", 100000, {"trial_list", "session_playback", "stimuli_figures"} | SUBJECT | ANALYSIS),
    # the virtual subjects' voices: their recordings and their analysis
    ("synthetic.noise_floor_dbfs", -60.0, SUBJECT | ANALYSIS),
    # the session's schedule: the playback and the virtual subjects (who follow it)
    ("session.lead_in_s", 1.5, {"session_playback"} | SUBJECT | ANALYSIS),
    # the glides' lowest frequency: the stimuli, the subjects, their analysis, the simulator's
    # predicted glides and their physics, comparison and predicted DR (not the simulated
    # glides of simulator.glides, not the Monte Carlo with its own montecarlo.f_low_hz)
    ("stimuli.glide.f_low_hz", 195.0, STIMULI | SUBJECT | ANALYSIS | SIM_PREDICTED),
    # the alignment's settings: no real subject is aligned here (recordings.align: false)
    ("recordings.alignment.hop_s", 0.02, set()),
]


def edited(text: str, key: str, value) -> str:
    """The config file ``text`` with the dotted ``key`` set to ``value`` (which must exist)."""
    cfg = yaml.safe_load(text)
    *path, last = key.split(".")
    node = cfg
    for part in path:
        node = node[part]
    assert last in node, f"{key} is not in the config: the table names a key that does not exist"
    assert node[last] != value, f"{key}: the new value {value!r} is the old one"
    node[last] = value
    return yaml.safe_dump(cfg, sort_keys=False, allow_unicode=True)


@pytest.fixture(scope="module")
def complete(tmp_path_factory) -> WorkflowCopy:
    wf = WorkflowCopy(tmp_path_factory.mktemp("narrow") / "wf")
    small_pipeline(wf)
    # one glottal source and one predicted vowel: the DAG keeps every rule of the default
    # target, at a third of the simulator's work (the singers' source must be one of them)
    wf.update_config({"simulator": {"sources": ["paper"], "predicted_vowels": ["a"]}, "insilico": {"source": "paper"}})
    wf.run()
    assert wf.planned_jobs() == {}, "a complete run must leave nothing to do"
    return wf


@pytest.mark.parametrize("key, value, expected", TABLE, ids=[row[0] for row in TABLE])
def test_a_config_edit_reruns_exactly_the_rules_that_read_it(complete, key, value, expected):
    wf = complete
    original = wf.config_path.read_text()
    try:
        wf.config_path.write_text(edited(original, key, value))
        planned = set(wf.planned_jobs())
    finally:
        wf.config_path.write_text(original)
    expected = set(expected) | {"provenance", "all"}
    assert planned == expected, (
        f"{key}: planned but not expected {sorted(planned - expected)}; expected but not planned "
        f"{sorted(expected - planned)}"
    )
