"""Does the stage find a modal-locking vowel effect when there is one, and only then?

Cohorts are simulated directly as all.csv rows (the synthetic cohort of the workflow is
not needed): 8 subjects x 96 glides (4 blocks of the 2^3 design), DR of each glide =
DR of a logarithmically linear jump pattern (the Monte Carlo's closed form) + a
subject offset + glide-to-glide noise. Without perturbation no glide jumps (both
vowels DR = 1/3 + noise); with the strong perturbation every [i] glide has a 100 Hz
jump at F_tilde ~ N(350 Hz, 50 Hz) (E[DR] = 0.24) and [ɑ] none.
"""

from __future__ import annotations

from itertools import product

import numpy as np
import pandas as pd

from modallock.stats.data import analysis_rows, check_glides
from modallock.stats.mixed import lme_table
from modallock.stats.montecarlo import jump_pattern_dr
from modallock.stats.ttests import hypothesis_tests

NOISE_SD = 0.09  # glide-to-glide SD of DR (the paper's SDs are ~0.1)
SUBJECT_SD = 0.02


def cohort(seed: int, perturb_i: bool, n_subjects: int = 8, repeats: int = 12) -> pd.DataFrame:
    rng = np.random.default_rng(seed)
    rows = []
    for s in range(n_subjects):
        offset = rng.normal(0, SUBJECT_SD)
        trial = 0
        for _ in range(repeats):
            for speed, direction, vowel in product(("fast", "slow"), ("fall", "rise"), ("a", "i")):
                trial += 1
                if perturb_i and vowel == "i":
                    base = jump_pattern_dr(np.array([rng.normal(350.0, 50.0)]), 100.0)[0]
                else:
                    base = 1 / 3
                dr = float(np.clip(base + offset + rng.normal(0, NOISE_SD), 0, 1))
                rows.append(
                    dict(
                        subject=f"S{s + 1:02d}",
                        trial=trial,
                        vowel=vowel,
                        direction=direction,
                        speed=speed,
                        full="True",
                        excluded="False",
                        exclusion_reason="",
                        qualified="True",
                        included="True",
                        t_A=np.nan,
                        t_B=np.nan,
                        t_a=np.nan,
                        t_b=np.nan,
                        dr=dr,
                    )
                )
    return analysis_rows(check_glides(pd.DataFrame(rows)))


def vowel_p_values(rows: pd.DataFrame) -> tuple[float, float]:
    """(mixed-model p of the vowel term, pooled Welch p of Hypothesis 1)."""
    table, fit = lme_table(rows, ["bfgs", "powell", "nm"], 1e-6)
    assert fit.converged
    tests = hypothesis_tests(rows, 1 / 3, 0.01, 0.05, 0.8).set_index("test")
    return float(table.set_index("term").loc["vowel", "p_value"]), float(tests.loc["H1 pooled", "p_value"])


def test_without_perturbation_the_vowel_effect_is_not_significant_in_most_seeds():
    p = np.array([vowel_p_values(cohort(seed, perturb_i=False)) for seed in range(20)])
    significant = (p < 0.05).sum(axis=0)
    assert significant[0] <= 3, p[:, 0]  # the nominal rate is 1 in 20
    assert significant[1] <= 3, p[:, 1]


def test_with_a_strong_perturbation_the_vowel_effect_is_found_in_every_seed():
    for seed in range(5):
        rows = cohort(100 + seed, perturb_i=True)
        p_lme, p_welch = vowel_p_values(rows)
        table, _ = lme_table(rows, ["bfgs", "powell", "nm"], 1e-6)
        vowel = table.set_index("term").loc["vowel"]
        assert p_lme < 1e-3 and p_welch < 1e-3
        # E[DR] 0.241 vs 1/3, less the part that clipping DR at 0 gives back
        assert -0.12 < vowel["estimate"] < -0.04
        assert vowel["df"] == len(rows) - 8 - 3
