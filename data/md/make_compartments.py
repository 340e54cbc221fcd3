"""Regenerate data/md/compartments_002.{json,png}: the two-compartment system of seed 002.

Brey, Moreno, Garcia-Rojo & Ruiz-Montero, PRE 64, 011305 (2001): 2D disks, no gravity,
box of width 2S = 100 and height L = 140 (elastic lid and side walls), dividing wall at
x = S above h = 50, sawtooth floor v_b = 1, alpha = 0.95, m = sigma = 1.  N is scanned
across the symmetry-breaking point xi_m = xi_0 ~ 1.20 (xi_0 tanh xi_0 = 1), with
xi_m = sqrt(a) C sigma N/(2S), C = 2 sqrt(2), and a = pi zeta*/(16 (kappa* - mu*)) in 2D
evaluated with kappa* - mu* = 1 (the paper's small-inelasticity approximation) and the
first-Sonine zeta*.  The theory line solves f(xi_l) = f(xi_r), xi_l + xi_r = 2 xi_m with
f(x) = (2x + sinh 2x)/cosh^2 x; eps = (N - 2<N_left>)/(2N) = (xi_r - xi_l)/(4 xi_m).

The symmetry breaks after t ~ 1e4 (N_left/N vs t in the figure), hence t_equil = 1.5e4.

Usage: PYTHONPATH=. python data/md/make_compartments.py [--quick]
"""

from __future__ import annotations

import json
import math
import platform
import sys
import time
from pathlib import Path

import numpy as np
from scipy.optimize import brentq

from chapman.atomic import write_text_atomic
from sim.experiments import run_compartments
from sim.io import package_version
from sim.observables import zeta_sonine

PARAMS = dict(alpha=0.95, half_width=50.0, height=140.0, gap=50.0, v_b=1.0, seed=2,
              t_equil=15000.0, t_run=40000.0, dt_sample=10.0, n_values=[300, 500, 700, 900])


def xi_per_particle(alpha: float, half_width: float) -> float:
    a = math.pi * zeta_sonine(2, alpha) / 16.0
    return math.sqrt(a) * 2 * math.sqrt(2) / (2 * half_width)


def f(x: float) -> float:
    return (2 * x + math.sinh(2 * x)) / math.cosh(x) ** 2


def eps_theory(xi_m: float) -> float:
    """|eps| of the asymmetric solution (0 below xi_0)."""
    xi0 = brentq(lambda x: x * math.tanh(x) - 1, 0.5, 2.0)
    if xi_m <= xi0:
        return 0.0
    # xi_l < xi0 < xi_r with f(xi_l) = f(2 xi_m - xi_l).
    xl = brentq(lambda x: f(x) - f(2 * xi_m - x), 1e-9, xi0 - 1e-12)
    return (2 * xi_m - 2 * xl) / (4 * xi_m)


def main(quick: bool = False) -> None:
    p = dict(PARAMS)
    if quick:
        p.update(t_equil=500.0, t_run=2000.0, n_values=[300, 900])
    t_all = time.perf_counter()
    rows = []
    series = {}
    kw = {k: p[k] for k in ("alpha", "half_width", "height", "gap", "v_b", "seed", "t_equil",
                            "t_run", "dt_sample")}
    for n in p["n_values"]:
        head, data, _ = run_compartments(n=n, **kw)
        xi_m = xi_per_particle(p["alpha"], p["half_width"]) * n
        head.update(xi_m=xi_m, abs_eps_theory=eps_theory(xi_m))
        rows.append(head)
        series[n] = data
        print(json.dumps(head), file=sys.stderr)
    out = dict(script="data/md/make_compartments.py", params=p, rows=rows,
               version=package_version(), python=platform.python_version(),
               wall_time_s=time.perf_counter() - t_all)
    here = Path(__file__).parent
    stem = "compartments_002_quick" if quick else "compartments_002"
    write_text_atomic(here / f"{stem}.json", json.dumps(out, indent=1) + "\n")

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 4))
    xs = np.linspace(0.3, 3.0, 200)
    a1.plot(xs, [eps_theory(x) for x in xs], "k-", label="theory (Brey et al. 2001)")
    a1.errorbar([r["xi_m"] for r in rows], [r["abs_eps"] for r in rows],
                yerr=[r["eps_err"] for r in rows], fmt="o", label="MD")
    a1.set_xlabel("xi_m")
    a1.set_ylabel("|eps|")
    a1.legend()
    for n, data in series.items():
        a2.plot(data["t"], data["n_left"] / n, lw=0.6, label=f"N={n}")
    a2.set_xlabel("t")
    a2.set_ylabel("N_left / N")
    a2.legend()
    fig.tight_layout()
    fig.savefig(here / f"{stem}.png", dpi=110)


if __name__ == "__main__":
    main(quick="--quick" in sys.argv)
