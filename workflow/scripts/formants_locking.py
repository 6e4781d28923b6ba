"""Rule `formants_locking`: results/glides/all.csv (the DR's glide table with F1, its crossings and locking at F1),
every glide's measures, and the lock duration's Table 1 and mixed model."""
from modallock.formants.stage import run_formants_locking
from modallock.smk import script_log

with script_log(snakemake) as log:  # noqa: F821 (snakemake is injected)
    i, o, p = snakemake.input, snakemake.output, snakemake.params
    run_formants_locking(
        dr_csv=i.dr,
        subject_csvs=i.subjects,
        stats_cfg=p.stats,
        glides_out=o.glides,
        locks_out=o.locks,
        table1_out=o.table1,
        lme_out=o.lme,
        logger=log,
    )
