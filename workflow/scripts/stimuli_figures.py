"""Rule `stimuli_figures`: spectrogram and instantaneous frequency of the glides; trial-list summary."""
from modallock.smk import script_log
from modallock.stimuli_figures import plot_reference_glides
from modallock.trials import summarise_trial_lists

with script_log(snakemake) as log:
    errors = plot_reference_glides(snakemake.input.manifest, snakemake.params.stimuli, snakemake.output.glides)
    log.info("glide frequency errors:\n%s", errors.to_string())
    summary, counts = summarise_trial_lists(snakemake.params.subjects, snakemake.input.trial_lists,
                                            snakemake.params.trials)
    summary.to_csv(snakemake.output.summary, index=False)
    counts.to_csv(snakemake.output.counts, index=False)
