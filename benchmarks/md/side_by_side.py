"""Side by side with Smallenburg's C code "Single" (github FSmallenburg/EDMD).

F. Smallenburg, "Efficient event-driven simulations of hard spheres", Eur. Phys. J. E 45,
22 (2022): one event per particle, neighbour lists with a 0.5 sigma shell, an event
calendar (binary tree + bucket lists + overflow).  Its code is never copied into this
repository: this script builds it from a local checkout whose path is given on the command
line, in a scratch directory, after changing three run settings by text substitution
(the run length is read from the environment, the thermostat is off so that both codes
simulate the same microcanonical elastic gas, the input file name).

For every case (3D elastic hard spheres, m = sigma = k_B T = 1, periodic cube) one
configuration is made here (``build_equilibrium`` melted for ``--melt`` collisions per
particle) and written in the C code's ``.sph`` format; both codes start from it (the C
code draws its own Maxwellian velocities, ours keeps the melted ones: both are equilibrium
states).  The two codes are then timed in alternation (C, ours, C, ours, ...), CPU time
only: the C code's time per collision is the difference between a long and a short run
(start-up cancels), ours the CPU time of ``run`` in this process.  The C code is 3D only.

Usage:
  PYTHONPATH=. python benchmarks/md/side_by_side.py --edmd /path/to/EDMD [--repeats 3]
      [--cases 32000:0.30,32000:0.45,108000:0.30,108000:0.45] [--target 2e6] [--no-write]
Writes benchmarks/md/side_by_side.{md,json}.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import re
import resource
import shutil
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import numba
import numpy as np

from sim.scenes import build_equilibrium
from sim.state import overlap_gap, run

HERE = Path(__file__).parent
BUILD = Path("/tmp/edmd_side_by_side")


def enskog_pairs_per_time(n: int, phi: float) -> float:
    """Pair collisions per unit time, Enskog with the Carnahan-Starling contact value."""
    chi = (1 - phi / 2) / (1 - phi) ** 3
    dens = 6 * phi / np.pi
    return 0.5 * n * 4 * np.sqrt(np.pi) * dens * chi


def checkout_dir(path: Path) -> tuple[Path, str]:
    """A source tree of the C code and its commit: ``path`` is a checkout (work tree) or a
    bare git directory (then its HEAD is exported with ``git archive`` to a scratch dir)."""
    if (path / "Single").is_dir():
        res = subprocess.run(["git", "-C", str(path), "rev-parse", "HEAD"],
                             capture_output=True, text=True)
        return path, res.stdout.strip() if res.returncode == 0 else "unknown"
    commit = subprocess.run(["git", "--git-dir", str(path), "rev-parse", "HEAD"],
                            capture_output=True, text=True, check=True).stdout.strip()
    tree = BUILD / "src"
    shutil.rmtree(tree, ignore_errors=True)
    tree.mkdir(parents=True)
    arc = subprocess.run(["git", "--git-dir", str(path), "archive", commit],
                         capture_output=True, check=True).stdout
    subprocess.run(["tar", "-x", "-C", str(tree)], input=arc, check=True)
    return tree, commit


def build_c(path: Path, cflags: str | None) -> tuple[Path, str, str]:
    """Compile the patched copy of Single/mdSingle.c; returns (binary, flags, commit)."""
    checkout, commit = checkout_dir(path)
    src_dir = checkout / "Single"
    if not (src_dir / "mdSingle.c").is_file():
        raise SystemExit(f"no Single/mdSingle.c under {checkout}")
    out = BUILD / "Single"
    shutil.rmtree(out, ignore_errors=True)
    shutil.copytree(src_dir, out)
    code = (out / "mdSingle.c").read_text()
    subs = [
        # Run length from the environment, so one binary serves short and long runs.
        (r"int main\(\)\s*\{\s*init\(\);",
         'int main()\n{\n    { char* s = getenv("EDMD_MAXTIME"); if (s) maxtime = atof(s); }\n'
         "    init();"),
        (r"const int usethermostat = 1;", "const int usethermostat = 0;"),
        (r"int initialconfig = \d+;", "int initialconfig = 0;"),
        (r'char inputfilename\[100\] = "[^"]*";', 'char inputfilename[100] = "init.sph";'),
        (r"int makesnapshots = \d+;", "int makesnapshots = 0;"),
    ]
    for pat, rep in subs:
        code, k = re.subn(pat, rep, code, count=1)
        if k != 1:
            raise SystemExit(f"could not patch the C code (pattern {pat!r}): another version?")
    (out / "mdSingle.c").write_text(code)
    if cflags is None:
        mk = (src_dir / "Makefile").read_text()
        m = re.search(r"^CFLAGS\s*=\s*(.*)$", mk, re.M)
        cflags = m.group(1).strip() if m else "-O3"
    subprocess.run(["gcc", *cflags.split(), "mdSingle.c", "-o", "md", "-lm"], cwd=out,
                   check=True)
    return out / "md", cflags, commit


def write_sph(path: Path, r: np.ndarray, box: np.ndarray, sig: np.ndarray) -> None:
    """The C code's snapshot format: N, box sides, then 'a x y z radius' per particle."""
    lines = [f"{r.shape[0]}", " ".join(f"{x:.17g}" for x in box)]
    lines += [f"a {x:.17g} {y:.17g} {z:.17g} {0.5 * s:.17g}"
              for (x, y, z), s in zip(r, sig, strict=True)]
    path.write_text("\n".join(lines) + "\n")


