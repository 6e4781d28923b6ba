"""Rule `insilico_trial_list`: one virtual singer's pseudo-randomised trial list (the stimuli stage's function)."""

from modallock.smk import script_log
from modallock.stimuli.stage import run_trial_list

with script_log(snakemake):  # noqa: F821 (snakemake is injected)
    p = snakemake.params  # noqa: F821
    run_trial_list(  # the stimuli stage's function, by its own parameter names
        subject=snakemake.wildcards.singer,  # noqa: F821
        n_blocks=p.n_blocks,
        seed=p.seed,
        trials_cfg=p.trials,
        trial_list_csv=snakemake.output.trial_list,  # noqa: F821
    )
