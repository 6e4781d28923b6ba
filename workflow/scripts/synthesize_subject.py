"""Rule `synthesize_subject`: one virtual subject's session, its schedule and its true f0."""
from modallock.smk import script_log
from modallock.synthetic.stage import run_synthesize_subject

with script_log(snakemake):  # noqa: F821 (snakemake is injected)
    p = snakemake.params
    run_synthesize_subject(
        subject=snakemake.wildcards.subject,
        trial_list_csv=snakemake.input.trial_list,
        profile=p.profile,
        seed=p.seed,
        config=p.config,
        outputs=list(snakemake.output),
    )
