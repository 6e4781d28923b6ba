"""File-to-file steps of the simulation stage (called by ``workflow/scripts/simulat*.py``).

Each function reads its inputs, runs the model of :mod:`.model` for one variant
(``source``: ``paper`` or ``interactive``, see :func:`.model.variant_config`) and writes
its outputs; ``sim_cfg`` is the ``simulator`` section of ``config/config.yaml`` as
written (the variant's overrides are merged here).
"""

from __future__ import annotations

import logging
from pathlib import Path

import numpy as np
import pandas as pd

from .diagnostics import PHYSICS_COLUMNS, glide_physics
from .glides import GlideSpec, calibrate, experiment_glides, paper_glides, predicted_dr_table, run_glide, trajectory
from .jumps import JUMP_COLUMNS, ROBUSTNESS_COLUMNS, analyse_glide, jump_robustness
from .model import VowelModel, variant_config
from .outputs import plot_glide, write_signals, write_wav

log = logging.getLogger(__name__)

#: Columns of the stage's ``jumps.csv``: those of :data:`.jumps.JUMP_COLUMNS`, the variant and
#: ``irregular`` (the jump moved by dt/2 or the perturbation, :func:`.jumps.jump_robustness`).
JUMPS_CSV_COLUMNS = ("glide", "source") + JUMP_COLUMNS[1:] + ("irregular",)


def _mkdirs(*paths) -> None:
    for path in paths:
        Path(path).parent.mkdir(parents=True, exist_ok=True)


def run_calibration(table_csv, sim_cfg: dict, source: str) -> pd.DataFrame:
    """f̃0(P) of the variant ``source`` (p_c = 0) to ``table_csv``."""
    table = calibrate(variant_config(sim_cfg, source))
    _mkdirs(table_csv)
    table.to_csv(table_csv, index=False)
    log.info("%s: f̃0(P):\n%s", source, table.round(2).to_string())
    return table


def simulate_checked(sim: dict, spec: GlideSpec, calibration: pd.DataFrame, model: VowelModel):
    """Run ``spec`` with its physics checks: ``(result, f̃0, trajectory, jumps row, physics row,
    robustness row)``.

    Besides the glide itself, the same glide from the initial state times
    ``1 + simulator.physics.perturbation`` (the chaos check) and at half the time step
    (the step check: its f0 track and jump figures) are run.
    """
    pcfg = sim["physics"]
    res, f_tilde = run_glide(sim, spec, calibration, model)
    traj = trajectory(sim, spec, res, f_tilde).assign(source=model.source)
    row = analyse_glide(traj, model.f1_hz, sim["jumps"])
    perturbed = VowelModel(sim, spec.vowel, area=model.area)
    perturbed.initial_scale = 1.0 + float(pcfg["perturbation"])
    res_p, f_p = run_glide(sim, spec, calibration, perturbed)
    traj_p = trajectory(sim, spec, res_p, f_p)
    half = VowelModel(sim, spec.vowel, dt=model.dt / 2, area=model.area)
    res_h, f_h = run_glide(sim, spec, calibration, half)
    traj_h = trajectory(sim, spec, res_h, f_h)
    row_h = analyse_glide(traj_h, half.f1_hz, sim["jumps"])
    physics = glide_physics(
        res,
        model,
        spec,
        *(t["f0_hz"].to_numpy(float) for t in (traj, traj_p, traj_h)),
        row,
        row_h,
        pcfg,
        float(sim["tracking"]["time_step_s"]),
    )
    robust = jump_robustness(
        row,
        row_h,
        analyse_glide(traj_p, model.f1_hz, sim["jumps"]),
        float(pcfg["limits"]["step_jump_diff_hz"]),
        model.source,
    )
    return res, f_tilde, traj, dict(row, source=model.source), physics, robust


def run_glide_files(
    calibration_csv,
    wav,
    trajectory_csv,
    signals,
    png,
    physics_csv,
    robustness_csv,
    sim_cfg: dict,
    source: str,
    glide: str,
) -> dict:
    """One of ``simulator.glides`` of the variant ``source``: WAV, signals, trajectory, figure, physics
    row and robustness row."""
    sim = variant_config(sim_cfg, source)
    spec = paper_glides(sim)[glide]
    model = VowelModel(sim, spec.vowel)
    res, f_tilde, traj, _, physics, robust = simulate_checked(sim, spec, pd.read_csv(calibration_csv), model)
    _mkdirs(wav, trajectory_csv, signals, png, physics_csv, robustness_csv)
    traj.to_csv(trajectory_csv, index=False)
    pd.DataFrame([robust], columns=list(ROBUSTNESS_COLUMNS)).to_csv(robustness_csv, index=False)
    write_wav(wav, res, sim["wav_peak"])
    write_signals(signals, res, f_tilde)
    pd.DataFrame([physics], columns=list(PHYSICS_COLUMNS)).to_csv(physics_csv, index=False)
    plot_glide(png, res, traj, model.f1_hz, glide_title(spec, source, physics), sim["spectrogram"])
    log.info(
        "%s glide %s: F1 = %.1f Hz, %d frames, physics %s",
        source,
        glide,
        model.f1_hz,
        len(traj),
        "pass" if physics["passes"] else f"FAIL ({physics['failed']})",
    )
    return physics


