"""One of the paper's glides of one variant, with its physics row (rule simulate_glide)."""

from modallock.simulator.stage import run_glide_files
from modallock.smk import script_log

with script_log(snakemake) as log:  # noqa: F821 (snakemake is injected)
    run_glide_files(
        calibration=snakemake.input.calibration,  # noqa: F821
        glide=snakemake.wildcards.glide,  # noqa: F821
        **snakemake.output,  # noqa: F821
        **snakemake.params,  # noqa: F821
    )
