$schema: "https://json-schema.org/draft/2020-12/schema"
description: >
  Schema of config/config.yaml. Every section forbids unknown keys, so a mistyped
  key stops the run with a message naming it.
type: object
additionalProperties: false
required: [subjects_sheet, exclusions_sheet, seed, stimuli, trials, session, recordings, synthetic, analysis,
           formants, stats, montecarlo, simulator, report, insilico]

$defs:
  positive: {type: number, exclusiveMinimum: 0}
  nonnegative: {type: number, minimum: 0}
  frequency_hz: {type: number, exclusiveMinimum: 0, maximum: 20000}

properties:
  subjects_sheet: {type: string}
  exclusions_sheet: {type: string}
  seed: {type: integer, minimum: 0}

  stimuli:
    type: object
    additionalProperties: false
    required: [sample_rate_hz, amplitude, glide, cue]
    properties:
      sample_rate_hz: {type: integer, minimum: 8000, maximum: 192000}
      amplitude: {type: number, exclusiveMinimum: 0, maximum: 1}
      glide:
        type: object
        additionalProperties: false
        required: [f_low_hz, f_high_hz, duration_s, constant_part_s, ramp_s]
        properties:
          f_low_hz: {$ref: "#/$defs/frequency_hz"}
          f_high_hz: {$ref: "#/$defs/frequency_hz"}
          duration_s:
            type: object
            additionalProperties: false
            required: [fast, slow]
            properties:
              fast: {type: number, exclusiveMinimum: 0, maximum: 60}
              slow: {type: number, exclusiveMinimum: 0, maximum: 60}
          constant_part_s: {type: number, minimum: 0, maximum: 10}
          ramp_s: {type: number, minimum: 0, maximum: 0.25}
      cue:
        type: object
        additionalProperties: false
        required: [vowel_s, n_beeps, beep_s, beep_silence_s, ramp_s, vowel_wav, vowel_synthesis]
        properties:
          vowel_s: {type: number, exclusiveMinimum: 0, maximum: 10}
          n_beeps: {type: integer, minimum: 0, maximum: 10}
          beep_s: {type: number, exclusiveMinimum: 0, maximum: 5}
          beep_silence_s: {type: number, minimum: 0, maximum: 10}
          ramp_s: {type: number, minimum: 0, maximum: 0.1}
          vowel_wav:
            type: object
            additionalProperties: false
            required: [a, i]
            properties:
              a: {type: [string, "null"]}
              i: {type: [string, "null"]}
          vowel_synthesis:
            type: object
            additionalProperties: false
            required: [f0_hz, open_quotient, speed_quotient, vibrato_hz, vibrato_cents, formants_hz, bandwidths_hz]
            properties:
              f0_hz: {type: number, minimum: 50, maximum: 1000}
              open_quotient: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
              speed_quotient: {type: number, exclusiveMinimum: 0, maximum: 10}
              vibrato_hz: {$ref: "#/$defs/nonnegative"}
              vibrato_cents: {$ref: "#/$defs/nonnegative"}
              formants_hz:
                type: object
                additionalProperties: false
                required: [a, i]
                properties:
                  a: {type: array, minItems: 1, items: {$ref: "#/$defs/frequency_hz"}}
                  i: {type: array, minItems: 1, items: {$ref: "#/$defs/frequency_hz"}}
              bandwidths_hz: {type: array, minItems: 1, items: {$ref: "#/$defs/frequency_hz"}}

  trials:
    type: object
    additionalProperties: false
    required: [block_size, repeats_per_block, max_identical_stimulus_run, max_identical_factor_run, max_search_nodes]
    properties:
      block_size: {type: integer, minimum: 8}
      repeats_per_block: {type: integer, minimum: 1}
      max_identical_stimulus_run: {type: integer, minimum: 1}
      max_identical_factor_run: {type: integer, minimum: 1}
      max_search_nodes: {type: integer, minimum: 1000}

  session:
    type: object
    additionalProperties: false
    required: [lead_in_s, inter_trial_pause_s]
    properties:
      lead_in_s: {type: number, minimum: 0, maximum: 60}
      inter_trial_pause_s: {type: number, minimum: 0, maximum: 60}

  recordings:
    type: object
    additionalProperties: false
    required: [dir, channel, min_sample_rate_hz, align, sync_channel, alignment]
    properties:
      dir: {type: string}
      channel: {type: integer, minimum: 0}
      min_sample_rate_hz: {type: integer, minimum: 8000}
      align: {type: boolean}
      sync_channel: {type: [integer, "null"], minimum: 0}
      alignment:
        type: object
        additionalProperties: false
        required: [max_offset_s, hop_s, max_hz, template_lead_s, template_s, search_s, min_waveform_correlation,
                   max_residual_s,
                   voice_level_db, voice_lag_s, voice_search_s, voice_min_span_s, voice_max_residual_s,
                   exclusion_s, min_confidence]
        properties:
          max_offset_s: {type: number, exclusiveMinimum: 0, maximum: 36000}
          hop_s: {type: number, minimum: 0.001, maximum: 0.1}
          max_hz: {type: number, minimum: 500, maximum: 48000}
          template_lead_s: {type: number, minimum: 0, maximum: 60}
          template_s: {type: number, minimum: 5, maximum: 3600}
          search_s: {type: number, exclusiveMinimum: 0, maximum: 5}
          min_waveform_correlation: {type: number, minimum: 0, maximum: 1}
          max_residual_s: {type: number, exclusiveMinimum: 0, maximum: 1}
          voice_level_db: {type: number, exclusiveMinimum: 0, maximum: 80}
          voice_lag_s: {type: number, minimum: 0, maximum: 2}
          voice_search_s: {type: number, exclusiveMinimum: 0, maximum: 10}
          voice_min_span_s: {type: number, minimum: 0}
          voice_max_residual_s: {type: number, exclusiveMinimum: 0, maximum: 5}
          exclusion_s: {type: number, exclusiveMinimum: 0, maximum: 60}
          min_confidence: {type: number, minimum: 0, maximum: 1}

  # Sections of the later stages; each stage's owner defines its keys here.
  # >>> synthetic schema
  # Pairs are [min, max] (uniform draws or ranges), quadruples [mean, sd, min, max]
  # (clipped normal draws); the order inside them is checked by modallock.synthetic.
  synthetic:
    type: object
    additionalProperties: false
    required: [sample_rate_hz, truth_step_s, truth_extent_s, peak_amplitude, noise_floor_dbfs, aspiration_db,
               source, vocal_tract, voice, locking, not_full_probability, short_octaves, profiles, failures]
    properties:
      sample_rate_hz: {type: integer, minimum: 16000, maximum: 192000}
      truth_step_s: {type: number, minimum: 0.0005, maximum: 0.02}
      truth_extent_s: {type: number, minimum: 0, maximum: 5}
      peak_amplitude: {type: number, exclusiveMinimum: 0, maximum: 1}
      noise_floor_dbfs: {type: number, minimum: -140, maximum: -20}
      aspiration_db: {type: number, minimum: -120, maximum: 0}
      source:
        type: object
        additionalProperties: false
        required: [open_quotient, speed_quotient, harmonic_cutoff_hz]
        properties:
          open_quotient: &syn_pair_unit
            {type: array, minItems: 2, maxItems: 2, items: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}}
          speed_quotient: {type: array, minItems: 2, maxItems: 2, items: {type: number, exclusiveMinimum: 0, maximum: 10}}
          harmonic_cutoff_hz: {type: number, minimum: 1000, maximum: 96000}
      vocal_tract:
        type: object
        additionalProperties: false
        required: [formants_hz, formant_sd_hz, f1_range_hz, bandwidths_hz]
        properties:
          formants_hz: &syn_formant_map
            type: object
            additionalProperties: false
            required: [a, i]
            properties:
              a: &syn_formant_list {type: array, minItems: 1, maxItems: 8, items: {type: number, minimum: 0, maximum: 8000}}
              i: *syn_formant_list
          formant_sd_hz: *syn_formant_map
          f1_range_hz:
            type: object
            additionalProperties: false
            required: [a, i]
            properties:
              a: &syn_pair_hz {type: array, minItems: 2, maxItems: 2, items: {type: number, exclusiveMinimum: 0, maximum: 8000}}
              i: *syn_pair_hz
          bandwidths_hz: {type: array, minItems: 1, maxItems: 8, items: {type: number, exclusiveMinimum: 0, maximum: 2000}}
      voice:
        type: object
        additionalProperties: false
        required: [onset_lag_s, tracking_lag_s, tail_s, onset_ramp_s, offset_ramp_s, duration_scale, end_error_cents,
                   overshoot_cents, overshoot_decay_s, corner_s, warp_sd, warp_subject_sd, max_warp, drift_cents,
                   drift_cutoff_hz, vibrato_hz, vibrato_cents, range_limit_hz, range_knee_cents, jitter_cents,
                   level_sd_db, shimmer_db]
        properties:
          onset_lag_s: &syn_quad_s {type: array, minItems: 4, maxItems: 4, items: {type: number, minimum: 0, maximum: 2}}
          tracking_lag_s: *syn_quad_s
          tail_s: &syn_pair_s {type: array, minItems: 2, maxItems: 2, items: {type: number, minimum: 0, maximum: 2}}
          onset_ramp_s: {type: number, exclusiveMinimum: 0, maximum: 0.5}
          offset_ramp_s: {type: number, exclusiveMinimum: 0, maximum: 0.5}
          duration_scale: {type: array, minItems: 3, maxItems: 3, items: {type: number, minimum: 0, maximum: 3}}
          end_error_cents: &syn_pair_cents {type: array, minItems: 2, maxItems: 2, items: {type: number, minimum: 0, maximum: 1200}}
          overshoot_cents: *syn_pair_cents
          overshoot_decay_s: {type: number, exclusiveMinimum: 0, maximum: 1}
          corner_s: {type: number, minimum: 0, maximum: 0.5}
          warp_sd: {type: array, minItems: 1, maxItems: 8, items: {type: number, minimum: 0, maximum: 1}}
          warp_subject_sd: {type: number, minimum: 0, maximum: 1}
          max_warp: {type: number, minimum: 0, exclusiveMaximum: 1}
          drift_cents: {type: number, minimum: 0, maximum: 600}
          drift_cutoff_hz: {type: number, exclusiveMinimum: 0, maximum: 50}
          vibrato_hz: {type: array, minItems: 2, maxItems: 2, items: {type: number, minimum: 0, maximum: 20}}
          vibrato_cents: *syn_pair_cents
          range_limit_hz: *syn_pair_hz
          range_knee_cents: {type: number, minimum: 0, maximum: 600}
          jitter_cents: {type: number, minimum: 0, maximum: 100}
          level_sd_db: {type: number, minimum: 0, maximum: 20}
          shimmer_db: {type: number, minimum: 0, maximum: 10}
      locking:
        type: object
        additionalProperties: false
        required: [probability, size_hz, position_sd_cents, jump_s]
        properties:
          probability: {type: number, minimum: 0, maximum: 1}
          size_hz: {type: array, minItems: 4, maxItems: 4, items: {type: number, minimum: 0, maximum: 1000}}
          position_sd_cents: {type: number, minimum: 0, maximum: 1200}
          jump_s: {type: array, minItems: 2, maxItems: 2, items: {type: number, exclusiveMinimum: 0, maximum: 1}}
      not_full_probability: {type: number, minimum: 0, maximum: 1}
      short_octaves: {type: array, minItems: 2, maxItems: 2, items: {type: number, minimum: 0, maximum: 1}}
      profiles:
        type: object
        minProperties: 1
        propertyNames: {pattern: "^[A-Za-z0-9_-]+$"}
        additionalProperties:
          type: object
          additionalProperties: false
          required: [failure_fraction, failures]
          properties:
            failure_fraction: {type: number, minimum: 0, maximum: 1}
            failures:
              type: object
              additionalProperties: false
              properties:
                octave: &syn_weight {type: number, minimum: 0}
                static: *syn_weight
                undulating: *syn_weight
                narrow: *syn_weight
      failures:
        type: object
        additionalProperties: false
        required: [octave_shift, static_offset_cents, undulating_octaves, undulating_hz, undulating_centre_cents,
                   narrow_octaves, narrow_margin_octaves]
        properties:
          octave_shift: {enum: [-1, 1]}
          static_offset_cents: {type: number, minimum: 0, maximum: 1200}
          undulating_octaves: {type: array, minItems: 2, maxItems: 2, items: {type: number, minimum: 0, maximum: 1}}
          undulating_hz: {type: array, minItems: 2, maxItems: 2, items: {type: number, exclusiveMinimum: 0, maximum: 10}}
          undulating_centre_cents: {type: number, minimum: 0, maximum: 1200}
          narrow_octaves: {type: array, minItems: 2, maxItems: 2, items: {type: number, minimum: 0, maximum: 1}}
          narrow_margin_octaves: {type: number, minimum: 0, maximum: 1}
  # <<< synthetic schema
  # >>> analysis schema
  analysis:
    type: object
    additionalProperties: false
    required: [synthetic_recordings_dir, window, pitch, dr, exclusion, qualification, schedule_check, voicing,
               figures]
    properties:
      synthetic_recordings_dir: {type: string}
      window:
        type: object
        additionalProperties: false
        required: [margin_before_s, margin_after_s]
        properties:
          margin_before_s: {type: number, minimum: 0, maximum: 10}
          margin_after_s: {type: number, minimum: 0, maximum: 10}
      pitch:
        type: object
        additionalProperties: false
        required: [time_step_s, pitch_floor_hz, pitch_ceiling_hz, max_number_of_candidates, very_accurate,
                   silence_threshold, voicing_threshold, octave_cost, octave_jump_cost, voiced_unvoiced_cost]
        properties:
          time_step_s: {type: [number, "null"], exclusiveMinimum: 0, maximum: 0.1}
          pitch_floor_hz: {type: number, minimum: 20, maximum: 2000}
          pitch_ceiling_hz: {type: number, minimum: 40, maximum: 5000}
          max_number_of_candidates: {type: integer, minimum: 2, maximum: 100}
          very_accurate: {type: boolean}
          silence_threshold: {type: number, minimum: 0, maximum: 1}
          voicing_threshold: {type: number, minimum: 0, maximum: 1}
          octave_cost: {type: number, minimum: 0, maximum: 10}
          octave_jump_cost: {type: number, minimum: 0, maximum: 10}
          voiced_unvoiced_cost: {type: number, minimum: 0, maximum: 10}
      dr:
        type: object
        additionalProperties: false
        required: [gamma, n_bands, min_gamma_cents, treatment]
        properties:
          gamma: {type: number, exclusiveMinimum: 1, maximum: 2}
          n_bands: {type: integer, minimum: 1, maximum: 1000}
          min_gamma_cents: {type: number, minimum: 0, maximum: 1200}
          treatment:
            type: object
            additionalProperties: false
            required: [max_gap_s, octave_errors, octave_max_frames, octave_tolerance_cents]
            properties:
              max_gap_s: {type: number, minimum: 0}
              octave_errors: {enum: [drop, fix, keep]}
              octave_max_frames: {type: integer, minimum: 0, maximum: 100}
              octave_tolerance_cents: {type: number, minimum: 0, exclusiveMaximum: 600}
      exclusion:
        type: object
        additionalProperties: false
        required: [min_voiced_frames, clip_level, max_clipped_fraction, max_subject_clipped_fraction,
                   exclude_failed_glides]
        properties:
          min_voiced_frames: {type: integer, minimum: 1}
          clip_level: {type: number, exclusiveMinimum: 0, maximum: 1}
          max_clipped_fraction: {type: number, minimum: 0, maximum: 1}
          max_subject_clipped_fraction: {type: number, minimum: 0, maximum: 1}
          exclude_failed_glides: {type: boolean}
      qualification:
        type: object
        additionalProperties: false
        required: [pitch, octave_min_offset_octaves, min_reference_correlation, min_range_octaves,
                   range_quantiles, min_voiced_frames, max_failed_fraction]
        properties:
          pitch:
            type: object
            additionalProperties: false
            properties:
              time_step_s: {type: [number, "null"], exclusiveMinimum: 0, maximum: 0.1}
              pitch_floor_hz: {type: number, minimum: 20, maximum: 2000}
              pitch_ceiling_hz: {type: number, minimum: 40, maximum: 5000}
          octave_min_offset_octaves: {type: number, exclusiveMinimum: 0, maximum: 2}
          min_reference_correlation: {type: number, minimum: -1, maximum: 1}
          min_range_octaves: {type: number, minimum: 0, maximum: 2}
          range_quantiles:
            type: array
            minItems: 2
            maxItems: 2
            items: {type: number, minimum: 0, maximum: 1}
          min_voiced_frames: {type: integer, minimum: 1}
          max_failed_fraction: {type: number, minimum: 0, maximum: 1}
      schedule_check:
        type: object
        additionalProperties: false
        required: [lead_s, frame_s, level_db, voice_onset_s, direction_correlation, max_disagreeing_fraction]
        properties:
          lead_s: {type: number, minimum: 0, maximum: 10}
          frame_s: {type: number, minimum: 0.001, maximum: 0.2}
          level_db: {type: number, exclusiveMinimum: 0, maximum: 80}
          voice_onset_s: {type: array, minItems: 2, maxItems: 2, items: {type: number, minimum: -10, maximum: 10}}
          direction_correlation: {type: number, minimum: 0, maximum: 1}
          max_disagreeing_fraction: {type: number, minimum: 0, maximum: 1}
      voicing:
        type: object
        additionalProperties: false
        required: [highpass_hz, highpass_order, hum_max_hz, hum_search_hz, floor_percentile, floor_margin_db]
        properties:
          highpass_hz: {type: number, minimum: 1, maximum: 1000}
          highpass_order: {type: integer, minimum: 1, maximum: 8}
          hum_max_hz: {type: number, minimum: 0, maximum: 2000}
          hum_search_hz: {type: number, minimum: 0, maximum: 5}
          floor_percentile: {type: number, minimum: 0, maximum: 50}
          floor_margin_db: {type: number, minimum: 0, maximum: 60}
      figures:
        type: object
        additionalProperties: false
        required: [columns, dpi, page_columns, page_dpi]
        properties:
          columns: {type: integer, minimum: 1, maximum: 50}
          dpi: {type: integer, minimum: 20, maximum: 600}
          page_columns: {type: integer, minimum: 1, maximum: 10}
          page_dpi: {type: integer, minimum: 50, maximum: 300}
  # <<< analysis schema
  # >>> stats schema
  # >>> formants schema
  formants:
    type: object
    additionalProperties: false
    required: [frame_step_s, n_periods, max_hz, floor_margin_db, min_harmonics, min_frames, max_clipped_fraction,
               source_degree, prior_hz, prior_bandwidths_hz, f1_search_hz, f2_search_hz, n_f1_starts, n_pooled_starts, formant_bounds_hz,
               bandwidth_bounds_hz, glide_f1_range, glide_f1_starts, max_iter, bootstrap, model_spread, misfit, burg, figure, locking]
    properties:
      frame_step_s: {type: number, exclusiveMinimum: 0, maximum: 1}
      n_periods: {type: number, minimum: 2, maximum: 20}
      max_hz: {$ref: "#/$defs/frequency_hz"}
      floor_margin_db: {type: number, minimum: 0, maximum: 60}
      min_harmonics: {type: integer, minimum: 2, maximum: 100}
      min_frames: {type: integer, minimum: 1}
      max_clipped_fraction: {type: number, minimum: 0, maximum: 1}
      source_degree: {type: integer, minimum: 0, maximum: 8}
      prior_hz:
        type: object
        required: [default]
        additionalProperties: {type: array, minItems: 3, maxItems: 3, items: {$ref: "#/$defs/frequency_hz"}}
      prior_bandwidths_hz: {type: array, minItems: 3, maxItems: 3, items: {$ref: "#/$defs/frequency_hz"}}
      f1_search_hz: {type: array, minItems: 2, maxItems: 2, items: {$ref: "#/$defs/frequency_hz"}}
      f2_search_hz: {type: array, minItems: 2, maxItems: 2, items: {$ref: "#/$defs/frequency_hz"}}
      n_f1_starts: {type: integer, minimum: 1, maximum: 200}
      n_pooled_starts:
        type: object
        additionalProperties: false
        required: [prior, searched]
        properties:
          prior: {type: integer, minimum: 1, maximum: 200}
          searched: {type: integer, minimum: 1, maximum: 200}
      formant_bounds_hz: {type: array, minItems: 2, maxItems: 2, items: {$ref: "#/$defs/frequency_hz"}}
      bandwidth_bounds_hz: {type: array, minItems: 2, maxItems: 2, items: {$ref: "#/$defs/frequency_hz"}}
      glide_f1_range: {type: array, minItems: 2, maxItems: 2, items: {$ref: "#/$defs/positive"}}
      glide_f1_starts: {type: array, minItems: 1, items: {$ref: "#/$defs/positive"}}
      max_iter: {type: integer, minimum: 1, maximum: 10000}
      bootstrap:
        type: object
        additionalProperties: false
        required: [n_resamples, level, block_s]
        properties:
          n_resamples: {type: integer, minimum: 10, maximum: 100000}
          level: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
          block_s: {type: number, exclusiveMinimum: 0, maximum: 10}
      model_spread:
        type: object
        additionalProperties: false
        required: [source_degrees, max_hz, max_iter]
        properties:
          source_degrees: {type: array, items: {type: integer, minimum: 0, maximum: 8}}
          max_hz: {type: array, items: {$ref: "#/$defs/frequency_hz"}}
          max_iter: {type: integer, minimum: 1, maximum: 10000}
      misfit:
        type: object
        additionalProperties: false
        required: [bands_per_octave]
        properties:
          bands_per_octave: {type: integer, minimum: 0, maximum: 48}
      burg:
        type: object
        additionalProperties: false
        required: [time_step_s, max_number_of_formants, maximum_formant_hz, window_length_s, pre_emphasis_from_hz]
        properties:
          time_step_s: {type: number, exclusiveMinimum: 0, maximum: 1}
          max_number_of_formants: {type: number, minimum: 1, maximum: 10}
          maximum_formant_hz: {$ref: "#/$defs/frequency_hz"}
          window_length_s: {type: number, exclusiveMinimum: 0, maximum: 1}
          pre_emphasis_from_hz: {type: number, minimum: 0}
      figure:
        type: object
        additionalProperties: false
        required: [max_points, dpi]
        properties:
          max_points: {type: integer, minimum: 10}
          dpi: {type: integer, minimum: 10, maximum: 600}
      locking:
        type: object
        additionalProperties: false
        required: [lock_tolerance, jump_band, jump_window_s, max_gap_s]
        properties:
          lock_tolerance: {type: number, exclusiveMinimum: 0, maximum: 0.5}
          jump_band: {type: number, exclusiveMinimum: 0, maximum: 0.5}
          jump_window_s: {type: number, exclusiveMinimum: 0, maximum: 1}
          max_gap_s: {type: number, minimum: 0, maximum: 1}
  # <<< formants schema
  stats:
    type: object
    additionalProperties: false
    required: [nominal_dr, min_subjects, table_digits, ttests, lme, model_selection]
    properties:
      nominal_dr: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
      min_subjects: {type: integer, minimum: 2}
      table_digits: {type: integer, minimum: 1, maximum: 8}
      ttests:
        type: object
        additionalProperties: false
        required: [power_effect_dr, power_alpha, power_target]
        properties:
          power_effect_dr: {type: number, exclusiveMinimum: 0, maximum: 1}
          power_alpha: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
          power_target: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
      lme:
        type: object
        additionalProperties: false
        required: [optimizers, loglik_tolerance]
        properties:
          optimizers:
            type: array
            minItems: 1
            items: {enum: [bfgs, powell, nm, cg, lbfgs]}
          loglik_tolerance: {type: number, exclusiveMinimum: 0, maximum: 1}
      model_selection:
        type: object
        additionalProperties: false
        required: [alpha]
        properties:
          alpha: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
  montecarlo:
    type: object
    additionalProperties: false
    required: [seed, n_tokens, mu_hz, sigma_hz, jump_hz, f_low_hz, gamma, glide_hz, sweep]
    properties:
      seed: {type: integer, minimum: 0}
      n_tokens: {type: integer, minimum: 2, maximum: 100000000}
      mu_hz: {type: array, minItems: 1, items: {$ref: "#/$defs/frequency_hz"}}
      sigma_hz: {type: number, minimum: 0, maximum: 1000}
      jump_hz: {type: number, exclusiveMinimum: 0, maximum: 1000}
      f_low_hz: {$ref: "#/$defs/frequency_hz"}
      gamma: {type: number, exclusiveMinimum: 1, maximum: 2}
      glide_hz:
        type: array
        minItems: 2
        maxItems: 2
        items: {$ref: "#/$defs/frequency_hz"}
      sweep:
        type: object
        additionalProperties: false
        required: [mu_start_hz, mu_stop_hz, mu_step_hz, jump_hz, n_tokens]
        properties:
          mu_start_hz: {$ref: "#/$defs/frequency_hz"}
          mu_stop_hz: {$ref: "#/$defs/frequency_hz"}
          mu_step_hz: {type: number, exclusiveMinimum: 0}
          jump_hz: {type: array, minItems: 1, items: {type: number, exclusiveMinimum: 0, maximum: 1000}}
          n_tokens: {type: integer, minimum: 2, maximum: 100000000}
  # <<< stats schema
  # >>> simulator schema
  simulator:
    type: object
    additionalProperties: false
    required: [dt_s, n_elements, sound_speed_m_s, air_density_kg_m3, settle_s, settle_ramp_s, folds, flow, tract,
               damping_controller, stability, initial, calibration, tracking, jumps, glides,
               predicted_vowels, spectrogram, wav_peak, physics]
    properties:
      source: {enum: [paper, interactive, twomass]}
      sources: {type: array, minItems: 1, uniqueItems: true, items: {enum: [paper, interactive, twomass]}}
      variants:
        type: object
        additionalProperties: false
        properties:
          interactive: {type: object}
          twomass: {type: object}
      two_mass:
        type: object
        additionalProperties: false
        required: [glottal_length_mm, reference_length_mm, masses_g, springs_n_m, coupling_n_m, thickness_mm,
                   damping_ratio_open, damping_ratio_contact, spring_cubic_per_cm2, contact_stiffness_ratio,
                   contact_cubic_per_cm2, rest_area_cm2, entrance_loss, flow_step]
        properties:
          glottal_length_mm: {type: number, exclusiveMinimum: 0, maximum: 30}
          reference_length_mm: {type: number, exclusiveMinimum: 0, maximum: 30}
          masses_g: &pair_positive {type: array, minItems: 2, maxItems: 2, items: {type: number, exclusiveMinimum: 0}}
          springs_n_m: *pair_positive
          coupling_n_m: {type: number, minimum: 0}
          thickness_mm: *pair_positive
          damping_ratio_open: *pair_positive
          damping_ratio_contact: *pair_positive
          spring_cubic_per_cm2: &pair_nonneg {type: array, minItems: 2, maxItems: 2, items: {type: number, minimum: 0}}
          contact_stiffness_ratio: *pair_positive
          contact_cubic_per_cm2: *pair_nonneg
          rest_area_cm2: {type: number, exclusiveMinimum: 0, maximum: 1}
          entrance_loss: {type: number, minimum: 0, maximum: 2}
          flow_step: {enum: [trapezoidal, backward_euler]}
      physics:
        type: object
        additionalProperties: false
        required: [window_s, closed_below_mm, perturbation, limits]
        properties:
          window_s: {type: number, exclusiveMinimum: 0, maximum: 10}
          closed_below_mm: {type: number, minimum: 0, maximum: 1}
          perturbation: {type: number, exclusiveMinimum: 0, maximum: 1.0e-3}
          limits:
            type: object
            additionalProperties: false
            required: [power_ratio_max, pc_rms_over_psub_max, velocity_over_bernoulli_max, fold_overlap_max_mm,
                       damping_ratio_max, beta_limit_fraction_max, chaos_f0_diff_hz, chaos_voicing_flips_max,
                       step_jump_diff_hz, step_f0_diff_hz, step_voicing_mismatch_max]
            properties:
              power_ratio_max: {type: number, exclusiveMinimum: 0}
              pc_rms_over_psub_max: {type: number, exclusiveMinimum: 0}
              velocity_over_bernoulli_max: {type: number, exclusiveMinimum: 0}
              fold_overlap_max_mm: {type: number, minimum: 0}
              damping_ratio_max: {type: number, exclusiveMinimum: 0}
              chaos_f0_diff_hz: {type: number, minimum: 0}
              beta_limit_fraction_max: {type: number, minimum: 0, maximum: 1}
              chaos_voicing_flips_max: {type: integer, minimum: 0}
              step_jump_diff_hz: {type: number, minimum: 0}
              step_f0_diff_hz: {type: number, minimum: 0}
              step_voicing_mismatch_max: {type: number, minimum: 0, maximum: 1}
      population:
        type: object
        additionalProperties: false
        required: [n_draws, seed, f1_i_range_hz, p_sub_range_pa, n_bootstrap]
        properties:
          n_draws: {type: integer, minimum: 1, maximum: 10000}
          seed: {type: integer, minimum: 0}
          f1_i_range_hz: {type: array, minItems: 2, maxItems: 2, items: {$ref: "#/$defs/frequency_hz"}}
          p_sub_range_pa: {type: array, minItems: 2, maxItems: 2, items: {type: number, exclusiveMinimum: 0}}
          n_bootstrap: {type: integer, minimum: 100}
      damping:
        type: object
        additionalProperties: false
        required: [mode, damping_ratio, update_s, beta_kg_s]
        properties:
          mode: {enum: [damping_ratio, constant]}
          damping_ratio: {type: number, exclusiveMinimum: 0, maximum: 2}
          update_s: {type: number, exclusiveMinimum: 0, maximum: 10}
          beta_kg_s: {type: number, exclusiveMinimum: 0}
      dt_s: {type: number, exclusiveMinimum: 0, maximum: 1.0e-3}
      n_elements: {type: integer, minimum: 4, maximum: 2000}
      sound_speed_m_s: {type: number, minimum: 200, maximum: 500}
      air_density_kg_m3: {type: number, exclusiveMinimum: 0, maximum: 5}
      settle_s: {type: number, minimum: 0, maximum: 10}
      settle_ramp_s: {type: number, exclusiveMinimum: 0, maximum: 10}
      folds:
        type: object
        additionalProperties: false
        required: [male_total_mass_g, male_spring_sum_n_m, scale_lambda, scale_alpha, mass_fractions,
                   spring_fractions, length_mm, spring_offset_mm, width_mm, h0_mm, h1_mm,
                   rest_opening_mm, hertz_n_m1_5]
        properties:
          male_total_mass_g: {type: number, exclusiveMinimum: 0, maximum: 10}
          male_spring_sum_n_m: {type: number, exclusiveMinimum: 0, maximum: 1.0e+5}
          scale_lambda: {type: number, exclusiveMinimum: 0, maximum: 2}
          scale_alpha: {type: number, minimum: 2, maximum: 3}
          mass_fractions: {type: array, minItems: 3, maxItems: 3, items: {type: number, minimum: 0, maximum: 1}}
          spring_fractions: {type: array, minItems: 2, maxItems: 2, items: {type: number, minimum: 0, maximum: 1}}
          length_mm: {type: number, exclusiveMinimum: 0, maximum: 50}
          spring_offset_mm: {type: number, minimum: 0, maximum: 25}
          width_mm: {type: number, exclusiveMinimum: 0, maximum: 50}
          h0_mm: {type: number, exclusiveMinimum: 0, maximum: 50}
          h1_mm: {type: number, exclusiveMinimum: 0, maximum: 50}
          rest_opening_mm: {type: number, minimum: -5, maximum: 5}
          hertz_n_m1_5: {type: number, minimum: 0}
      flow:
        type: object
        additionalProperties: false
        required: [subglottal_pressure_pa, inertia_coefficient_kg_m4, loss_coefficient_pa_m2_s]
        properties:
          subglottal_pressure_pa: {type: number, exclusiveMinimum: 0, maximum: 1.0e+4}
          inertia_coefficient_kg_m4: {type: number, exclusiveMinimum: 0}
          loss_coefficient_pa_m2_s: {type: number, exclusiveMinimum: 0}
          viscosity_pa_s: {type: number, exclusiveMinimum: 0, maximum: 1.0e-3}
          kinetic_coefficient: {type: number, minimum: 0, maximum: 5}
      tract:
        type: object
        additionalProperties: false
        required: [lip_resistance_theta, inlet_volume_flow_matched, vowels]
        properties:
          lip_resistance_theta: {type: number, exclusiveMinimum: 0}
          inlet_volume_flow_matched: {type: boolean}
          wall:
            type: object
            additionalProperties: false
            required: [closed_tract_resonance_hz, resistance_over_mass_s]
            properties:
              closed_tract_resonance_hz: {type: number, minimum: 0, maximum: 1000}
              resistance_over_mass_s: {type: number, minimum: 0, maximum: 1.0e+5}
          vowels:
            type: object
            minProperties: 1
            additionalProperties:
              type: object
              additionalProperties: false
              required: [file, length_scale]
              properties:
                file: {type: string, pattern: "\\.csv$"}
                length_scale: {type: number, exclusiveMinimum: 0, maximum: 5}
                area_scale: {type: number, exclusiveMinimum: 0, maximum: 10}
                standin_for: {type: string}
      damping_controller:
        type: object
        additionalProperties: false
        required: [target_amplitude_mm, beta_initial_kg_s, beta_scale_kg_s, proportional_gain, integral_gain, envelope_s,
                   update_s, beta_min_kg_s, beta_max_kg_s]
        properties:
          target_amplitude_mm: {type: number, exclusiveMinimum: 0, maximum: 5}
          beta_initial_kg_s: {type: number, exclusiveMinimum: 0}
          beta_scale_kg_s: {type: number, exclusiveMinimum: 0}
          proportional_gain: {type: number, minimum: 0, maximum: 100}
          integral_gain: {type: number, minimum: 0, maximum: 100}
          envelope_s: {type: number, exclusiveMinimum: 0, maximum: 1}
          update_s: {type: number, exclusiveMinimum: 0, maximum: 10}
          beta_min_kg_s: {type: number, exclusiveMinimum: 0}
          beta_max_kg_s: {type: number, exclusiveMinimum: 0}
      stability:
        type: object
        additionalProperties: false
        required: [opening_limit_mm, pressure_limit_pa]
        properties:
          opening_limit_mm: {type: number, exclusiveMinimum: 0}
          pressure_limit_pa: {type: number, exclusiveMinimum: 0}
      initial:
        type: object
        additionalProperties: false
        required: [displacement_mm]
        properties:
          displacement_mm: {type: number, minimum: 0, maximum: 5}
      calibration:
        type: object
        additionalProperties: false
        required: [vowel, p_min, p_max, n_points, settle_s, glide_s]
        properties:
          vowel: {type: string}
          calibrated_by: {enum: [paper, interactive, twomass]}
          p_min: {type: number, exclusiveMinimum: 0}
          p_max: {type: number, exclusiveMinimum: 0}
          n_points: {type: integer, minimum: 3, maximum: 1000}
          settle_s: {type: number, minimum: 0, maximum: 10}
          glide_s: {type: number, exclusiveMinimum: 0, maximum: 600}
      tracking:
        type: object
        additionalProperties: false
        required: [time_step_s, floor_hz, ceiling_hz, voicing_threshold, octave_jump_cost]
        properties:
          time_step_s: {type: number, exclusiveMinimum: 0, maximum: 0.1}
          floor_hz: {$ref: "#/$defs/frequency_hz"}
          ceiling_hz: {$ref: "#/$defs/frequency_hz"}
          voicing_threshold: {type: number, minimum: 0, maximum: 1}
          octave_jump_cost: {type: number, minimum: 0, maximum: 10}
      jumps:
        type: object
        additionalProperties: false
        required: [jump_min_hz, jump_window_s, jump_context_s, leave_tolerance, sustain_window_s, sustain_fraction]
        properties:
          jump_min_hz: {type: number, exclusiveMinimum: 0}
          jump_window_s: {type: number, exclusiveMinimum: 0, maximum: 1}
          jump_context_s: {type: number, exclusiveMinimum: 0, maximum: 1}
          leave_tolerance: {type: number, exclusiveMinimum: 0, maximum: 1}
          sustain_window_s: {type: number, exclusiveMinimum: 0, maximum: 10}
          sustain_fraction: {type: number, minimum: 0, maximum: 1}
      glides:
        type: object
        minProperties: 1
        propertyNames: {pattern: "^[A-Za-z0-9_-]+$"}
        additionalProperties:
          type: object
          additionalProperties: false
          required: [vowel, f_start_hz, f_end_hz, duration_s, feedback]
          properties:
            vowel: {type: string}
            f_start_hz: {$ref: "#/$defs/frequency_hz"}
            f_end_hz: {$ref: "#/$defs/frequency_hz"}
            duration_s: {type: number, exclusiveMinimum: 0, maximum: 120}
            feedback: {type: boolean}
            law: {enum: [linear, log]}
            settle_from_hz: {$ref: "#/$defs/frequency_hz"}
      predicted_vowels: {type: array, items: {enum: [a, i]}}
      spectrogram:
        type: object
        additionalProperties: false
        required: [window_s, max_hz, dynamic_range_db]
        properties:
          window_s: {type: number, exclusiveMinimum: 0, maximum: 1}
          max_hz: {$ref: "#/$defs/frequency_hz"}
          dynamic_range_db: {type: number, exclusiveMinimum: 0, maximum: 200}
      wav_peak: {type: number, exclusiveMinimum: 0, maximum: 1}
      vtl:
        type: object
        additionalProperties: false
        required: [speaker, glottis_model, glottis_shape, settle_s, runs, f1_search_hz, transfer_function_samples,
                   pitch, subharmonic_ratio, jumps, lock_tolerance, wav_peak]
        properties:
          in_comparison: {type: boolean}
          speaker: {type: string, minLength: 1}
          glottis_model: {enum: ["Geometric glottis", "Two-mass model", "Triangular glottis"]}
          glottis_shape: {type: string, minLength: 1}
          settle_s: {type: number, minimum: 0, maximum: 10}
          runs:
            type: object
            minProperties: 1
            propertyNames: {pattern: "^[A-Za-z0-9_-]+$"}
            additionalProperties:
              type: object
              additionalProperties: false
              required: [tract_shape, f_low_hz, f_high_hz, duration_s]
              properties:
                tract_shape: {type: string, minLength: 1}
                f_low_hz: {type: number, minimum: 40, maximum: 600}
                f_high_hz: {type: number, minimum: 40, maximum: 600}
                duration_s: {type: number, exclusiveMinimum: 0, maximum: 60}
          f1_search_hz: {type: array, minItems: 2, maxItems: 2, items: {$ref: "#/$defs/frequency_hz"}}
          transfer_function_samples: {type: integer, minimum: 512, maximum: 16384}
          pitch:
            type: object
            additionalProperties: false
            required: [time_step_s, pitch_floor_hz, pitch_ceiling_hz, max_number_of_candidates, very_accurate,
                       silence_threshold, voicing_threshold, octave_cost, octave_jump_cost, voiced_unvoiced_cost]
            properties:
              time_step_s: {type: [number, "null"], minimum: 0, maximum: 0.1}
              pitch_floor_hz: {$ref: "#/$defs/frequency_hz"}
              pitch_ceiling_hz: {$ref: "#/$defs/frequency_hz"}
              max_number_of_candidates: {type: integer, minimum: 2, maximum: 100}
              very_accurate: {type: boolean}
              silence_threshold: {type: number, minimum: 0, maximum: 1}
              voicing_threshold: {type: number, minimum: 0, maximum: 1}
              octave_cost: {type: number, minimum: 0, maximum: 1}
              octave_jump_cost: {type: number, minimum: 0, maximum: 10}
              voiced_unvoiced_cost: {type: number, minimum: 0, maximum: 10}
          subharmonic_ratio: {type: number, exclusiveMinimum: 0, maximum: 1}
          jumps:
            type: object
            additionalProperties: false
            required: [jump_min_hz, jump_window_s, jump_context_s, leave_tolerance]
            properties:
              jump_min_hz: {type: number, exclusiveMinimum: 0}
              jump_window_s: {type: number, exclusiveMinimum: 0, maximum: 1}
              jump_context_s: {type: number, exclusiveMinimum: 0, maximum: 1}
              leave_tolerance: {type: number, exclusiveMinimum: 0, maximum: 1}
          lock_tolerance: {type: number, exclusiveMinimum: 0, maximum: 1}
          wav_peak: {type: number, exclusiveMinimum: 0, maximum: 1}
  # <<< simulator schema
  report:
    type: object
    additionalProperties: false
    required: [locking_sketch, phi_bound_glides, agreement, decimals]
    properties:
      locking_sketch:
        type: object
        additionalProperties: false
        required: [rise, fall]
        properties:
          rise: {type: string}
          fall: {type: string}
      phi_bound_glides: {type: array, items: {type: string}}
      agreement:
        type: object
        additionalProperties: false
        required: [z_within]
        properties:
          z_within: {type: number, exclusiveMinimum: 0, maximum: 10}
      decimals:
        type: object
        additionalProperties: false
        required: [dr, p, t, hz, z, seconds, ratio, mm, general]
        properties:
          dr: {type: integer, minimum: 0, maximum: 8}
          p: {type: integer, minimum: 1, maximum: 8}
          t: {type: integer, minimum: 0, maximum: 8}
          hz: {type: integer, minimum: 0, maximum: 8}
          z: {type: integer, minimum: 0, maximum: 8}
          seconds: {type: integer, minimum: 0, maximum: 8}
          ratio: {type: integer, minimum: 0, maximum: 8}
          mm: {type: integer, minimum: 0, maximum: 8}
          general: {type: integer, minimum: 1, maximum: 8}
  insilico:
    type: object
    additionalProperties: false
    required: [source, counter_pressure, singers, n_blocks, seed, delay_s, gains, control_interval_s,
               max_correction_cents, heard, truth,
               voice, recording, exclusions_sheet, paper_vowel_effect, paper_vowel_effect_se]
    properties:
      source: {enum: [paper, interactive, twomass]}
      counter_pressure: {type: boolean}
      singers: {type: integer, minimum: 1, maximum: 200}
      n_blocks: {type: array, minItems: 1, items: {type: integer, minimum: 1, maximum: 20}}
      seed: {type: integer, minimum: 0}
      delay_s: {type: number, minimum: 0, maximum: 1}
      gains: {type: array, minItems: 1, items: {type: number, minimum: 0, maximum: 1000}}
      control_interval_s: {type: number, exclusiveMinimum: 0, maximum: 0.1}
      max_correction_cents: {type: number, minimum: 0, maximum: 2400}
      heard:
        type: object
        additionalProperties: false
        required: [window_s, smooth_s, min_amplitude_mm]
        properties:
          window_s: {type: number, exclusiveMinimum: 0, maximum: 1}
          smooth_s: {type: number, exclusiveMinimum: 0, maximum: 1}
          min_amplitude_mm: {type: number, exclusiveMinimum: 0}
      truth:
        type: object
        additionalProperties: false
        required: [level_window_s, cycle_window_s]
        properties:
          level_window_s: {type: number, exclusiveMinimum: 0, maximum: 0.1}
          cycle_window_s: {type: number, exclusiveMinimum: 0, maximum: 0.1}
      voice:
        type: object
        additionalProperties: false
        required: [f1_range_hz, p_sub_range_pa]
        properties:
          f1_range_hz:
            type: object
            additionalProperties: false
            required: [i, a]
            properties:
              i: {type: array, minItems: 2, maxItems: 2, items: {$ref: "#/$defs/frequency_hz"}}
              a: {type: array, minItems: 2, maxItems: 2, items: {$ref: "#/$defs/frequency_hz"}}
          p_sub_range_pa: {type: array, minItems: 2, maxItems: 2, items: {type: number, exclusiveMinimum: 0}}
      recording:
        type: object
        additionalProperties: false
        required: [sample_rate_hz, peak_amplitude, noise_floor_dbfs]
        properties:
          sample_rate_hz: {type: integer, minimum: 8000}
          peak_amplitude: {type: number, exclusiveMinimum: 0, maximum: 1}
          noise_floor_dbfs: {type: number, maximum: 0}
      exclusions_sheet: {type: string}
      paper_vowel_effect: {type: number}
      paper_vowel_effect_se: {type: number, exclusiveMinimum: 0}
