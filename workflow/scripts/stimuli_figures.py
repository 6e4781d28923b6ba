"""Rule `stimuli_figures`: spectrogram and instantaneous frequency of the glides; trial-list summary."""
from modallock.smk import script_log
from modallock.stimuli.stage import run_stimuli_figures

with script_log(snakemake):  # noqa: F821 (snakemake is injected)
    i, o, p = snakemake.input, snakemake.output, snakemake.params
    run_stimuli_figures(
        manifest_csv=i.manifest,
        subjects=p.subjects,
        trial_list_csvs=list(i.trial_lists),
        stimuli_cfg=p.stimuli,
        trials_cfg=p.trials,
        glides_png=o.glides,
        summary_csv=o.summary,
        counts_csv=o.counts,
    )
