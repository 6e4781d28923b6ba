"""Rule `trial_list`: one subject's pseudo-randomised trial list."""
from modallock.smk import script_log
from modallock.stimuli.stage import run_trial_list

with script_log(snakemake):
    p = snakemake.params
    run_trial_list(snakemake.wildcards.subject, p.n_blocks, p.seed, p.trials, snakemake.output[0])
