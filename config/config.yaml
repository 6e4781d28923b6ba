# modallock configuration: the single source of every constant the workflow uses.
# Each value names the section of Aalto, Malinen & Vainio (paper.tex) it comes from,
# or says that it is a choice of this project where the paper is silent.
# Validated against config/schema.yaml when the workflow starts (a mistyped key or a
# value out of range stops the run with a message naming the key).

# The subjects for whom trial lists are made (real subjects to be recorded and the
# virtual subjects of the synthetic cohort): see config/subjects.tsv.
subjects_sheet: config/subjects.tsv

# The researcher's own exclusions of glides after listening or inspection (tab-separated
# subject, trial, reason; docs/recordings.md, "Exclusions"). Applied in the aggregate.
exclusions_sheet: config/exclusions.tsv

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
  # Channel analysed in a multichannel WAV (0-based; project choice).
  channel: 0
  # Lowest sample rate accepted for a recording (Hz; project choice).
  min_sample_rate_hz: 16000
  # Alignment (docs/recordings.md, "Alignment"; project choices, the paper's onsets came
  # from its own session timing): true = trials.csv is a copy of the session schedule
  # (onsets in playback time) and the offset and clock drift of each session.wav are
  # estimated and applied (results/alignment/); false = glide_onset_s is used as written.
  align: false
  # Channel (0-based) holding a loopback of the playback, cross-correlated with
  # stimuli/sessions/{subject}.wav; null = estimate the offset from the voice.
  sync_channel: null
  alignment:
    # Offsets searched (s, either sign) and the coarse step (s; spectrogram hop and
    # voice-activity frame).
    max_offset_s: 120.0
    hop_s: 0.01
    # Loopback: spectrogram bins up to max_hz; the coarse template is the playback from
    # template_lead_s before the first scheduled onset, template_s long (short enough
    # that a drift of a few hundred ppm stays within a hop); each glide is then looked
    # for within search_s of its predicted place.
    max_hz: 4000.0
    template_lead_s: 4.0
    template_s: 60.0
    search_s: 0.05
    # A glide is found where the normalised correlation of its waveform with the loopback
    # reaches this (a loopback copy: near 1); fewer than half found, or glides off the
    # fitted offset + drift line by more than max_residual_s (s): ambiguous.
    min_waveform_correlation: 0.8
    max_residual_s: 0.002
    # Voice: frames within voice_level_db of the loud (99th percentile) frames are voice;
    # the voice starts voice_lag_s after the onset (the synthetic cohort's mean onset
    # lag, synthetic.voice.onset_lag_s); each trial's voice onset is looked for within
    # voice_search_s of its predicted place; a drift is fitted only over schedules
    # spanning voice_min_span_s (reaction times of tens of ms swamp it over less); the
    # typical trial (median absolute deviation) may be voice_max_residual_s off.
    voice_level_db: 25.0
    voice_lag_s: 0.12
    voice_search_s: 0.6
    voice_min_span_s: 300.0
    voice_max_residual_s: 0.1
    # Confidence = 1 - second / best peak of the coarse correlation, the second at least
    # exclusion_s from the best; below min_confidence the estimate is ambiguous and the
    # subject stops.
    exclusion_s: 1.0
    min_confidence: 0.1

# >>> synthetic config
# The synthetic cohort (the default data): virtual subjects who imitate the reference glides,
# synthesised by a source-filter model (results/synthetic/recordings/{subject}/ in the
# recordings contract, with the true f0 in truth.csv). Unless a paper section is named,
# every value is a project choice that makes the cohort look like the paper's data
# ("Data analysis", "Results" Table 1, "Discussion").
synthetic:
  # Output rate of the synthetic recordings (>= recordings.min_sample_rate_hz).
  sample_rate_hz: 16000
  # Step of the control grid of f0 and amplitude, and of truth.csv (s); must be a whole
  # number of samples. 5 ms follows every vibrato cycle and jump closely.
  truth_step_s: 0.005
  # truth.csv covers each trial from its glide onset to the reference glide's end plus
  # this (s); it must exceed voice.tail_s's upper end.
  truth_extent_s: 0.5
  # Peak level of the whole session after normalisation (full scale = 1).
  peak_amplitude: 0.5
  # Room/microphone noise floor over the whole session (dB re full scale, RMS).
  noise_floor_dbfs: -65.0
  # Aspiration noise of the voice relative to its level (dB).
  aspiration_db: -30.0
  source:
    # Rosenberg (1971) glottal pulse, drawn per subject: open quotient and speed
    # quotient ranges (typical modal female voice), the flow derivative (lip
    # radiation included) summed harmonic by harmonic up to harmonic_cutoff_hz.
    open_quotient: [0.55, 0.75]
    speed_quotient: [1.5, 3.0]
    harmonic_cutoff_hz: 7000.0
  vocal_tract:
    # Female formant means F1-F3 of Peterson & Barney (1952), J. Acoust. Soc. Am. 24,
    # 175-184, Table II (women) as for the cue vowels; F4 is a project choice. Paper,
    # "Quantification of the jumping pattern": F1 of [i] near 300 Hz, of [ɑ] above 600 Hz.
    formants_hz:
      a: [850.0, 1220.0, 2810.0, 4000.0]
      i: [310.0, 2790.0, 3310.0, 4300.0]
    # Between-subject scatter of each formant (SD, Hz), drawn once per subject and vowel.
    formant_sd_hz:
      a: [50.0, 60.0, 100.0, 150.0]
      i: [20.0, 100.0, 100.0, 150.0]
    # F1 is clipped to these ranges (Hz) so that [i] stays near 300 and [ɑ] above 600.
    f1_range_hz:
      a: [650.0, 1000.0]
      i: [270.0, 350.0]
    # Formant bandwidths after Fant (1972) for a female voice (Hz), F1..F4.
    bandwidths_hz: [80.0, 100.0, 150.0, 200.0]
  voice:
    # Voice onset after the glide onset (s): mean, SD, min, max (reaction to the
    # countdown beeps).
    onset_lag_s: [0.12, 0.04, 0.04, 0.25]
    # Delay of the imitated pitch movement behind the reference (s): mean, SD, min, max.
    tracking_lag_s: [0.15, 0.05, 0.05, 0.3]
    # Voice end after the reference glide's end (s): uniform [min, max].
    tail_s: [0.05, 0.2]
    # Raised-cosine voice onset and offset (s).
    onset_ramp_s: 0.03
    offset_ramp_s: 0.06
    # Relative duration of the imitated glide: SD and [min, max].
    duration_scale: [0.05, 0.88, 1.12]
    # Error of the start and end pitch (cents): SD, clipped at +-max.
    end_error_cents: [8.0, 15.0]
    # Overshoot past the end pitch (cents, uniform [min, max]) decaying over decay_s.
    overshoot_cents: [0.0, 12.0]
    overshoot_decay_s: 0.08
    # Rounded corners of the pitch movement: Gaussian smoothing SD (s).
    corner_s: 0.05
    # Irregular pace of the glide: a monotone time warp W'(u) = 1 + sum b_k cos(k pi u)
    # with b_k ~ N(0, sd_k) per trial, k = 1, 2, 3 (|sum b_k| is limited to max_warp),
    # and b_2 shifted per subject by N(0, subject_sd) (a subject effect on DR).
    warp_sd: [0.25, 0.55, 0.25]
    warp_subject_sd: 0.06
    max_warp: 0.85
    # Slow pitch drift ("zig-zag", paper Fig. i_glide): Gaussian noise low-passed at
    # drift_cutoff_hz, SD in cents.
    drift_cents: 40.0
    drift_cutoff_hz: 2.5
    # Vibrato drawn per subject: rate (Hz) and extent (cents, peak) uniform ranges.
    vibrato_hz: [4.5, 6.5]
    vibrato_cents: [5.0, 15.0]
    # The singer's range (Hz): f0 stays inside it, approached smoothly (tanh) over the
    # last range_knee_cents. Project choice: it keeps passing glides inside the paper's
    # pitch-analysis range 200-400 Hz ("Data analysis"), where Praat's cc pitch can read
    # them, so the virtual singers' lowest note is a little sharp of the guide's 200 Hz
    # (the overshoot at the ends is absorbed here; notes:
    # docs/config-notes.md#synthetic.voice.range_limit_hz).
    range_limit_hz: [207.0, 400.0]
    range_knee_cents: 30.0
    # Frame-to-frame pitch jitter (cents SD on the control grid).
    jitter_cents: 1.5
    # Level of each glide (dB SD) and slow shimmer (dB SD, low-passed like the drift).
    level_sd_db: 2.0
    shimmer_db: 0.5
  locking:
    # Modal locking near F1 (paper, "Simulation results" and "Discussion"): while the
    # latent pitch f~0 passes through (F~ - size, F~), f0 sits at F~ = F1 x N(0,
    # position_sd_cents); the jump between F~ - size and F~ is a smooth accelerated
    # movement lasting jump_s (uniform [min, max]), not a step. Probability per glide
    # whose latent pitch crosses F~ (so [ɑ], F1 > 600 Hz, is never perturbed).
    probability: 0.8
    # Jump size (Hz): mean, SD, min, max (the paper's numerical experiment: 100 Hz;
    # the subjects' compensation makes the observed jumps smaller). Project choice,
    # set with the drift and warp above so that the cohort's true f0 has the DR
    # statistics of the paper's Table 1 (notes: docs/config-notes.md#synthetic.locking.size_hz).
    size_hz: [15.0, 6.0, 5.0, 35.0]
    position_sd_cents: 40.0
    jump_s: [0.03, 0.07]
  # Passing subjects: share of glides that are not full (paper, "Data analysis": 8 of
  # 864 glides excluded); the range at one end stops short of f_A or f_B by an amount
  # uniform in short_octaves (octaves).
  not_full_probability: 0.01
  short_octaves: [0.1, 0.3]
  # Behaviour profiles (column `synthetic` of the subjects sheet). failure_fraction of a
  # profile's glides show one of its failures (weights), the others are ordinary glides
  # (paper, "Data analysis": "most of their productions" show the failure pattern).
  profiles:
    pass: {failure_fraction: 0.0, failures: {}}
    octave: {failure_fraction: 0.8, failures: {octave: 1.0}}
    static: {failure_fraction: 0.8, failures: {static: 0.7, undulating: 0.3}}
    undulating: {failure_fraction: 0.8, failures: {undulating: 1.0}}
    narrow: {failure_fraction: 0.8, failures: {narrow: 1.0}}
  failures:
    # "one octave away from the guiding glide signal": -1 an octave below, +1 above.
    # Praat cc in 200-400 Hz sees almost no voicing in the first (100-200 Hz) and the
    # guide's pitch (the subharmonic) in the second: only a wider pitch range shows it.
    octave_shift: -1
    # Static pitch: held near the onset pitch, offset (cents, SD).
    static_offset_cents: 100.0
    # Undulating pitch around the middle of the octave: extent (octaves, uniform) and
    # rate (Hz, uniform), centre scatter (cents, SD).
    undulating_octaves: [0.1, 0.25]
    undulating_hz: [0.6, 1.5]
    undulating_centre_cents: 60.0
    # Narrow range: the glide moves this far (octaves, uniform; paper: under a quarter),
    # and its pitch (drift and vibrato included) stays within margin of the movement.
    narrow_octaves: [0.04, 0.14]
    narrow_margin_octaves: 0.04
