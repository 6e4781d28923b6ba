"""predicted_population.csv, predicted_effect.csv and their figure (rule simulation_population)."""

from modallock.simulator.stage import run_population
from modallock.smk import script_log

with script_log(snakemake) as log:  # noqa: F821
    o, p = snakemake.output, snakemake.params  # noqa: F821
    run_population(snakemake.input.calibration, o.population, o.effect, o.figure, p.sim, p.stimuli, p.dr,  # noqa: F821
                   p.source)
