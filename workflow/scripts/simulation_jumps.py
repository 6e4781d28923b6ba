"""jumps.csv: one row per simulated glide and variant (rule simulation_jumps)."""

from modallock.simulator.stage import run_jumps
from modallock.smk import script_log

with script_log(snakemake) as log:  # noqa: F821
    run_jumps(snakemake.input.trajectories, snakemake.output.table, snakemake.params.sim)  # noqa: F821
