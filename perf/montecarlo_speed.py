"""Speed of the DR Monte Carlo: closed form vs sampled trajectories (prints medians).

    python perf/montecarlo_speed.py

The closed form (modallock.stats.montecarlo.jump_pattern_dr) against the sampled-
trajectory DR of the analysis stage (modallock.dr.duration_ratio_batch) on tokens
rendered by jump_pattern_f0 (3000 frames per token: 1 ms frames on a 3 s glide).
"""

from __future__ import annotations

import time

import numpy as np

from modallock.dr import duration_ratio_batch
from modallock.stats.montecarlo import jump_pattern_dr, jump_pattern_f0, simulate_dr


def median_time(fn, repeats: int) -> float:
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return float(np.median(times))


def main() -> None:
    rng = np.random.default_rng(0)
    n = 1_000_000
    t = median_time(lambda: simulate_dr(300.0, 50.0, 100.0, n, rng), 5)
    print(f"closed form, draws + DR + moments: {n} tokens in {t:.3f} s (median of 5)")
    f = rng.normal(300.0, 50.0, n)
    t = median_time(lambda: jump_pattern_dr(f, 100.0), 5)
    print(f"closed form, DR only:              {n} tokens in {t:.3f} s (median of 5)")
    m, frames = 2000, 3000
    time_s = np.linspace(0.0, 3.0, frames)
    f0 = np.stack([jump_pattern_f0(time_s, x, 100.0, 3.0) for x in rng.normal(300.0, 50.0, m)])
    duration_ratio_batch(time_s, f0[:2])  # compile
    t = median_time(lambda: duration_ratio_batch(time_s, f0), 3)
    print(
        f"sampled, duration_ratio_batch:     {m} tokens x {frames} frames in {t:.3f} s "
        f"(median of 3) -> {t * n / m:.0f} s per million, rendering not counted"
    )


if __name__ == "__main__":
    main()
