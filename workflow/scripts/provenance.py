"""Rule `provenance`: results/provenance.json."""
from modallock.report.stage import run_provenance
from modallock.smk import script_log

with script_log(snakemake):
    # the git state of the checkout this script belongs to
    run_provenance(snakemake.config, snakemake.scriptdir, snakemake.input.lock, snakemake.output[0])
