"""Rule `report_figures`: DR per subject and condition; predicted vs observed DR; the locking sketch."""
from modallock.report_figures import plot_dr_by_condition, plot_locking_sketch, plot_predicted_vs_observed
from modallock.smk import script_log

with script_log(snakemake) as log:
    i, o = snakemake.input, snakemake.output
    per_subject = plot_dr_by_condition(i.glides, o.dr_by_condition)
    log.info("DR by condition: %d subject x condition cells", len(per_subject))
    table = plot_predicted_vs_observed(i.predicted, i.table1, o.predicted_vs_observed)
    log.info("predicted vs observed:\n%s", table.to_string())
    plot_locking_sketch(i.sketch_rise, i.sketch_fall, i.jumps, o.locking_sketch)
