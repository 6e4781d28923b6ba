"""Rule `analysis_aggregate`: all.csv (with the researcher's exclusions), subjects.csv, summary.csv."""
from modallock.analysis.stage import run_aggregate
from modallock.smk import script_log

with script_log(snakemake) as log:  # noqa: F821 (snakemake is injected)
    i, o = snakemake.input, snakemake.output
    run_aggregate(
        glide_csvs=i.glides,
        subject_csvs=i.subjects,
        exclusions_tsv=i.exclusions,
        all_csv=o.glides,
        subjects_csv=o.subjects,
        summary_csv=o.summary,
        logger=log,
    )
