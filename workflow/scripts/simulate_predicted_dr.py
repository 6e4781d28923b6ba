"""predicted_dr.csv: DR of each predicted trajectory (rule simulation_predicted_dr)."""

import pandas as pd

from modallock.simulator.glides import predicted_dr_table
from modallock.smk import script_log

with script_log(snakemake) as log:  # noqa: F821
    trajectories = pd.concat(pd.read_csv(p) for p in snakemake.input.trajectories)  # noqa: F821
    table = predicted_dr_table(trajectories, snakemake.params.f_low_hz, snakemake.params.dr)  # noqa: F821
    table.to_csv(snakemake.output.table, index=False)  # noqa: F821
    log.info("\n%s", table.to_string())
