"""Table 2 (REML mixed model) and the ML model selection (rule stats_lme)."""

from modallock.smk import script_log
from modallock.stats.stage import run_mixed

with script_log(snakemake) as log:  # noqa: F821 (snakemake is injected)
    out = snakemake.output
    run_mixed(snakemake.input.glides, out.lme, out.selection, out.fit, snakemake.params.stats)
