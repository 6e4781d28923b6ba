"""Rule `insilico_aggregate`: one gain's all.csv, subjects.csv, summary.csv by the analysis stage's own aggregate."""

from modallock.analysis.stage import run_aggregate
from modallock.smk import script_log

with script_log(snakemake) as log:  # noqa: F821 (snakemake is injected)
    i, o = snakemake.input, snakemake.output  # noqa: F821
    run_aggregate(  # the analysis stage's function, by its own parameter names
        glide_csvs=i.glides,
        subject_csvs=i.subjects,
        exclusions_tsv=i.exclusions,
        all_csv=o.glides,
        subjects_csv=o.subjects,
        summary_csv=o.summary,
        logger=log,
    )
