"""Simulate one of the paper's glides: WAV, signals, trajectory CSV, spectrogram (rule simulate_glide)."""

import pandas as pd

from modallock.simulator.glides import paper_glides, run_glide, trajectory
from modallock.simulator.model import VowelModel
from modallock.simulator.outputs import plot_glide, write_signals, write_wav
from modallock.smk import script_log

with script_log(snakemake) as log:  # noqa: F821
    sim, out = snakemake.params.sim, snakemake.output  # noqa: F821
    spec = paper_glides(sim)[snakemake.wildcards.glide]  # noqa: F821
    calibration = pd.read_csv(snakemake.input.calibration)  # noqa: F821
    model = VowelModel(sim, spec.vowel)
    res, f_tilde = run_glide(sim, spec, calibration, model)
    traj = trajectory(sim, spec, res, f_tilde)
    traj.to_csv(out.trajectory, index=False)
    write_wav(out.wav, res, sim["wav_peak"])
    write_signals(out.signals, res, f_tilde)
    fb = "with" if spec.feedback else "without"
    plot_glide(out.png, res, traj, model.f1_hz, f"{spec.name}: {spec.f_start_hz:.0f} → {spec.f_end_hz:.0f} Hz, "
               f"{spec.duration_s:g} s, {fb} feedback", sim["spectrogram"])
    log.info("glide %s: F1 = %.1f Hz, %d frames", spec.name, model.f1_hz, len(traj))
