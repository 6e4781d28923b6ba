"""Rule `align_recording`: offset and clock drift of a subject's recordings against the schedule."""
from modallock.analysis.stage import run_alignment
from modallock.smk import script_log

with script_log(snakemake) as log:  # noqa: F821 (snakemake is injected)
    p, out = snakemake.params, snakemake.output
    run_alignment(
        subject=snakemake.wildcards.subject,
        folder=p.folder,
        playback_wav=next(iter(snakemake.input.playback), None),
        recordings_cfg=p.recordings,
        stimuli_cfg=p.stimuli,
        analysis_cfg=p.analysis,
        alignment_csv=out.estimates,
        aligned_trials_csv=out.trials,
        logger=log,
    )
