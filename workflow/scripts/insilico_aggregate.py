"""Rule `insilico_aggregate`: one gain's all.csv, subjects.csv, summary.csv by the analysis stage's own aggregate."""
from modallock.analysis.stage import run_aggregate
from modallock.smk import script_log

with script_log(snakemake) as log:  # noqa: F821 (snakemake is injected)
    out = snakemake.output
    run_aggregate(snakemake.input.glides, snakemake.input.subjects, snakemake.input.exclusions,
                  out.glides, out.subjects, out.summary, logger=log)
