"""Rule `formants_figure`: a subject's pooled harmonic levels, the fitted envelope, F1 and Praat's F1."""
from modallock.formants.stage import run_formants_figure
from modallock.smk import script_log

with script_log(snakemake) as log:  # noqa: F821 (snakemake is injected)
    run_formants_figure(
        subject=snakemake.wildcards.subject,
        levels_csv=snakemake.input.levels,
        formants_csv=snakemake.input.table,
        figure_cfg=snakemake.params.figure,
        png=snakemake.output[0],
        logger=log,
    )
