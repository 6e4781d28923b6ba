"""Predicted trajectories of the experiment's glides over one vowel (rule simulate_predicted)."""

from modallock.simulator.stage import run_predicted
from modallock.smk import script_log

with script_log(snakemake) as log:  # noqa: F821
    o, p = snakemake.output, snakemake.params  # noqa: F821
    run_predicted(snakemake.input.calibration, o.trajectory, o.physics, o.figures, p.sim, p.stimuli,  # noqa: F821
                  p.source, snakemake.wildcards.vowel)  # noqa: F821
