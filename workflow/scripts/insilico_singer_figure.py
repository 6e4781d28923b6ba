"""Rule `insilico_singer_figure`: one singer's glides, Praat f0 against the intention, F1 marked."""

from modallock.insilico.stage import run_singer_figure
from modallock.smk import script_log

with script_log(snakemake):  # noqa: F821 (snakemake is injected)
    i = snakemake.input  # noqa: F821
    run_singer_figure(
        singer=snakemake.wildcards.singer,  # noqa: F821
        f0=i.f0,
        truth=i.truth,
        trials=i.trials,
        subject=i.subject,
        **snakemake.output,  # noqa: F821
    )
