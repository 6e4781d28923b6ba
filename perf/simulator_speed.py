"""Real-time factor of the simulator: a 2 s glide, N = 100 elements, 20 µs steps.

Prints the first-call time (numba compile, or loading the cache when it is warm), the
median, fastest and slowest wall (and CPU) time of ``--repeats`` runs of the time loop
(the spread shows how much the shared machine disturbed the runs), the CPU time per
step of the tract (Crank–Nicolson in its eigenbasis, as the loop runs it, and the
tridiagonal solve it replaces) and of the folds (RK4 + flow) alone, and on the last line
``real_time_factor=<simulated seconds per median wall second>``. One core, compile
excluded. Before the last line, VocalTractLab's factor on a glide of the same length
(``vtl_real_time_factor=``; skipped where the optional extra ``peer`` is missing). Before that, the CPU-time factor (simulated seconds per CPU second), which
is what an undisturbed core gives; on a shared machine the wall time is longer.

What remains per step: the folds (four RK4 stages, each a serial chain of the
flow's division, the log of the aerodynamic force and the 2x2 solves: latency, not
arithmetic) a little over half, the modal tract step (2(N + 1) independent
multiply-adds, vectorised) a third, the controller and the output the rest.

Then the same glide with the interactive source (``simulator.source: interactive``, the
flow solved with the tract at each step) and its factor on the last line,
``interactive_real_time_factor=<…>`` (the project's target: at least 30, median, one core);
then the two-mass source (``twomass_real_time_factor=<…>``, the same target).

    python perf/simulator_speed.py [--repeats 9]
"""

from __future__ import annotations

import argparse
import statistics
import time

import numpy as np
from numba import njit

from modallock.config import load_config
from modallock.simulator.folds import rk4_step
from modallock.simulator.model import VowelModel, variant_config
from modallock.simulator.sources import paper
from modallock.simulator.tract import cn_step, modal_step


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=9)
    ap.add_argument("--duration", type=float, default=2.0, help="simulated glide length (s)")
    args = ap.parse_args()
    sim = load_config()["simulator"]
    model = VowelModel(sim, "oe")
    dt = model.dt
    n = int(round(args.duration / dt))
    # f̃0 350 -> 810 Hz with P ∝ f̃0² (the benchmark needs no calibration)
    f = np.linspace(350.0, 810.0, n + 1)
    p_steps = (f / 187.0) ** 2

    t0 = time.perf_counter()
    model.simulate(p_steps[:100], feedback=True)
    first = time.perf_counter() - t0
    hits = sum(paper.run_loop.stats.cache_hits.values())
    print(f"first call: {first:.2f} s ({'numba cache loaded' if hits else 'compiled'}; not in the timing below)")

    walls, cpus = [], []
    for _ in range(args.repeats):
        t0, c0 = time.perf_counter(), time.process_time()
        model.simulate(p_steps, feedback=True)
        walls.append(time.perf_counter() - t0)
        cpus.append(time.process_time() - c0)
    med, cpu = statistics.median(walls), statistics.median(cpus)
    print(
        f"{args.duration:g} s glide, N = {sim['n_elements']}, dt = {dt * 1e6:g} µs, {n} steps: median wall "
        f"{med:.3f} s (fastest {min(walls):.3f}, slowest {max(walls):.3f}), CPU {cpu:.3f} s over {args.repeats} "
        f"runs ({med / n * 1e6:.3f} µs/step wall, {cpu / n * 1e6:.3f} µs/step CPU; wall > CPU means the core "
        f"was shared)"
    )

    # breakdown: each element's compiled step alone, in a compiled loop of n steps
    fp, cn = model.folds, model.cn
    psi, pi = np.zeros(model.fem.n_nodes), np.zeros(model.fem.n_nodes)
    work = np.empty_like(psi)
    targs = (
        cn.b_diag,
        cn.b_off,
        cn.k_diag,
        cn.k_off,
        cn.s_sub,
        cn.s_cprime,
        cn.s_inv,
        cn.s_low,
        dt,
        cn.c2,
        cn.source_gain,
        work,
    )
    fargs = (
        np.linalg.inv(fp.mass),
        fp.stiffness,
        fp.g_m,
        fp.h0_m,
        model.c_iner * fp.width_m * fp.h1_m,
        model.c_g,
        model.p_sub,
        0.5 * model.rho * fp.width_m * fp.length_m * fp.h1_m**2,
        fp.moment_area_m2,
        fp.k_hertz,
        dt,
    )
    x = model.initial_state()
    y = np.zeros(2 * model.modal.n_modes)
    _tract_loop(2, psi, pi, *targs)
    _modal_loop(2, y, model.modal.table)
    _fold_loop(2, x, *fargs)
    for name, fn in (
        (
            f"tract, modal Crank–Nicolson ({model.modal.n_modes} modes; used by the loop)",
            lambda: _modal_loop(n, y, model.modal.table),
        ),
        ("tract, tridiagonal Crank–Nicolson (N + 1 nodes; replaced)", lambda: _tract_loop(n, psi, pi, *targs)),
        ("folds (RK4 with the flow in each stage)", lambda: _fold_loop(n, x, *fargs)),
    ):
        c = []
        for _ in range(args.repeats):
            c0 = time.process_time()
            fn()
            c.append(time.process_time() - c0)
        print(f"  {name}: {statistics.median(c) / n * 1e6:.3f} µs/step CPU")
    print(
        f"CPU-time real-time factor {args.duration / cpu:.1f} (simulated s per CPU s: what one undisturbed core "
        f"would give); fastest run {args.duration / min(walls):.1f}"
    )
    _print_vtl(sim, args)
    print(f"real_time_factor={args.duration / med:.1f}")

    inter = VowelModel(variant_config(sim, "interactive"), "oe")
    walls, cpus = _timed_runs(inter, p_steps, args.repeats)
    med_i, cpu_i = statistics.median(walls), statistics.median(cpus)
    print(
        f"interactive source, same glide: median wall {med_i:.3f} s (fastest {min(walls):.3f}, slowest "
        f"{max(walls):.3f}), CPU {cpu_i:.3f} s ({med_i / n * 1e6:.3f} µs/step wall); CPU-time factor "
        f"{args.duration / cpu_i:.1f}"
    )
    print(f"interactive_real_time_factor={args.duration / med_i:.1f}")

    # the two-mass source over the same f̃0 range, Q from its own calibration's rule of thumb
    # (f̃0 ≈ 131 Hz x Q; the benchmark needs no calibration)
    two = VowelModel(variant_config(sim, "twomass"), "oe")
    walls, cpus = _timed_runs(two, f / 131.0, args.repeats)
    med_t, cpu_t = statistics.median(walls), statistics.median(cpus)
    print(
        f"twomass source, same f̃0 range: median wall {med_t:.3f} s (fastest {min(walls):.3f}, slowest "
        f"{max(walls):.3f}), CPU {cpu_t:.3f} s ({med_t / n * 1e6:.3f} µs/step wall); CPU-time factor "
        f"{args.duration / cpu_t:.1f}"
    )
    print(f"twomass_real_time_factor={args.duration / med_t:.1f}")


