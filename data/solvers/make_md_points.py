"""Short MD runs for the solver comparisons that data/md/ does not hold (Figs. 6, 7 of seed 000
and the alpha = 0.9 branch of Fig. 2 of seed 002).

Each run is short (well under 3 minutes on the 2-core machine named in
benchmarks/solvers/machine.txt); the output data/solvers/md_points.json stores, for every
run, the parameters, the seed, the wall time and the small time-averaged profiles the
comparisons need.  Units: m = sigma = k_B = 1 (temperatures are half the paper's, which
uses k_B = 1/2).  Column powers are per unit floor length (as returned by sim).

Usage (repository root): PYTHONPATH=. python data/solvers/make_md_points.py
"""

from __future__ import annotations

import json
import platform
import time
from pathlib import Path

import numpy as np

from chapman.atomic import write_text_atomic
from sim.experiments import run_column, run_compartments

HERE = Path(__file__).parent

# Fig. 6 (xi_m vs alpha): alpha = 0.95 is data/md/column_000.h5; two more alphas here.
# Fig. 7 (F vs xi_0 at alpha = 0.95): vary the particles per floor length N_x.
def _column(alpha: float, n_x: float, v_b: float, seed: int, t_run: float, z_max: float,
            dz: float) -> dict:
    return dict(alpha=alpha, n_x=n_x, width=50.0, v_b=v_b, g=1.0, seed=seed, t_equil=1000.0,
                t_run=t_run, dt_sample=1.0, dz=dz, z_max=z_max)


# The dilute theory needs a dilute gas: at v_b = 6 the alpha = 0.9 and 0.8 columns with
# N_x = 6 reach area fractions 0.09 and 0.21 at the density maximum (first trial of this
# script), so v_b is raised (the profiles scale with v_b^2 in T and z, n ~ 1/v_b^2).
COLUMNS = [
    _column(0.9, 6.0, 15.0, 11, 4000.0, 3000.0, 10.0),
    _column(0.85, 6.0, 15.0, 12, 4000.0, 3000.0, 10.0),
    _column(0.8, 6.0, 15.0, 13, 4000.0, 3000.0, 10.0),
    _column(0.95, 2.0, 6.0, 14, 8000.0, 6000.0, 10.0),
    _column(0.95, 4.0, 6.0, 15, 8000.0, 4000.0, 10.0),
    _column(0.95, 10.0, 15.0, 16, 4000.0, 4000.0, 10.0),
    _column(0.95, 16.0, 15.0, 17, 3000.0, 4000.0, 10.0),
]
# Fig. 2 of seed 002 at alpha = 0.9 (alpha = 0.95 is data/md/compartments_002.json).
COMPARTMENTS = [
    dict(alpha=0.9, n=n, half_width=50.0, height=140.0, gap=50.0, v_b=1.0, seed=20 + i,
         t_equil=3000.0, t_run=20000.0, dt_sample=10.0)
    for i, n in enumerate([200, 350, 500, 650])
]


def _clean(x):
    if isinstance(x, np.ndarray):
        return [float(v) for v in x]
    if isinstance(x, (np.floating, np.integer)):
        return float(x)
    return x


def main() -> None:
    out = {"script": "data/solvers/make_md_points.py", "python": platform.python_version(),
           "columns": [], "compartments": []}
    for p in COLUMNS:
        t0 = time.perf_counter()
        head, prof, _ = run_column(**p)
        wall = time.perf_counter() - t0
        keep = {k: _clean(prof[k]) for k in ("z", "n", "T", "dissipation_rate")}
        out["columns"].append({"params": p, "wall_time_s": wall,
                               "headline": {k: _clean(v) for k, v in head.items()},
                               "profiles": keep})
        print("column", p["alpha"], p["n_x"], f"{wall:.1f} s", flush=True)
    for p in COMPARTMENTS:
        t0 = time.perf_counter()
        head, data, _ = run_compartments(**p)
        wall = time.perf_counter() - t0
        keep = {k: _clean(data[k]) for k in ("z", "n_l", "n_r", "T_l", "T_r")}
        out["compartments"].append({"params": p, "wall_time_s": wall,
                                    "headline": {k: _clean(v) for k, v in head.items()},
                                    "profiles": keep})
        print("compartments", p["alpha"], p["n"], f"{wall:.1f} s", flush=True)
    write_text_atomic(HERE / "md_points.json", json.dumps(out, indent=1, default=float) + "\n")


if __name__ == "__main__":
    main()
