# Stage synthetic -- the embedded default data (the synthetic cohort): each
# virtual subject of config/subjects.tsv (column `synthetic` = behaviour profile)
# performs her own trial list; her session is written in the recordings contract
# (session.wav + trials.csv) with the true f0 of every trial beside it (truth.csv).
# One job per virtual subject; the logic is in modallock.synthetic.
import re

SYNTHETIC_DIR = "results/synthetic/recordings"
SYNTHETIC_FILES = ("session.wav", "trials.csv", "truth.csv", "truth_trials.csv", "subject.json")


rule synthesize_subject:
    input:
        trial_list="stimuli/trial_lists/{subject}.csv",
        code=script_code("synthesize_subject.py"),
    output:
        session=f"{SYNTHETIC_DIR}/{{subject}}/session.wav",
        trials=f"{SYNTHETIC_DIR}/{{subject}}/trials.csv",
        truth=f"{SYNTHETIC_DIR}/{{subject}}/truth.csv",
        truth_trials=f"{SYNTHETIC_DIR}/{{subject}}/truth_trials.csv",
        subject=f"{SYNTHETIC_DIR}/{{subject}}/subject.json",
    log:
        "logs/synthetic/{subject}.log",
    benchmark:
        "benchmarks/synthesize_subject/{subject}.tsv"
    wildcard_constraints:
        subject="|".join(re.escape(s) for s in SYNTHETIC_SUBJECTS) or "(?!)",
    conda:
        CONDA_ENV
    params:
        profile=lambda w: SUBJECTS.loc[w.subject, "synthetic"],
        seed=lambda w: subject_seed_of(w.subject),
        # each behaviour profile reads its own part of the synthetic section: all of it
        config=pick_config(*(f"stimuli.{k}" for k in SCHEDULE_STIMULI), "session", "synthetic"),
    script:
        "../scripts/synthesize_subject.py"


SYNTHETIC_TARGETS = expand(f"{SYNTHETIC_DIR}/{{subject}}/{{file}}", subject=SYNTHETIC_SUBJECTS, file=SYNTHETIC_FILES)
ALL_TARGETS.extend(SYNTHETIC_TARGETS)


rule stage_synthetic:
    input:
        SYNTHETIC_TARGETS,
    # `snakemake --cores 2 stage_synthetic` makes (or updates) the synthetic cohort only.
    localrule: True
