"""How VocalTractLab's jumps depend on the jump criterion (docs/simulator-peer.md).

Reads the trajectories of ``snakemake simulation_vtl`` (results/simulation/vtl/glides/*.csv)
and prints, for each (window, least change) pair, every glide's jump count and its
from -> to medians, starting with simulator.jumps' own 40 Hz within 30 ms and ending with
simulator.vtl.jumps'. No VTL run: only the analysis is repeated.

    python studies/vtl_jump_criteria.py
"""

from __future__ import annotations

from pathlib import Path

import pandas as pd

from modallock.config import load_config
from modallock.peer_vtl.jumps import jump_rows, jumps_table

CRITERIA = ((0.03, 40.0), (0.1, 40.0), (0.15, 40.0), (0.2, 60.0))


def main() -> None:
    cfg = load_config()["simulator"]
    paths = sorted(Path("results/simulation/vtl/glides").glob("*.csv"))
    if not paths:
        raise SystemExit("no VTL trajectories: run `snakemake --cores 2 simulation_vtl` first")
    trajs = [pd.read_csv(p, dtype={"vowel": str}) for p in paths]
    vtl = cfg["vtl"]["jumps"]
    for window, least in (*CRITERIA, (vtl["jump_window_s"], vtl["jump_min_hz"])):
        jcfg = {**vtl, "jump_window_s": window, "jump_min_hz": least}
        table = jumps_table([row for traj in trajs for row in jump_rows(traj, jcfg)])
        cells = [
            f"{g}: {n}" + (f" ({a:.0f} -> {b:.0f} Hz)" if n else "")
            for g, n, a, b in zip(table["glide"], table["n_jumps"], table["jump_from_hz"], table["jump_to_hz"])
        ]
        print(f"{least:g} Hz within {window:g} s: " + "; ".join(cells))


if __name__ == "__main__":
    main()
