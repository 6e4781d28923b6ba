"""Rule `stimuli`: reference glides, cues and stimuli/manifest.csv."""
from modallock.smk import script_log
from modallock.stimuli.stage import run_stimuli

with script_log(snakemake):
    run_stimuli(snakemake.params.stimuli, snakemake.output.manifest)
