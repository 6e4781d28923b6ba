"""Rule `formants_subject`: one subject's F1 per glide and pooled per vowel (sweep fit and Praat's Burg), her
crossings and locking measures at F1 per glide, and her TextGrid with the F1 tier."""
from modallock.formants.stage import run_formants_subject
from modallock.smk import script_log

with script_log(snakemake) as log:  # noqa: F821 (snakemake is injected)
    i, o, p = snakemake.input, snakemake.output, snakemake.params
    run_formants_subject(
        subject=snakemake.wildcards.subject,
        folder=p.folder,
        recordings_cfg=p.recordings,
        stimuli_cfg=p.stimuli,
        window_cfg=p.window,
        clip_level=p.clip_level,
        formants_cfg=p.formants,
        seed=p.seed,
        f0_csv=i.f0,
        formants_csv=o.table,
        levels_csv=o.levels,
        aligned_trials_csv=next(iter(i.aligned), None),
        glides_csv=o.glides,
        textgrid_in=i.textgrid,
        textgrid_out=o.textgrid,
        logger=log,
    )
