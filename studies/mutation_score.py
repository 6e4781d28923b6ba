"""Mutation testing of the referees, and the share of mutants their own unit tests kill.

Runs mutmut (configured in ``[tool.mutmut]`` of pyproject.toml: the mutants of
``dr.py``, ``analysis/glides.py`` and ``simulator/diagnostics.py``, the tests of
``tests/test_dr.py``, ``test_fullness_edges.py``, ``tests/simulator/test_physics.py``
and ``test_physics_verdict.py``) on the three referees, with ``NUMBA_DISABLE_JIT=1`` so that
the DR kernels run as Python and their mutants are reached, and prints per referee the
number of mutants, killed and surviving, and the kill rate, as ``name=value`` lines; the
surviving mutants' names go to ``mutants/survivors.txt`` (see them with ``mutmut show NAME``)::

    python studies/mutation_score.py            # about 15-20 min on one core of the shared machine
    python studies/mutation_score.py --report   # only read the results of the last run

The referees: ``dr.py`` whole (the Duration Ratio and fullness), ``glide_fullness`` of
``analysis/glides.py`` (the rest of that module is the analysis, tested with recordings), and the
physics verdict: every function of ``simulator/diagnostics.py`` but ``self_oscillation`` (the
phonation-threshold tool), ``glide_physics`` (the adapter from a model run to the verdict's
signals) and ``operating_point`` (a label), which need model runs and are covered by
``tests/simulator/test_interactive_glides.py``, the threshold tests and the workflow tests.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
from pathlib import Path

PROJECT = Path(__file__).resolve().parents[1]

#: The functions of simulator/diagnostics.py that make the verdict.
VERDICT_FUNCTIONS = (
    "interval_mean_power",
    "work_j",
    "_windows",
    "power_ratios",
    "windowed_rms",
    "particle_velocity",
    "bernoulli_limit",
    "driven_velocity_ratio",
    "fold_overlap_max_mm",
    "beta_limit_fraction",
    "chaos_difference",
    "voicing_flips",
    "track_difference",
    "_same_frames",
    "step_difference",
    "failed_limits",
    "glide_verdict",
)

#: referee: (mutmut's results file under mutants/, the mutant-name patterns)
REFEREES = {
    "dr": ("src/modallock/dr.py.meta", ["modallock.dr.*"]),
    "glide_fullness": (
        "src/modallock/analysis/glides.py.meta",
        ["modallock.analysis.glides.x_glide_fullness__mutmut_*"],
    ),
    "physics_verdict": (
        "src/modallock/simulator/diagnostics.py.meta",
        [f"modallock.simulator.diagnostics.x_{f}__mutmut_*" for f in VERDICT_FUNCTIONS],
    ),
}


def _selected(name: str, patterns: list[str]) -> bool:
    from fnmatch import fnmatchcase

    return any(fnmatchcase(name, p) for p in patterns)


def report() -> list[str]:
    """Print the scores of the last run; return the surviving mutants' names."""
    survivors = []
    for referee, (meta, patterns) in REFEREES.items():
        codes = json.loads((PROJECT / "mutants" / meta).read_text())["exit_code_by_key"]
        codes = {k: v for k, v in codes.items() if _selected(k, patterns)}
        run = {k: v for k, v in codes.items() if v is not None}
        survived = sorted(k for k, v in run.items() if v == 0)
        survivors += survived
        print(f"{referee}_mutants={len(codes)}")
        print(f"{referee}_run={len(run)}")
        print(f"{referee}_killed={len(run) - len(survived)}")
        print(f"{referee}_survived={len(survived)}")
        print(f"{referee}_kill_rate={(len(run) - len(survived)) / len(run):.3f}" if run else f"{referee}_kill_rate=nan")
    (PROJECT / "mutants" / "survivors.txt").write_text("\n".join(survivors) + "\n")
    return survivors


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--report", action="store_true", help="only read the results of the last run")
    args = ap.parse_args()
    if not args.report:
        patterns = [p for _, pats in REFEREES.values() for p in pats]
        env = dict(os.environ, NUMBA_DISABLE_JIT="1")
        subprocess.run(
            [sys.executable, "-m", "mutmut", "run", "--max-children", "1", *patterns], cwd=PROJECT, env=env, check=True
        )
    report()


if __name__ == "__main__":
    main()
