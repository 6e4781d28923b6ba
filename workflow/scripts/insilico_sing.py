"""Rule `insilico_sing`: one virtual singer's session at one feedback gain."""
from modallock.insilico.stage import run_sing
from modallock.smk import script_log

with script_log(snakemake) as log:  # noqa: F821 (snakemake is injected)
    p = snakemake.params
    run_sing(p.folder, snakemake.input.trial_list, p.seed, p.gain, p.config, snakemake.input.calibration, logger=log)