def glide_title(spec: GlideSpec, source: str, physics: dict) -> str:
    """Figure title: the glide, its variant and its physics verdict."""
    fb = "with" if spec.feedback else "without"
    verdict = "physics limits met" if physics["passes"] else f"breaks: {physics['failed'].replace(';', ', ')}"
    return (
        f"{spec.name} [{source}]: {spec.f_start_hz:.0f} → {spec.f_end_hz:.0f} Hz, {spec.duration_s:g} s, "
        f"{fb} feedback\n{verdict}\n{physics['operating_point']}"
    )


def run_jumps(trajectory_csvs, robustness_csvs, jumps_csv, sim_cfg: dict) -> pd.DataFrame:
    """``jumps.csv`` (one row per glide and variant) from the trajectories of every variant, with
    ``irregular`` from their robustness rows."""
    rows = []
    for path in trajectory_csvs:
        traj = pd.read_csv(path)
        source = str(traj["source"].iloc[0]) if "source" in traj else "paper"
        f1 = VowelModel(variant_config(sim_cfg, source), traj["vowel"].iloc[0]).f1_hz
        rows.append(dict(analyse_glide(traj, f1, sim_cfg["jumps"]), source=source))
    robust = pd.concat([pd.read_csv(p) for p in robustness_csvs], ignore_index=True)[["glide", "source", "irregular"]]
    table = (
        pd.DataFrame(rows).drop(columns="irregular", errors="ignore").merge(robust, on=["glide", "source"], how="left")
    )
    table = table.reindex(columns=list(JUMPS_CSV_COLUMNS))
    _mkdirs(jumps_csv)
    table.to_csv(jumps_csv, index=False)
    log.info("\n%s", table.to_string())
    return table


#: Columns of the side-by-side comparison of the variants (and of any peer's jumps.csv).
COMPARISON_COLUMNS = (
    "source",
    "glide",
    "direction",
    "f1_hz",
    "n_jumps",
    "jump_from_hz",
    "jump_to_hz",
    "jump_hz",
    "lock_f0_hz",
    "lock_over_f1",
    "phi_hz",
    "lock_duration_s",
    "physics_passes",
    "physics_failed",
    "operating_point",
)


def comparison_table(jumps_csvs, physics_csv=None) -> pd.DataFrame:
    """The variants side by side: jumps, plateau relative to F1, φ, and the physics verdict.

    ``jumps_csvs`` is any list of tables with the ``jumps.csv`` columns and ``source``
    (this stage's, a peer synthesiser's); ``physics_csv`` adds the verdict where a
    (glide, source) has a physics row (a peer without one gets NaN).
    """
    jumps = pd.concat([pd.read_csv(p) for p in jumps_csvs], ignore_index=True)
    if "source" not in jumps:
        raise ValueError(f"{', '.join(map(str, jumps_csvs))}: a jumps table needs a 'source' column")
    out = jumps.assign(
        jump_hz=jumps["jump_to_hz"] - jumps["jump_from_hz"], lock_over_f1=jumps["lock_f0_hz"] / jumps["f1_hz"]
    )
    if physics_csv is not None:
        ph = pd.read_csv(physics_csv)[["glide", "source", "passes", "failed", "operating_point"]]
        out = out.merge(
            ph.rename(columns={"passes": "physics_passes", "failed": "physics_failed"}),
            on=["glide", "source"],
            how="left",
        )
    else:
        out = out.assign(physics_passes=np.nan, physics_failed=np.nan, operating_point=np.nan)
    return out[list(COMPARISON_COLUMNS)]


def run_comparison(jumps_csvs, physics_csv, table_csv, table_md) -> pd.DataFrame:
    """``comparison.csv`` / ``.md``: :func:`comparison_table` of the given jumps tables."""
    table = comparison_table(jumps_csvs, physics_csv)
    _mkdirs(table_csv, table_md)
    table.to_csv(table_csv, index=False)
    Path(table_md).write_text(markdown_table(table))
    return table


