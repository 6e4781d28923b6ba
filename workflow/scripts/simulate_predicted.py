"""Predicted trajectories of the experiment's glides over one vowel (rule simulate_predicted)."""

from pathlib import Path

import pandas as pd

from modallock.simulator.glides import experiment_glides, run_glide, trajectory
from modallock.simulator.model import VowelModel
from modallock.simulator.outputs import plot_glide
from modallock.smk import script_log

with script_log(snakemake) as log:  # noqa: F821
    sim, vowel = snakemake.params.sim, snakemake.wildcards.vowel  # noqa: F821
    calibration = pd.read_csv(snakemake.input.calibration)  # noqa: F821
    model = VowelModel(sim, vowel)
    Path(snakemake.output.figures).mkdir(parents=True, exist_ok=True)  # noqa: F821
    tables = []
    for label, spec in experiment_glides(snakemake.params.stimuli, vowel).items():  # noqa: F821
        res, f_tilde = run_glide(sim, spec, calibration, model)
        traj = trajectory(sim, spec, res, f_tilde).assign(f1_hz=model.f1_hz)
        tables.append(traj)
        plot_glide(f"{snakemake.output.figures}/{label}.png", res, traj, model.f1_hz,  # noqa: F821
                   f"predicted {label}", sim["spectrogram"])
        log.info("%s: F1 = %.1f Hz", label, model.f1_hz)
    pd.concat(tables).to_csv(snakemake.output.trajectory, index=False)  # noqa: F821
