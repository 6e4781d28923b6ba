# Stage analysis -- from each subject's recording to one row per glide with its
# Duration Ratio (paper, "Quantification of the jumping pattern" and "Data analysis").
# Subjects: every folder of recordings/ holding a trials.csv + the synthetic cohort.
# One job per subject (validation, Praat pitch of all its glides, DR, qualification,
# TextGrid), one figure job per subject, one aggregate job over all subjects.
import re

from modallock.analysis.recordings import discover_subjects, merge_subjects

RECORDED_SUBJECTS = discover_subjects(config["recordings"]["dir"])
ANALYSIS_SUBJECTS = merge_subjects(
    RECORDED_SUBJECTS,
    SYNTHETIC_SUBJECTS if "synthetic" in STAGES else [],
    config["recordings"]["dir"],
    config["analysis"]["synthetic_recordings_dir"],
)
# Only these ids match {subject} in the rules below (keeps all.csv / summary.csv apart).
ANALYSIS_SUBJECT_RE = "|".join(re.escape(s) for s in ANALYSIS_SUBJECTS) or "(?!)"
ANALYSIS_CONFIG = {k: v for k, v in config["analysis"].items() if k != "figures"}


def recording_folder(subject):
    if subject in RECORDED_SUBJECTS:
        return Path(config["recordings"]["dir"], subject)
    return Path(config["analysis"]["synthetic_recordings_dir"], subject)


def recording_files(wildcards):
    """trials.csv and the WAVs of a subject's folder (real: every WAV found in it)."""
    folder = recording_folder(wildcards.subject)
    if wildcards.subject in RECORDED_SUBJECTS:
        wavs = sorted(str(p) for p in folder.rglob("*") if p.suffix.lower() == ".wav")
        return [str(folder / "trials.csv")] + wavs
    return [str(folder / "trials.csv"), str(folder / "session.wav")]


rule analyse_subject:
    input:
        recording=recording_files,
        code=script_code("analyse_subject.py"),
    output:
        f0="results/f0/{subject}.csv",
        glides="results/glides/{subject}.csv",
        diagnostics="results/glides/diagnostics/{subject}.csv",
        subject="results/subjects/{subject}.csv",
        textgrid="results/textgrids/{subject}.TextGrid",
    wildcard_constraints:
        subject=ANALYSIS_SUBJECT_RE,
    params:
        folder=lambda w: str(recording_folder(w.subject)),
        source=lambda w: "real" if w.subject in RECORDED_SUBJECTS else "synthetic",
        recordings=config["recordings"],
        stimuli=config["stimuli"],
        analysis=ANALYSIS_CONFIG,
    benchmark: "benchmarks/analyse_subject/{subject}.tsv"
    log:
        "logs/analysis/analyse_{subject}.log",
    script:
        "../scripts/analyse_subject.py"


rule glide_figure:
    input:
        f0="results/f0/{subject}.csv",
        glides="results/glides/{subject}.csv",
        code=script_code("analyse_figure.py"),
    output:
        report("results/figures/glides/{subject}.png", category="2. Subjects", subcategory="{subject}",
               caption="../report/subject_glides.rst"),
    wildcard_constraints:
        subject=ANALYSIS_SUBJECT_RE,
    params:
        stimuli=config["stimuli"],
        analysis=config["analysis"],
    log:
        "logs/analysis/figure_{subject}.log",
    script:
        "../scripts/analyse_figure.py"


rule analysis_aggregate:
    input:
        glides=expand("results/glides/{subject}.csv", subject=ANALYSIS_SUBJECTS),
        subjects=expand("results/subjects/{subject}.csv", subject=ANALYSIS_SUBJECTS),
        code=script_code("analyse_aggregate.py"),
    output:
        glides="results/glides/all.csv",
        subjects=report("results/subjects.csv", category="2. Subjects", subcategory="all subjects",
                        caption="../report/subjects.rst"),
        summary=report("results/glides/summary.csv", category="2. Subjects", subcategory="all subjects",
                       caption="../report/glide_summary.rst"),
    log:
        "logs/analysis/aggregate.log",
    script:
        "../scripts/analyse_aggregate.py"


ANALYSIS_TARGETS = (
    ["results/glides/all.csv", "results/subjects.csv", "results/glides/summary.csv"]
    + expand("results/textgrids/{subject}.TextGrid", subject=ANALYSIS_SUBJECTS)
    + expand("results/figures/glides/{subject}.png", subject=ANALYSIS_SUBJECTS)
)
ALL_TARGETS.extend(ANALYSIS_TARGETS)


rule stage_analysis:
    # `snakemake --cores 2 stage_analysis` makes (or updates) this stage only.
    localrule: True
    input:
        ANALYSIS_TARGETS,
