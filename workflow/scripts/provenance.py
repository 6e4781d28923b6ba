"""Rule `provenance`: results/provenance.json."""
import json

from modallock.provenance import collect
from modallock.smk import script_log

with script_log(snakemake) as log:
    record = collect(snakemake.config, directory=snakemake.params.project_dir)
    with open(snakemake.output[0], "w") as fh:
        json.dump(record, fh, indent=2)
    log.info("provenance: %s", record["git"])
