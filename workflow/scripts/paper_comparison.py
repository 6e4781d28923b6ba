"""Rule `paper_comparison`: the paper's tables beside the project's."""
from modallock.report_tables import write_paper_comparison
from modallock.smk import script_log

with script_log(snakemake) as log:
    i, o = snakemake.input, snakemake.output
    write_paper_comparison(i.table1, i.lme, i.ttests, i.montecarlo,
                           {"table1": o.table1, "table2": o.table2, "ttests": o.ttests, "montecarlo": o.montecarlo})
    log.info("wrote %s", list(o))
