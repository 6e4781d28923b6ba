"""Table 2 (REML mixed model) and the ML model selection (rule stats_lme)."""

from modallock.smk import script_log
from modallock.stats.stage import run_mixed

with script_log(snakemake) as log:  # noqa: F821 (snakemake is injected)
    out = snakemake.output
    run_mixed(
        glides_csv=snakemake.input.glides,
        lme_csv=out.lme,
        selection_csv=out.selection,
        fit_csv=out.fit,
        stats_cfg=snakemake.params.stats,
    )
