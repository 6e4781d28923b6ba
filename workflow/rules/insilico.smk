# Stage insilico -- in-silico participants (docs/insilico.md): virtual singers made of the
# simulator (variant insilico.source) and an auditory pitch controller perform the
# experiment at each feedback gain of insilico.gains; their recordings go through the
# analysis stage's and the statistics stage's own code into results/insilico/g{gain}/, and
# results/insilico/compensation.csv says at which gains the physics agrees with the subjects.
# One job per singer and gain. Target `insilico`; not part of `all` (its cost: docs/insilico.md).
import re

from modallock.insilico.labels import gain_label
from modallock.config import variant_config

INS = config["insilico"]
INS_DIR = "results/insilico"
INS_SINGERS = [f"vs{i + 1:02d}" for i in range(int(INS["singers"]))]
INS_INDEX = {s: i for i, s in enumerate(INS_SINGERS)}
INS_GAINS = [gain_label(g) for g in INS["gains"]]
INS_GAIN_VALUE = {gain_label(g): float(g) for g in INS["gains"]}
INS_SINGER_RE = "|".join(INS_SINGERS) or "(?!)"
INS_GAIN_RE = "|".join(re.escape(g) for g in INS_GAINS) or "(?!)"
# What a singer reads: the simulator variant she is made of, without what only the simulation
# stage's glides, tables and peer read; the insilico keys of her voice, controller, recording and
# truth; the paper's silence threshold (her truth's voicing). At g = 0 she does not listen, so
# insilico.heard is left out of those jobs' params.
INS_SIM_UNREAD = ("sources", "calibration", "tracking", "jumps", "glides", "predicted_vowels", "spectrogram")
INS_SIM_UNREAD += ("wav_peak", "physics", "population", "vtl")
INS_SING_KEYS = ("source", "counter_pressure", "delay_s", "control_interval_s", "max_correction_cents")
INS_SING_KEYS += ("heard", "truth", "voice", "recording")
INS_SIM = {k: v for k, v in variant_config(config["simulator"], INS["source"]).items() if k not in INS_SIM_UNREAD}
INS_CONFIG = {k: config[k] for k in ("stimuli", "session", "synthetic")} | {
    "simulator": INS_SIM,
    "insilico": {k: INS[k] for k in INS_SING_KEYS},
    "analysis": {"pitch": {"silence_threshold": config["analysis"]["pitch"]["silence_threshold"]}},
}

# At g = 0 she does not listen: her params without insilico.heard.
INS_DEAF_CONFIG = INS_CONFIG | {"insilico": {k: v for k, v in INS_CONFIG["insilico"].items() if k != "heard"}}
INS_ANALYSIS_CONFIG = {k: v for k, v in config["analysis"].items() if k != "figures"}


wildcard_constraints:
    singer=INS_SINGER_RE,
    gain=INS_GAIN_RE,


rule insilico_trial_list:
    input:
        code=script_code("insilico_trial_list.py"),
    output:
        trial_list=f"{INS_DIR}/trial_lists/{{singer}}.csv",
    log:
        "logs/insilico/trial_list_{singer}.log",
    benchmark:
        "benchmarks/insilico_trial_list/{singer}.tsv"
    conda:
        CONDA_ENV
    params:
        n_blocks=lambda w: int(INS["n_blocks"][INS_INDEX[w.singer] % len(INS["n_blocks"])]),
        seed=lambda w: int(INS["seed"]) + INS_INDEX[w.singer],
        trials=config["trials"],
    script:
        "../scripts/insilico_trial_list.py"


rule insilico_sing:
    input:
        trial_list=f"{INS_DIR}/trial_lists/{{singer}}.csv",
        calibration=SIM_CALIBRATION.get(INS["source"], f"{SIM_DIR}/calibration.csv"),
        code=script_code("insilico_sing.py"),
    output:
        session=f"{INS_DIR}/g{{gain}}/recordings/{{singer}}/session.wav",
        trials=f"{INS_DIR}/g{{gain}}/recordings/{{singer}}/trials.csv",
        truth=f"{INS_DIR}/g{{gain}}/recordings/{{singer}}/truth.csv",
        subject=f"{INS_DIR}/g{{gain}}/recordings/{{singer}}/subject.json",
    log:
        "logs/insilico/sing_g{gain}_{singer}.log",
    benchmark:
        "benchmarks/insilico_sing/g{gain}_{singer}.tsv"
    conda:
        CONDA_ENV
    params:
        folder=lambda w: f"{INS_DIR}/g{w.gain}/recordings/{w.singer}",
        seed=lambda w: int(INS["seed"]) + INS_INDEX[w.singer],
        gain=lambda w: INS_GAIN_VALUE[w.gain],
        config=lambda w: INS_CONFIG if INS_GAIN_VALUE[w.gain] > 0 else INS_DEAF_CONFIG,
    script:
        "../scripts/insilico_sing.py"


