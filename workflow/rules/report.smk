# The reproduction report (`snakemake --report results/report.html`) and the run's provenance.
from modallock.report.provenance import config_hash, git_state


rule paper_comparison:
    input:
        table1="results/stats/table1.csv",
        lme="results/stats/lme.csv",
        ttests="results/stats/ttests.csv",
        montecarlo="results/montecarlo/dr_jump.csv",
        code=script_code("paper_comparison.py"),
    output:
        table1=report(
            "results/report/table1_vs_paper.csv", category=REPORT["stats"], caption="../report/table1_vs_paper.rst"
        ),
        table2=report(
            "results/report/table2_vs_paper.csv", category=REPORT["stats"], caption="../report/table2_vs_paper.rst"
        ),
        ttests=report(
            "results/report/ttests_vs_paper.csv", category=REPORT["stats"], caption="../report/ttests_vs_paper.rst"
        ),
        montecarlo=report(
            "results/report/montecarlo_vs_paper.csv",
            category=REPORT["montecarlo"],
            caption="../report/montecarlo_vs_paper.rst",
        ),
    log:
        "logs/report/paper_comparison.log",
    conda:
        CONDA_ENV
    script:
        "../scripts/paper_comparison.py"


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
        dr_by_condition=report(
            "results/figures/report/dr_by_condition.png",
            category=REPORT["stats"],
            caption="../report/dr_by_condition.rst",
        ),
        predicted_vs_observed=report(
            "results/figures/report/predicted_vs_observed.png",
            category=REPORT["simulation"],
            caption="../report/predicted_vs_observed.rst",
        ),
        locking_sketch=report(
            "results/figures/report/locking_sketch.png",
            category=REPORT["simulation"],
            caption="../report/locking_sketch.rst",
        ),
    log:
        "logs/report/report_figures.log",
    conda:
        CONDA_ENV
    script:
        "../scripts/report_figures.py"


ALL_TARGETS.extend(list(rules.paper_comparison.output) + list(rules.report_figures.output))

# Everything the other stages make; provenance is refreshed whenever any of it changes,
# or when the commit or the configuration changes (params trigger).
_PRODUCTS = list(ALL_TARGETS)


rule provenance:
    input:
        _PRODUCTS,
        lock=LOCK_FILE,
        code=script_code("provenance.py"),
    output:
        report("results/provenance.json", category=REPORT["provenance"], caption="../report/provenance.rst"),
    log:
        "logs/report/provenance.log",
    conda:
        CONDA_ENV
    params:
        config_sha256=config_hash(config),
        git=str(git_state(workflow.basedir)),
    script:
        "../scripts/provenance.py"


ALL_TARGETS.append("results/provenance.json")
