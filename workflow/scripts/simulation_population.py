"""predicted_population.csv, predicted_effect.csv and their figure (rule simulation_population)."""

from modallock.simulator.stage import run_population
from modallock.smk import script_log

with script_log(snakemake) as log:  # noqa: F821 (snakemake is injected)
    run_population(calibration=snakemake.input.calibration, **snakemake.output, **snakemake.params)  # noqa: F821