# The analysis stage's own function (validation, Praat f0, fullness, DR, qualification) on a recording.
rule insilico_analyse:
    input:
        recording=[
            f"{INS_DIR}/g{{gain}}/recordings/{{subject}}/trials.csv",
            f"{INS_DIR}/g{{gain}}/recordings/{{subject}}/session.wav",
        ],
        code=script_code("insilico_analyse.py"),
    output:
        f0=f"{INS_DIR}/g{{gain}}/f0/{{subject}}.csv",
        glides=f"{INS_DIR}/g{{gain}}/glides/{{subject}}.csv",
        diagnostics=f"{INS_DIR}/g{{gain}}/glides/diagnostics/{{subject}}.csv",
        subject=f"{INS_DIR}/g{{gain}}/subjects/{{subject}}.csv",
        textgrid=f"{INS_DIR}/g{{gain}}/textgrids/{{subject}}.TextGrid",
    log:
        "logs/insilico/analyse_g{gain}_{subject}.log",
    benchmark:
        "benchmarks/insilico_analyse/g{gain}_{subject}.tsv"
    wildcard_constraints:
        subject=INS_SINGER_RE,
    conda:
        CONDA_ENV
    params:
        folder=lambda w: f"{INS_DIR}/g{w.gain}/recordings/{w.subject}",
        source="synthetic",
        recordings={k: v for k, v in config["recordings"].items() if k not in ("align", "sync_channel", "alignment")},
        stimuli=config["stimuli"],
        analysis=INS_ANALYSIS_CONFIG,
    script:
        "../scripts/insilico_analyse.py"


# The analysis stage's own aggregate (qualification, exclusions) over one gain's singers.
rule insilico_aggregate:
    input:
        glides=expand(f"{INS_DIR}/g{{{{gain}}}}/glides/{{singer}}.csv", singer=INS_SINGERS),
        subjects=expand(f"{INS_DIR}/g{{{{gain}}}}/subjects/{{singer}}.csv", singer=INS_SINGERS),
        exclusions=INS["exclusions_sheet"],
        code=script_code("insilico_aggregate.py"),
    output:
        glides=f"{INS_DIR}/g{{gain}}/glides/all.csv",
        subjects=f"{INS_DIR}/g{{gain}}/subjects.csv",
        summary=f"{INS_DIR}/g{{gain}}/glides/summary.csv",
    log:
        "logs/insilico/aggregate_g{gain}.log",
    benchmark:
        "benchmarks/insilico_aggregate/g{gain}.tsv"
    conda:
        CONDA_ENV
    script:
        "../scripts/insilico_aggregate.py"


# The statistics stage's own functions on one gain's cohort.
rule insilico_stats:
    input:
        glides=f"{INS_DIR}/g{{gain}}/glides/all.csv",
        code=script_code("insilico_stats.py"),
    output:
        table1=f"{INS_DIR}/g{{gain}}/stats/table1.csv",
        table1_md=f"{INS_DIR}/g{{gain}}/stats/table1.md",
        ttests=f"{INS_DIR}/g{{gain}}/stats/ttests.csv",
        lme=f"{INS_DIR}/g{{gain}}/stats/lme.csv",
        selection=f"{INS_DIR}/g{{gain}}/stats/model_selection.csv",
        fit=f"{INS_DIR}/g{{gain}}/stats/lme_fit.csv",
    log:
        "logs/insilico/stats_g{gain}.log",
    benchmark:
        "benchmarks/insilico_stats/g{gain}.tsv"
    conda:
        CONDA_ENV
    params:
        stats=config["stats"],
    script:
        "../scripts/insilico_stats.py"


