# Statistics stage (paper, "Quantification of the jumping pattern", "Data analysis",
# "Results"): Table 1, t-tests, mixed model and model selection from results/glides/dr.csv
# (made by the analysis stage; results/glides/all.csv is the same table with the formants
# stage's F1 columns), and the DR Monte Carlo.

GLIDES_CSV = "results/glides/dr.csv"
STATS_OUTPUTS = [
    "results/stats/table1.csv",
    "results/stats/table1.md",
    "results/stats/ttests.csv",
    "results/stats/lme.csv",
    "results/stats/model_selection.csv",
    "results/stats/lme_fit.csv",
]
MONTECARLO_OUTPUTS = [
    "results/montecarlo/dr_jump.csv",
    "results/montecarlo/dr_sweep.csv",
    "results/montecarlo/dr_sweep.png",
]

ALL_TARGETS.extend(MONTECARLO_OUTPUTS + STATS_OUTPUTS)


rule stats_table1:
    input:
        glides=GLIDES_CSV,
        code=script_code("stats_table1.py"),
    output:
        csv="results/stats/table1.csv",
        md="results/stats/table1.md",
    log:
        "logs/stats/table1.log",
    conda:
        CONDA_ENV
    params:
        stats=pick_config("min_subjects", "table_digits", under="stats"),
    script:
        "../scripts/stats_table1.py"


rule stats_ttests:
    input:
        glides=GLIDES_CSV,
        code=script_code("stats_ttests.py"),
    output:
        report("results/stats/ttests.csv", category=REPORT["stats"], caption="../report/ttests.rst"),
    log:
        "logs/stats/ttests.log",
    conda:
        CONDA_ENV
    params:
        stats=pick_config("min_subjects", "nominal_dr", "ttests", under="stats"),
    script:
        "../scripts/stats_ttests.py"


rule stats_lme:
    input:
        glides=GLIDES_CSV,
        code=script_code("stats_lme.py"),
    output:
        lme="results/stats/lme.csv",
        selection=report(
            "results/stats/model_selection.csv", category=REPORT["stats"], caption="../report/model_selection.rst"
        ),
        fit="results/stats/lme_fit.csv",
    log:
        "logs/stats/lme.log",
    benchmark:
        "benchmarks/stats_lme/all.tsv"
    conda:
        CONDA_ENV
    params:
        stats=pick_config("min_subjects", "lme", "model_selection.alpha", under="stats"),
    script:
        "../scripts/stats_lme.py"


rule montecarlo_dr:
    input:
        code=script_code("montecarlo_dr.py"),
    output:
        "results/montecarlo/dr_jump.csv",
    log:
        "logs/stats/montecarlo_dr.log",
    benchmark:
        "benchmarks/montecarlo_dr/all.tsv"
    conda:
        CONDA_ENV
    params:
        # the sweep's values are read by montecarlo_sweep only
        montecarlo=pick_config(
            "seed", "n_tokens", "mu_hz", "sigma_hz", "jump_hz", "f_low_hz", "gamma", "glide_hz", under="montecarlo"
        ),
    script:
        "../scripts/montecarlo_dr.py"


rule montecarlo_sweep:
    input:
        main="results/montecarlo/dr_jump.csv",
        code=script_code("montecarlo_sweep.py"),
    output:
        csv="results/montecarlo/dr_sweep.csv",
        png=report("results/montecarlo/dr_sweep.png", category=REPORT["montecarlo"], caption="../report/dr_sweep.rst"),
    log:
        "logs/stats/montecarlo_sweep.log",
    benchmark:
        "benchmarks/montecarlo_sweep/all.tsv"
    conda:
        CONDA_ENV
    params:
        # the sweep's own jump sizes and token count; not mu_hz, jump_hz, n_tokens of the paper's table
        montecarlo=pick_config("seed", "sigma_hz", "f_low_hz", "gamma", "glide_hz", "sweep", under="montecarlo"),
    script:
        "../scripts/montecarlo_sweep.py"
