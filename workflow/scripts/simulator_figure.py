"""Rule `simulator_figure`: f0 against the command per simulator source (and peer run), F1 marked."""
from modallock.report.stage import run_simulator_figure
from modallock.smk import script_log

with script_log(snakemake):  # noqa: F821 (snakemake is injected)
    i = snakemake.input
    run_simulator_figure(
        simulated_csvs=i.simulated, jumps_csv=i.jumps, peer_csvs=i.peer, figure_path=snakemake.output[0]
    )
