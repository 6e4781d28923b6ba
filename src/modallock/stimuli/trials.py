"""Pseudo-randomised trial lists (paper, "Experimental setup").

Each subject has her own list: blocks of ``block_size`` (24) trials in which each of
the eight conditions occurs ``repeats_per_block`` (3) times; three identical stimuli
are never in a row and four identical directions, vowels or speeds are never in a
row -- not even across block boundaries.

The generator is a randomised depth-first search per block, constrained by the tail
of the list so far. Its search is bounded (``max_search_nodes``), so it always
terminates: with a list, or with :class:`TrialListError` naming the constraints.
:func:`find_violations` checks a finished list independently of the generator.
"""

from __future__ import annotations

import hashlib
from collections.abc import Sequence

import numpy as np
import pandas as pd

from ..design import CONDITIONS, FACTORS, LEVELS, Condition

TRIAL_LIST_COLUMNS = ("trial", "block", "vowel", "direction", "speed")
PLURAL = {"stimulus": "stimuli", "vowel": "vowels", "direction": "directions", "speed": "speeds"}


class TrialListError(RuntimeError):
    """The constraints of the trial list cannot be met (or a list violates them)."""


def constraints_from_config(trials_cfg: dict) -> dict:
    """The design's constraints from ``config['trials']``, as keyword arguments of
    :func:`make_trial_list` and :func:`find_violations` (the search budget aside)."""
    keys = ("block_size", "repeats_per_block", "max_identical_stimulus_run", "max_identical_factor_run")
    return {k: int(trials_cfg[k]) for k in keys}


def subject_seed(subject_id: str, base_seed: int) -> int:
    """Seed of a subject's trial list, derived from the id and the config's base seed.

    It depends on nothing else, so a subject's list is the same whichever other
    subjects exist.

    Parameters
    ----------
    subject_id : str
    base_seed : int

    Returns
    -------
    int
        A 63-bit non-negative seed.
    """
    digest = hashlib.sha256(f"{base_seed}:{subject_id}".encode()).digest()
    return int.from_bytes(digest[:8], "big") >> 1


def _run_length(history: list[Condition], candidate: Condition, key) -> int:
    """Length of the run of equal ``key`` values that ``candidate`` would end."""
    value = key(candidate)
    n = 1
    for previous in reversed(history):
        if key(previous) != value:
            break
        n += 1
    return n


def _allowed(history: list[Condition], candidate: Condition, max_stimulus_run: int, max_factor_run: int) -> bool:
    if _run_length(history, candidate, lambda c: c) > max_stimulus_run:
        return False
    return all(_run_length(history, candidate, lambda c, f=f: getattr(c, f)) <= max_factor_run for f in FACTORS)


