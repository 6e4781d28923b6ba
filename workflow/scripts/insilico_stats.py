"""Rule `insilico_stats`: the statistics stage's Table 1, t-tests and mixed model on one gain's cohort."""

from modallock.insilico.stage import run_stats
from modallock.smk import script_log

with script_log(snakemake) as log:  # noqa: F821 (snakemake is injected)
    run_stats(glides=snakemake.input.glides, **snakemake.output, **snakemake.params, logger=log)  # noqa: F821
