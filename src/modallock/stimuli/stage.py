"""File-to-file steps of stage 1 (called by ``workflow/scripts/{stimuli,trial_list,
session_playback,stimuli_figures}.py``, one per rule).

Each function reads its inputs, calls the pure functions of the subpackage and writes its
outputs; ``stimuli_cfg``, ``trials_cfg`` and ``session_cfg`` are the ``stimuli``, ``trials``
and ``session`` sections of ``config/config.yaml``, narrowed by the rule to the keys it reads. Each imports what its rule needs inside
the function, so that an edit to the trial-list code does not rerun the sound rules (see
:mod:`modallock.codeinputs`).
"""

from __future__ import annotations

import logging
from pathlib import Path

log = logging.getLogger(__name__)


def run_stimuli(stimuli_cfg: dict, manifest_csv) -> None:
    """Reference glides and cues beside ``manifest_csv`` (``glides/``, ``cues/``), and the manifest."""
    from .sounds import write_stimulus_set

    manifest_path = Path(manifest_csv)
    manifest = write_stimulus_set(stimuli_cfg, manifest_path.parent, project_dir=".")
    manifest.to_csv(manifest_path, index=False)
    log.info("wrote %d stimuli to %s", len(manifest), manifest_path.parent)


def run_trial_list(subject: str, n_blocks: int, seed: int, trials_cfg: dict, trial_list_csv) -> None:
    """One subject's pseudo-randomised trial list of ``n_blocks`` blocks to ``trial_list_csv``."""
    from .trials import constraints_from_config, longest_runs, make_trial_list

    table = make_trial_list(
        n_blocks=n_blocks,
        seed=seed,
        max_search_nodes=trials_cfg["max_search_nodes"],
        **constraints_from_config(trials_cfg),
    )
    table.to_csv(trial_list_csv, index=False)
    log.info("%s: %d trials, seed %d, longest runs %s", subject, len(table), seed, longest_runs(table))


def run_session_playback(
    subject: str, manifest_csv, trial_list_csv, stimuli_cfg: dict, session_cfg: dict, wav_path, schedule_csv
) -> None:
    """The whole session as played in the earphones (16-bit WAV) and its schedule (``trials.csv`` format)."""
    import pandas as pd
    import soundfile as sf

    from .session import schedule, session_playback
    from .sounds import read_stimulus_set

    trial_list = pd.read_csv(trial_list_csv)
    cues, glides, fs = read_stimulus_set(manifest_csv)
    audio = session_playback(trial_list, cues, glides, stimuli_cfg, session_cfg)
    sf.write(wav_path, audio, fs, subtype="PCM_16")
    schedule(trial_list, stimuli_cfg, session_cfg).to_csv(schedule_csv, index=False, float_format="%.6f")
    log.info("%s: %d trials, %.1f s of audio", subject, len(trial_list), len(audio) / fs)


def run_stimuli_figures(
    manifest_csv, subjects, trial_list_csvs, stimuli_cfg: dict, trials_cfg: dict, glides_png, summary_csv, counts_csv
) -> None:
    """The reference-glide figure, and the trial-list summary and condition counts over ``subjects``."""
    from .figures import plot_reference_glides
    from .trials import summarise_trial_lists

    errors = plot_reference_glides(manifest_csv, stimuli_cfg, glides_png)
    log.info("glide frequency errors:\n%s", errors.to_string())
    summary, counts = summarise_trial_lists(subjects, trial_list_csvs, trials_cfg)
    summary.to_csv(summary_csv, index=False)
    counts.to_csv(counts_csv, index=False)