def make_trial_list(
    n_blocks: int,
    seed: int,
    block_size: int = 24,
    repeats_per_block: int = 3,
    max_identical_stimulus_run: int = 2,
    max_identical_factor_run: int = 3,
    max_search_nodes: int = 200_000,
) -> pd.DataFrame:
    """Generate one subject's trial list.

    Parameters
    ----------
    n_blocks : int
        Number of blocks (>= 1).
    seed : int
        Seed of the random generator (see :func:`subject_seed`).
    block_size : int
        Trials per block; must equal 8 * ``repeats_per_block``.
    repeats_per_block : int
        Occurrences of each condition per block.
    max_identical_stimulus_run : int
        Longest allowed run of the same condition (paper: 2).
    max_identical_factor_run : int
        Longest allowed run of the same vowel, direction or speed (paper: 3).
    max_search_nodes : int
        Budget of the search per block; exceeding it raises :class:`TrialListError`.

    Returns
    -------
    pandas.DataFrame
        Columns ``trial`` (1..n), ``block`` (1..n_blocks), ``vowel``, ``direction``, ``speed``.
    """
    if n_blocks < 1:
        raise ValueError(f"n_blocks must be >= 1, got {n_blocks}")
    if block_size != len(CONDITIONS) * repeats_per_block:
        raise TrialListError(
            f"block_size {block_size} must equal {len(CONDITIONS)} conditions x repeats_per_block "
            f"{repeats_per_block} = {len(CONDITIONS) * repeats_per_block}; change trials.block_size "
            f"or trials.repeats_per_block in the config"
        )
    if max_identical_stimulus_run < 1 or max_identical_factor_run < 1:
        raise TrialListError("run limits must be >= 1")
    rng = np.random.default_rng(seed)
    history: list[Condition] = []
    blocks: list[int] = []
    for block in range(1, n_blocks + 1):
        block_list = _search_block(
            history, rng, repeats_per_block, max_identical_stimulus_run, max_identical_factor_run, max_search_nodes
        )
        if block_list is None:
            raise TrialListError(
                f"could not build block {block} of {n_blocks} within {max_search_nodes} search steps: "
                f"no ordering of {len(CONDITIONS)} conditions x {repeats_per_block} satisfies 'no more than "
                f"{max_identical_stimulus_run} identical stimuli and no more than {max_identical_factor_run} "
                f"identical directions, vowels or speeds in a row'; relax trials.max_identical_* in the config"
            )
        history.extend(block_list)
        blocks.extend([block] * len(block_list))
    table = pd.DataFrame(
        {
            "trial": np.arange(1, len(history) + 1),
            "block": blocks,
            "vowel": [c.vowel for c in history],
            "direction": [c.direction for c in history],
            "speed": [c.speed for c in history],
        }
    )
    problems = find_violations(
        table, block_size, repeats_per_block, max_identical_stimulus_run, max_identical_factor_run
    )
    if problems:  # the validator is independent of the search: never ship a bad list
        raise TrialListError("generated list violates its constraints: " + "; ".join(problems))
    return table


def _search_block(history, rng, repeats, max_stim, max_factor, budget):
    """Randomised DFS for one block, given the list so far; ``None`` if the budget runs out."""
    remaining = {c: repeats for c in CONDITIONS}
    block: list[Condition] = []
    size = len(CONDITIONS) * repeats
    # stack of candidate lists, one per position; each shuffled once when first reached
    stack: list[list[Condition]] = []
    nodes = 0
    full = history  # constraints look back across the block boundary

    def candidates() -> list[Condition]:
        options = [c for c in CONDITIONS if remaining[c] > 0 and _allowed(full + block, c, max_stim, max_factor)]
        order = rng.permutation(len(options))
        return [options[i] for i in order]

    stack.append(candidates())
    while True:
        nodes += 1
        if nodes > budget:
            return None
        if len(block) == size:
            return block
        if not stack:
            return None  # search space exhausted: infeasible given the history
        if stack[-1]:
            choice = stack[-1].pop()
            block.append(choice)
            remaining[choice] -= 1
            if len(block) == size:
                return block
            stack.append(candidates())
        else:
            stack.pop()
            if not block:
                return None
            undone = block.pop()
            remaining[undone] += 1


def longest_runs(table: pd.DataFrame) -> dict[str, int]:
    """Longest run of identical stimuli and of each factor's level in a trial list.

    Returns
    -------
    dict
        Keys ``stimulus``, ``vowel``, ``direction``, ``speed``.
    """
    out = {}
    keys = {"stimulus": list(zip(table["vowel"], table["direction"], table["speed"]))}
    keys.update({f: list(table[f]) for f in FACTORS})
    for name, values in keys.items():
        best = run = 0
        for i, v in enumerate(values):
            run = run + 1 if i and v == values[i - 1] else 1
            best = max(best, run)
        out[name] = best
    return out


