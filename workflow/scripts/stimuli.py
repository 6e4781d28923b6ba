"""Rule `stimuli`: reference glides, cues and stimuli/manifest.csv."""
from modallock.smk import script_log
from modallock.stimuli.stage import run_stimuli

with script_log(snakemake):  # noqa: F821 (snakemake is injected)
    run_stimuli(stimuli_cfg=snakemake.params.stimuli, manifest_csv=snakemake.output.manifest)