# <<< synthetic config

# >>> analysis config
analysis:
  # Where the synthetic stage writes the virtual subjects' recordings (same contract as
  # recordings/; project layout, see README).
  synthetic_recordings_dir: results/synthetic/recordings
  window:
    # "Data analysis": glides are chopped "based on the timing of the guiding signals":
    # from glide_onset_s to the end of the reference's final constant part, plus these
    # margins (project choice: subjects lag the reference by a few hundred ms). The
    # margin is cut at the end of the audio; the glide itself must fit.
    margin_before_s: 0.0
    margin_after_s: 0.25
  pitch:
    # "Data analysis": Praat "To Pitch (cc)", default parameters, admissible range
    # 200-400 Hz. Praat's defaults: time step 0 = automatic (0.25 / pitch floor for cc),
    # 15 candidates, not very accurate, silence 0.03, voicing 0.45, octave cost 0.01,
    # octave-jump cost 0.35, voiced/unvoiced cost 0.14.
    time_step_s: null
    pitch_floor_hz: 200.0
    pitch_ceiling_hz: 400.0
    max_number_of_candidates: 15
    very_accurate: false
    silence_threshold: 0.03
    voicing_threshold: 0.45
    octave_cost: 0.01
    octave_jump_cost: 0.35
    voiced_unvoiced_cost: 0.14
  dr:
    # "Quantification of the jumping pattern": f_A = gamma * f_low (f_low = the glides'
    # stimuli.glide.f_low_hz), f_a = gamma f_A, f_b = gamma f_a, f_B = gamma f_b, gamma = 2^(1/5).
    gamma: 1.148698354997035
    # "Data analysis": fullness = every one of ten log-equal bands of [f_A, f_B] holds f0.
    n_bands: 10
    # Smallest gamma accepted, in cents (project choice): f_A must stand clear of the
    # glide's constant start at f_low, where a held note's pitch scatters (the synthetic
    # voices' vibrato alone spans 20 cents; sung vibrato about +-70 cents, Prame 1997,
    # J. Acoust. Soc. Am. 102, 616-621). The paper's gamma is 240 cents.
    min_gamma_cents: 50.0
    # How frames become the continuous f0(t) of the DR definition (project choices, the
    # paper's MATLAB algorithm is unpublished; see modallock.dr): unvoiced runs whose
    # span between voiced frames is <= max_gap_s are bridged log-linearly, longer gaps
    # break the intervals; runs of <= octave_max_frames frames an octave (+-
    # octave_tolerance_cents) off their neighbours are pitch-tracker octave errors:
    # drop (= unvoiced, then bridged), fix (moved by the octave) or keep. Octave-error
    # frames are also left out of the fullness bands unless "keep".
    treatment:
      max_gap_s: 0.05
      octave_errors: drop
      octave_max_frames: 3
      octave_tolerance_cents: 200.0
  exclusion:
    # Project choices: a glide with fewer voiced frames is excluded as "silent";
    # |sample| >= clip_level counts as clipped, and a glide with more than
    # max_clipped_fraction of its samples clipped is excluded as "clipped" (1 = never).
    # "Data analysis": glides that are not full are excluded ("not_full").
    min_voiced_frames: 20
    clip_level: 0.999
    max_clipped_fraction: 1.0
    # A subject with more than this fraction of the glide windows' samples clipped is
    # flagged in subjects.csv's reason and the job's log, with the figure (project choice:
    # 1 %; a voice that clips that often has lost the waveform peaks at every loud glide,
    # which changes its spectrum, though Praat's cc f0 mostly survives).
    max_subject_clipped_fraction: 0.01
    # Also exclude a qualified subject's glides that show a failure pattern (the paper
    # excluded only the 8 non-full glides: false).
    exclude_failed_glides: false
  qualification:
    # "Data analysis": subjects were disqualified when most of their productions were
    # an octave away from the guide, static or undulating, or ranged less than a quarter
    # (of the octave). Measured per glide on a wide-range cc pitch track (a 200-400 Hz
    # track hides an octave-up voice as its subharmonic); project thresholds:
    pitch:
      pitch_floor_hz: 75.0
      pitch_ceiling_hz: 1000.0
      # 20 ms frames are plenty for the three pattern measures (100-175 frames per
      # glide) and halve the cost of this second track.
      time_step_s: 0.02
    # static or undulating (tested first): correlation of log f0 with log f_ref below
    # this (ordinary glides correlate > 0.95, a pitch held or wobbling near 0).
    min_reference_correlation: 0.45
    # octave: |median log2(f0 / f_ref)| >= this (octaves); a pitch that stays near the
    # onset pitch is up to ~0.6 octave from the reference, an octave-away glide ~1.
    octave_min_offset_octaves: 0.75
    # narrow: spread between these quantiles of log2 f0 below a quarter octave.
    min_range_octaves: 0.25
    range_quantiles: [0.05, 0.95]
    # silent (cannot be judged): fewer voiced frames in the wide-range track.
    min_voiced_frames: 20
    # "most of their productions": disqualified above this fraction of failed glides.
    max_failed_fraction: 0.5
  schedule_check:
    # Each trial's audio against its schedule row (project choices, docs/recordings.md):
    # the voice (frames of frame_s within level_db of the trial's loudest, looked for
    # from lead_s before glide_onset_s) must start within voice_onset_s of the onset (s;
    # the synthetic voices start 0.04-0.25 s late); the measured f0 must not run the
    # other way (correlation with the reference <= -direction_correlation); the voiced
    # stretch must last closer to its own speed's glide than to the other's. A subject
    # with more than max_disagreeing_fraction of the judged trials disagreeing stops.
    lead_s: 1.0
    frame_s: 0.02
    level_db: 25.0
    voice_onset_s: [-0.3, 0.8]
    direction_correlation: 0.5
    max_disagreeing_fraction: 0.25
  voicing:
    # Where the voice is, in a recording as a lab makes it (project choices,
    # docs/recordings.md, "Recordings as labs make them"), for the schedule check and the
    # voice alignment: frame levels on a copy high-passed at highpass_hz (zero-phase
    # Butterworth of highpass_order; below the lowest f0 looked for, the wide track's
    # 75 Hz floor, and above the 50/60 Hz mains: DC and the hum's fundamental go); a frame
    # is voice when it is also floor_margin_db above the recording's noise floor, the
    # floor_percentile percentile of its frame levels (a session is mostly pauses).
    # 3 dB: a white floor's 20 ms frame power scatters by 0.35 dB (320 samples at 16 kHz),
    # so 3 dB over its 10th percentile is 7 standard deviations out. Where the DC or the
    # hum stands above that floor, the pitch is also measured on the copy, from which the
    # hum (its harmonics below hum_max_hz, under the voices' f0 range of the paper's
    # 200-400 Hz analysis; the fundamental found within hum_search_hz of 50 or 60 Hz: the
    # grid's frequency drifts by up to 0.2 Hz, EN 50160) is subtracted.
    highpass_hz: 70.0
    highpass_order: 4
    hum_max_hz: 190.0
    hum_search_hz: 0.5
    floor_percentile: 10.0
    floor_margin_db: 3.0
  figures:
    # Per-subject glide figure (project choice): panels per row and resolution of the
    # overview of all glides (thumbnails), and of the pages of one condition each, sized to be
    # read at 100 % zoom (about 900 px wide, 9-10 pt text).
    columns: 10
    dpi: 90
    page_columns: 4
    page_dpi: 100
