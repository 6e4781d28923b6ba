"""The predicted population of the interactive variant, as the workflow's
``simulation_population`` rule makes it, into a scratch directory (default /tmp):
predicted_population.csv, predicted_effect.csv and the figure, and a summary.

    python studies/simulator_interactive_population.py [--out /tmp/modallock_population]
"""

from __future__ import annotations

import argparse
from pathlib import Path

from modallock.config import load_config
from modallock.simulator.stage import run_calibration, run_population


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", default="/tmp/modallock_population")
    args = ap.parse_args()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    cfg = load_config()
    run_calibration(out / "calibration.csv", cfg["simulator"], "paper")
    pop = run_population(
        out / "calibration.csv",
        out / "predicted_population.csv",
        out / "predicted_effect.csv",
        out / "predicted_effect.png",
        cfg["simulator"],
        cfg["stimuli"],
        cfg["analysis"]["dr"],
        "interactive",
    )
    print(pop.groupby("vowel")["dr"].describe().to_string())
    print((out / "predicted_effect.csv").read_text())


if __name__ == "__main__":
    main()
