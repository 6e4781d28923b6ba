"""physics.csv: the physics diagnostics of every simulated glide (rule simulation_physics)."""

from modallock.simulator.stage import run_physics
from modallock.smk import script_log

with script_log(snakemake) as log:  # noqa: F821
    run_physics(snakemake.input.rows, snakemake.output.table)  # noqa: F821