def run_c(binary: Path, workdir: Path, maxtime: float) -> tuple[float, int, str]:
    """(CPU seconds of the child, pair collisions at the last report, stdout)."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    env = dict(os.environ, EDMD_MAXTIME=repr(maxtime))
    res = subprocess.run([str(binary)], cwd=workdir, env=env, capture_output=True, text=True,
                         check=True)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    counts = re.findall(r"Simtime: ([0-9.]+), Collisions: (\d+)", res.stdout)
    if not counts:
        raise RuntimeError("no collision count in the C code's output:\n" + res.stdout[-2000:])
    t_last, c_last = counts[-1]
    if abs(float(t_last) - maxtime) > 1e-6:
        raise RuntimeError(f"C code stopped at {t_last}, expected {maxtime}")
    return cpu, int(c_last), res.stdout


def machine() -> dict[str, Any]:
    lscpu = subprocess.run(["lscpu"], capture_output=True, text=True).stdout.splitlines()[:14]
    gcc = subprocess.run(["gcc", "--version"], capture_output=True, text=True).stdout
    return dict(lscpu=lscpu, python=platform.python_version(), numba=numba.__version__,
                gcc=gcc.splitlines()[0] if gcc else "")


def case(binary: Path, n: int, phi: float, repeats: int, target: float, melt: float,
         seed: int) -> dict[str, Any]:
    st = build_equilibrium(d=3, n=n, phi=phi, seed=seed)
    run(st, n_collisions=int(melt * n), chunk=10**6)
    r, _ = st.synced()
    work = BUILD / f"run_{n}_{phi}"
    work.mkdir(parents=True, exist_ok=True)
    write_sph(work / "init.sph", r, st.L, st.sig)
    rate = enskog_pairs_per_time(n, phi)
    # Short run: start-up plus a little; long run: start-up plus `target` more collisions.
    t_short = 1.0
    t_long = t_short + max(1.0, round(target / rate))
    n_ours = int(target)
    c_rates: list[float] = []
    o_rates: list[float] = []
    loads: list[float] = []
    c_pairs_per_time = []
    for _ in range(repeats):
        loads.append(os.getloadavg()[0])
        cpu_s, col_s, _ = run_c(binary, work, t_short)
        cpu_l, col_l, out = run_c(binary, work, t_long)
        c_rates.append((col_l - col_s) / (cpu_l - cpu_s) / 1e6)
        c_pairs_per_time.append((col_l - col_s) / (t_long - t_short))
        loads.append(os.getloadavg()[0])
        t0 = time.process_time()
        run(st, n_collisions=n_ours, chunk=10**7)
        o_rates.append(n_ours / (time.process_time() - t0) / 1e6)
    temp = re.findall(r"Average kinetic energy: ([0-9.]+)", out)
    gap = overlap_gap(st)
    res = dict(d=3, n=n, phi=phi, c_mcoll_per_s=c_rates, ours_mcoll_per_s=o_rates,
               c_best=max(c_rates), ours_best=max(o_rates),
               c_median=float(np.median(c_rates)), ours_median=float(np.median(o_rates)),
               ratio_best=max(o_rates) / max(c_rates),
               ratio_median=float(np.median(o_rates) / np.median(c_rates)),
               c_collisions_per_run=int(round(float(np.mean(c_pairs_per_time)) * (t_long
                                                                                 - t_short))),
               ours_collisions_per_run=n_ours,
               c_pairs_per_time=float(np.mean(c_pairs_per_time)),
               enskog_pairs_per_time=rate, c_final_kinetic_energy=temp[-1] if temp else None,
               ours_path="lists" if st.neighbour_lists else "cells", ours_min_gap=gap,
               load_avg_1min=loads)
    print(json.dumps({k: v for k, v in res.items() if k != "load_avg_1min"}), flush=True)
    return res


def table(rows: list[dict[str, Any]]) -> list[str]:
    out = ["| N | phi | C Single Mcoll/s (best, median) | ours Mcoll/s (best, median) | "
           "ours path | ratio best | ratio median | load (1 min) |",
           "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        out.append(f"| {r['n']} | {r['phi']} | {r['c_best']:.3f}, {r['c_median']:.3f} | "
                   f"{r['ours_best']:.3f}, {r['ours_median']:.3f} | {r['ours_path']} | "
                   f"{r['ratio_best']:.2f} | {r['ratio_median']:.2f} | "
                   f"{min(r['load_avg_1min']):.1f}-{max(r['load_avg_1min']):.1f} |")
    return out


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--edmd", required=True, type=Path,
                    help="local checkout (or git dir) of FSmallenburg/EDMD")
    ap.add_argument("--cases", default="32000:0.30,32000:0.45,108000:0.30,108000:0.45")
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--target", type=float, default=2e6, help="collisions per timed run")
    ap.add_argument("--melt", type=float, default=20.0)
    ap.add_argument("--seed", type=int, default=7)
    ap.add_argument("--cflags", default=None, help="default: the checkout's Makefile CFLAGS")
    ap.add_argument("--no-write", action="store_true")
    a = ap.parse_args(argv)
    binary, cflags, commit = build_c(a.edmd.resolve(), a.cflags)
    cases = [(int(c.split(":")[0]), float(c.split(":")[1])) for c in a.cases.split(",")]
    # Compile (or load) the numba kernels before any timing.
    run(build_equilibrium(d=3, n=1000, phi=0.3, seed=1), n_collisions=1000)
    rows = [case(binary, n, phi, a.repeats, a.target, a.melt, a.seed) for n, phi in cases]
    info = machine()
    out = dict(script="benchmarks/md/side_by_side.py", edmd_commit=commit, cflags=cflags,
               rows=rows, **info, date=time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()))
    lines = ["# Side by side: this MD vs Smallenburg's C code \"Single\"", "",
             "Generated by `PYTHONPATH=. python benchmarks/md/side_by_side.py --edmd CHECKOUT`"
             f" ({out['date']}).", "",
             "Reference: F. Smallenburg, Eur. Phys. J. E 45, 22 (2022), github "
             f"FSmallenburg/EDMD commit {commit[:12]}, `Single`, built with `gcc {cflags}` "
             f"({info['gcc']}), thermostat off. 3D elastic hard spheres, m = sigma = k_B T = "
             "1, periodic cube, same melted start for both codes. Million pair collisions per "
             "CPU second; C: (long - short run) / CPU-time difference; ours: CPU time of "
             f"`run` in-process; {a.repeats} alternating repeats of about {a.target:.0e} "
             "collisions each. The C code is 3D only (no 2D comparison).", "",
             f"Python {info['python']}, numba {info['numba']}. The machine (2 cores) was "
             "shared with other jobs: the load column is the 1-minute load average "
             "sampled before each run.", "",
             *table(rows), "", "Earlier tables, why they differ (another CPU, a loaded "
             "machine) and the load-independent instruction counts: `attempts.md` (section "
             "\"Side by side, round 3\") and `instructions.md`.", "",
             "Machine (`lscpu | head`):", "", "```", *info["lscpu"], "```", ""]
    print("\n".join(lines))
    if not a.no_write:
        (HERE / "side_by_side.json").write_text(json.dumps(out, indent=1) + "\n")
        (HERE / "side_by_side.md").write_text("\n".join(lines))


if __name__ == "__main__":
    sys.exit(main())
