"""Speed of one virtual singer: a whole session (120 glides, 5 blocks) on one core.

    python perf/insilico_speed.py [--repeats 3] [--gain 10] [--source interactive]

Prints the median wall and CPU time of :func:`modallock.insilico.singer.sing_session`
over the repeats (the f̃0 calibration, made once by the workflow, is excluded; the first
run compiles nothing, the loops are cached) and the load average, so that figures taken
on a shared machine can be read. Requirement: under 60 s on one core.
"""

from __future__ import annotations

import argparse
import os
import time

os.environ.setdefault("OMP_NUM_THREADS", "1")  # one core
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np  # noqa: E402

from modallock.config import load_config  # noqa: E402
from modallock.insilico.singer import sing_session  # noqa: E402
from modallock.simulator.glides import calibrate  # noqa: E402
from modallock.simulator.model import variant_config  # noqa: E402
from modallock.stimuli.trials import constraints_from_config, make_trial_list  # noqa: E402

if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--config", default="config/config.yaml")
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--gain", type=float, default=10.0)
    parser.add_argument("--blocks", type=int, default=5)
    parser.add_argument("--source", default=None, help="simulator variant (default insilico.source)")
    args = parser.parse_args()
    config = load_config(args.config)
    if args.source:
        config["insilico"]["source"] = args.source
    cal = calibrate(variant_config(config["simulator"], "paper"))
    trials = make_trial_list(
        args.blocks,
        seed=int(config["insilico"]["seed"]),
        max_search_nodes=config["trials"]["max_search_nodes"],
        **constraints_from_config(config["trials"]),
    )
    sing_session(trials.head(2), 1, args.gain, config, cal)  # warm-up: imports, cached loops
    wall, cpu = [], []
    for r in range(args.repeats):
        t0, c0 = time.perf_counter(), time.process_time()
        s = sing_session(trials, int(config["insilico"]["seed"]) + r, args.gain, config, cal)
        wall.append(time.perf_counter() - t0)
        cpu.append(time.process_time() - c0)
    audio_s = s["truth"]["intention_hz"].notna().sum() * 0.005
    print(
        f"source {config['insilico']['source']}, g = {args.gain:g}/s, {len(trials)} glides "
        f"({audio_s:.0f} s voiced), {args.repeats} repeats, load average {os.getloadavg()[0]:.1f}"
    )
    print(
        f"one singer: median wall {np.median(wall):.1f} s, median CPU {np.median(cpu):.1f} s "
        f"(requirement < 60 s on one core)"
    )
    print(f"singer_seconds={np.median(wall):.2f} singer_cpu_seconds={np.median(cpu):.2f}")
