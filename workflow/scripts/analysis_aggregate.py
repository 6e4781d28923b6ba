"""Rule `analysis_aggregate`: all.csv (with the researcher's exclusions), subjects.csv, summary.csv."""
from modallock.analysis.stage import run_aggregate
from modallock.smk import script_log

with script_log(snakemake) as log:  # noqa: F821 (snakemake is injected)
    out = snakemake.output
    run_aggregate(snakemake.input.glides, snakemake.input.subjects, snakemake.input.exclusions,
                  out.glides, out.subjects, out.summary, logger=log)
