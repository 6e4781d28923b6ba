"""Rule `report_figures`: DR per subject and condition; predicted vs observed DR; the locking sketch."""
from modallock.report.stage import run_report_figures
from modallock.smk import script_log

with script_log(snakemake):  # noqa: F821 (snakemake is injected)
    i, o = snakemake.input, snakemake.output
    run_report_figures(
        glides_csv=i.glides,
        table1_csv=i.table1,
        predicted_csv=i.predicted,
        sketch_rise_csv=i.sketch_rise,
        sketch_fall_csv=i.sketch_fall,
        jumps_csv=i.jumps,
        dr_by_condition_png=o.dr_by_condition,
        predicted_vs_observed_png=o.predicted_vs_observed,
        locking_sketch_png=o.locking_sketch,
    )
