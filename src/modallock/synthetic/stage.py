"""File-to-file step of the synthetic cohort (called by ``workflow/scripts/synthesize_subject.py``)."""

from __future__ import annotations

import logging
from pathlib import Path

log = logging.getLogger(__name__)


def run_synthesize_subject(subject: str, trial_list_csv, profile: str, seed: int, config: dict, outputs) -> dict:
    """One virtual subject's session in the recordings contract, with her true f0.

    Parameters
    ----------
    subject : str
        Her id (for the log).
    trial_list_csv : path
        Her trial list (``stimuli/trial_lists/{subject}.csv``).
    profile, seed
        Her behaviour profile and seed (``config/subjects.tsv``).
    config : dict
        The ``stimuli`` (the session schedule's keys), ``session`` and ``synthetic`` sections of
        ``config/config.yaml``, as the rule narrows them.
    outputs : sequence of path
        The files the rule declares, all in one folder: ``session.wav``, ``trials.csv``,
        ``truth.csv``, ``truth_trials.csv``, ``subject.json``.

    Returns
    -------
    dict
        File name -> path written.

    Raises
    ------
    RuntimeError
        If the files written are not the files the rule declares.
    """
    import pandas as pd

    from .cohort import write_subject

    folder = Path(list(outputs)[0]).parent
    paths = write_subject(folder, pd.read_csv(trial_list_csv), profile, seed, config)
    missing = {str(Path(p)) for p in outputs} - {str(p) for p in paths.values()}
    if missing:
        raise RuntimeError(f"write_subject did not write {sorted(missing)}; rule outputs and package disagree")
    info = pd.read_csv(paths["truth_trials.csv"])
    log.info(
        "%s (profile %s, seed %d): %d trials, kinds %s, %d modal-locking episodes",
        subject,
        profile,
        seed,
        len(info),
        info["kind"].value_counts().to_dict(),
        int(info["locked"].sum()),
    )
    return paths
