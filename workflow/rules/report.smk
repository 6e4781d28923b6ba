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
    params:
        z_within=config["report"]["agreement"]["z_within"],
    script:
        "../scripts/paper_comparison.py"


# The landing page's table (workflow/report/workflow.rst shows headline.html when it exists).
rule report_headline:
    input:
        **rules.paper_comparison.output,
        jumps=f"{SIM_DIR}/jumps.csv",
        physics=f"{SIM_DIR}/physics.csv",
        subjects_sheet=config["subjects_sheet"],
        subjects="results/subjects.csv",
        glides="results/glides/dr.csv",
        code=script_code("report_headline.py"),
    output:
        csv=report("results/report/headline.csv", category=REPORT["headline"], caption="../report/headline.rst"),
        html="results/report/headline.html",
    log:
        "logs/report/headline.log",
    benchmark:
        "benchmarks/report_headline/all.tsv"
    conda:
        CONDA_ENV
    params:
        report=pick_config("locking_sketch", "phi_bound_glides", "agreement.z_within", "decimals", under="report"),
    script:
        "../scripts/report_headline.py"


# Every CSV table of the report as an HTML table shown in the page (the CSV stays in the
# report for download): name -> (CSV, category of REPORT, subcategory, caption).
REPORT_TABLES = {
    "trial_list_summary": ("results/stimuli/trial_list_summary.csv", "stimuli", None, "trial_list_summary.rst"),
    "condition_counts": ("results/stimuli/condition_counts.csv", "stimuli", None, "condition_counts.rst"),
    "subjects": ("results/subjects.csv", "subjects", "all subjects", "subjects.rst"),
    "glide_summary": ("results/glides/summary.csv", "subjects", "all subjects", "glide_summary.rst"),
    "table1_vs_paper": (rules.paper_comparison.output.table1, "stats", None, "table1_vs_paper.rst"),
    "table2_vs_paper": (rules.paper_comparison.output.table2, "stats", None, "table2_vs_paper.rst"),
    "ttests_vs_paper": (rules.paper_comparison.output.ttests, "stats", None, "ttests_vs_paper.rst"),
    "ttests": ("results/stats/ttests.csv", "stats", None, "ttests.rst"),
    "lock_table1": ("results/formants/lock_table1.csv", "stats", None, "lock_table1.rst"),
    "lock_lme": ("results/formants/lock_lme.csv", "stats", None, "lock_lme.rst"),
    "model_selection": ("results/stats/model_selection.csv", "stats", None, "model_selection.rst"),
    "montecarlo_vs_paper": (rules.paper_comparison.output.montecarlo, "montecarlo", None, "montecarlo_vs_paper.rst"),
    "jumps": (f"{SIM_DIR}/jumps.csv", "simulation", None, "jumps.rst"),
    "physics": (f"{SIM_DIR}/physics.csv", "simulation", None, "physics.rst"),
    "comparison": (f"{SIM_DIR}/comparison.csv", "simulation", None, "comparison.rst"),
}


rule report_tables:
    input:
        **{name: spec[0] for name, spec in REPORT_TABLES.items()},
        code=script_code("report_tables.py"),
    output:
        **{
            name: report(
                f"results/report/tables/{name}.html",
                category=REPORT[spec[1]],
                subcategory=spec[2],
                caption=f"../report/{spec[3]}",
            )
            for name, spec in REPORT_TABLES.items()
        },
    log:
        "logs/report/tables.log",
    benchmark:
        "benchmarks/report_tables/all.tsv"
    conda:
        CONDA_ENV
    params:
        decimals=config["report"]["decimals"],
    script:
        "../scripts/report_tables.py"


rule report_figures:
    input:
        glides="results/glides/dr.csv",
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
    benchmark:
        "benchmarks/report_figures/all.tsv"
    conda:
        CONDA_ENV
    script:
        "../scripts/report_figures.py"


# f0 against the command of every simulator source (the crossover glides of the locking
# sketch) and, when the peer is in the comparison, of every VocalTractLab run.
rule simulator_figure:
    input:
        simulated=[
            f"results/{v}/glides/{config['report']['locking_sketch'][d]}.csv"
            for v in SIM_VDIRS.values()
            for d in ("rise", "fall")
        ],
        jumps=f"{SIM_DIR}/jumps.csv",
        peer=(
            [f"{SIM_DIR}/vtl/glides/{run}.csv" for run in SIM["vtl"]["runs"]]
            if SIM.get("vtl", {}).get("in_comparison", False)
            else []
        ),
        code=script_code("simulator_figure.py"),
    output:
        report(
            "results/figures/report/simulator_f0_vs_command.svg",
            category=REPORT["simulation"],
            caption="../report/simulator_f0_vs_command.rst",
        ),
    log:
        "logs/report/simulator_figure.log",
    benchmark:
        "benchmarks/simulator_figure/all.tsv"
    conda:
        CONDA_ENV
    script:
        "../scripts/simulator_figure.py"


ALL_TARGETS.extend(
    list(rules.paper_comparison.output)
    + list(rules.simulator_figure.output)
    + list(rules.report_headline.output)
    + list(rules.report_tables.output)
    + list(rules.report_figures.output)
)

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
