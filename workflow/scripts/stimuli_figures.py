"""Rule `stimuli_figures`: spectrogram and instantaneous frequency of the glides; trial-list summary."""
import pandas as pd

from modallock.smk import script_log
from modallock.stimuli_figures import plot_reference_glides
from modallock.trials import summarise_trial_list

with script_log(snakemake) as log:
    errors = plot_reference_glides(snakemake.input.manifest, snakemake.params.stimuli, snakemake.output.glides)
    log.info("glide frequency errors:\n%s", errors.to_string())
    t = snakemake.params.trials
    constraints = dict(block_size=t["block_size"], repeats_per_block=t["repeats_per_block"],
                       max_identical_stimulus_run=t["max_identical_stimulus_run"],
                       max_identical_factor_run=t["max_identical_factor_run"])
    summaries, counts = [], []
    for subject, path in zip(snakemake.params.subjects, snakemake.input.trial_lists):
        summary, count = summarise_trial_list(subject, pd.read_csv(path), **constraints)
        summaries.append(summary)
        counts.append(count)
    pd.DataFrame(summaries).to_csv(snakemake.output.summary, index=False)
    pd.concat(counts).to_csv(snakemake.output.counts, index=False)
