"""Rule `synthesize_subject`: one virtual subject's session, its schedule and its true f0."""
from modallock.smk import script_log
from modallock.synthetic.stage import run_synthesize_subject

with script_log(snakemake):
    p = snakemake.params
    run_synthesize_subject(snakemake.wildcards.subject, snakemake.input.trial_list, p.profile, p.seed, p.config,
                           list(snakemake.output))
