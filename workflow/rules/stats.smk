# Statistics stage (issue 4): Table 1, t-tests, mixed model and model selection from
# results/glides/all.csv (made by the analysis stage), and the DR Monte Carlo.

GLIDES_CSV = "results/glides/all.csv"
STATS_OUTPUTS = [
    "results/stats/table1.csv", "results/stats/table1.md", "results/stats/ttests.csv",
    "results/stats/lme.csv", "results/stats/model_selection.csv", "results/stats/lme_fit.csv",
]
MONTECARLO_OUTPUTS = ["results/montecarlo/dr_jump.csv", "results/montecarlo/dr_sweep.csv",
                      "results/montecarlo/dr_sweep.png"]

ALL_TARGETS.extend(MONTECARLO_OUTPUTS + STATS_OUTPUTS)
STATS_REPORT = "3. Statistics"


rule stats_table1:
    input:
        glides=GLIDES_CSV,
        code=script_code("stats_table1.py"),
    output:
        csv="results/stats/table1.csv",
        md="results/stats/table1.md",
    params:
        stats=config["stats"],
    log:
        "logs/stats/table1.log",
    script:
        "../scripts/stats_table1.py"


rule stats_ttests:
    input:
        glides=GLIDES_CSV,
        code=script_code("stats_ttests.py"),
    output:
        report("results/stats/ttests.csv", category=STATS_REPORT, caption="../report/ttests.rst"),
    params:
        stats=config["stats"],
    log:
        "logs/stats/ttests.log",
    script:
        "../scripts/stats_ttests.py"


rule stats_lme:
    input:
        glides=GLIDES_CSV,
        code=script_code("stats_lme.py"),
    output:
        lme="results/stats/lme.csv",
        selection=report("results/stats/model_selection.csv", category=STATS_REPORT,
                         caption="../report/model_selection.rst"),
        fit="results/stats/lme_fit.csv",
    params:
        stats=config["stats"],
    log:
        "logs/stats/lme.log",
    script:
        "../scripts/stats_lme.py"


rule montecarlo_dr:
    input:
        code=script_code("montecarlo_dr.py"),
    output:
        "results/montecarlo/dr_jump.csv",
    params:
        montecarlo=config["montecarlo"],
    benchmark: "benchmarks/montecarlo_dr/all.tsv"
    log:
        "logs/stats/montecarlo_dr.log",
    script:
        "../scripts/montecarlo_dr.py"


rule montecarlo_sweep:
    input:
        main="results/montecarlo/dr_jump.csv",
        code=script_code("montecarlo_sweep.py"),
    output:
        csv="results/montecarlo/dr_sweep.csv",
        png=report("results/montecarlo/dr_sweep.png", category="4. Monte Carlo", caption="../report/dr_sweep.rst"),
    params:
        montecarlo=config["montecarlo"],
    log:
        "logs/stats/montecarlo_sweep.log",
    script:
        "../scripts/montecarlo_sweep.py"
