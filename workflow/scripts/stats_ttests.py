"""The t-tests of Hypotheses 1 and 2 with the power of the [ɑ] test (rule stats_ttests)."""

from modallock.smk import script_log
from modallock.stats.stage import run_ttests

with script_log(snakemake) as log:  # noqa: F821 (snakemake is injected)
    run_ttests(glides_csv=snakemake.input.glides, ttests_csv=snakemake.output[0], stats_cfg=snakemake.params.stats)
