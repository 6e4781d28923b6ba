"""Rule `report_headline`: the landing page's table, paper vs project with agreement verdicts."""
from modallock.report.stage import run_headline
from modallock.smk import script_log

with script_log(snakemake):  # noqa: F821 (snakemake is injected)
    i, o = snakemake.input, snakemake.output
    run_headline(
        comparisons={"table1": i.table1, "table2": i.table2, "ttests": i.ttests, "montecarlo": i.montecarlo},
        jumps_csv=i.jumps,
        physics_csv=i.physics,
        subjects_sheet=i.subjects_sheet,
        subjects_csv=i.subjects,
        glides_csv=i.glides,
        report_cfg=snakemake.params.report,
        headline_csv=o.csv,
        headline_html=o.html,
    )
