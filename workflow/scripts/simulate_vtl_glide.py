"""One VocalTractLab run (rise and fall): trajectory CSV, WAV, figure (rule simulate_vtl_glide)."""

from modallock.peer_vtl.stage import run_vtl_glide
from modallock.smk import script_log

with script_log(snakemake) as log:  # noqa: F821 (snakemake is injected)
    run_vtl_glide(run=snakemake.wildcards.run, **snakemake.output, **snakemake.params)  # noqa: F821
