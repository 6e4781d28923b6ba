"""Rule `glide_figure`: each glide's f0 with reference, critical frequencies and DR intervals."""
import pandas as pd

from modallock.analysis.figures import glide_figure
from modallock.smk import script_log

with script_log(snakemake) as log:
    f0 = pd.read_csv(snakemake.input.f0)
    glides = pd.read_csv(snakemake.input.glides, keep_default_na=True)
    glides["exclusion_reason"] = glides["exclusion_reason"].fillna("")
    glide_figure(snakemake.wildcards.subject, f0, glides, snakemake.params.stimuli, snakemake.params.analysis,
                 snakemake.output[0])
    log.info("%s: %d glides drawn", snakemake.wildcards.subject, len(glides))
