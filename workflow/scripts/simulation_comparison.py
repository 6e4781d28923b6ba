"""comparison.csv/.md: the variants' jumps side by side with their physics (rule simulation_comparison)."""

from modallock.simulator.stage import run_comparison
from modallock.smk import script_log

with script_log(snakemake) as log:  # noqa: F821
    i, o = snakemake.input, snakemake.output  # noqa: F821
    run_comparison(list(i.jumps), i.physics, o.table, o.markdown)