# <<< analysis config

# >>> formants config
# F1 from the glides themselves (src/modallock/formants, workflow/rules/formants.smk,
# docs/formants.md). The paper ("Glide production experiment") leaves the f0-F1 crossing
# as "a difficult estimation problem"; every value here is a project choice unless a
# source is named.
formants:
  # Harmonic levels of each voiced frame, from the analysis stage's Praat f0 track: a Hann
  # window of n_periods periods (4: its transform is zero at +-f0/2 and +-f0, so neighbouring
  # harmonics do not leak and the half-integer multiples measure the noise between them),
  # one frame every frame_step_s, harmonics up to max_hz (F1-F3 of a female voice lie
  # below it: Peterson & Barney 1952, women, F3 of [i] 3310 Hz).
  frame_step_s: 0.02
  n_periods: 4.0
  max_hz: 4000.0
  # A harmonic is used where it stands floor_margin_db above both half-integer
  # neighbours; a frame where at least min_harmonics are. Noise adds its power to a
  # harmonic's: 10 log10(1 + 10^(-m/10)) dB, 0.41 dB at a 10 dB margin, 0.04 dB at 20 dB
  # (project choice: 20 dB; notes: docs/config-notes.md#formants.floor_margin_db).
  floor_margin_db: 20.0
  min_harmonics: 3
  # Fewer usable frames than this in a glide: no estimate, with the reason (also the
  # fewest voiced frames). More than max_clipped_fraction of a glide's samples at
  # analysis.exclusion.clip_level: "clipped" (clipping flattens the loud harmonics).
  min_frames: 20
  max_clipped_fraction: 0.001
  # Envelope fit (least squares in dB): three resonances F1-F3 (all-pole, Fant 1960), a
  # source spectrum smooth in the harmonic number (polynomial of this degree in log k),
  # a frame level and the higher formants' skirt. Project choice: the lowest degree at
  # which F1 of [i] on the synthetic cohort's Rosenberg pulses agrees with the higher
  # degrees' (notes: docs/config-notes.md#formants.source_degree).
  source_degree: 4
  # Starting formants per vowel: the female means of Peterson & Barney (1952), J. Acoust.
  # Soc. Am. 24, 175-184, Table II, as stimuli.cue.vowel_synthesis; default: a uniform
  # tube of a female tract's length (14.7 cm, 600/1800/3000 Hz) for any other vowel.
  prior_hz:
    a: [850.0, 1220.0, 2810.0]
    i: [310.0, 2790.0, 3310.0]
    default: [600.0, 1800.0, 3000.0]
  # Starting bandwidths B1-B3 after Fant (1972) for a female voice, as the cue vowels'.
  prior_bandwidths_hz: [80.0, 100.0, 150.0]
  # The pooled fit also starts from n_f1_starts log-spaced F1 values in f1_search_hz (a
  # coarse profile): from the best profile point of each of the n_pooled_starts F1 values
  # of lowest cost, and keeps the lowest cost; "prior" for a vowel with a prior of its own,
  # "searched" for one whose F2 is searched too (project choice: a vowel whose F2 is
  # searched has more basins of low cost; notes: docs/config-notes.md#formants.n_pooled_starts).
  f1_search_hz: [200.0, 1100.0]
  n_f1_starts: 12
  n_pooled_starts: {prior: 2, searched: 3}
  # A vowel without a prior of its own (default) has F2 searched too, over this range
  # (Hz; a back vowel's F2 lies near its F1, a front vowel's above 2 kHz).
  f2_search_hz: [500.0, 2800.0]
  # Bounds of every formant and bandwidth (Hz).
  formant_bounds_hz: [150.0, 4500.0]
  bandwidth_bounds_hz: [20.0, 600.0]
  # Per glide: F1 and B1 with the rest at the pooled fit, F1 within glide_f1_range times
  # the pooled F1, started from glide_f1_starts times it.
  glide_f1_range: [0.6, 1.6]
  glide_f1_starts: [1.0]
  max_iter: 50
  bootstrap:
    # One-step cluster bootstrap (Andrews 2002, Econometrica 70, 119-162): whole glides for
    # the pooled estimate, blocks of block_s of a glide's frames (about one vibrato cycle)
    # for a glide's; percentile interval of this level. Seeded from `seed` and the subject.
    n_resamples: 200
    level: 0.95
    block_s: 0.25
  # Model error beside sampling error: the pooled F1 is fitted again under each alternative
  # envelope model (another source degree at max_hz, or a lower band limit at source_degree),
  # from the configured fit; the RMS deviation of their F1 from it is the model's spread
  # (f1_model_sd_hz; a glide, fitted at the pooled rest, carries it relative to its F1), added
  # to the bootstrap's half-widths in quadrature at the interval's level (z = 1.96). The alternatives are the models the design choices found
  # equally adequate on the synthetic cohort (degrees 4-6 agree; harmonics to 3 or 4 kHz; notes:
  # docs/config-notes.md#formants.model_spread), fixed before the coverage was measured.
  # Each alternative fit takes max_iter Levenberg-Marquardt steps from the configured fit (5
  # bring F1 within 0.2 Hz of the converged alternative on the synthetic cohort, at a fifth of
  # its cost; notes as above).
  model_spread:
    source_degrees: [5, 6]
    max_hz: [3000.0]
    max_iter: 5
  # The misfit shared across glides: a model that misfits at some frequencies misfits there in
  # every glide of the vowel, which resampling glides cannot show. The pooled fit's residuals
  # clustered two ways, by glide and by band of 1/bands_per_octave octave of k·f0 from 1 kHz
  # (Cameron, Gelbach & Miller 2011, J. Bus. Econ. Stat. 29, 238-249, eq. 2.13); what that adds
  # to the glide-clustered variance is f1_misfit_sd_hz, added to the half-widths in quadrature
  # beside the model spread (a glide carries it relative to its F1). Bands of 1/6 octave:
  # project choice, fixed before the coverage was measured; 0 leaves the term out (notes:
  # docs/config-notes.md#formants.misfit).
  misfit:
    bands_per_octave: 6
  # Praat "To Formant (burg)" on the same glides (what a phonetician tries first):
  # Praat's defaults for a female voice (5 formants up to 5500 Hz, 25 ms window,
  # pre-emphasis from 50 Hz); a 20 ms time step.
  burg:
    time_step_s: 0.02
    max_number_of_formants: 5
    maximum_formant_hz: 5500.0
    window_length_s: 0.025
    pre_emphasis_from_hz: 50.0
  # Per-subject figure (results/figures/formants/{subject}.png): at most max_points of a
  # vowel's harmonics drawn (every n-th), at this resolution.
  figure:
    max_points: 4000
    dpi: 90
  # What f0 does at F1 (results/formants/glides.csv; src/modallock/formants/locking.py):
  # lock = the longest stay of f0 within lock_tolerance of F1 (the paper's f0 ≈ F1; the
  # reference crosses a ±3 % band in 0.13 s on a fast glide, 0.26 s on a slow one), bridging
  # unvoiced gaps up to max_gap_s (as analysis.dr.treatment.max_gap_s); jump = the largest f0 change
  # over jump_window_s within jump_band of F1 (the synthetic cohort's jumps last 30-70
  # ms, synthetic.locking.jump_s).
  locking:
    lock_tolerance: 0.03
    jump_band: 0.10
    jump_window_s: 0.05
    max_gap_s: 0.05
