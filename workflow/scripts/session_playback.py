"""Rule `session_playback`: the whole session as played in the earphones + its schedule."""
from modallock.smk import script_log
from modallock.stimuli.stage import run_session_playback

with script_log(snakemake):  # noqa: F821 (snakemake is injected)
    i, o, p = snakemake.input, snakemake.output, snakemake.params
    run_session_playback(
        subject=snakemake.wildcards.subject,
        manifest_csv=i.manifest,
        trial_list_csv=i.trial_list,
        stimuli_cfg=p.stimuli,
        session_cfg=p.session,
        wav_path=o.wav,
        schedule_csv=o.schedule,
    )
