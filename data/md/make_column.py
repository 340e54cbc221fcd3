"""Regenerate data/md/column_000.{h5,json,png}: the open vibrated column of seed 000.

Brey, Ruiz-Montero & Moreno, PRE 63, 061305 (2001), MD of Fig. 2-5: 2D disks, alpha = 0.95,
N_x = 6 particles per unit floor length, sawtooth floor v_b = 6, g = 1, m = sigma = 1,
periodic lateral boundary, no lid.  The paper does not give the width; 100 sigma is used.
Temperatures here use k_B = 1; the paper's k_B = 1/2 doubles them (its T_min = 162.6
corresponds to 81.3 here).

Usage: PYTHONPATH=. python data/md/make_column.py [--quick]
"""

from __future__ import annotations

import json
import platform
import sys
import time
from pathlib import Path

import numpy as np

from chapman.atomic import write_text_atomic
from sim.experiments import run_column
from sim.io import package_version, write_results

PARAMS = dict(alpha=0.95, n_x=6.0, width=100.0, v_b=6.0, g=1.0, seed=0, t_equil=1000.0,
              t_run=20000.0, dt_sample=1.0, dz=5.0, z_max=1000.0)


def main(quick: bool = False) -> None:
    p = dict(PARAMS)
    if quick:
        p.update(t_equil=200.0, t_run=500.0)
    t0 = time.perf_counter()
    head, prof, st = run_column(**p)
    head["wall_time_s"] = time.perf_counter() - t0
    head["T_min_paper_units"] = 2 * head["T_min"]
    here = Path(__file__).parent
    stem = "column_000_quick" if quick else "column_000"
    params = dict(st.params, **p, script="data/md/make_column.py")
    write_results(here / f"{stem}.h5", params, prof, head)
    meta = dict(script="data/md/make_column.py", params=params, headline=head,
                version=package_version(), python=platform.python_version(),
                paper_T_min_kB_half=162.6)
    write_text_atomic(here / f"{stem}.json", json.dumps(meta, indent=1, default=float) + "\n")

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    z = prof["z"]
    ok = prof["n"] * p["dz"] * p["width"] > 0.2  # bins holding on average > 0.2 particles
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 4))
    a1.plot(z, prof["n"])
    a1.axvline(head["z_density_max"], color="k", ls=":", lw=0.8)
    a1.set_xlabel("z / sigma")
    a1.set_ylabel("n sigma^2")
    a1.set_title("density (seed 000 column)")
    a2.plot(z[ok], 2 * prof["T"][ok], label="T")
    a2.plot(z[ok], 2 * prof["T_x"][ok], lw=0.7, label="T_x")
    a2.plot(z[ok], 2 * prof["T_z"][ok], lw=0.7, label="T_z")
    a2.axhline(162.6, color="k", ls="--", lw=0.8, label="paper T_min = 162.6")
    a2.set_xlabel("z / sigma")
    a2.set_ylabel("T (k_B = 1/2, paper units)")
    a2.set_ylim(0, float(np.nanmax(2 * prof["T"][ok])) * 1.1)
    a2.legend()
    a2.set_title(f"alpha={p['alpha']}, N_x={p['n_x']}, v_b={p['v_b']}")
    fig.tight_layout()
    fig.savefig(here / f"{stem}.png", dpi=110)
    print(json.dumps(head, default=float))


if __name__ == "__main__":
    main(quick="--quick" in sys.argv)
