"""Predicted trajectories of the experiment's glides over one vowel (rule simulate_predicted)."""

from modallock.simulator.stage import run_predicted
from modallock.smk import script_log

with script_log(snakemake) as log:  # noqa: F821 (snakemake is injected)
    run_predicted(
        calibration=snakemake.input.calibration,  # noqa: F821
        vowel=snakemake.wildcards.vowel,  # noqa: F821
        **snakemake.output,  # noqa: F821
        **snakemake.params,  # noqa: F821
    )
