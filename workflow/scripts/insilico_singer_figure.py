"""Rule `insilico_singer_figure`: one singer's glides, Praat f0 against the intention, F1 marked."""
from modallock.insilico.stage import plot_singer
from modallock.smk import script_log

with script_log(snakemake):  # noqa: F821 (snakemake is injected)
    i = snakemake.input
    plot_singer(snakemake.wildcards.singer, i.f0, i.truth, i.trials, i.subject, snakemake.output[0])
