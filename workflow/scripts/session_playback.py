"""Rule `session_playback`: the whole session as played in the earphones + its schedule."""
from modallock.smk import script_log
from modallock.stimuli.stage import run_session_playback

with script_log(snakemake):
    i, o, p = snakemake.input, snakemake.output, snakemake.params
    run_session_playback(snakemake.wildcards.subject, i.manifest, i.trial_list, p.stimuli, p.session, o.wav,
                         o.schedule)
