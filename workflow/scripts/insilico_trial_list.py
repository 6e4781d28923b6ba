"""Rule `insilico_trial_list`: one virtual singer's pseudo-randomised trial list (the stimuli stage's function)."""
from modallock.smk import script_log
from modallock.stimuli.stage import run_trial_list

with script_log(snakemake):  # noqa: F821 (snakemake is injected)
    p = snakemake.params
    run_trial_list(snakemake.wildcards.singer, p.n_blocks, p.seed, p.trials, snakemake.output[0])
