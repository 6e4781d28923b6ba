"""Rule `insilico_compensation`: the vowel effect against the feedback gain (CSV and figure)."""

from modallock.insilico.stage import run_compensation
from modallock.smk import script_log

with script_log(snakemake) as log:  # noqa: F821 (snakemake is injected)
    i = snakemake.input  # noqa: F821
    # the inputs truth and trials order the jobs; the params of the same names group them by gain
    run_compensation(
        glides=i.glides, subjects=i.subjects, lme=i.lme, **snakemake.output, **snakemake.params, logger=log  # noqa: F821
    )
