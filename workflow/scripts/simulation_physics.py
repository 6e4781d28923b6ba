"""physics.csv: the physics diagnostics of every simulated glide (rule simulation_physics)."""

from modallock.simulator.stage import run_physics
from modallock.smk import script_log

with script_log(snakemake) as log:  # noqa: F821 (snakemake is injected)
    run_physics(rows=snakemake.input.rows, **snakemake.output)  # noqa: F821
