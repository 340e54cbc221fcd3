"""Instructions per pair collision, this MD and Smallenburg's C code "Single", by callgrind.

Instruction counts do not depend on the machine's load (timings on the shared 2-core
machine move by up to 2x), so they say where the two codes differ in work, apart from
memory stalls.  Ours: the instructions executed inside the compiled event loop
(``sim.events.run_events``: the addresses of its code mapping, read from /proc/self/maps),
numba compiled for a generic x86-64 CPU (``NUMBA_CPU_NAME=generic``; valgrind does not run
AVX-512).  The C code: the difference of two runs of different length (start-up cancels),
built with ``--cflags`` (default -march=x86-64-v3 for the same reason).  Same melted start
(3D elastic hard spheres, periodic cube) for both, as in ``side_by_side.py``.

Usage:
  PYTHONPATH=. python benchmarks/md/instructions.py --edmd /path/to/EDMD
      [--cases 10000:0.30,10000:0.45] [--collisions 2e5] [--no-write]
Writes benchmarks/md/instructions.{json,md}.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

from side_by_side import BUILD, build_c, machine, write_sph  # noqa: E402

HERE = Path(__file__).parent
VALGRIND_CFLAGS = "-Wall -Ofast -funroll-loops -march=x86-64-v3"


def child(checkpoint: str, collisions: int) -> None:
    """Run inside valgrind: the collisions, then the code mapping of the event loop."""
    from sim import events as ev
    from sim.io import load_checkpoint
    from sim.state import run

    st = load_checkpoint(checkpoint)
    run(st, n_collisions=collisions, chunk=10**9, resort_every=0)
    (cres,) = ev.run_events.overloads.values()
    addr = cres.library.get_pointer_to_function(cres.fndesc.llvm_func_name)
    for line in open("/proc/self/maps"):
        lo, hi = (int(x, 16) for x in line.split()[0].split("-"))
        if lo <= addr < hi:
            print(f"MAP {lo:x} {hi:x} {int(st.acc[ev.AC_NPAIR])}", flush=True)


def callgrind_costs(out: Path, lo: int, hi: int) -> int:
    """Instructions at addresses in [lo, hi) of a ``--dump-instr=yes`` callgrind file."""
    total = 0
    pos = 0
    skip = False
    for line in out.open(errors="replace"):
        if not line or line[0] not in "0123456789+-*":
            skip = skip or line.startswith("calls=")
            continue
        parts = line.split()
        p = parts[0]
        if p.startswith("0x"):
            pos = int(p, 16)
        elif p[0] in "+-":
            pos += int(p, 0)
        elif p != "*":
            pos = int(p, 0)
        if skip:  # the inclusive cost line of a call
            skip = False
            continue
        if len(parts) >= 3 and lo <= pos < hi:
            total += int(parts[2])
    return total


def ours(checkpoint: Path, collisions: int, work: Path) -> dict[str, Any]:
    env = dict(os.environ, NUMBA_CPU_NAME="generic", NUMBA_CACHE_DIR=str(work / "numba"))
    me = [sys.executable, str(Path(__file__).resolve()), "--child", str(checkpoint)]
    subprocess.run(me + ["1000"], env=env, check=True, capture_output=True)  # compile
    out = work / "ours.callgrind"
    res = subprocess.run(["valgrind", "--tool=callgrind", "--dump-instr=yes",
                          f"--callgrind-out-file={out}", *me, str(collisions)], env=env,
                         capture_output=True, text=True, check=True)
    lo, hi, npair = re.search(r"MAP (\w+) (\w+) (\d+)", res.stdout).groups()
    start_pairs = int(npair) - collisions
    instr = callgrind_costs(out, int(lo, 16), int(hi, 16))
    return dict(instructions=instr, collisions=collisions, start_pairs=start_pairs,
                per_collision=instr / collisions)


def c_code(binary: Path, workdir: Path, t_short: float, t_long: float) -> dict[str, Any]:
    counts = {}
    for t in (t_short, t_long):
        out = workdir / f"c_{t}.callgrind"
        res = subprocess.run(["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}",
                              str(binary)], cwd=workdir, capture_output=True, text=True,
                             env=dict(os.environ, EDMD_MAXTIME=repr(t)), check=True)
        coll = int(re.findall(r"Collisions: (\d+)", res.stdout)[-1])
        instr = int(re.search(r"Collected : (\d+)", res.stderr).group(1))
        counts[t] = (coll, instr)
    dc = counts[t_long][0] - counts[t_short][0]
    di = counts[t_long][1] - counts[t_short][1]
    return dict(instructions=di, collisions=dc, per_collision=di / dc)


def case(binary: Path, n: int, phi: float, collisions: int, seed: int) -> dict[str, Any]:
    from side_by_side import enskog_pairs_per_time

    from sim.io import save_checkpoint
    from sim.scenes import build_equilibrium
    from sim.state import run

    st = build_equilibrium(d=3, n=n, phi=phi, seed=seed)
    run(st, n_collisions=5 * n, chunk=10**7)
    work = BUILD / f"instr_{n}_{phi}"
    work.mkdir(parents=True, exist_ok=True)
    r, _ = st.synced()
    write_sph(work / "init.sph", r, st.L, st.sig)
    with tempfile.TemporaryDirectory() as tmp:
        ck = Path(tmp) / "start.h5"
        save_checkpoint(st, ck)
        o = ours(ck, collisions, Path(tmp))
    span = max(1.0, round(collisions / enskog_pairs_per_time(n, phi)))
    c = c_code(binary, work, 1.0, 1.0 + span)
    row = dict(n=n, phi=phi, seed=seed, ours_path="lists" if st.neighbour_lists else "cells",
               ours=o, c=c, ratio=o["per_collision"] / c["per_collision"])
    print(json.dumps(row), flush=True)
    return row


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--edmd", type=Path)
    ap.add_argument("--cases", default="10000:0.30,10000:0.45")
    ap.add_argument("--collisions", type=float, default=2e5)
    ap.add_argument("--seed", type=int, default=7)
    ap.add_argument("--cflags", default=VALGRIND_CFLAGS)
    ap.add_argument("--no-write", action="store_true")
    ap.add_argument("--child", nargs=2, help=argparse.SUPPRESS)
    a = ap.parse_args()
    if a.child:
        child(a.child[0], int(a.child[1]))
        return
    if a.edmd is None:
        ap.error("--edmd is required (a checkout or bare git directory of FSmallenburg/EDMD)")
    binary, cflags, commit = build_c(a.edmd, a.cflags)
    rows = [case(binary, int(n), float(phi), int(a.collisions), a.seed)
            for n, phi in (c.split(":") for c in a.cases.split(","))]
    if a.no_write:
        return
    head = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True,
                          text=True, cwd=HERE).stdout.strip()
    meta = dict(commit=head, edmd_commit=commit, cflags=cflags,
                date=time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()), **machine())
    (HERE / "instructions.json").write_text(json.dumps(dict(rows=rows, **meta), indent=1)
                                            + "\n")
    lines = ["# Instructions per pair collision: this MD vs Smallenburg's C code \"Single\"", "",
             f"Generated by `benchmarks/md/instructions.py` ({meta['date']}, this repository at "
             f"{head}, EDMD at {commit[:12]}, C built with `{cflags}`, numba for a generic "
             "x86-64 CPU). callgrind instruction counts: independent of the machine's load, "
             "blind to memory stalls (see `side_by_side.md` for times). 3D elastic hard "
             "spheres, periodic cube, the same melted start.", "",
             "| N | phi | ours (path) | C Single | ours / C |", "|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r['n']} | {r['phi']} | {r['ours']['per_collision']:.0f} "
                     f"({r['ours_path']}) | {r['c']['per_collision']:.0f} | {r['ratio']:.2f} |")
    (HERE / "instructions.md").write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
