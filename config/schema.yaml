$schema: "https://json-schema.org/draft/2020-12/schema"
description: >
  Schema of config/config.yaml. Every section forbids unknown keys, so a mistyped
  key stops the run with a message naming it.
type: object
additionalProperties: false
required: [subjects_sheet, seed, stimuli, trials, session, recordings]

$defs:
  positive: {type: number, exclusiveMinimum: 0}
  nonnegative: {type: number, minimum: 0}
  frequency_hz: {type: number, exclusiveMinimum: 0, maximum: 20000}

properties:
  subjects_sheet: {type: string}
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
    required: [dir, channel, min_sample_rate_hz]
    properties:
      dir: {type: string}
      channel: {type: integer, minimum: 0}
      min_sample_rate_hz: {type: integer, minimum: 8000}

  # Sections of the later stages; each stage's owner defines its keys here.
  # >>> synthetic schema
  synthetic: {type: object}
  # <<< synthetic schema
  # >>> analysis schema
  analysis: {type: object}
  # <<< analysis schema
  # >>> stats schema
  stats: {type: object}
  montecarlo: {type: object}
  # <<< stats schema
  # >>> simulator schema
  simulator: {type: object}
  # <<< simulator schema
