"""Long conservation check: 10^7 elastic collisions in periodic boxes (3D and 2D).

Records the relative energy drift, the momentum drift (relative to N sqrt(m T)) and the
smallest pair gap after the run (O(N^2) check).  m = sigma = k_B T = 1.

Usage: PYTHONPATH=. python benchmarks/md/conservation_1e7.py
Writes benchmarks/md/conservation_1e7.json.
"""

from __future__ import annotations

import json
import math
import platform
import time
from pathlib import Path

import numba
import numpy as np

from chapman.atomic import write_text_atomic
from sim import events as ev
from sim.scenes import build_equilibrium
from sim.state import overlap_gap, run


def check(d: int, n: int, phi: float, n_coll: int, seed: int) -> dict:
    st = build_equilibrium(d=d, n=n, phi=phi, seed=seed)
    _, v = st.synced()
    e0 = ev.kinetic_energy(v, st.m)
    p0 = (st.m[:, None] * v).sum(0)
    t0 = time.perf_counter()
    run(st, n_collisions=n_coll, chunk=10**6)
    wall = time.perf_counter() - t0
    _, v = st.synced()
    e1 = ev.kinetic_energy(v, st.m)
    p1 = (st.m[:, None] * v).sum(0)
    scale = n * math.sqrt(2 * e0 / (d * n))
    return dict(d=d, n=n, phi=phi, seed=seed,
                path="lists" if st.neighbour_lists else "cells", collisions=st.n_pair,
                energy_rel_drift=float(e1 / e0 - 1),
                momentum_rel_drift=float(np.max(np.abs(p1 - p0)) / scale),
                min_gap=overlap_gap(st), wall_time_s=wall)


def main() -> None:
    rows = [check(3, 4000, 0.30, 10_000_000, 1), check(2, 4000, 0.50, 10_000_000, 2),
            check(3, 4000, 0.45, 10_000_000, 3)]  # the last one on neighbour lists
    out = dict(script="benchmarks/md/conservation_1e7.py", rows=rows,
               python=platform.python_version(), numba=numba.__version__,
               criteria="energy < 1e-10 relative, momentum < 1e-12 of N sqrt(mT), gap > -1e-9")
    write_text_atomic(Path(__file__).with_name("conservation_1e7.json"),
                      json.dumps(out, indent=1) + "\n")
    print(json.dumps(out, indent=1))


if __name__ == "__main__":
    main()
