"""Calibrate f̃0(P) with p_c = 0 (rule simulation_calibrate)."""

from modallock.simulator.glides import calibrate
from modallock.smk import script_log

with script_log(snakemake) as log:  # noqa: F821
    table = calibrate(snakemake.params.sim)  # noqa: F821
    log.info("f̃0(P):\n%s", table.round(2).to_string())
    table.to_csv(snakemake.output.table, index=False)  # noqa: F821
