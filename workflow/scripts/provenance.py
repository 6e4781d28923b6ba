"""Rule `provenance`: results/provenance.json."""
from modallock.report.stage import run_provenance
from modallock.smk import script_log

with script_log(snakemake):  # noqa: F821 (snakemake is injected)
    # the git state of the checkout this script belongs to
    run_provenance(
        config=snakemake.config,
        project_dir=snakemake.scriptdir,
        lock_txt=snakemake.input.lock,
        provenance_json=snakemake.output[0],
    )
