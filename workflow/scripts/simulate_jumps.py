"""jumps.csv: one row per simulated glide (rule simulation_jumps)."""

import pandas as pd

from modallock.simulator.jumps import analyse_glide, jumps_table
from modallock.simulator.model import VowelModel
from modallock.smk import script_log

with script_log(snakemake) as log:  # noqa: F821
    sim = snakemake.params.sim  # noqa: F821
    rows = []
    for path in snakemake.input.trajectories:  # noqa: F821
        traj = pd.read_csv(path)
        f1 = VowelModel(sim, traj["vowel"].iloc[0]).f1_hz
        rows.append(analyse_glide(traj, f1, sim["jumps"]))
    table = jumps_table(rows)
    table.to_csv(snakemake.output.table, index=False)  # noqa: F821
    log.info("\n%s", table.to_string())