def find_violations(
    table: pd.DataFrame,
    block_size: int = 24,
    repeats_per_block: int = 3,
    max_identical_stimulus_run: int = 2,
    max_identical_factor_run: int = 3,
) -> list[str]:
    """Check a trial list against every constraint of the design.

    Parameters
    ----------
    table : pandas.DataFrame
        A trial list with the columns of :data:`TRIAL_LIST_COLUMNS`.
    block_size, repeats_per_block, max_identical_stimulus_run, max_identical_factor_run
        As for :func:`make_trial_list`.

    Returns
    -------
    list of str
        One message per violation; empty for a valid list.
    """
    problems: list[str] = []
    missing = [c for c in TRIAL_LIST_COLUMNS if c not in table.columns]
    if missing:
        return [f"missing column(s): {', '.join(missing)}"]
    n = len(table)
    if list(table["trial"]) != list(range(1, n + 1)):
        problems.append("trial numbers are not 1..n in order")
    for factor in FACTORS:
        bad = sorted(set(table[factor]) - set(LEVELS[factor]))
        if bad:
            problems.append(f"unknown {factor} label(s): {bad}")
    if problems:
        return problems
    if n % block_size:
        problems.append(f"{n} trials is not a whole number of blocks of {block_size}")
    expected_blocks = [b for b in range(1, n // block_size + 1) for _ in range(block_size)]
    if list(table["block"]) != expected_blocks[:n] or len(expected_blocks) != n:
        problems.append(f"blocks must be consecutive runs of {block_size} trials numbered 1, 2, ...")
    for block, rows in table.groupby("block"):
        counts = rows.groupby(list(FACTORS)).size()
        for cond in CONDITIONS:
            k = int(counts.get(tuple(cond), 0))
            if k != repeats_per_block:
                problems.append(f"block {block}: condition {cond.label} occurs {k} times, not {repeats_per_block}")
    stimuli: Sequence = list(zip(table["vowel"], table["direction"], table["speed"]))
    checks = [("stimulus", stimuli, max_identical_stimulus_run)] + [
        (f, list(table[f]), max_identical_factor_run) for f in FACTORS
    ]
    for name, values, limit in checks:
        run = 0
        for i, v in enumerate(values):
            run = run + 1 if i and v == values[i - 1] else 1
            if run == limit + 1:
                problems.append(
                    f"{run} identical {PLURAL[name]} in a row ending at trial {int(table['trial'].iloc[i])} (limit {limit})"
                )
    return problems


def summarise_trial_list(subject: str, table: pd.DataFrame, **constraints) -> tuple[dict, pd.DataFrame]:
    """Per-subject summary of a trial list, for the report.

    Parameters
    ----------
    subject : str
    table : pandas.DataFrame
        The subject's trial list.
    **constraints
        Passed to :func:`find_violations` (block size, run limits).

    Returns
    -------
    summary : dict
        ``subject, n_trials, n_blocks, longest_stimulus_run, longest_vowel_run,
        longest_direction_run, longest_speed_run, violations`` ('' for none).
    counts : pandas.DataFrame
        Long format ``subject, block, vowel, direction, speed, count``.
    """
    runs = longest_runs(table)
    summary = {
        "subject": subject,
        "n_trials": len(table),
        "n_blocks": int(table["block"].max()),
        **{f"longest_{k}_run": v for k, v in runs.items()},
        "violations": "; ".join(find_violations(table, **constraints)),
    }
    counts = table.groupby(["block", *FACTORS]).size().rename("count").reset_index()
    counts.insert(0, "subject", subject)
    return summary, counts


def summarise_trial_lists(subjects, paths, trials_cfg: dict) -> tuple[pd.DataFrame, pd.DataFrame]:
    """:func:`summarise_trial_list` over several subjects' trial-list CSV files.

    Returns
    -------
    summary : pandas.DataFrame
        One row per subject.
    counts : pandas.DataFrame
        Long format ``subject, block, vowel, direction, speed, count``.
    """
    constraints = constraints_from_config(trials_cfg)
    parts = [summarise_trial_list(subject, pd.read_csv(path), **constraints) for subject, path in zip(subjects, paths)]
    return pd.DataFrame([summary for summary, _ in parts]), pd.concat([counts for _, counts in parts])
