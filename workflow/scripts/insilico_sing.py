"""Rule `insilico_sing`: one virtual singer's session at one feedback gain."""

from modallock.insilico.stage import run_sing
from modallock.smk import script_log

with script_log(snakemake) as log:  # noqa: F821 (snakemake is injected)
    i = snakemake.input  # noqa: F821
    run_sing(trial_list=i.trial_list, calibration=i.calibration, **snakemake.params, logger=log)  # noqa: F821
