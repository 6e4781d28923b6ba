# Stage analysis -- from each subject's recording to one row per glide with its
# Duration Ratio (paper, "Quantification of the jumping pattern" and "Data analysis").
# Subjects: every folder of recordings/ holding a trials.csv (or ses-*/trials.csv) + the
# synthetic cohort. One job per subject (validation, Praat pitch of all its glides, DR,
# qualification, TextGrid), one figure job per subject, one aggregate job over all
# subjects (which applies the researcher's exclusions sheet); with recordings.align, one
# alignment job per real subject before its analysis.
# The parse-time helpers are in modallock.analysis.layout (light: no Praat, no numba).
import re

from modallock.analysis.layout import (
    content_digest,
    discover_subjects,
    layout_notes,
    merge_subjects,
    recording_inputs,
    subject_problems,
)
from modallock.design import CONDITIONS, IPA

RECORDINGS_DIR = config["recordings"]["dir"]
SYNTHETIC_RECORDINGS_DIR = config["analysis"]["synthetic_recordings_dir"]
RECORDED_SUBJECTS = discover_subjects(RECORDINGS_DIR)
for _note in layout_notes(RECORDINGS_DIR):
    logger.warning(_note)
for _subject in RECORDED_SUBJECTS:
    for _note in subject_problems(Path(RECORDINGS_DIR, _subject)):
        logger.warning(_note)
ANALYSIS_SUBJECTS = merge_subjects(
    RECORDED_SUBJECTS,
    SYNTHETIC_SUBJECTS,
    RECORDINGS_DIR,
    SYNTHETIC_RECORDINGS_DIR,
)
# Only these ids match {subject} in the rules below (keeps all.csv / summary.csv apart).
ANALYSIS_SUBJECT_RE = "|".join(re.escape(s) for s in ANALYSIS_SUBJECTS) or "(?!)"
RECORDED_SUBJECT_RE = "|".join(re.escape(s) for s in RECORDED_SUBJECTS) or "(?!)"
# What a subject's analysis reads of the analysis section: not the figures, nor the folder of
# the synthetic recordings (its folder param) nor dr.min_gamma_cents (checked when the workflow starts).
ANALYSIS_KEYS = (
    "window",
    "pitch",
    "dr.gamma",
    "dr.n_bands",
    "dr.treatment",
    "exclusion",
    "qualification",
    "schedule_check",
    "voicing",
)
ALIGN = bool(config["recordings"]["align"])
# Digests of the recordings' content are remembered here (by size, time stamps, inode).
DIGEST_CACHE = ".snakemake/modallock/recording_digests.json"
FOLDER = {s: str(Path(RECORDINGS_DIR, s)) for s in RECORDED_SUBJECTS}
FOLDER.update({s: str(Path(SYNTHETIC_RECORDINGS_DIR, s)) for s in ANALYSIS_SUBJECTS if s not in FOLDER})
# Every file a real subject's analysis reads (the synthetic ones are made by a rule).
RECORDING_FILES = {s: recording_inputs(FOLDER[s]) for s in RECORDED_SUBJECTS}
RECORDING_FILES.update(
    {s: [f"{FOLDER[s]}/trials.csv", f"{FOLDER[s]}/session.wav"] for s in ANALYSIS_SUBJECTS if s not in RECORDING_FILES}
)


rule align_recording:
    input:
        recording=lambda w: RECORDING_FILES[w.subject],
        playback=lambda w: (
            [f"stimuli/sessions/{w.subject}.wav"]
            if w.subject in PLAYBACK_SUBJECTS and config["recordings"]["sync_channel"] is not None
            else []
        ),
        code=script_code("align_recording.py"),
    output:
        estimates="results/alignment/{subject}.csv",
        trials="results/alignment/{subject}_trials.csv",
    log:
        "logs/analysis/align_{subject}.log",
    benchmark:
        "benchmarks/align_recording/{subject}.tsv"
    wildcard_constraints:
        subject=RECORDED_SUBJECT_RE,
    conda:
        CONDA_ENV
    params:
        folder=lambda w: FOLDER[w.subject],
        content=lambda w: content_digest(RECORDING_FILES[w.subject], DIGEST_CACHE),
        # the folder is its own param
        recordings=lambda w: recordings_config(w.subject, ("dir", "align")),
        stimuli=pick_config("glide", under="stimuli"),
        analysis=pick_config("voicing", under="analysis"),
    script:
        "../scripts/align_recording.py"


