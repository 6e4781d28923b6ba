"""Rule `insilico_table1`: the paper's Table 1 beside each gain's in-silico Table 1."""

from modallock.insilico.stage import run_table1_vs_paper
from modallock.smk import script_log

with script_log(snakemake):  # noqa: F821 (snakemake is injected)
    run_table1_vs_paper(table1=snakemake.input.table1, **snakemake.output, **snakemake.params)  # noqa: F821
