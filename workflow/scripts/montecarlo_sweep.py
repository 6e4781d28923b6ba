"""E[DR], SD[DR] over a range of mu and jump sizes, table and figure (rule montecarlo_sweep)."""

from modallock.smk import script_log
from modallock.stats.stage import run_sweep

with script_log(snakemake) as log:  # noqa: F821 (snakemake is injected)
    out = snakemake.output
    run_sweep(snakemake.input.main, out.csv, out.png, snakemake.params.montecarlo)
