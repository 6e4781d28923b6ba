"""Calibrate f̃0(P) with p_c = 0 (rule simulation_calibrate)."""

from modallock.simulator.stage import run_calibration
from modallock.smk import script_log

with script_log(snakemake) as log:  # noqa: F821 (snakemake is injected)
    run_calibration(**snakemake.output, **snakemake.params)  # noqa: F821
