"""Cost per collision against N, timed in alternation (issue 18, must-show: 1e6 vs 1e4).

3D elastic hard spheres, periodic cube, phi = 0.30 (default path: cells), the states of
every N built and melted first (5 N collisions each, seed 7), then ``--rounds`` rounds in
which each N runs ``--collisions`` pair collisions in turn (order reversed every other
round), so that a change of machine load hits every N alike.  CPU time per pair collision
(``time.process_time``); median and best over the rounds; the 1-minute load average before
every timed run is recorded.

Usage: PYTHONPATH=. python benchmarks/md/n_scaling_alt.py [--ns 1e4,1e5,1e6] [--rounds 3]
       [--collisions 1e6] [--phi 0.3] [--path auto|cells|lists] [--tag NAME] [--force]
Writes benchmarks/md/n_scaling_alt_<tag>.json and prints one JSON line per timed run.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

from scaling import machine, state_bytes_per_particle, timed  # noqa: E402

from sim.scenes import build_equilibrium
from sim.state import run

HERE = Path(__file__).parent


def git_head() -> str:
    out = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True,
                         text=True, cwd=HERE)
    return out.stdout.strip()


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--ns", default="1e4,1e5,1e6")
    ap.add_argument("--phi", type=float, default=0.30)
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--collisions", type=float, default=1e6)
    ap.add_argument("--path", choices=("auto", "cells", "lists"), default="auto",
                    help="auto: the default choice of sim.state.make_state")
    ap.add_argument("--tag", default="now")
    ap.add_argument("--force", action="store_true")
    a = ap.parse_args()
    path = HERE / f"n_scaling_alt_{a.tag}.json"
    if path.exists() and not a.force:
        print(f"{path} exists (use --force to overwrite)", file=sys.stderr)
        sys.exit(2)
    ns = [int(float(x)) for x in a.ns.split(",")]
    kw = {} if a.path == "auto" else dict(neighbour_lists=a.path == "lists")
    run(build_equilibrium(d=3, n=1000, phi=a.phi, seed=1, **kw), n_collisions=1000)  # compile
    states = {}
    for n in ns:
        st = build_equilibrium(d=3, n=n, phi=a.phi, seed=7, **kw)
        run(st, n_collisions=5 * n, chunk=10**7)
        states[n] = st
    runs: dict[int, list[dict]] = {n: [] for n in ns}
    for k in range(a.rounds):
        for n in (ns if k % 2 == 0 else ns[::-1]):
            load = os.getloadavg()[0]
            r = timed(states[n], int(a.collisions))
            r.update(n=n, round=k, load=load)
            print(json.dumps(r), flush=True)
            runs[n].append(r)
    base = statistics.median(r["ns_per_pair"] for r in runs[ns[0]])
    rows = []
    for n in ns:
        med = statistics.median(r["ns_per_pair"] for r in runs[n])
        rows.append(dict(n=n, path="lists" if states[n].neighbour_lists else "cells",
                         median_ns_per_pair=med,
                         best_ns_per_pair=min(r["ns_per_pair"] for r in runs[n]),
                         vs_smallest=med / base,
                         bytes_per_particle=state_bytes_per_particle(states[n]),
                         cells_per_pair=runs[n][-1]["cells_per_pair"],
                         stale_per_pair=runs[n][-1]["stale_per_pair"]))
        print(json.dumps(rows[-1]), flush=True)
    out = dict(params=vars(a), commit=git_head(), rows=rows, runs=runs, **machine())
    path.write_text(json.dumps(out, indent=1) + "\n")


if __name__ == "__main__":
    t0 = time.time()
    main()
    print(f"wall {time.time() - t0:.0f} s", file=sys.stderr)
