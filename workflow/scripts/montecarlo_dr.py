"""The paper's Monte Carlo on DR: E[DR], SD[DR] of jump patterns per mu (rule montecarlo_dr)."""

from modallock.smk import script_log
from modallock.stats.stage import run_montecarlo

with script_log(snakemake) as log:  # noqa: F821 (snakemake is injected)
    run_montecarlo(out_csv=snakemake.output[0], mc_cfg=snakemake.params.montecarlo)