# <<< formants config

# >>> stats config
# Statistics stage (paper, "Quantification of the jumping pattern", "Data
# analysis", "Results"): Table 1, t-tests, mixed model, on the glides of
# results/glides/all.csv with included = True.
stats:
  # "Quantification of the jumping pattern": DR of a logarithmically linear full glide
  # without perturbation, the null value of Hypothesis 2.
  nominal_dr: 0.3333333333333333
  # Fewest subjects with included glides (a random subject intercept needs >= 2;
  # project choice, the paper has 8).
  min_subjects: 2
  # Decimals of the Markdown Table 1 (the paper prints three).
  table_digits: 3
  ttests:
    # Power of the two-sided test E[DR([ɑ])] = 1/3 ("Results": "the probability of a
    # Type II Error is still large") against a true shift of power_effect_dr (project
    # choice: 0.01, i.e. 3 % of the nominal 1/3, a little smaller than the [i] shift
    # 0.013 the paper found) at level power_alpha; power_target is the power whose
    # sample size is reported (the conventional 80 %).
    power_effect_dr: 0.01
    power_alpha: 0.05
    power_target: 0.8
  lme:
    # statsmodels MixedLM optimisers tried in order (project choice: each fit is checked
    # against the profiled likelihood below; notes: docs/config-notes.md#stats.lme.optimizers).
    optimizers: [bfgs, powell, nm]
    # A fit is accepted only if its log-likelihood is within this of the maximum of the
    # profiled log-likelihood over the variance ratio (project choice).
    loglik_tolerance: 1.0e-6
  model_selection:
    # Level of the likelihood-ratio tests of the interaction models against the
    # additive one ("Results": "the interactions were never significant").
    alpha: 0.05

# Monte Carlo experiment on DR ("Quantification of the jumping pattern"): full,
# logarithmically linear jump patterns; the rising glide follows f_tilde up to
# F_tilde - jump_hz, jumps to F_tilde and stays locked there until f_tilde catches up
# (falling: the same, time reversed); F_tilde ~ N(mu, sigma).
montecarlo:
  # Seed of the F_tilde draws (project choice; each (mu, jump) gets its own stream).
  seed: 20120101
  # "one million tokens of F_tilde" per mu.
  n_tokens: 1000000
  # "mu = 300 Hz ... varying mu": 250, 300, 350 and 600 Hz; "sigma = 50 Hz";
  # "jump size of 100 Hz".
  mu_hz: [250.0, 300.0, 350.0, 600.0]
  sigma_hz: 50.0
  jump_hz: 100.0
  # The DR definition: f_low = 200 Hz, gamma = 2^(1/5).
  f_low_hz: 200.0
  gamma: 1.148698354997035
  # Range of the underlying log-linear glide f_tilde (Hz). Project choice: it must
  # start below f_A - jump (229.7 Hz - the largest jump of the sweep) so that every
  # jump starts inside the glide, as the paper's E[DR] values need (notes:
  # docs/config-notes.md#montecarlo.glide_hz).
  glide_hz: [25.0, 1600.0]
  # The figure: E[DR] and SD[DR] over a range of mu and jump sizes (project choice).
  sweep:
    mu_start_hz: 150.0
    mu_stop_hz: 650.0
    mu_step_hz: 10.0
    jump_hz: [25.0, 50.0, 100.0, 150.0, 200.0]
    # Tokens per (mu, jump) point of the figure (MC error of E[DR] < 0.0013).
    n_tokens: 100000
# <<< stats config

