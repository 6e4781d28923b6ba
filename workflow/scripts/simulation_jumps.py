"""jumps.csv: one row per simulated glide and variant (rule simulation_jumps)."""

from modallock.simulator.stage import run_jumps
from modallock.smk import script_log

with script_log(snakemake) as log:  # noqa: F821 (snakemake is injected)
    i = snakemake.input  # noqa: F821
    run_jumps(trajectories=i.trajectories, robustness=i.robustness, **snakemake.output, **snakemake.params)  # noqa: F821
