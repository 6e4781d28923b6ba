"""Rule `trial_list`: one subject's pseudo-randomised trial list."""
from modallock.smk import script_log
from modallock.stimuli.stage import run_trial_list

with script_log(snakemake):  # noqa: F821 (snakemake is injected)
    p = snakemake.params
    run_trial_list(
        subject=snakemake.wildcards.subject,
        n_blocks=p.n_blocks,
        seed=p.seed,
        trials_cfg=p.trials,
        trial_list_csv=snakemake.output[0],
    )