def _timed_runs(model, p_steps, repeats: int) -> tuple[list, list]:
    """Wall and CPU times (s) of ``repeats`` runs of ``model`` over ``p_steps`` (compiled first)."""
    model.simulate(p_steps[:100], feedback=True)  # compile or load the cache
    walls, cpus = [], []
    for _ in range(repeats):
        t0, c0 = time.perf_counter(), time.process_time()
        model.simulate(p_steps, feedback=True)
        walls.append(time.perf_counter() - t0)
        cpus.append(time.process_time() - c0)
    return walls, cpus


def _print_vtl(sim: dict, args) -> None:
    """VocalTractLab's factor on a glide of the same length (docs/simulator-peer.md), if installed."""
    from modallock.peer_vtl.glides import real_time_factor

    try:
        rtf = real_time_factor(sim["vtl"], "2", 150.0, 450.0, args.duration, args.repeats)
    except ImportError as exc:
        print(f"VocalTractLab: not run ({exc})")
        return
    print(
        f"VocalTractLab 2.4 (JD3, triangular glottis, shape 2, commanded F0 150 -> 450 Hz over {args.duration:g} s): "
        f"median wall {rtf['sound_s'] / rtf['wall']:.3f} s, CPU {rtf['sound_s'] / rtf['cpu']:.3f} s over "
        f"{args.repeats} runs ({1 / rtf['cpu']:.2f} CPU s per s of sound); vtl_real_time_factor={rtf['wall']:.2f}"
    )


@njit
def _tract_loop(n, psi, pi, b_diag, b_off, k_diag, k_off, s_sub, s_cprime, s_inv, s_low, dt, c2, sg, work):
    for _ in range(n):
        cn_step(psi, pi, 1.0, 1.0, b_diag, b_off, k_diag, k_off, s_sub, s_cprime, s_inv, s_low, dt, c2, sg, work)


@njit
def _modal_loop(n, y, table):
    for _ in range(n):
        modal_step(y, 2.0, table)


@njit
def _fold_loop(n, x, mi, kk, g, h0, inertance, c_g, p_sub, aero_coef, moment_area, k_hertz, dt):
    for _ in range(n):
        rk4_step(
            x, 4.0, 4.0, 4.0, 0.01, 1.0, 10.0, dt, mi, kk, g, h0, inertance, c_g, p_sub, aero_coef, moment_area, k_hertz
        )


if __name__ == "__main__":
    main()
