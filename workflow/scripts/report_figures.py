"""Rule `report_figures`: DR per subject and condition; predicted vs observed DR; the locking sketch."""
from modallock.report.stage import run_report_figures
from modallock.smk import script_log

with script_log(snakemake):
    i, o = snakemake.input, snakemake.output
    run_report_figures(i.glides, i.table1, i.predicted, i.sketch_rise, i.sketch_fall, i.jumps, o.dr_by_condition,
                       o.predicted_vs_observed, o.locking_sketch)