def markdown_table(table: pd.DataFrame) -> str:
    """A plain Markdown table of ``table`` (numbers to 3 significant digits, NaN as –)."""

    def cell(x) -> str:
        if isinstance(x, (float, np.floating)):
            return "–" if not np.isfinite(x) else f"{x:.3g}"
        return "–" if x is None or (isinstance(x, float) and np.isnan(x)) else str(x)

    lines = ["| " + " | ".join(map(str, table.columns)) + " |", "|" + "---|" * len(table.columns)]
    lines += ["| " + " | ".join(cell(x) for x in row) + " |" for row in table.itertuples(index=False)]
    return "\n".join(lines) + "\n"


def run_physics(row_csvs, physics_csv) -> pd.DataFrame:
    """``physics.csv``: the per-glide physics rows of every variant in one table."""
    table = pd.concat([pd.read_csv(p) for p in row_csvs], ignore_index=True)[list(PHYSICS_COLUMNS)]
    _mkdirs(physics_csv)
    table.to_csv(physics_csv, index=False)
    log.info("\n%s", table.to_string())
    return table


def run_predicted(
    calibration_csv, trajectory_csv, physics_csv, figures_dir, sim_cfg: dict, stimuli_cfg: dict, source: str, vowel: str
) -> pd.DataFrame:
    """Predicted trajectories of the experiment's glides over ``vowel`` (variant ``source``),
    their physics rows and one figure per glide."""
    sim = variant_config(sim_cfg, source)
    calibration = pd.read_csv(calibration_csv)
    model = VowelModel(sim, vowel)
    Path(figures_dir).mkdir(parents=True, exist_ok=True)
    tables, rows = [], []
    for label, spec in experiment_glides(stimuli_cfg, vowel).items():
        res, _, traj, _, physics, _ = simulate_checked(sim, spec, calibration, model)
        tables.append(traj.assign(f1_hz=model.f1_hz))
        rows.append(physics)
        plot_glide(
            Path(figures_dir) / f"{label}.png",
            res,
            traj,
            model.f1_hz,
            "predicted " + glide_title(spec, source, physics),
            sim["spectrogram"],
        )
        log.info(
            "%s %s: F1 = %.1f Hz, physics %s",
            source,
            label,
            model.f1_hz,
            "pass" if physics["passes"] else f"FAIL ({physics['failed']})",
        )
    _mkdirs(trajectory_csv, physics_csv)
    out = pd.concat(tables)
    out.to_csv(trajectory_csv, index=False)
    pd.DataFrame(rows, columns=list(PHYSICS_COLUMNS)).to_csv(physics_csv, index=False)
    return out


def run_predicted_dr(trajectory_csvs, table_csv, f_low_hz: float, dr_cfg: dict) -> pd.DataFrame:
    """``predicted_dr.csv``: DR of each predicted trajectory (with its variant)."""
    trajectories = pd.concat(pd.read_csv(p) for p in trajectory_csvs)
    parts = []
    for source, part in trajectories.groupby("source", sort=False):
        parts.append(predicted_dr_table(part, f_low_hz, dr_cfg).assign(source=source))
    table = pd.concat(parts, ignore_index=True)
    _mkdirs(table_csv)
    table.to_csv(table_csv, index=False)
    log.info("\n%s", table.to_string())
    return table


def run_population(
    calibration_csv, population_csv, effect_csv, figure_png, sim_cfg: dict, stimuli_cfg: dict, dr_cfg: dict, source: str
) -> pd.DataFrame:
    """``predicted_population.csv``, ``predicted_effect.csv`` and the effect figure (variant ``source``);
    the figure places the paper's fixed vowel effect (Table 2) on the predicted draws."""
    from ..report.paper import paper_values
    from .population import effect_table, plot_effect, simulate_population

    table2 = paper_values("table2")
    paper_effect = float(table2.loc[table2.iloc[:, 0] == "vowel"].iloc[0, 1])

    sim = variant_config(sim_cfg, source)
    pop_cfg = sim["population"]
    population = simulate_population(sim, stimuli_cfg, dr_cfg, pd.read_csv(calibration_csv), pop_cfg)
    effect = effect_table(population, source, int(pop_cfg["seed"]), int(pop_cfg["n_bootstrap"]))
    _mkdirs(population_csv, effect_csv, figure_png)
    population.to_csv(population_csv, index=False)
    effect.to_csv(effect_csv, index=False)
    plot_effect(population, effect, paper_effect, figure_png)
    log.info(
        "%s: %d DR values (%d NaN); effect\n%s",
        source,
        len(population),
        int(population["dr"].isna().sum()),
        effect.to_string(index=False),
    )
    return population