rule insilico_compensation:
    input:
        glides=expand(f"{INS_DIR}/g{{gain}}/glides/all.csv", gain=INS_GAINS),
        subjects=expand(f"{INS_DIR}/g{{gain}}/subjects.csv", gain=INS_GAINS),
        lme=expand(f"{INS_DIR}/g{{gain}}/stats/lme.csv", gain=INS_GAINS),
        truth=expand(f"{INS_DIR}/g{{gain}}/recordings/{{singer}}/truth.csv", gain=INS_GAINS, singer=INS_SINGERS),
        trials=expand(f"{INS_DIR}/g{{gain}}/recordings/{{singer}}/trials.csv", gain=INS_GAINS, singer=INS_SINGERS),
        code=script_code("insilico_compensation.py"),
    output:
        csv=report(
            f"{INS_DIR}/compensation.csv", category=REPORT["insilico"], caption="../report/insilico_compensation.rst"
        ),
        png=report(
            f"{INS_DIR}/compensation.png", category=REPORT["insilico"], caption="../report/insilico_compensation.rst"
        ),
    log:
        "logs/insilico/compensation.log",
    benchmark:
        "benchmarks/insilico_compensation/all.tsv"
    conda:
        CONDA_ENV
    params:
        gains=[INS_GAIN_VALUE[g] for g in INS_GAINS],
        delay_s=float(INS["delay_s"]),
        truth={g: [f"{INS_DIR}/g{g}/recordings/{s}/truth.csv" for s in INS_SINGERS] for g in INS_GAINS},
        trials={g: [f"{INS_DIR}/g{g}/recordings/{s}/trials.csv" for s in INS_SINGERS] for g in INS_GAINS},
        jumps=config["simulator"]["jumps"],
        power={k: config["stats"]["ttests"][k] for k in ("power_alpha", "power_target")},
        paper_effect=float(INS["paper_vowel_effect"]),
        paper_se=float(INS["paper_vowel_effect_se"]),
    script:
        "../scripts/insilico_compensation.py"


rule insilico_table1:
    input:
        table1=expand(f"{INS_DIR}/g{{gain}}/stats/table1.csv", gain=INS_GAINS),
        code=script_code("insilico_table1.py"),
    output:
        table=report(
            f"{INS_DIR}/table1_vs_paper.csv", category=REPORT["insilico"], caption="../report/insilico_table1.rst"
        ),
    log:
        "logs/insilico/table1.log",
    benchmark:
        "benchmarks/insilico_table1/all.tsv"
    conda:
        CONDA_ENV
    params:
        gains=[INS_GAIN_VALUE[g] for g in INS_GAINS],
    script:
        "../scripts/insilico_table1.py"


rule insilico_singer_figure:
    input:
        f0=f"{INS_DIR}/g{{gain}}/f0/{{singer}}.csv",
        truth=f"{INS_DIR}/g{{gain}}/recordings/{{singer}}/truth.csv",
        trials=f"{INS_DIR}/g{{gain}}/recordings/{{singer}}/trials.csv",
        subject=f"{INS_DIR}/g{{gain}}/recordings/{{singer}}/subject.json",
        code=script_code("insilico_singer_figure.py"),
    output:
        png=report(
            f"{INS_DIR}/g{{gain}}/figures/{{singer}}.png",
            category=REPORT["insilico"],
            subcategory="one singer's glides",
            caption="../report/insilico_singer.rst",
        ),
    log:
        "logs/insilico/figure_g{gain}_{singer}.log",
    benchmark:
        "benchmarks/insilico_singer_figure/g{gain}_{singer}.tsv"
    conda:
        CONDA_ENV
    script:
        "../scripts/insilico_singer_figure.py"


INSILICO_TARGETS = (
    [f"{INS_DIR}/compensation.csv", f"{INS_DIR}/compensation.png", f"{INS_DIR}/table1_vs_paper.csv"]
    + expand(f"{INS_DIR}/g{{gain}}/stats/ttests.csv", gain=INS_GAINS)
    + expand(f"{INS_DIR}/g{{gain}}/figures/{{singer}}.png", gain=INS_GAINS, singer=INS_SINGERS[:1])
)


rule insilico:
    input:
        INSILICO_TARGETS,
    # `snakemake --cores 2 insilico` runs the in-silico experiment (not part of `all`).
    localrule: True
