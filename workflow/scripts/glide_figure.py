"""Rule `glide_figure`: each glide's f0 with reference, critical frequencies and DR intervals."""
from modallock.analysis.stage import run_glide_figure
from modallock.smk import script_log

with script_log(snakemake) as log:  # noqa: F821 (snakemake is injected)
    run_glide_figure(snakemake.wildcards.subject, snakemake.input.f0, snakemake.input.glides,
                     snakemake.params.stimuli, snakemake.params.analysis, snakemake.output[0], logger=log)
