"""E[DR], SD[DR] over a range of mu and jump sizes, table and figure (rule montecarlo_sweep)."""

from modallock.smk import script_log
from modallock.stats.stage import run_sweep

with script_log(snakemake) as log:  # noqa: F821 (snakemake is injected)
    out = snakemake.output
    run_sweep(main_csv=snakemake.input.main, sweep_csv=out.csv, figure_png=out.png, mc_cfg=snakemake.params.montecarlo)
