"""Rule `session_playback`: the whole session as played in the earphones + its schedule."""
import pandas as pd
import soundfile as sf

from modallock.session import schedule, session_playback
from modallock.smk import script_log
from modallock.stimuli import read_stimulus_set

with script_log(snakemake) as log:
    trial_list = pd.read_csv(snakemake.input.trial_list)
    cues, glides, fs = read_stimulus_set(snakemake.input.manifest)
    stimuli, session = snakemake.params.stimuli, snakemake.params.session
    audio = session_playback(trial_list, cues, glides, stimuli, session)
    sf.write(snakemake.output.wav, audio, fs, subtype="PCM_16")
    schedule(trial_list, stimuli, session).to_csv(snakemake.output.schedule, index=False, float_format="%.6f")
    log.info("%s: %d trials, %.1f s of audio", snakemake.wildcards.subject, len(trial_list), len(audio) / fs)
