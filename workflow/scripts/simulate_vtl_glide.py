"""One VocalTractLab run (rise and fall): trajectory CSV, WAV, figure (rule simulate_vtl_glide)."""

from modallock.simulator.peer_vtl_stage import run_vtl_glide
from modallock.smk import script_log

with script_log(snakemake) as log:  # noqa: F821 (snakemake is injected)
    out = snakemake.output  # noqa: F821
    run_vtl_glide(snakemake.wildcards.run, snakemake.params.vtl, out.trajectory, out.wav, out.png)  # noqa: F821
