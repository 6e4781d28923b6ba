"""Rule `analysis_aggregate`: all.csv, subjects.csv and summary.csv over every analysed subject."""
from modallock.analysis.subject import aggregate, write_table
from modallock.smk import script_log

with script_log(snakemake) as log:
    tables = aggregate(list(snakemake.input.glides), list(snakemake.input.subjects))
    write_table(tables["glides"], snakemake.output.glides)
    write_table(tables["subjects"], snakemake.output.subjects)
    write_table(tables["summary"], snakemake.output.summary)
    g = tables["glides"]
    log.info("%d subjects, %d glides, %d qualified subjects, %d glides included", len(tables["subjects"]),
             len(g), int(tables["subjects"]["qualified"].sum()), int(g["included"].sum()))
