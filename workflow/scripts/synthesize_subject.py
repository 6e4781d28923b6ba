"""Rule `synthesize_subject`: one virtual subject's session, its schedule and its true f0."""
from pathlib import Path

import pandas as pd

from modallock.smk import script_log
from modallock.synthetic import write_subject

with script_log(snakemake) as log:
    folder = Path(snakemake.output.session).parent
    trial_list = pd.read_csv(snakemake.input.trial_list)
    paths = write_subject(folder, trial_list, snakemake.params.profile, snakemake.params.seed,
                          snakemake.params.config)
    expected = {str(Path(p)) for p in snakemake.output}
    missing = expected - {str(p) for p in paths.values()}
    if missing:
        raise RuntimeError(f"write_subject did not write {sorted(missing)}; rule outputs and package disagree")
    info = pd.read_csv(paths["truth_trials.csv"])
    log.info("%s (profile %s, seed %d): %d trials, kinds %s, %d modal-locking episodes",
             snakemake.wildcards.subject, snakemake.params.profile, snakemake.params.seed, len(info),
             info["kind"].value_counts().to_dict(), int(info["locked"].sum()))
