"""Table 1 of the paper: mean, SD, N of DR per condition (rule stats_table1)."""

from modallock.smk import script_log
from modallock.stats.stage import run_table1

with script_log(snakemake) as log:  # noqa: F821 (snakemake is injected)
    run_table1(
        glides_csv=snakemake.input.glides,
        table_csv=snakemake.output.csv,
        table_md=snakemake.output.md,
        stats_cfg=snakemake.params.stats,
    )
