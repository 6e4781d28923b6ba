# Simulation stage (issue 5): the paper's vowel production model. Calibrate f̃0(P) with
# p_c = 0, simulate the paper's glides (one job each) and the experiment's glides per
# vowel (one job per vowel), then jumps.csv and predicted_dr.csv.

SIM = config["simulator"]
SIM_GLIDES = list(SIM["glides"])
SIM_DIR = "results/simulation"

ALL_TARGETS.extend(
    [f"{SIM_DIR}/jumps.csv", f"{SIM_DIR}/predicted_dr.csv"]
    + expand(f"{SIM_DIR}/glides/{{glide}}.{{ext}}", glide=SIM_GLIDES, ext=["wav", "csv", "png"])
)


rule simulation_calibrate:
    input:
        code=script_code("simulate_calibration.py"),
    output:
        table=f"{SIM_DIR}/calibration.csv",
    params:
        sim=SIM,
    log:
        "logs/simulation/calibrate.log",
    script:
        "../scripts/simulate_calibration.py"


rule simulate_glide:
    input:
        calibration=rules.simulation_calibrate.output.table,
        code=script_code("simulate_glide.py"),
    output:
        wav=f"{SIM_DIR}/glides/{{glide}}.wav",
        trajectory=f"{SIM_DIR}/glides/{{glide}}.csv",
        signals=f"{SIM_DIR}/glides/{{glide}}_signals.npz",
        png=report(f"{SIM_DIR}/glides/{{glide}}.png", category="5. Simulation", subcategory="glides",
                   labels={"glide": "{glide}"}, caption="../report/simulated_glide.rst"),
    wildcard_constraints:
        glide="|".join(SIM_GLIDES),
    params:
        sim=SIM,
    benchmark: "benchmarks/simulate_glide/{glide}.tsv"
    log:
        "logs/simulation/glide_{glide}.log",
    script:
        "../scripts/simulate_glide.py"


rule simulate_predicted:
    input:
        calibration=rules.simulation_calibrate.output.table,
        code=script_code("simulate_predicted.py"),
    output:
        trajectory=f"{SIM_DIR}/predicted/{{vowel}}.csv",
        figures=directory(f"{SIM_DIR}/predicted/{{vowel}}_figures"),
    wildcard_constraints:
        vowel="|".join(SIM["predicted_vowels"]),
    params:
        sim=SIM,
        stimuli=config["stimuli"],
    benchmark: "benchmarks/simulate_predicted/{vowel}.tsv"
    log:
        "logs/simulation/predicted_{vowel}.log",
    script:
        "../scripts/simulate_predicted.py"


rule simulation_jumps:
    input:
        trajectories=expand(f"{SIM_DIR}/glides/{{glide}}.csv", glide=SIM_GLIDES),
        code=script_code("simulate_jumps.py"),
    output:
        table=report(f"{SIM_DIR}/jumps.csv", category="5. Simulation", caption="../report/jumps.rst"),
    params:
        sim=SIM,
    log:
        "logs/simulation/jumps.log",
    script:
        "../scripts/simulate_jumps.py"


rule simulation_predicted_dr:
    input:
        trajectories=expand(f"{SIM_DIR}/predicted/{{vowel}}.csv", vowel=SIM["predicted_vowels"]),
        code=script_code("simulate_predicted_dr.py"),
    output:
        table=f"{SIM_DIR}/predicted_dr.csv",
    params:
        f_low_hz=config["stimuli"]["glide"]["f_low_hz"],
        dr=config["analysis"]["dr"],
    log:
        "logs/simulation/predicted_dr.log",
    script:
        "../scripts/simulate_predicted_dr.py"
