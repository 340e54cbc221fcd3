"""Regenerate data/md/hcs.json: HCS zeta* and a2 from event-driven MD, d = 2, 3.

For each (d, alpha) several independent runs (seeds base_seed + k) are analysed with
:func:`sim.experiments.run_hcs`; the value is the mean over runs and the error one
standard deviation of that mean (independent runs, not blocks).  Units m = sigma = 1.

Usage: python data/md/make_hcs.py [--quick]
"""

from __future__ import annotations

import json
import math
import platform
import sys
import time
from pathlib import Path

import numpy as np

from chapman.atomic import write_text_atomic
from sim.experiments import run_hcs
from sim.io import package_version
from sim.observables import a2_sonine, zeta_sonine

# 2D boxes are kept below half the shear-instability length at alpha = 0.6 (N = 400 gives
# L = 177 sigma); 3D with N = 2000 is L = 59 sigma, a third of it.
PARAMS = dict(n={2: 400, 3: 2000}, runs={2: 40, 3: 8}, phi=0.01, coll_per_particle=100.0,
              transient=10.0, base_seed=1000, alphas=[0.9, 0.8, 0.6], dims=[2, 3])


def main(quick: bool = False) -> None:
    p = dict(PARAMS)
    if quick:
        p.update(coll_per_particle=30.0, runs={2: 2, 3: 2})
    t_all = time.perf_counter()
    rows = []
    for d in p["dims"]:
        for alpha in p["alphas"]:
            t0 = time.perf_counter()
            per_run = []
            for k in range(p["runs"][d]):
                res, _, _ = run_hcs(d=d, alpha=alpha, n=p["n"][d], phi=p["phi"],
                                    coll_per_particle=p["coll_per_particle"],
                                    transient=p["transient"], seed=p["base_seed"] + k)
                per_run.append(res)

            def stat(key: str, runs: list[dict] = per_run) -> tuple[float, float]:
                x = np.array([r[key] for r in runs])
                return float(x.mean()), float(x.std(ddof=1) / math.sqrt(len(x)))

            z, ze = stat("zeta")
            zc, zce = stat("zeta_enskog_corrected")
            a2, a2e = stat("a2")
            a2r, _ = stat("a2_raw")
            dd, de = stat("D")
            dc, dce = stat("D_enskog_corrected")
            row = dict(d=d, alpha=alpha, zeta=z, zeta_err=ze, zeta_enskog_corrected=zc,
                       zeta_enskog_corrected_err=zce,
                       chi=per_run[0]["chi"], a2=a2, a2_err=a2e, a2_raw=a2r, D_enskog_corrected=dc,
                       D_enskog_corrected_err=dce,
                       n=p["n"][d], runs=p["runs"][d],
                       box_over_shear_length=per_run[0]["box_over_shear_length"], D=dd, D_err=de,
                       flow_max=max(r["flow_max"] for r in per_run),
                       zeta_theory=zeta_sonine(d, alpha), a2_theory=a2_sonine(d, alpha),
                       collisions=int(sum(r["n_collisions"] for r in per_run)),
                       wall_time_s=time.perf_counter() - t0)
            rows.append(row)
            print(json.dumps(row), file=sys.stderr)
    out = dict(
        description="HCS of smooth inelastic hard disks/spheres: zeta* (as measured, "
                    "Boltzmann nu0) and zeta_enskog_corrected = zeta*/chi(phi), a2 (finite-N "
                    "corrected: (1+a2_raw)(dN+2)/(dN) - 1), D* (as measured) and "
                    "D_enskog_corrected = D* chi, vs first-Sonine theory (van Noije & Ernst, "
                    "Granular Matter 1, 57 (1998))",
        script="data/md/make_hcs.py", params=p, quick=quick, version=package_version(),
        python=platform.python_version(), machine=platform.processor() or platform.machine(),
        wall_time_s=time.perf_counter() - t_all, rows=rows,
    )
    name = "hcs_quick.json" if quick else "hcs.json"
    write_text_atomic(Path(__file__).with_name(name), json.dumps(out, indent=1) + "\n")


if __name__ == "__main__":
    main(quick="--quick" in sys.argv)
