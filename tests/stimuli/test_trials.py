"""Trial lists: the generator meets every constraint; the independent validator catches violations."""

import pandas as pd
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from modallock.design import Condition
from modallock.stimuli.trials import (
    TrialListError,
    find_violations,
    longest_runs,
    make_trial_list,
    subject_seed,
)


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(seed=st.integers(min_value=0, max_value=2**63 - 1), n_blocks=st.integers(min_value=1, max_value=8))
def test_generated_lists_satisfy_every_constraint(seed, n_blocks):
    table = make_trial_list(n_blocks, seed)
    assert len(table) == 24 * n_blocks
    assert find_violations(table) == []
    runs = longest_runs(table)
    assert runs["stimulus"] <= 2 and max(runs["vowel"], runs["direction"], runs["speed"]) <= 3
    counts = table.groupby(["block", "vowel", "direction", "speed"]).size()
    assert (counts == 3).all() and len(counts) == 8 * n_blocks


def test_same_seed_same_list_and_seed_depends_only_on_id():
    assert make_trial_list(3, 42).equals(make_trial_list(3, 42))
    assert not make_trial_list(3, 42).equals(make_trial_list(3, 43))
    assert subject_seed("S01", 7) == subject_seed("S01", 7)
    assert subject_seed("S01", 7) != subject_seed("S02", 7)
    assert subject_seed("S01", 7) != subject_seed("S01", 8)


def _list_from(conditions, block_size=24):
    return pd.DataFrame(
        {
            "trial": range(1, len(conditions) + 1),
            "block": [i // block_size + 1 for i in range(len(conditions))],
            "vowel": [c.vowel for c in conditions],
            "direction": [c.direction for c in conditions],
            "speed": [c.speed for c in conditions],
        }
    )


def _valid_conditions(n_blocks=2):
    table = make_trial_list(n_blocks, 1)
    return [Condition(*r) for r in table[["vowel", "direction", "speed"]].itertuples(index=False)]


def test_validator_rejects_three_identical_stimuli_in_a_row():
    conds = _valid_conditions(1)
    # swap so that three equal stimuli stand together (block stays balanced)
    target = conds[0]
    others = [i for i, c in enumerate(conds) if c == target and i > 2]
    conds[1], conds[others[0]] = conds[others[0]], conds[1]
    conds[2], conds[others[1]] = conds[others[1]], conds[2]
    problems = find_violations(_list_from(conds))
    assert any("3 identical stimuli in a row ending at trial 3" in p for p in problems)


def test_validator_rejects_four_identical_vowels_across_a_block_boundary():
    """Two blocks valid on their own, joined so that [i] runs 2 + 2 across the boundary."""
    blocks = [make_trial_list(1, s) for s in range(400)]
    ending = next(b for b in blocks if list(b.vowel.iloc[-3:]) == ["a", "i", "i"])
    starting = next(b for b in blocks if list(b.vowel.iloc[:3]) == ["i", "i", "a"])
    assert find_violations(ending) == [] and find_violations(starting) == []
    joined = pd.concat([ending, starting.assign(block=2)], ignore_index=True)
    joined["trial"] = range(1, 49)
    problems = find_violations(joined)
    assert any("4 identical vowels in a row ending at trial 26" in p for p in problems)


def test_validator_rejects_unbalanced_block_and_bad_labels():
    conds = _valid_conditions(1)
    conds[0] = conds[1] if conds[1] != conds[0] else conds[2]
    assert any("occurs" in p for p in find_violations(_list_from(conds)))
    bad = _list_from(_valid_conditions(1))
    bad.loc[3, "vowel"] = "o"
    assert any("unknown vowel" in p for p in find_violations(bad))
    gap = _list_from(_valid_conditions(1)).drop(index=5).reset_index(drop=True)
    assert any("trial numbers" in p for p in find_violations(gap))


def test_impossible_constraints_stop_with_a_clear_error():
    # alternating every factor allows only two conditions: a balanced block cannot exist
    with pytest.raises(TrialListError, match="max_identical"):
        make_trial_list(1, 0, max_identical_factor_run=1, max_search_nodes=5000)
    with pytest.raises(TrialListError, match="block_size 20"):
        make_trial_list(1, 0, block_size=20)
