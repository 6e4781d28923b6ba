"""Rule `insilico_compensation`: the vowel effect against the feedback gain (CSV and figure)."""
from modallock.insilico.stage import run_compensation
from modallock.smk import script_log

with script_log(snakemake) as log:  # noqa: F821 (snakemake is injected)
    p, i, o = snakemake.params, snakemake.input, snakemake.output
    run_compensation(p.gains, p.delay_s, i.glides, i.lme, p.truth, p.trials, p.jumps, p.paper_effect, p.paper_se,
                     o.csv, o.png, logger=log)