rule analyse_subject:
    input:
        recording=lambda w: RECORDING_FILES[w.subject],
        aligned=lambda w: (
            [f"results/alignment/{w.subject}_trials.csv"] if ALIGN and w.subject in RECORDED_SUBJECTS else []
        ),
        code=script_code("analyse_subject.py"),
    output:
        f0="results/f0/{subject}.csv",
        glides="results/glides/{subject}.csv",
        diagnostics="results/glides/diagnostics/{subject}.csv",
        subject="results/subjects/{subject}.csv",
        # the DR's tiers; formants_subject adds the F1 tier (results/textgrids/{subject}.TextGrid)
        textgrid="results/textgrids/dr/{subject}.TextGrid",
    log:
        "logs/analysis/analyse_{subject}.log",
    benchmark:
        "benchmarks/analyse_subject/{subject}.tsv"
    wildcard_constraints:
        subject=ANALYSIS_SUBJECT_RE,
    conda:
        CONDA_ENV
    params:
        folder=lambda w: FOLDER[w.subject],
        source=lambda w: "real" if w.subject in RECORDED_SUBJECTS else "synthetic",
        # the content of every file read: a replaced recording reruns, whatever its time stamp
        content=lambda w: (
            content_digest(RECORDING_FILES[w.subject], DIGEST_CACHE) if w.subject in RECORDED_SUBJECTS else {}
        ),
        # the alignment's settings reach this job through its aligned schedule (input)
        recordings=lambda w: recordings_config(w.subject, ("dir", "align", "sync_channel", "alignment")),
        stimuli=pick_config("glide", under="stimuli"),
        analysis=pick_config(*ANALYSIS_KEYS, under="analysis"),
    script:
        "../scripts/analyse_subject.py"


rule glide_figure:
    input:
        f0="results/f0/{subject}.csv",
        glides="results/glides/{subject}.csv",
        # F1 and its crossings, drawn on every glide
        f1="results/formants/glides/{subject}.csv",
        code=script_code("glide_figure.py"),
    output:
        # one legible page per condition (Condition.label, e.g. fast-rise-i), and the overview
        **{
            c.label: report(
                f"results/figures/glides/{{subject}}/{c.label}.png",
                category=REPORT["subjects"],
                subcategory="{subject}",
                labels={"glides": f"{c.speed} {c.direction} [{IPA[c.vowel]}]"},
                caption="../report/subject_glide_page.rst",
            )
            for c in CONDITIONS
        },
        overview=report(
            "results/figures/glides/{subject}.png",
            category=REPORT["subjects"],
            subcategory="{subject}",
            labels={"glides": "all (overview)"},
            caption="../report/subject_glides.rst",
        ),
    log:
        "logs/analysis/figure_{subject}.log",
    benchmark:
        "benchmarks/glide_figure/{subject}.tsv"
    wildcard_constraints:
        subject=ANALYSIS_SUBJECT_RE,
    conda:
        CONDA_ENV
    params:
        stimuli=pick_config("glide", under="stimuli"),
        analysis=pick_config("dr.gamma", "figures", under="analysis"),
    script:
        "../scripts/glide_figure.py"


rule analysis_aggregate:
    input:
        glides=expand("results/glides/{subject}.csv", subject=ANALYSIS_SUBJECTS),
        subjects=expand("results/subjects/{subject}.csv", subject=ANALYSIS_SUBJECTS),
        exclusions=config["exclusions_sheet"],
        code=script_code("analysis_aggregate.py"),
    output:
        # the DR's table, read by the statistics; formants_locking adds F1 (results/glides/all.csv)
        glides="results/glides/dr.csv",
        subjects=report(
            "results/subjects.csv",
            category=REPORT["subjects"],
            subcategory="all subjects",
            caption="../report/subjects.rst",
        ),
        summary=report(
            "results/glides/summary.csv",
            category=REPORT["subjects"],
            subcategory="all subjects",
            caption="../report/glide_summary.rst",
        ),
    log:
        "logs/analysis/aggregate.log",
    conda:
        CONDA_ENV
    params:
        # the sheet's content: an edit reruns this job (and the statistics), whatever its time stamp
        exclusions=lambda w: content_digest([config["exclusions_sheet"]]),
    script:
        "../scripts/analysis_aggregate.py"


ANALYSIS_TARGETS = (
    ["results/glides/all.csv", "results/subjects.csv", "results/glides/summary.csv"]
    + expand("results/textgrids/{subject}.TextGrid", subject=ANALYSIS_SUBJECTS)
    + expand("results/figures/glides/{subject}.png", subject=ANALYSIS_SUBJECTS)
    + expand(
        "results/figures/glides/{subject}/{page}.png", subject=ANALYSIS_SUBJECTS, page=[c.label for c in CONDITIONS]
    )
    + (expand("results/alignment/{subject}.csv", subject=RECORDED_SUBJECTS) if ALIGN else [])
)
ALL_TARGETS.extend(ANALYSIS_TARGETS)


rule stage_analysis:
    input:
        ANALYSIS_TARGETS,
    # `snakemake --cores 2 stage_analysis` makes (or updates) this stage only.
    localrule: True
