"""VocalTractLab's jumps.csv and run summary from its trajectories (rule simulation_vtl)."""

from modallock.simulator.peer_vtl_stage import run_vtl_jumps
from modallock.smk import script_log

with script_log(snakemake) as log:  # noqa: F821 (snakemake is injected)
    out = snakemake.output  # noqa: F821
    run_vtl_jumps(snakemake.input.trajectories, out.jumps, out.summary, snakemake.params.vtl)  # noqa: F821
