"""Rule `provenance`: results/provenance.json."""
from modallock.report.stage import run_provenance
from modallock.smk import script_log

with script_log(snakemake):
    run_provenance(snakemake.config, snakemake.params.project_dir, snakemake.input.lock, snakemake.output[0])
