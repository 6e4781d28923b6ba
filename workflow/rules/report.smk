# The reproduction report (`snakemake --report results/report.html`) and the run's provenance.
from modallock.provenance import config_hash, git_state

STATS_REPORT = "3. Statistics"


rule paper_comparison:
    input:
        table1="results/stats/table1.csv",
        lme="results/stats/lme.csv",
        ttests="results/stats/ttests.csv",
        montecarlo="results/montecarlo/dr_jump.csv",
        code=script_code("report_tables.py"),
    output:
        table1=report("results/report/table1_vs_paper.csv", category=STATS_REPORT, caption="../report/table1_vs_paper.rst"),
        table2=report("results/report/table2_vs_paper.csv", category=STATS_REPORT, caption="../report/table2_vs_paper.rst"),
        ttests=report("results/report/ttests_vs_paper.csv", category=STATS_REPORT, caption="../report/ttests_vs_paper.rst"),
        montecarlo=report("results/report/montecarlo_vs_paper.csv", category="4. Monte Carlo",
                          caption="../report/montecarlo_vs_paper.rst"),
    log:
        "logs/report/paper_comparison.log",
    script:
        "../scripts/report_tables.py"


rule report_figures:
    input:
        glides="results/glides/all.csv",
        table1="results/stats/table1.csv",
        predicted="results/simulation/predicted_dr.csv",
        sketch_rise=f"results/simulation/glides/{config['report']['locking_sketch']['rise']}.csv",
        sketch_fall=f"results/simulation/glides/{config['report']['locking_sketch']['fall']}.csv",
        jumps="results/simulation/jumps.csv",
        code=script_code("report_figures.py"),
    output:
        dr_by_condition=report("results/figures/report/dr_by_condition.png", category=STATS_REPORT,
                               caption="../report/dr_by_condition.rst"),
        predicted_vs_observed=report("results/figures/report/predicted_vs_observed.png", category="5. Simulation",
                                     caption="../report/predicted_vs_observed.rst"),
        locking_sketch=report("results/figures/report/locking_sketch.png", category="5. Simulation",
                              caption="../report/locking_sketch.rst"),
    log:
        "logs/report/report_figures.log",
    script:
        "../scripts/report_figures.py"


ALL_TARGETS.extend(
    list(rules.paper_comparison.output) + list(rules.report_figures.output)
)

# Everything the other stages make; provenance is refreshed whenever any of it changes,
# or when the commit or the configuration changes (params trigger).
_PRODUCTS = list(ALL_TARGETS)


rule provenance:
    input:
        _PRODUCTS,
        code=script_code("provenance.py"),
    output:
        report("results/provenance.json", category="0. Provenance", caption="../report/provenance.rst"),
    params:
        project_dir=workflow.basedir,
        config_sha256=config_hash(config),
        git=str(git_state(workflow.basedir)),
    log:
        "logs/report/provenance.log",
    script:
        "../scripts/provenance.py"


ALL_TARGETS.append("results/provenance.json")
