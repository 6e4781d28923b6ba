"""VocalTractLab's jumps.csv and run summary from its trajectories (rule simulation_vtl)."""

from modallock.peer_vtl.stage import run_vtl_jumps
from modallock.smk import script_log

with script_log(snakemake) as log:  # noqa: F821 (snakemake is injected)
    run_vtl_jumps(trajectories=snakemake.input.trajectories, **snakemake.output, **snakemake.params)  # noqa: F821
