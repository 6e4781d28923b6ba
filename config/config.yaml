# modallock configuration: the single source of every constant the workflow uses.
# Each value names the section of Aalto, Malinen & Vainio (paper.tex) it comes from,
# or says that it is a choice of this project where the paper is silent.
# Validated against config/schema.yaml when the workflow starts (a mistyped key or a
# value out of range stops the run with a message naming the key).

# The subjects for whom trial lists are made (real subjects to be recorded and the
# virtual subjects of the synthetic cohort): see config/subjects.tsv.
subjects_sheet: config/subjects.tsv

# Base of every seed: a subject's seed is derived from it and the subject id unless
# subjects.tsv gives one (project choice; makes every random draw reproducible).
seed: 20120101

stimuli:
  # "Glide imitation stimuli": all stimuli are synthesised at this rate (project choice).
  sample_rate_hz: 44100
  # Peak amplitude of glides and beeps, full scale = 1 (project choice; no clipping).
  amplitude: 0.5
  glide:
    # "Glide imitation stimuli": octave glides between 200 Hz and 400 Hz.
    f_low_hz: 200.0
    f_high_hz: 400.0
    # "Glide imitation stimuli": T = 1.5 s (fast) or 3.0 s (slow).
    duration_s:
      fast: 1.5
      slow: 3.0
    # "Glide imitation stimuli": constant-frequency part of 0.25 s before and after.
    constant_part_s: 0.25
    # Raised-cosine fade at the very start and end of each glide only (project choice:
    # 10 ms removes the click and leaves the 0.25 s constant parts audible).
    ramp_s: 0.01
  cue:
    # "Glide imitation stimuli": a 0.5 s sample of the vowel ...
    vowel_s: 0.5
    # ... then three countdown beeps, each 0.25 s of signal and 0.75 s of silence,
    # a triangle tone at the onset pitch of the glide.
    n_beeps: 3
    beep_s: 0.25
    beep_silence_s: 0.75
    # Raised-cosine fade of each beep and of the vowel sample (project choice, 5 ms).
    ramp_s: 0.005
    # The paper played a pre-recorded vowel. Name a WAV per vowel here (path relative
    # to the project) to use a recording; null synthesises one (see vowel_synthesis).
    vowel_wav:
      a: null
      i: null
    # Synthetic cue vowels (project choice, the paper's are not available): a
    # Rosenberg glottal pulse train through a cascade of second-order formant
    # resonators at the adult female averages of Peterson & Barney (1952),
    # J. Acoust. Soc. Am. 24, 175-184, Table II (women): [i] 310/2790/3310 Hz,
    # [ɑ] 850/1220/2810 Hz. Bandwidths after Fant (1972) for a female voice.
    vowel_synthesis:
      f0_hz: 220.0
      open_quotient: 0.6
      speed_quotient: 2.0
      vibrato_hz: 5.0
      vibrato_cents: 15.0
      formants_hz:
        a: [850.0, 1220.0, 2810.0]
        i: [310.0, 2790.0, 3310.0]
      bandwidths_hz: [80.0, 100.0, 150.0]

trials:
  # "Experimental setup": blocks of 24 in which each of the 2^3 conditions occurs
  # three times.
  block_size: 24
  repeats_per_block: 3
  # "Experimental setup": three identical stimuli never in a row (so runs <= 2) ...
  max_identical_stimulus_run: 2
  # ... and never four identical directions, vowels or speeds in a row (runs <= 3).
  max_identical_factor_run: 3
  # Search budget of the constrained shuffle (project choice): the generator stops
  # with an error naming the constraints if it cannot meet them within this budget.
  max_search_nodes: 200000

session:
  # Silence before the first trial and after each reference glide (project choice;
  # the paper does not give the inter-trial interval).
  lead_in_s: 1.0
  inter_trial_pause_s: 1.5

recordings:
  # The recordings contract (README): recordings/{subject}/session.wav + trials.csv.
  dir: recordings
  # Channel analysed in a multichannel WAV (0-based).
  channel: 0
  # Lowest sample rate accepted for a recording.
  min_sample_rate_hz: 16000

# >>> synthetic config
# <<< synthetic config

# >>> analysis config
# <<< analysis config

# >>> stats config
# <<< stats config

# >>> simulator config
# <<< simulator config
