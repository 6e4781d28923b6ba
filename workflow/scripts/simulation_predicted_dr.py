"""predicted_dr.csv: DR of each predicted trajectory (rule simulation_predicted_dr)."""

from modallock.simulator.stage import run_predicted_dr
from modallock.smk import script_log

with script_log(snakemake) as log:  # noqa: F821
    p = snakemake.params  # noqa: F821
    run_predicted_dr(snakemake.input.trajectories, snakemake.output.table, p.f_low_hz, p.dr)  # noqa: F821