# >>> simulator config
# The vowel production model (paper, "The vocal folds model", "Full model of vowel
# production", "Simulation results"). SI units unless the key names another. Values
# marked RECONSTRUCTION are not in the paper (they are in works not available here):
# they were chosen to meet every total and behaviour the paper states, and are not the
# paper's numbers.
simulator:
  # The glottal source of this section (docs/simulator-physics.md): "paper" is Eq. (Vout)
  # as the paper writes it (a stiff flow source that ignores p_c), with the reconstruction's
  # values below; "interactive" is the energy-consistent level-1 source of
  # simulator/sources/interactive.py, with the overrides of variants.interactive. The workflow runs
  # every variant of `sources` (glides, jumps.csv, physics.csv side by side).
  source: paper
  sources: [paper, interactive, twomass]
  # "Numerical realization": time step 20 µs (s), N = 100 piecewise-linear elements.
  dt_s: 2.0e-5
  n_elements: 100
  # Sound speed (m/s; the area-function README's value) and air density (kg/m³).
  sound_speed_m_s: 350.0
  air_density_kg_m3: 1.2
  # Pre-roll simulated before every glide and not written out (project choice, so that
  # every glide starts from a settled oscillation): constant P for settle_s (s) at the
  # glide's first f̃0 -- or, for a glide with settle_from_hz, at that f̃0 followed by a
  # linear ramp of f̃0 to the glide's first one over settle_ramp_s (s). 0.3 s exceeds the
  # settling time of the oscillation and the β controller from rest (notes:
  # docs/config-notes.md#simulator.settle_s).
  settle_s: 0.3
  settle_ramp_s: 0.3
  folds:
    # "Model parameters": male nominal totals, total vibrating mass m1+m2+m3 (g) and
    # spring sum k1+k2 at P = 1 (N/m); scaled to the female values 0.1213 g and
    # 161.3 N/m by M_f = λ^α M_m, K_f = λ^(α−2) K_m with λ = 0.55, α = 2.3.
    male_total_mass_g: 0.48
    male_spring_sum_n_m: 193.0
    scale_lambda: 0.55
    scale_alpha: 2.3
    # RECONSTRUCTION: split of the mass into m_j1 (x = L), m_j2 (x = 0), m_j3 (x = L/2)
    # and of the springs into k_j1, k_j2; symmetric, so that the translational mode is
    # at sqrt(Σk/Σm)/2π = 183.5 Hz (female, P = 1) next to the paper's nominal 187 Hz.
    mass_fractions: [0.3, 0.3, 0.4]
    spring_fractions: [0.5, 0.5]
    # RECONSTRUCTION (mm): fold thickness L; spring offset l from L/2 (springs at
    # L/2 ± l, l <= L/2; 2 mm puts the rocking mode at 189.5 Hz, near the translational);
    # channel width h (the fold length, 12 mm for a female glottis); H0 the rest height
    # of the wedge at the trachea end; H1 the height at which v_o is defined. With the
    # volume flow h·H1·v_o entering the tract (tract.inlet_volume_flow_matched), H1 sets
    # only the counter-pressure moment H1(H0 − H1/2)h/(4L) (the flow through the glottis
    # is unchanged when C_g ∝ H1, as Hagen–Poiseuille gives): 0.43 mm with H0 = 12 mm is
    # where the [ø:] stand-in glides lock at F1 and are released (notes:
    # docs/config-notes.md#simulator.folds.h1_mm).
    length_mm: 5.0
    spring_offset_mm: 2.0
    width_mm: 12.0
    h0_mm: 12.0
    h1_mm: 0.43
    # RECONSTRUCTION: g, the opening at the superior end at rest (mm); 0.4 mm keeps the
    # oscillation self-sustained from rest at every P of the glides (notes:
    # docs/config-notes.md#simulator.folds.rest_opening_mm).
    rest_opening_mm: 0.4
    # RECONSTRUCTION: Hertz impact coefficient k_H (N/m^1.5). Soft (the collision force
    # at 0.1 mm overlap is ~1 mN, a few % of the spring forces), so that contact does not
    # raise f̃0(P = 1) far above the paper's nominal 187 Hz ("Model parameters"; notes:
    # docs/config-notes.md#simulator.folds.hertz_n_m1_5).
    hertz_n_m1_5: 1.0e+3
  flow:
    # RECONSTRUCTION: subglottal pressure (Pa). 610 Pa is within speech values (0.4–1 kPa)
    # and where the [ø:] stand-in glides lock at F1 and are released (notes:
    # docs/config-notes.md#simulator.flow.subglottal_pressure_pa).
    subglottal_pressure_pa: 610.0
    # RECONSTRUCTION: C_iner (kg/m⁴). With the volume flow Q = h H1 v_o, Eq. (Vout) reads
    # C_iner Q̇ = p_sub − C_g Q/(h H1 ΔW1³): C_iner is the inertance of the flow. 1200 kg/m⁴
    # makes the flow time constant comparable to a period at the typical opening, which
    # is what transfers energy to the folds (notes:
    # docs/config-notes.md#simulator.flow.inertia_coefficient_kg_m4).
    inertia_coefficient_kg_m4: 1200.0
    # RECONSTRUCTION: C_g (Pa·m²·s). Hagen–Poiseuille gives 12 μ L H1 = 4.6e-10 for
    # μ = 1.8e-5 Pa·s, L = 5 mm, H1 = 0.43 mm; rounded down to 4.2e-10 (notes:
    # docs/config-notes.md#simulator.flow.loss_coefficient_pa_m2_s).
    loss_coefficient_pa_m2_s: 4.2e-10
    # Used by the interactive source only (see variants.interactive).
    viscosity_pa_s: 1.85e-5
    kinetic_coefficient: 1.37
  tract:
    # "Vocal tract": normalised lip resistance θ, the tract's only loss. RECONSTRUCTION:
    # 0.09 gives the [ø:] stand-in an F1 bandwidth of 59 Hz, within the closed-glottis F1
    # bandwidths measured by Fujimura & Lindqvist (1971, JASA 49:541), typically 35 Hz
    # (semi-open) to 70 Hz (close vowels) -- the right reference, since the glottis of
    # Eq. (Vout) is a flow source that adds no loss to the tract. θ = 1 would be a matched,
    # fully absorbing end (notes: docs/config-notes.md#simulator.tract.lip_resistance_theta).
    lip_resistance_theta: 0.09
    # Glottal boundary condition Ψ_s(0) = −κ v_o. true: κ = h·H1/A(0), the volume flow
    # h·H1·v_o enters the tract (the paper's Ψ_s(0) = −v_o when A(0) = h·H1); false: κ = 1
    # literally. RECONSTRUCTION: true conserves the volume flow between glottis and tract.
    inlet_volume_flow_matched: true
    # Yielding-wall loss (tract.py: with_wall_loss): a mass-dominated wall adds to a
    # resonance at f the decay rate ½ (f_w/f)² r_w/m_w, f_w the closed-tract resonance and
    # r_w/m_w the wall's resistance over its mass per unit area (1/s). 0: the paper's
    # lossless horn, θ its only loss (the paper variant; see variants.interactive).
    wall: {closed_tract_resonance_hz: 180.0, resistance_over_mass_s: 0.0}
    # Area functions (src/modallock/data/area_functions/SOURCES.md). "oe" is the named
    # STAND-IN for the paper's [ø:] (Hannukainen et al. 2007, not public): Maeda's [oe]
    # (male, 19 cm) with every length times 0.80726 (15.34 cm), which puts its lowest
    # resonance with θ = 0.09 at F1 = 647 Hz (the paper's value), and every area times
    # 0.1565, so that its glottal-end area A(0) = 0.36 cm² equals the female [i]'s
    # (Maeda's table starts above the epilarynx with 2.3 cm²; areas do not move the
    # resonances but set the acoustic load on the glottis, and so the coupling).
    # "i" and "a": female [i] (F1 312 Hz) and [ɑ] (F1 815 Hz) of Story et al. (1998),
    # unscaled, for the predicted trajectories of the experiment's glides.
    vowels:
      oe: {file: maeda_oe.csv, length_scale: 0.80726, area_scale: 0.1565, standin_for: "[ø:] of the paper (F1 = 647 Hz)"}
      i: {file: story1998_female_i.csv, length_scale: 1.0}
      a: {file: story1998_female_A.csv, length_scale: 1.0}
  damping_controller:
    # "Model parameters": b_ji = β, adjusted every 100 ms so that the oscillation stays
    # sustained and stable; plus a proportional term on a 5 ms envelope (project choice:
    # the 100 ms update alone swings between decay and blow-up). See controls.py.
    # Target amplitude a* of the opening ΔW1 (mm; RECONSTRUCTION, a female glottal
    # half-opening of 0.28 mm with closure of ~0.1 mm per cycle). After the falling
    # glide's release the folds oscillate at about 0.15 mm even with β at beta_min (a
    # branch without closure), so a* sets the margin of the sustain check (0.5 a*; notes:
    # docs/config-notes.md#simulator.damping_controller.target_amplitude_mm).
    target_amplitude_mm: 0.28
    # β at the start of a run (kg/s; project choice).
    beta_initial_kg_s: 0.01
    # β_s, the least change of β per unit relative amplitude error (kg/s); RECONSTRUCTION:
    # 0.003 is 3 % of the critical damping 2·sqrt(k·m) of a fold mode (notes:
    # docs/config-notes.md#simulator.damping_controller.beta_scale_kg_s). Gains k_P, k_I
    # dimensionless (project choice, as the proportional term above).
    beta_scale_kg_s: 0.003
    proportional_gain: 2.0
    integral_gain: 1.0
    # The 5 ms envelope (s, project choice, above) and the paper's 100 ms update (s).
    envelope_s: 0.005
    update_s: 0.1
    # β is kept positive (the paper: β > 0) and below a value far above any needed.
    beta_min_kg_s: 1.0e-4
    beta_max_kg_s: 1.0
  stability:
    # A run stops with an error naming time and state beyond these (project choice:
    # 10 mm of opening or 100 kPa of counter pressure are unphysical).
    opening_limit_mm: 10.0
    pressure_limit_pa: 1.0e+5
  initial:
    # Initial outward displacement of the superior ends (mm; project choice), to start the
    # oscillation.
    displacement_mm: 0.1
  calibration:
    # f̃0(P) measured with p_c = 0 (project choice: f̃0 ∝ √P does not hold at low P, and
    # the reconstructed folds are bistable without feedback between about 500 and 800 Hz,
    # so each direction is calibrated by its own slow glide of P, geometric from p_min to
    # p_max or back over glide_s after settle_s; f̃0 = median cycle frequency of the opening
    # in each of n_points log-equal bins of P). The range covers about 180–860 Hz.
    vowel: oe
    # The variant whose f̃0(P) table drives a variant's glides (every variant of the paper's
    # folds is driven with the paper variant's P(t); a source with its own tension
    # parameter names itself).
    calibrated_by: paper
    p_min: 0.5
    p_max: 22.0
    n_points: 60
    settle_s: 0.3
    glide_s: 6.0
  tracking:
    # f0 of the output (lip pressure) by Praat's autocorrelation method (project choice,
    # as for recordings): frame step (s), range (Hz), voicing threshold, octave-jump cost.
    time_step_s: 0.005
    floor_hz: 150.0
    ceiling_hz: 1000.0
    voicing_threshold: 0.3
    octave_jump_cost: 0.35
  jumps:
    # Jump detection (project choice): f0 changes by more than jump_min_hz within
    # jump_window_s; f0 has left f̃0 where |f0/f̃0 − 1| > leave_tolerance; jump_from/to are
    # medians over jump_context_s before/after. See simulator/jumps.py.
    jump_min_hz: 40.0
    jump_window_s: 0.03
    jump_context_s: 0.02
    leave_tolerance: 0.04
    # Sustained: the opening's amplitude in every window of this length stays above
    # this fraction of the controller's target (the project's acceptance criterion).
    sustain_window_s: 0.1
    sustain_fraction: 0.5
  # "f0–F1 crossover" (2 s, 350 <-> 810 Hz, f̃0 linear in time, with and without
  # feedback), "Glides near subharmonics of F1" (187 <-> 390 Hz), and very slow glides
  # (P nearly constant) for the lower bound of the jump: 16 s over the same range
  # (project choice: 29 Hz/s, eight times slower than the 2 s glides).
  glides:
    oe_rise: {vowel: oe, f_start_hz: 350.0, f_end_hz: 810.0, duration_s: 2.0, feedback: true}
    oe_fall: {vowel: oe, f_start_hz: 810.0, f_end_hz: 350.0, duration_s: 2.0, feedback: true}
    oe_rise_nofb: {vowel: oe, f_start_hz: 350.0, f_end_hz: 810.0, duration_s: 2.0, feedback: false}
    oe_fall_nofb: {vowel: oe, f_start_hz: 810.0, f_end_hz: 350.0, duration_s: 2.0, feedback: false}
    # oe_sub_rise settles at 300 Hz and ramps down to 187 Hz before it starts (project
    # choice: from rest with feedback at 187 Hz the coupled model does not start; notes:
    # docs/config-notes.md#simulator.glides.oe_sub_rise).
    oe_sub_rise: {vowel: oe, f_start_hz: 187.0, f_end_hz: 390.0, duration_s: 2.0, feedback: true,
                  settle_from_hz: 300.0}
    oe_sub_fall: {vowel: oe, f_start_hz: 390.0, f_end_hz: 187.0, duration_s: 2.0, feedback: true}
    oe_slow_rise: {vowel: oe, f_start_hz: 350.0, f_end_hz: 810.0, duration_s: 16.0, feedback: true}
    oe_slow_fall: {vowel: oe, f_start_hz: 810.0, f_end_hz: 350.0, duration_s: 16.0, feedback: true}
  # Predicted trajectories: the experiment's glides (config stimuli.glide) over these
  # vowels, with feedback, one job per vowel.
  predicted_vowels: [i, a]
  # Figures: spectrogram window (s), upper frequency (Hz), dynamic range (dB; project
  # choices).
  spectrogram:
    window_s: 0.03
    max_hz: 2500.0
    dynamic_range_db: 60.0
  # Peak of the normalised lip-pressure WAV, full scale = 1 (project choice).
  wav_peak: 0.9
  # Physics diagnostics of every simulated glide (simulator/diagnostics.py, physics.csv;
  # project choices, docs/simulator-physics.md, "The diagnostics").
  physics:
    # Power and counter-pressure RMS over consecutive windows of this length (s; 50 ms).
    window_s: 0.05
    # Openings below this (mm) count as closed for the particle velocity U/(h ΔW1).
    closed_below_mm: 1.0e-6
    # Chaos check: the glide again from the initial state times (1 + perturbation).
    perturbation: 1.0e-9
    # The limits a physically valid glide meets (project limits; docs/simulator-physics.md,
    # "The diagnostics"): power ratio p_c·U / p_sub·U (largest 50 ms window) ≤ 1.05; 50 ms
    # RMS of p_c ≤ p_sub; exit velocity ≤ 1.1 × sqrt(2 p_sub/ρ); fold overlap ≤ 0.1 mm;
    # damping ratio ≤ 0.2 (where the damping law does not set it); f0 moved by ≤ 1 Hz by
    # the perturbation; jump figures moved by ≤ 5 Hz at dt/2. Frame by frame (project
    # limits; notes: docs/config-notes.md#simulator.physics.limits): β at a clip value of
    # its controller on at most 1 % of the steps (20 ms of a 2 s glide, under one 50 ms
    # window); no frame voiced in one run only after the 1e-9 perturbation (a stable run
    # cannot amplify it into a voicing decision); at dt/2 the f0 track's 50 ms median moved
    # by ≤ 5 Hz (as the jump figures) and at most 5 % of the voiced frames voiced in one run
    # only (onsets and offsets may move by a frame).
    limits:
      power_ratio_max: 1.05
      pc_rms_over_psub_max: 1.0
      velocity_over_bernoulli_max: 1.1
      fold_overlap_max_mm: 0.1
      damping_ratio_max: 0.2
      beta_limit_fraction_max: 0.01
      chaos_f0_diff_hz: 1.0
      chaos_voicing_flips_max: 0
      step_jump_diff_hz: 5.0
      step_f0_diff_hz: 5.0
      step_voicing_mismatch_max: 0.05
  # Predicted population (simulator/population.py): n_draws virtual speakers, each with
  # both tracts' lengths scaled so that F1 of [i] is uniform over f1_i_range_hz (Story's
  # 312 Hz lies inside; 270–350 Hz spans adult female [i], Hillenbrand et al. 1995, JASA
  # 97:3099) and p_sub uniform over p_sub_range_pa (conversational to loud speech, Titze
  # 1994); the vowel effect's 95 % interval by n_bootstrap resamples of the draws.
  population:
    n_draws: 20
    seed: 20261215
    f1_i_range_hz: [270.0, 350.0]
    p_sub_range_pa: [500.0, 1000.0]
    n_bootstrap: 2000
  # The two-mass folds of the twomass source (simulator/sources/twomass.py; used by it only).
  # Ishizaka & Flanagan (1972, Bell Syst. Tech. J. 51:1233, Table I and Sec. III), in SI as
  # restated by Steinecke & Herzel (1995, J. Acoust. Soc. Am. 97:1874), for their glottal
  # length of 14 mm (a male glottis); masses, springs and the rest area are scaled per unit
  # length to a female membranous length of 10 mm (Titze 1994, Principles of Voice
  # Production, ch. 1: about 10 mm female, 16 mm male), which keeps the frequencies, the
  # thicknesses and the damping ratios.
  two_mass:
    glottal_length_mm: 10.0
    reference_length_mm: 14.0
    # Lower and upper mass m1, m2 (g), springs k1, k2 and coupling k_c (N/m), thicknesses
    # d1, d2 (mm): IF 1972's 0.125, 0.025 g; 80, 8, 25 N/m; 2.5, 0.5 mm.
    masses_g: [0.125, 0.025]
    springs_n_m: [80.0, 8.0]
    coupling_n_m: 25.0
    thickness_mm: [2.5, 0.5]
    # Damping ratios ζ1, ζ2 of r_i = 2ζ_i sqrt(m_i k_i), open and in contact (IF 1972: 0.1,
    # 0.6; 1.1, 1.9). Their larger modal damping ratio is 0.215 at every Q.
    damping_ratio_open: [0.1, 0.6]
    damping_ratio_contact: [1.1, 1.9]
    # Cubic spring coefficient η_k of k x (1 + η_k x²) (1/cm²; IF 1972: 100 for both).
    spring_cubic_per_cm2: [100.0, 100.0]
    # Collision: stiffness h_i = 3 k_i with cubic η_h = 500 /cm² (IF 1972).
    contact_stiffness_ratio: [3.0, 3.0]
    contact_cubic_per_cm2: [500.0, 500.0]
    # Rest area A0 of each section (cm²) at 14 mm: IF 1972's 0.05 (0.0357 cm² at 10 mm,
    # a rest gap of 0.36 mm; notes: docs/config-notes.md#simulator.two_mass.rest_area_cm2).
    rest_area_cm2: 0.05
    # Entrance (vena contracta) loss coefficient at the lower section (IF 1972: 0.37); the
    # jet separates at the narrowest section with no pressure recovery.
    entrance_loss: 0.37
    # Integration rule of the glottal flow d(IU)/dt (numerics, not a model value):
    # "trapezoidal" (second order; the RK4 stages see the momentum integrated to their own
    # time and p_c extrapolated linearly over the step) or "backward_euler" (first order, the
    # interactive source's rule; the whole step's value at every stage, p_c held). Project
    # choice; the two rules are compared in docs/simulator-physics.md, "The flow step: backward
    # Euler or trapezoidal" (studies/simulator_twomass_step_convergence.py).
    flow_step: trapezoidal
  # Damping law of the interactive source (simulator/sources/interactive.py): "damping_ratio"
  # sets β every update_s from P so that the folds' larger modal damping ratio is
  # damping_ratio (the paper's 100 ms update, from P only, never from the amplitude);
  # "constant" keeps β = beta_kg_s. Unused by the paper's variant (damping_controller);
  # variants.interactive.damping, with its source, replaces all four values.
  damping: {mode: damping_ratio, damping_ratio: 0.02, update_s: 0.1, beta_kg_s: 0.005}
  variants:
    # The energy-consistent interactive source. Every value that differs from the paper
    # variant is here, with its source; the folds' masses and springs, the tract's
    # lengths, θ and the time stepping are the paper variant's.
    interactive:
      flow:
        # Subglottal pressure (Pa): 610 Pa as the paper variant, for a like-for-like
        # comparison; within 0.5–1 kPa of conversational speech (Titze 1994, Principles
        # of Voice Production, ch. 3).
        subglottal_pressure_pa: 610.0
        # Dynamic viscosity of air at body temperature (Pa·s; 1.85e-5 at 37 °C).
        viscosity_pa_s: 1.85e-5
        # Kinetic-loss coefficient of the transglottal pressure at the narrowest gap:
        # 1 + the entrance loss 0.37 of Ishizaka & Flanagan (1972, BSTJ 51:1233), no exit
        # pressure recovery (Titze 2008, JASA 123:2733, takes k_t ≈ 1–1.37).
        kinetic_coefficient: 1.37
      folds:
        # RECONSTRUCTION, chosen so that the model self-oscillates at all: H0, the glottis at
        # the trachea end (mm; 1.2 mm, a mildly convergent channel; notes:
        # docs/config-notes.md#simulator.variants.interactive.folds.h0_mm), and the Hertz
        # coefficient k_H (N/m^1.5; 1e6 keeps the fold overlap near 0.1 mm; notes:
        # docs/config-notes.md#simulator.variants.interactive.folds.hertz_n_m1_5).
        h0_mm: 1.2
        hertz_n_m1_5: 1.0e+6
      tract:
        # Yielding walls (the paper's horn is lossless): wall mass 1.5 g/cm² and resistance
        # 1600 dyn·s/cm³ per unit area (Sondhi & Schroeter 1987, IEEE Trans. ASSP 35:955,
        # after the soft-tissue measurements of Ishizaka, French & Flanagan 1975, JASA
        # 57:1193), r_w/m_w = 1067 1/s, and the closed-tract resonance 180 Hz of Fant (1972,
        # STL-QPSR 13(4):28). They add 0.5 (180/f)² 1067/π Hz to the bandwidth of a resonance
        # at f: 56 Hz to F1 of [i] (312 Hz; 77 Hz in all with θ), 13 Hz to [ø:]'s (647 Hz;
        # 72 Hz), 8 Hz to [ɑ]'s (815 Hz; 102 Hz) -- the rise of the closed-glottis F1
        # bandwidth towards low F1 that Fujimura & Lindqvist (1971) measured.
        wall: {closed_tract_resonance_hz: 180.0, resistance_over_mass_s: 1067.0}
        # Measured areas at their own scale: Maeda's [oe] with area_scale 1 (A(0) = 2.3 cm²),
        # its length scaled for F1 = 647 Hz as in the paper variant; Story's [i], [ɑ] as shipped.
        vowels:
          oe: {file: maeda_oe.csv, length_scale: 0.80726, area_scale: 1.0, standin_for: "[ø:] of the paper (F1 = 647 Hz)"}
      # Damping ratio 0.1, constant along the glide (β set every 100 ms from P): the lower of
      # Ishizaka & Flanagan's (1972, BSTJ 51:1233) open-phase fold damping ratios (0.1 and
      # 0.6), within the limit 0.2. Taken from the literature, not from what the glides do
      # (notes: docs/config-notes.md#simulator.variants.interactive.damping).
      damping: {mode: damping_ratio, damping_ratio: 0.1, update_s: 0.1, beta_kg_s: 0.005}
    # Ishizaka & Flanagan's two-mass folds with flow separation (simulator.two_mass), the
    # interactive source's momentum flow and its tract (yielding walls, measured areas).
    # Nothing here was chosen from what the glides do.
    twomass:
      flow:
        # Subglottal pressure (Pa): 1000 Pa, the upper end of 0.5–1 kPa of speech (Titze 1994,
        # ch. 3); the viscosity of air at 37 °C (Pa·s) as the interactive variant (notes:
        # docs/config-notes.md#simulator.variants.twomass.flow.subglottal_pressure_pa).
        subglottal_pressure_pa: 1000.0
        viscosity_pa_s: 1.85e-5
      tract:
        wall: {closed_tract_resonance_hz: 180.0, resistance_over_mass_s: 1067.0}
        vowels:
          oe: {file: maeda_oe.csv, length_scale: 0.80726, area_scale: 1.0, standin_for: "[ø:] of the paper (F1 = 647 Hz)"}
      # Q's own f̃0(Q) table (p_c = 0): f̃0 is about proportional to Q; 1.0–7.5 covers 160–960 Hz.
      calibration: {calibrated_by: twomass, p_min: 1.0, p_max: 7.5}
  # VocalTractLab 2.4 as an independent peer of the simulator (rules in
  # workflow/rules/peer_vtl.smk, target simulation_vtl, optional extra "peer").
  # VTL (Birkholz, vocaltractlab.de; API 2.4.2 in PyPI vocaltractlab-cython 0.0.16) couples
  # a self-oscillating glottis to its own tube tract; see docs/simulator-peer.md.
  vtl:
    # Put VTL's jumps in comparison.csv (and so its runs in the default target and the
    # report): false by default, because the four runs take about 1-2.5 min and need the
    # optional extra "peer"; `snakemake --cores 2 simulation_vtl` runs them on their own.
    in_comparison: false
    # The speaker shipped with VTL (JD3, a male adult) and its glottis model "Triangular
    # glottis" (Birkholz, Kröger & Neuschaefer-Rube 2011, Interspeech: a two-mass model
    # driven by the transglottal pressure), selected in a copy of the speaker file; its
    # glottis shape "modal" (PR = 800 Pa lung pressure; F0 replaced by the command).
    speaker: JD3
    glottis_model: Triangular glottis
    glottis_shape: modal
    # Constant command before each run (s, project choice, as simulator.settle_s): the
    # oscillation settles at f_low_hz before the glide starts.
    settle_s: 0.3
    # The glide protocol of the project's reference VTL measurement (docs/simulator-peer.md): commanded F0 f_low -> f_high ->
    # f_low (Hz), linear in time, duration_s each way (s); JD3's shape "2" ([ø], F1 = 318 Hz
    # from VTL's transfer function), the same at half speed, and shape "a" (F1 = 668 Hz,
    # above the whole glide) as the control. shape2_paper: the simulator's [ø:] glides
    # ("f0–F1 crossover", 350 <-> 810 Hz over F1 = 647 Hz, 2 s) scaled to this F1
    # (0.541 F1 <-> 1.252 F1).
    runs:
      shape2: {tract_shape: "2", f_low_hz: 150.0, f_high_hz: 450.0, duration_s: 2.5}
      shape2_slow: {tract_shape: "2", f_low_hz: 150.0, f_high_hz: 450.0, duration_s: 5.0}
      shapea: {tract_shape: "a", f_low_hz: 150.0, f_high_hz: 450.0, duration_s: 2.5}
      shape2_paper: {tract_shape: "2", f_low_hz: 171.7, f_high_hz: 397.5, duration_s: 2.0}
    # F1 = the lowest peak of VTL's volume-velocity transfer function in this range (Hz),
    # from this many spectrum samples (2.7 Hz bins at 44.1 kHz; VTL's maximum is 16384).
    f1_search_hz: [100.0, 1500.0]
    transfer_function_samples: 16384
    # f0 by Praat "To Pitch (cc)" (the paper's tracker; analysis.pitch's keys): Praat's
    # defaults, with a range that holds the whole glide (the commanded 150-450 Hz and f0
    # a few per cent off it) and the simulator's 5 ms frames (simulator.tracking).
    pitch:
      time_step_s: 0.005
      pitch_floor_hz: 100.0
      pitch_ceiling_hz: 700.0
      max_number_of_candidates: 15
      very_accurate: false
      silence_threshold: 0.03
      voicing_threshold: 0.45
      octave_cost: 0.01
      octave_jump_cost: 0.35
      voiced_unvoiced_cost: 0.14
    # Frames whose Praat f0 is below this fraction of the command are a period of several
    # oscillation cycles (VTL passes through period-doubled and -tripled stretches where
    # f0 leaves F1; project choice: 0.6 lies between 1/2 and the lowest ratio of f0 to the
    # command on the F1 plateau, 0.74); flagged, and left out of the jump analysis.
    subharmonic_ratio: 0.6
    # Jumps by simulator/jumps.py (project choice): VTL's switches between branches take
    # 50-150 ms (through the subharmonic stretch on the rise, a fast slide on the fall), so
    # simulator.jumps' 40 Hz within 30 ms finds none of them. A 0.15 s window spans them;
    # with it the least change is raised to 60 Hz, over three times what the command itself
    # moves in the window (18 Hz at 120 Hz/s), so that following a fast command is not a
    # jump (notes: docs/config-notes.md#simulator.vtl.jumps).
    jumps:
      jump_min_hz: 60.0
      jump_window_s: 0.15
      jump_context_s: 0.02
      leave_tolerance: 0.04
    # The plateau of summary.csv: frames with |f0/F1 - 1| <= lock_tolerance (project
    # choice, the simulator's leave_tolerance).
    lock_tolerance: 0.04
    # Peak of the written WAV, full scale = 1 (as simulator.wav_peak).
    wav_peak: 0.9
