"""comparison.csv/.md: the variants' jumps side by side with their physics (rule simulation_comparison)."""

from modallock.simulator.stage import run_comparison
from modallock.smk import script_log

with script_log(snakemake) as log:  # noqa: F821 (snakemake is injected)
    i = snakemake.input  # noqa: F821
    run_comparison(jumps=list(i.jumps), physics=i.physics, **snakemake.output)  # noqa: F821
