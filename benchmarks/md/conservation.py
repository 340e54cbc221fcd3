"""Long conservation check: 10^7 or 10^8 elastic collisions in periodic boxes (3D and 2D).

Every ``--check-every`` collisions the run stops (chunking never changes the trajectory)
and records the relative energy drift, the momentum drift (relative to N sqrt(m T)) and
the smallest pair gap (cell search, < 0 = overlap); the JSON keeps the final drifts and
the worst value over all checks.  m = sigma = k_B T = 1, N = 4000.

Progress is checkpointed (``sim.io.save_checkpoint``, bit-exact state plus the running
extremes) every ``--checkpoint-every`` collisions in ``--checkpoint-dir``; a re-run with
the same options resumes each case where it stopped and skips finished ones (delete the
folder to start afresh).

Usage (from the repository root):
    PYTHONPATH=. nice -n 19 python benchmarks/md/conservation.py --collisions 1e8
Writes benchmarks/md/conservation_1e8.json (``conservation_1e7.json`` for 1e7, the
cases of the original three-case script).
"""

from __future__ import annotations

import argparse
import json
import math
import os
import platform
import sys
import time
from pathlib import Path
from typing import Any

import numba
import numpy as np

from chapman.atomic import write_text_atomic
from sim import events as ev
from sim.io import check_signature, load_checkpoint, load_extra, save_checkpoint
from sim.scenes import build_equilibrium
from sim.state import SimState, overlap_gap, run

HERE = Path(__file__).parent
N = 4000
# name -> (d, phi, seed); 3D boxes from phi 0.28 run on neighbour lists by default (3d-0.45),
# 3d-0.30 is kept on the cell path (``CELLS``) so that both 3D paths are checked.
CELLS = ("3d-0.30",)
CASES: dict[str, tuple[int, float, int]] = {
    "3d-0.30": (3, 0.30, 1), "3d-0.45": (3, 0.45, 3), "2d-0.50": (2, 0.50, 2)}
CRITERIA = "energy < 1e-10 relative, momentum < 1e-12 of N sqrt(mT), gap > -1e-9"


def _fail(msg: str) -> None:
    print(f"conservation.py: {msg}", file=sys.stderr)
    raise SystemExit(2)


def parse_args(argv: list[str] | None = None) -> argparse.Namespace:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--collisions", default="1e7",
                   help="pair collisions per case, integer >= 1e4 (1e8 accepted)")
    p.add_argument("--cases", default=",".join(CASES),
                   help=f"comma-separated subset of {', '.join(CASES)}")
    p.add_argument("--check-every", type=int, default=1_000_000,
                   help="collisions between energy/momentum/gap checks (>= 1000)")
    p.add_argument("--checkpoint-every", type=int, default=10_000_000,
                   help="collisions between checkpoints (a multiple of --check-every)")
    p.add_argument("--checkpoint-dir", default="_runs/conservation",
                   help="where checkpoints and finished cases are kept (git-ignored)")
    p.add_argument("--out", default=None, help="output JSON (default conservation_1eK.json)")
    p.add_argument("--force", action="store_true", help="overwrite an existing output")
    a = p.parse_args(argv)
    try:
        a.collisions = int(float(a.collisions))
    except ValueError:
        _fail(f"--collisions must be a number >= 1e4, got {a.collisions!r}")
    if a.collisions < 10_000:
        _fail(f"--collisions must be >= 1e4, got {a.collisions}")
    a.cases = [c.strip() for c in a.cases.split(",") if c.strip()]
    bad = [c for c in a.cases if c not in CASES]
    if bad or not a.cases:
        _fail(f"--cases must be a subset of {', '.join(CASES)}, got {bad or 'nothing'}")
    if a.check_every < 1000:
        _fail(f"--check-every must be >= 1000, got {a.check_every}")
    if a.checkpoint_every < a.check_every or a.checkpoint_every % a.check_every:
        _fail(f"--checkpoint-every must be a multiple of --check-every ({a.check_every}), "
              f"got {a.checkpoint_every}")
    if a.out is None:
        exp = math.log10(a.collisions)
        tag = f"1e{round(exp)}" if abs(exp - round(exp)) < 1e-9 else str(a.collisions)
        a.out = str(HERE / f"conservation_{tag}.json")
    if Path(a.out).exists() and not a.force:
        _fail(f"{a.out} exists; pass --force to overwrite it")
    return a


def measure(st: SimState) -> tuple[float, np.ndarray, float]:
    """Kinetic energy, total momentum and smallest pair gap at the state's time."""
    _, v = st.synced()
    return float(ev.kinetic_energy(v, st.m)), (st.m[:, None] * v).sum(0), overlap_gap(st)


