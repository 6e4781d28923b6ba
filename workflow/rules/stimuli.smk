# Stage 1 -- what is played to a subject (paper, "Glide imitation stimuli" and
# "Experimental setup"): reference glides and cues, one trial list per subject, and
# the session playback (WAV + schedule in the trials.csv format) per real subject.


# The stimuli values a session's schedule is made of (onsets from the cue and glide
# durations at the sample rate): the session playback and the synthetic subjects read these.
SCHEDULE_STIMULI = ("sample_rate_hz", "glide", "cue.vowel_s", "cue.n_beeps", "cue.beep_s", "cue.beep_silence_s")


rule stimuli:
    input:
        code=script_code("stimuli.py"),
    output:
        manifest="stimuli/manifest.csv",
        wavs=expand("stimuli/glides/glide_{direction}_{speed}.wav", direction=["fall", "rise"], speed=["fast", "slow"])
        + expand("stimuli/cues/cue_{vowel}_{direction}.wav", vowel=["a", "i"], direction=["fall", "rise"]),
    log:
        "logs/stimuli/stimuli.log",
    conda:
        CONDA_ENV
    params:
        # every sound is made here: the whole section
        stimuli=config["stimuli"],
    script:
        "../scripts/stimuli.py"


rule trial_list:
    input:
        code=script_code("trial_list.py"),
    output:
        "stimuli/trial_lists/{subject}.csv",
    log:
        "logs/stimuli/trial_list_{subject}.log",
    conda:
        CONDA_ENV
    params:
        n_blocks=lambda w: int(SUBJECTS.loc[w.subject, "n_blocks"]),
        seed=lambda w: subject_seed_of(w.subject),
        trials=config["trials"],  # the design's constraints and the search budget: all of it
    script:
        "../scripts/trial_list.py"


rule session_playback:
    input:
        manifest="stimuli/manifest.csv",
        trial_list="stimuli/trial_lists/{subject}.csv",
        code=script_code("session_playback.py"),
    output:
        wav="stimuli/sessions/{subject}.wav",
        schedule="stimuli/sessions/{subject}.csv",
    log:
        "logs/stimuli/session_{subject}.log",
    conda:
        CONDA_ENV
    params:
        stimuli=pick_config(*SCHEDULE_STIMULI, under="stimuli"),
        session=config["session"],
    script:
        "../scripts/session_playback.py"


rule stimuli_figures:
    input:
        manifest="stimuli/manifest.csv",
        trial_lists=expand("stimuli/trial_lists/{subject}.csv", subject=TRIAL_LIST_SUBJECTS),
        code=script_code("stimuli_figures.py"),
    output:
        glides=report(
            "results/figures/stimuli/reference_glides.png",
            category=REPORT["stimuli"],
            caption="../report/reference_glides.rst",
        ),
        summary=report(
            "results/stimuli/trial_list_summary.csv",
            category=REPORT["stimuli"],
            caption="../report/trial_list_summary.rst",
        ),
        counts=report(
            "results/stimuli/condition_counts.csv",
            category=REPORT["stimuli"],
            caption="../report/condition_counts.rst",
        ),
    log:
        "logs/stimuli/stimuli_figures.log",
    conda:
        CONDA_ENV
    params:
        stimuli=pick_config("glide", under="stimuli"),
        # the design's constraints, not the search budget
        trials=pick_config(
            "block_size", "repeats_per_block", "max_identical_stimulus_run", "max_identical_factor_run", under="trials"
        ),
        subjects=TRIAL_LIST_SUBJECTS,
    script:
        "../scripts/stimuli_figures.py"


wildcard_constraints:
    subject=r"[A-Za-z0-9][A-Za-z0-9_-]*",


STIMULI_TARGETS = (
    ["stimuli/manifest.csv"]
    + expand("stimuli/trial_lists/{subject}.csv", subject=TRIAL_LIST_SUBJECTS)
    + expand("stimuli/sessions/{subject}.{ext}", subject=PLAYBACK_SUBJECTS, ext=["wav", "csv"])
    + ["results/figures/stimuli/reference_glides.png", "results/stimuli/trial_list_summary.csv"]
)
ALL_TARGETS.extend(STIMULI_TARGETS)


rule stage_stimuli:
    input:
        STIMULI_TARGETS,
    # `snakemake --cores 2 stage_stimuli` makes (or updates) this stage only.
    localrule: True