# <<< simulator config

report:
  # Simulated glides drawn as the paper's Fig. "sweeps1"b (first the rise, then the fall,
  # both with feedback); names of entries of simulator.glides.
  locking_sketch:
    rise: oe_rise
    fall: oe_fall
  # The paper's "common lower bound φ ≈ 174 Hz" of φ_u and φ_d comes from "extremely slow
  # glides" ("f0–F1 crossover"): the landing page compares it with φ of these entries of
  # simulator.glides (a glide not simulated is reported as not comparable).
  phi_bound_glides: [oe_slow_rise, oe_slow_fall]
  # Agreement with the paper (docs/report.md, "Agreement with the paper: the rule"): a
  # project number is within the paper's sampling error when |z| <= z_within, z = (project
  # - paper) / SE with SE the paper's standard error incl. its rounding. Project choice,
  # 2: about the two-sided 95 % interval of a normal error (1.96; notes:
  # docs/config-notes.md#report.agreement.z_within).
  agreement:
    z_within: 2.0
  # Decimals of the report's HTML tables per kind of quantity (src/modallock/report/tables.py
  # tells the kind from the column name), as the paper prints them: DR, its SD and the mixed
  # model's estimates and SEs to 3 decimals (Tables 1 and 2), p to 3 (p = 0.001, "Results"),
  # t to 2 (Table 2: -0.98, 0.56), frequencies to whole Hz ("470 Hz", "174 Hz"). Project
  # choice: z to 1 decimal, seconds to 2, ratios to 2, mm to 3, other numbers to 3
  # significant digits (`general`).
  decimals: {dr: 3, p: 3, t: 2, hz: 0, z: 1, seconds: 2, ratio: 2, mm: 3, general: 3}

