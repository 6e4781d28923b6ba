"""Rule `stimuli_figures`: spectrogram and instantaneous frequency of the glides; trial-list summary."""
from modallock.smk import script_log
from modallock.stimuli.stage import run_stimuli_figures

with script_log(snakemake):
    i, o, p = snakemake.input, snakemake.output, snakemake.params
    run_stimuli_figures(i.manifest, p.subjects, list(i.trial_lists), p.stimuli, p.trials, o.glides, o.summary,
                        o.counts)
