"""Rule `paper_comparison`: the paper's tables beside the project's, with agreement verdicts."""
from modallock.report.stage import run_paper_comparison
from modallock.smk import script_log

with script_log(snakemake):  # noqa: F821 (snakemake is injected)
    i, o = snakemake.input, snakemake.output
    run_paper_comparison(
        table1_csv=i.table1,
        lme_csv=i.lme,
        ttests_csv=i.ttests,
        montecarlo_csv=i.montecarlo,
        out={"table1": o.table1, "table2": o.table2, "ttests": o.ttests, "montecarlo": o.montecarlo},
        z_within=snakemake.params.z_within,
    )
