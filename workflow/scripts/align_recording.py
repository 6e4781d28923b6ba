"""Rule `align_recording`: offset and clock drift of a subject's recordings against the schedule."""
from modallock.analysis.stage import run_alignment
from modallock.smk import script_log

with script_log(snakemake) as log:  # noqa: F821 (snakemake is injected)
    p, out = snakemake.params, snakemake.output
    run_alignment(snakemake.wildcards.subject, p.folder, next(iter(snakemake.input.playback), None), p.recordings,
                  p.stimuli, p.analysis, out.estimates, out.trials, logger=log)