def start(d: int, phi: float, seed: int, cells: bool) -> tuple[SimState, dict[str, Any]]:
    st = build_equilibrium(d=d, n=N, phi=phi, seed=seed,
                           neighbour_lists=False if cells else None)
    e0, p0, gap = measure(st)
    extra = dict(e0=e0, p0=p0, max_abs_energy=0.0, max_momentum=0.0, min_gap=gap,
                 n_checks=0, wall=0.0, cpu=0.0)
    return st, extra


def run_case(name: str, n_coll: int, check_every: int, ckpt_every: int,
             ckpt_dir: Path) -> dict[str, Any]:
    d, phi, seed = CASES[name]
    done = ckpt_dir / f"{name}_{n_coll}.json"
    if done.exists():
        print(f"{name}: finished earlier ({done})", file=sys.stderr)
        return json.loads(done.read_text())
    ckpt = ckpt_dir / f"{name}_{n_coll}.h5"
    sig = dict(case=name, d=d, phi=phi, seed=seed, n=N, collisions=n_coll,
               check_every=check_every)
    if ckpt.exists():
        try:
            check_signature(ckpt, sig)
        except ValueError as exc:
            _fail(str(exc))
        st = load_checkpoint(ckpt)
        extra = {k: (float(v) if v.ndim == 0 else v) for k, v in load_extra(ckpt).items()}
        print(f"{name}: resumed at {st.n_pair} collisions", file=sys.stderr)
    else:
        st, extra = start(d, phi, seed, name in CELLS)
    scale = N * math.sqrt(2 * extra["e0"] / (d * N))  # N sqrt(m T)
    load0 = os.getloadavg()
    while st.n_pair < n_coll:
        w0, c0 = time.perf_counter(), time.process_time()
        run(st, n_collisions=min(check_every, n_coll - st.n_pair), chunk=check_every)
        extra["wall"] += time.perf_counter() - w0
        extra["cpu"] += time.process_time() - c0
        e, p, gap = measure(st)
        de = abs(e / extra["e0"] - 1)
        dp = float(np.max(np.abs(p - extra["p0"]))) / scale
        extra["max_abs_energy"] = max(extra["max_abs_energy"], de)
        extra["max_momentum"] = max(extra["max_momentum"], dp)
        extra["min_gap"] = min(extra["min_gap"], gap)
        extra["n_checks"] += 1
        if st.n_pair % ckpt_every == 0 and st.n_pair < n_coll:
            save_checkpoint(st, ckpt, extra=extra, signature=sig)
            print(f"{name}: {st.n_pair:.3g} collisions, |dE/E| {de:.2e}, gap {gap:.2e}, "
                  f"{extra['cpu']:.0f} s CPU", file=sys.stderr)
    e1, p1, gap1 = measure(st)
    row = dict(case=name, d=d, n=N, phi=phi, seed=seed,
               path="lists" if st.neighbour_lists else "cells", collisions=int(st.n_pair),
               energy_rel_drift=float(e1 / extra["e0"] - 1),
               momentum_rel_drift=float(np.max(np.abs(p1 - extra["p0"]))) / scale,
               min_gap=gap1, max_abs_energy_drift_over_checks=float(extra["max_abs_energy"]),
               max_momentum_drift_over_checks=float(extra["max_momentum"]),
               min_gap_over_checks=float(extra["min_gap"]), checks=int(extra["n_checks"]),
               check_every=check_every, wall_time_s=float(extra["wall"]),
               cpu_time_s=float(extra["cpu"]),
               collisions_per_cpu_s=float(st.n_pair / extra["cpu"]),
               loadavg_at_start_of_last_session=list(load0))
    write_text_atomic(done, json.dumps(row, indent=1) + "\n")
    ckpt.unlink(missing_ok=True)
    return row


def main(argv: list[str] | None = None) -> None:
    a = parse_args(argv)
    ckpt_dir = Path(a.checkpoint_dir)
    ckpt_dir.mkdir(parents=True, exist_ok=True)
    rows = [run_case(c, a.collisions, a.check_every, a.checkpoint_every, ckpt_dir)
            for c in a.cases]
    out = dict(script="benchmarks/md/conservation.py", argv=sys.argv[1:], rows=rows,
               python=platform.python_version(), numba=numba.__version__,
               machine=platform.machine(), date=time.strftime("%Y-%m-%d %H:%M UTC",
                                                              time.gmtime()),
               criteria=CRITERIA)
    write_text_atomic(a.out, json.dumps(out, indent=1) + "\n")
    print(json.dumps(out, indent=1))


if __name__ == "__main__":
    main()
