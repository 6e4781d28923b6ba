# Stage formants -- F1 from the glides themselves (paper, "Glide production experiment":
# the f0-F1 crossing "remains a difficult estimation problem"). One job per subject reads
# what the analysis stage has (the recording, chopped into the same glide windows, its
# Praat f0 track and TextGrid) and writes the subject's F1 per glide and pooled per vowel,
# by the sweep fit and by Praat's Burg tracker, what f0 does where it meets F1 in each of
# her glides, and her TextGrid with an F1 tier; one job stacks the subjects' F1; one joins
# the measures to the DR's glide table (results/glides/all.csv), with the DR's Table 1 and
# mixed model on the lock duration (docs/formants.md). The statistics read the DR's table
# (results/glides/dr.csv), so nothing here reruns them.


rule formants_subject:
    input:
        recording=lambda w: RECORDING_FILES[w.subject],
        aligned=lambda w: (
            [f"results/alignment/{w.subject}_trials.csv"] if ALIGN and w.subject in RECORDED_SUBJECTS else []
        ),
        f0="results/f0/{subject}.csv",
        textgrid="results/textgrids/dr/{subject}.TextGrid",
        code=script_code("formants_subject.py"),
    output:
        table="results/formants/{subject}.csv",
        levels="results/formants/levels/{subject}.csv",
        glides="results/formants/glides/{subject}.csv",
        textgrid="results/textgrids/{subject}.TextGrid",
    log:
        "logs/formants/{subject}.log",
    benchmark:
        "benchmarks/formants_subject/{subject}.tsv"
    wildcard_constraints:
        subject=ANALYSIS_SUBJECT_RE,
    conda:
        CONDA_ENV
    params:
        folder=lambda w: FOLDER[w.subject],
        # the content of every file read: a replaced recording reruns, whatever its time stamp
        content=lambda w: (
            content_digest(RECORDING_FILES[w.subject], DIGEST_CACHE) if w.subject in RECORDED_SUBJECTS else {}
        ),
        recordings=pick_config("channel", "min_sample_rate_hz", under="recordings"),
        stimuli=pick_config("glide", under="stimuli"),
        window=config["analysis"]["window"],
        clip_level=config["analysis"]["exclusion"]["clip_level"],
        # the figure's size of the harmonic levels, not its resolution
        formants=pick_config(*(k for k in config["formants"] if k != "figure"), "figure.max_points", under="formants"),
        seed=config["seed"],
    script:
        "../scripts/formants_subject.py"


rule formants_figure:
    input:
        levels="results/formants/levels/{subject}.csv",
        table="results/formants/{subject}.csv",
        code=script_code("formants_figure.py"),
    output:
        report(
            "results/figures/formants/{subject}.png",
            category=REPORT["subjects"],
            subcategory="{subject}",
            labels={"glides": "F1 from the glides"},
            caption="../report/subject_formants.rst",
        ),
    log:
        "logs/formants/figure_{subject}.log",
    benchmark:
        "benchmarks/formants_figure/{subject}.tsv"
    wildcard_constraints:
        subject=ANALYSIS_SUBJECT_RE,
    conda:
        CONDA_ENV
    params:
        figure=pick_config("dpi", under="formants.figure"),
    script:
        "../scripts/formants_figure.py"


rule formants_aggregate:
    input:
        subjects=expand("results/formants/{subject}.csv", subject=ANALYSIS_SUBJECTS),
        code=script_code("formants_aggregate.py"),
    output:
        "results/formants/all.csv",
    log:
        "logs/formants/aggregate.log",
    benchmark:
        "benchmarks/formants_aggregate.tsv"
    conda:
        CONDA_ENV
    script:
        "../scripts/formants_aggregate.py"


rule formants_locking:
    input:
        dr="results/glides/dr.csv",
        subjects=expand("results/formants/glides/{subject}.csv", subject=ANALYSIS_SUBJECTS),
        code=script_code("formants_locking.py"),
    output:
        glides="results/glides/all.csv",
        locks="results/formants/glides.csv",
        table1=report("results/formants/lock_table1.csv", category=REPORT["stats"], caption="../report/lock_table1.rst"),
        lme=report("results/formants/lock_lme.csv", category=REPORT["stats"], caption="../report/lock_lme.rst"),
    log:
        "logs/formants/locking.log",
    benchmark:
        "benchmarks/formants_locking.tsv"
    conda:
        CONDA_ENV
    params:
        stats=pick_config("lme", "min_subjects", under="stats"),
    script:
        "../scripts/formants_locking.py"


FORMANTS_TARGETS = [
    "results/formants/all.csv",
    "results/formants/glides.csv",
    "results/formants/lock_table1.csv",
    "results/formants/lock_lme.csv",
] + expand("results/figures/formants/{subject}.png", subject=ANALYSIS_SUBJECTS)
# In the default target: results/glides/all.csv and the TextGrids carry F1, the report shows
# the figures and the lock tables (docs/formants.md, "Speed": its cost in the default run).
ALL_TARGETS.extend(FORMANTS_TARGETS)


rule stage_formants:
    input:
        FORMANTS_TARGETS,
    # `snakemake --cores 2 stage_formants` makes (or updates) this stage only.
    localrule: True
