"""predicted_dr.csv: DR of each predicted trajectory (rule simulation_predicted_dr)."""

from modallock.simulator.stage import run_predicted_dr
from modallock.smk import script_log

with script_log(snakemake) as log:  # noqa: F821 (snakemake is injected)
    run_predicted_dr(trajectories=snakemake.input.trajectories, **snakemake.output, **snakemake.params)  # noqa: F821
