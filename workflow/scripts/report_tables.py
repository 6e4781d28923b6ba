"""Rule `report_tables`: every CSV of the report as an HTML table shown in the page."""
from modallock.report.stage import run_report_tables
from modallock.smk import script_log

with script_log(snakemake):  # noqa: F821 (snakemake is injected)
    names = list(snakemake.output.keys())
    run_report_tables(
        csvs={n: snakemake.input[n] for n in names},
        htmls={n: snakemake.output[n] for n in names},
        decimals=snakemake.params.decimals,
    )