# In-silico participants (src/modallock/insilico, workflow/rules/insilico.smk, docs/insilico.md):
# virtual singers made of the simulator and an auditory pitch controller perform the
# experiment; their recordings go through the analysis and statistics stages' own code
# into results/insilico/g{gain}/. Target `insilico` (not in `all`).
insilico:
  # Simulator variant the singers are made of (a member of simulator.sources): the two-mass
  # folds with flow separation, the physically valid source that phonates
  # (docs/simulator-physics.md); `interactive` reproduces the earlier in-silico results.
  source: twomass
  # The tract's pressure on the folds (p_c = ρΨ_t(0)); false: p_c = 0, the tract only
  # listens (the control of the tests: then the vowel cannot act on f0).
  counter_pressure: true
  # Singers vs01.., each with her own pseudo-randomised trial list of n_blocks blocks of
  # trials.block_size (the paper's design, "Experimental setup"; 4-5 blocks as the default
  # cohort's subjects.tsv). Their seeds are seed + index (project choice).
  singers: 8
  n_blocks: [5, 5, 4, 5, 4, 5, 5, 4]
  seed: 20261216
  # Auditory feedback latency τ (s): pitch-shift reflex latencies of 0.1-0.2 s (Burnett,
  # Freedland, Larson & Hain 1998, JASA 103:3153); a whole number of control intervals.
  delay_s: 0.12
  # Integral feedback gains g (1/s) studied (project choice); 0 is feed-forward only (the
  # simulator's glide).
  gains: [0, 2, 5, 10, 20]
  # Control interval Δ (s; project choice): the correction is updated and held every 5 ms,
  # the analysis' frame step, the paper variant's damping-controller envelope window, and
  # short against τ.
  control_interval_s: 0.005
  # Bound of the correction |c| (cents; project choice: a singer does not push her
  # tension more than half an octave away from her feed-forward plan).
  max_correction_cents: 600.0
  # The f0 she hears: latest cycle frequency of the glottal opening over window_s (s),
  # running mean over smooth_s (s); no voice heard below min_amplitude_mm of half
  # peak-to-peak opening (project choices; the controller's only: truth.csv does not use it).
  heard:
    window_s: 0.03
    smooth_s: 0.01
    min_amplitude_mm: 0.02
  # Where truth.csv calls the simulator's own f0 voiced: a cycle of the folds and the clean
  # recorded signal's AC level over level_window_s (s) within Praat's silence threshold
  # (analysis.pitch.silence_threshold, the paper's 0.03: -30.5 dB) of the glide's loudest
  # such window, the paper's own criterion of a voiced frame (docs/insilico.md). 10 ms:
  # two periods at the experiment's lowest f0 of 200 Hz. The folds' cycles are the upward
  # crossings of the opening about its running mean over cycle_window_s (s, project choice:
  # the same 10 ms as the controller's heard.smooth_s).
  truth:
    level_window_s: 0.01
    cycle_window_s: 0.01
  # The voice drawn per singer, uniform over each range: F1 of [i] and [ɑ] (Hz) by the
  # length of the area function (270-350 Hz spans adult female [i], 750-900 Hz female [ɑ];
  # Hillenbrand et al. 1995, JASA 97:3099), p_sub (Pa) conversational to loud (Titze 1994,
  # ch. 3; notes: docs/config-notes.md#insilico.voice).
  voice:
    f1_range_hz:
      i: [270.0, 350.0]
      a: [750.0, 900.0]
    p_sub_range_pa: [500.0, 1000.0]
  # The recording: rate (Hz, >= recordings.min_sample_rate_hz), peak after normalisation
  # (full scale = 1) and noise floor (dB re full scale, RMS), as the synthetic cohort's.
  recording:
    sample_rate_hz: 16000
    peak_amplitude: 0.5
    noise_floor_dbfs: -65.0
  # The researcher's exclusions sheet for the singers' glides (as exclusions_sheet; empty).
  exclusions_sheet: config/insilico_exclusions.tsv
  # The paper's fixed vowel effect and its SE (Table 2), the band of the compensation figure.
  paper_vowel_effect: -0.017
  paper_vowel_effect_se: 0.007
