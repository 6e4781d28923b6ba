"""Rule `stimuli`: reference glides, cues and stimuli/manifest.csv."""
from pathlib import Path

from modallock.smk import script_log
from modallock.stimuli import write_stimulus_set

with script_log(snakemake) as log:
    manifest_path = Path(snakemake.output.manifest)
    manifest = write_stimulus_set(snakemake.params.stimuli, manifest_path.parent, project_dir=".")
    manifest.to_csv(manifest_path, index=False)
    log.info("wrote %d stimuli to %s", len(manifest), manifest_path.parent)
