"""Rule `formants_aggregate`: results/formants/all.csv from the subjects' F1 tables."""
from modallock.formants.stage import run_formants_aggregate
from modallock.smk import script_log

with script_log(snakemake) as log:  # noqa: F821 (snakemake is injected)
    run_formants_aggregate(subject_csvs=snakemake.input.subjects, all_csv=snakemake.output[0], logger=log)
