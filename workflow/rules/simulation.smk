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


# >>> VocalTractLab peer (issue 10, item 4) -----------------------------------------------
# VocalTractLab 2.4 over the glide protocol of simulator.vtl: one job per run (a rise and a
# fall), then vtl/jumps.csv (jumps.csv's columns and source = vtl) and vtl/summary.csv.
# Needs the optional extra "peer" (vocaltractlab-cython); about 10-20 s of CPU per run, so
# not part of `all`: `snakemake simulation_vtl`.
if "vtl" in SIM:
    VTL = SIM["vtl"]
    VTL_RUNS = list(VTL["runs"])
    VTL_DIR = f"{SIM_DIR}/vtl"

    rule simulate_vtl_glide:
        input:
            code=script_code("simulate_vtl_glide.py"),
        output:
            trajectory=f"{VTL_DIR}/glides/{{run}}.csv",
            wav=f"{VTL_DIR}/glides/{{run}}.wav",
            png=report(f"{VTL_DIR}/glides/{{run}}.png", category="5. Simulation", subcategory="VocalTractLab",
                       labels={"run": "{run}"}, caption="../report/vtl_glide.rst"),
        wildcard_constraints:
            run="|".join(VTL_RUNS),
        params:
            vtl=VTL,
        log:
            "logs/simulation/vtl_{run}.log",
        script:
            "../scripts/simulate_vtl_glide.py"

    rule simulation_vtl:
        input:
            trajectories=expand(f"{VTL_DIR}/glides/{{run}}.csv", run=VTL_RUNS),
            code=script_code("simulation_vtl.py"),
        output:
            jumps=f"{VTL_DIR}/jumps.csv",
            summary=f"{VTL_DIR}/summary.csv",
        params:
            vtl=VTL,
        log:
            "logs/simulation/vtl_jumps.log",
        script:
            "../scripts/simulation_vtl.py"
# <<< VocalTractLab peer ------------------------------------------------------------------
