# The VocalTractLab peer (docs/simulator-peer.md): VocalTractLab 2.4 over the glide protocol
# of simulator.vtl, one job per run (a rise and a fall), then vtl/jumps.csv (jumps.csv's
# columns and source = vtl) and vtl/summary.csv. Needs the optional extra "peer"
# (vocaltractlab-cython); about 10-20 s of CPU per run, so not part of `all`:
# `snakemake --cores 2 simulation_vtl`. Its jumps enter the simulation stage's comparison.csv
# with simulator.vtl.in_comparison (simulation.smk).

if "vtl" in SIM:
    VTL = SIM["vtl"]
    VTL_RUNS = list(VTL["runs"])
    VTL_DIR = f"{SIM_DIR}/vtl"
    # What each rule's script reads of simulator.vtl (a run job: its own run only), so that a
    # value reruns only the jobs that read it.
    VTL_GLIDE_KEYS = ("speaker", "glottis_model", "glottis_shape", "settle_s", "f1_search_hz")
    VTL_GLIDE_KEYS += ("transfer_function_samples", "pitch", "subharmonic_ratio", "wav_peak")
    VTL_JUMPS_KEYS = ("jumps", "lock_tolerance")

    rule simulate_vtl_glide:
        input:
            code=script_code("simulate_vtl_glide.py"),
        output:
            trajectory=f"{VTL_DIR}/glides/{{run}}.csv",
            wav=f"{VTL_DIR}/glides/{{run}}.wav",
            png=report(
                f"{VTL_DIR}/glides/{{run}}.png",
                category=REPORT["simulation"],
                subcategory="VocalTractLab",
                labels={"run": "{run}"},
                caption="../report/vtl_glide.rst",
            ),
        log:
            "logs/peer_vtl/glide_{run}.log",
        benchmark:
            "benchmarks/simulate_vtl_glide/{run}.tsv"
        wildcard_constraints:
            run="|".join(VTL_RUNS),
        conda:
            CONDA_ENV
        params:
            vtl=lambda w: {k: VTL[k] for k in VTL_GLIDE_KEYS} | {"runs": {w.run: VTL["runs"][w.run]}},
        script:
            "../scripts/simulate_vtl_glide.py"

    rule simulation_vtl:
        input:
            trajectories=expand(f"{VTL_DIR}/glides/{{run}}.csv", run=VTL_RUNS),
            code=script_code("simulation_vtl.py"),
        output:
            jumps=f"{VTL_DIR}/jumps.csv",
            summary=f"{VTL_DIR}/summary.csv",
        log:
            "logs/peer_vtl/jumps.log",
        benchmark:
            "benchmarks/simulation_vtl/all.tsv"
        conda:
            CONDA_ENV
        params:
            vtl={k: VTL[k] for k in VTL_JUMPS_KEYS},
        script:
            "../scripts/simulation_vtl.py"
