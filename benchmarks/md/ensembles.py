"""Parallel MD ensembles: K independent runs serially and on 2 workers; throughput and bit-identity.

Two routes, each run serially (1 worker) and on ``--workers`` workers:

* ``sweep``: the real ``chapman sweep md hcs ... --seeds K`` (Dask LocalCluster; each run is
  ``python -m chapman md hcs ... --json`` in its own process).  Per-seed results are compared
  between the serial and the parallel sweep with the machine-dependent keys left out
  (``chapman.cli.sweep.VOLATILE_KEYS``).
* ``pool``: ``concurrent.futures.ProcessPoolExecutor`` (spawn) on the ``sim`` API, an
  elastic periodic box per seed; the result is the SHA-256 of every state array after the
  run, compared between the serial and the parallel pool.  This route has no per-run
  interpreter start and no Dask, so it separates their overhead from the physics.

Throughput = pair collisions of all K runs / wall seconds of the whole ensemble (cluster
start included); speed-up = parallel / serial throughput; efficiency = speed-up / workers.
CPU seconds of each ensemble are the children's rusage (sweep) or the workers' own
process time (pool).  The 1-minute load average is recorded before each ensemble (the
machine is shared); ``--wait-load`` waits (at most ``--wait-max`` s) for it to drop first.

Usage (from the repository root):
    PYTHONPATH=. nice -n 19 python benchmarks/md/ensembles.py
Writes benchmarks/md/ensembles.{json,md} (refuses to overwrite without --force).
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import platform
import resource
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ProcessPoolExecutor
from multiprocessing import get_context
from pathlib import Path
from typing import Any

import numba

from chapman.atomic import write_text_atomic
from chapman.cli.sweep import VOLATILE_KEYS

HERE = Path(__file__).parent


def _fail(msg: str) -> None:
    print(f"ensembles.py: {msg}", file=sys.stderr)
    raise SystemExit(2)


def parse_args(argv: list[str] | None = None) -> argparse.Namespace:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--runs", type=int, default=4, help="K, runs per ensemble (>= 2)")
    p.add_argument("--workers", type=int, default=2, help="workers of the parallel ensembles "
                   "(>= 2)")
    p.add_argument("--hcs-coll-per-particle", type=float, default=1000.0,
                   help="md hcs --coll-per-particle of each sweep run (> 0)")
    p.add_argument("--box-collisions", type=int, default=4_000_000,
                   help="pair collisions of each pool run (>= 1000)")
    p.add_argument("--routes", default="sweep,pool", help="comma-separated: sweep, pool")
    p.add_argument("--wait-load", type=float, default=0.3,
                   help="wait before each ensemble until other processes keep fewer than "
                        "this many cores busy (>= 0)")
    p.add_argument("--wait-max", type=float, default=600.0,
                   help="longest wait for the load, seconds (>= 0)")
    p.add_argument("--out", default=str(HERE / "ensembles"),
                   help="output stem: writes STEM.json and STEM.md")
    p.add_argument("--force", action="store_true", help="overwrite existing outputs")
    a = p.parse_args(argv)
    if a.runs < 2:
        _fail(f"--runs must be an integer >= 2, got {a.runs}")
    if a.workers < 2:
        _fail(f"--workers must be an integer >= 2, got {a.workers}")
    if not a.hcs_coll_per_particle > 0:
        _fail(f"--hcs-coll-per-particle must be > 0, got {a.hcs_coll_per_particle}")
    if a.box_collisions < 1000:
        _fail(f"--box-collisions must be >= 1000, got {a.box_collisions}")
    a.routes = [r.strip() for r in a.routes.split(",") if r.strip()]
    if not a.routes or set(a.routes) - {"sweep", "pool"}:
        _fail(f"--routes must be a subset of sweep,pool, got {','.join(a.routes)!r}")
    if a.wait_load < 0 or a.wait_max < 0:
        _fail(f"--wait-load and --wait-max must be >= 0, got {a.wait_load}, {a.wait_max}")
    for ext in (".json", ".md"):
        if Path(a.out + ext).exists() and not a.force:
            _fail(f"{a.out + ext} exists; pass --force to overwrite it")
    return a


def busy_seconds() -> float:
    """CPU seconds spent busy by all processes on all cores since boot (/proc/stat)."""
    fields = Path("/proc/stat").read_text().splitlines()[0].split()[1:]
    user, nice, system, _idle, _iowait, irq, softirq, steal = map(int, fields[:8])
    return (user + nice + system + irq + softirq + steal) / os.sysconf("SC_CLK_TCK")


def settle(threshold: float, wait_max: float) -> dict[str, Any]:
    """Wait (at most ``wait_max`` s) until the other processes keep fewer than ``threshold``
    cores busy over a 3 s window (``/proc/stat``; nothing of ours runs meanwhile)."""
    t0 = time.perf_counter()
    while True:
        b0 = busy_seconds()
        time.sleep(3.0)
        busy = (busy_seconds() - b0) / 3.0
        if busy < threshold or time.perf_counter() - t0 >= wait_max:
            break
    return dict(loadavg_before=list(os.getloadavg()), busy_cores_before=busy,
                waited_s=time.perf_counter() - t0)


# ---------------------------------------------------------------- sweep route (chapman CLI)

def hcs_command(coll_per_particle: float) -> list[str]:
    return ["md", "hcs", "--d", "3", "--n", "4000", "--alpha", "0.98", "--phi", "0.1",
            "--coll-per-particle", f"{coll_per_particle:g}"]


def sweep_ensemble(command: list[str], k: int, workers: int, folder: Path) -> dict[str, Any]:
    """One ``chapman sweep`` of ``command`` over seeds 0..k-1 on ``workers`` workers."""
    out = folder / f"sweep_w{workers}.h5"
    argv = [sys.executable, "-m", "chapman", "sweep", *command, "--seeds", str(k),
            "--workers", str(workers), "--out", str(out), "--json"]
    ru0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0, b0 = time.perf_counter(), busy_seconds()
    done = subprocess.run(argv, capture_output=True, text=True)
    wall, busy = time.perf_counter() - t0, busy_seconds() - b0
    ru1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    if done.returncode != 0:
        _fail(f"chapman sweep failed: {done.stderr.strip().splitlines()[-1:]}")
    summary = json.loads(done.stdout)
    records = [json.loads(p.read_text()) for p in sorted(Path(summary["runs_folder"]).iterdir())]
    if summary["failed"] or len(records) != k:
        _fail(f"chapman sweep: {len(records)} records, failed {summary['failed']}")
    runs = []
    for rec in records:
        res = rec["result"]
        seed = int(rec["argv"][rec["argv"].index("--seed") + 1])
        physics = {key: val for key, val in res.items() if key not in VOLATILE_KEYS}
        runs.append(dict(seed=seed, collisions=int(res["n_collisions"]),
                         md_wall_s=res["wall_time_s"], run_wall_s=rec["seconds"],
                         process_overhead_s=rec["seconds"] - res["wall_time_s"],
                         result_sha256=hashlib.sha256(json.dumps(
                             physics, sort_keys=True).encode()).hexdigest()))
    runs.sort(key=lambda r: r["seed"])
    return dict(wall_s=wall, sweep_seconds=summary["seconds"], busy_s=busy,
                cpu_s=(ru1.ru_utime - ru0.ru_utime) + (ru1.ru_stime - ru0.ru_stime), runs=runs)


# ---------------------------------------------------------------- pool route (sim API)

def box_run(seed: int, n_collisions: int) -> dict[str, Any]:
    """One elastic periodic box (3D, N = 4000, phi = 0.3) in this process; state hash."""
    from sim.scenes import build_equilibrium
    from sim.state import SimState, run

    c0, w0 = time.process_time(), time.perf_counter()
    st = build_equilibrium(d=3, n=4000, phi=0.30, seed=seed)
    run(st, n_collisions=n_collisions, chunk=10**7)
    h = hashlib.sha256()
    for name in SimState.ARRAYS:
        h.update(name.encode())
        h.update(getattr(st, name).tobytes())
    return dict(seed=seed, collisions=int(st.n_pair), run_wall_s=time.perf_counter() - w0,
                cpu_s=time.process_time() - c0, pid=os.getpid(), state_sha256=h.hexdigest())


def _warm() -> int:
    """Load the compiled kernels (numba disk cache) before the clock starts."""
    box_run(0, 1000)
    return os.getpid()


def pool_ensemble(k: int, workers: int, n_collisions: int) -> dict[str, Any]:
    """K box runs on a spawn ProcessPoolExecutor: fresh interpreters, no inherited state."""
    t0 = time.perf_counter()
    with ProcessPoolExecutor(max_workers=workers, mp_context=get_context("spawn")) as pool:
        list(pool.map(_warm_one, range(workers)))  # one warm-up per worker (not timed below)
        t1, b1 = time.perf_counter(), busy_seconds()
        runs = list(pool.map(box_run, range(k), [n_collisions] * k))
        wall, busy = time.perf_counter() - t1, busy_seconds() - b1
    return dict(wall_s=wall, startup_and_warmup_s=t1 - t0, busy_s=busy,
                cpu_s=sum(r["cpu_s"] for r in runs), runs=runs,
                worker_processes_used=len({r["pid"] for r in runs}))


def _warm_one(_: int) -> int:
    return _warm()


# ---------------------------------------------------------------- analysis and output

def summarise(serial: dict[str, Any], parallel: dict[str, Any], workers: int,
              key: str) -> dict[str, Any]:
    coll = sum(r["collisions"] for r in serial["runs"])
    thr_s, thr_p = coll / serial["wall_s"], coll / parallel["wall_s"]
    same = [a[key] == b[key] and a["collisions"] == b["collisions"]
            for a, b in zip(serial["runs"], parallel["runs"], strict=True)]
    speedup = thr_p / thr_s
    # Same work in both: CPU serial / CPU parallel measures what running side by side costs
    # (shared caches, memory bandwidth, more processes) whatever else keeps the cores busy.
    cpu_eff = serial["cpu_s"] / parallel["cpu_s"]
    out = dict(collisions_total=coll, throughput_serial=thr_s, throughput_parallel=thr_p,
               speedup=speedup, efficiency=speedup / workers, cpu_efficiency=cpu_eff,
               speedup_with_free_cores_estimate=workers * cpu_eff,
               bit_identical_per_seed=same, bit_identical=all(same))
    if "process_overhead_s" in serial["runs"][0]:
        for name, ens in (("serial", serial), ("parallel", parallel)):
            runs = ens["runs"]
            out[f"process_overhead_per_run_s_{name}"] = (
                sum(r["process_overhead_s"] for r in runs) / len(runs))
            # wall x workers not spent inside a run: cluster start, scheduling, idle tail
            w = 1 if name == "serial" else workers
            out[f"dask_overhead_per_run_s_{name}"] = (
                (ens["wall_s"] * w - sum(r["run_wall_s"] for r in runs)) / len(runs))
    return out


def lscpu() -> list[str]:
    return subprocess.run(["lscpu"], capture_output=True, text=True).stdout.splitlines()[:14]


def markdown(res: dict[str, Any]) -> str:
    lines = ["# Parallel MD ensembles: serial vs parallel, throughput and bit-identity", "",
             f"Generated {res['date']} by `PYTHONPATH=. nice -n 19 python "
             f"benchmarks/md/ensembles.py {' '.join(res['argv'])}`; Python {res['python']}, "
             f"numba {res['numba']}, dask/distributed {res['distributed']}.", "",
             f"K = {res['runs']} independent runs per ensemble, serial (1 worker) and on "
             f"{res['workers']} workers, on a {os.cpu_count()}-core machine **shared with other "
             "jobs**. Before each ensemble the script waits until other processes keep fewer "
             f"than {res['wait_load']} cores busy (at most {res['wait_max']:.0f} s); the table "
             "gives the 1-minute load average and the busy cores over the last 3 s before "
             "each ensemble, and \"other cores busy\": the CPU time of all other processes "
             "during the ensemble (`/proc/stat`) per wall second. Our "
             "processes ran under `nice -n 19`, so other jobs win any contention.", "",
             "| route | workers | load before (1 min / 3 s) | other cores busy | wall s | CPU s "
             "| Mcoll / wall s | speed-up | efficiency | CPU efficiency "
             "| per-seed bit-identical |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for route, desc in res["routes"].items():
        s = desc["summary"]
        for name, w in (("serial", 1), ("parallel", res["workers"])):
            e = desc[name]
            thr = s["throughput_serial" if name == "serial" else "throughput_parallel"]
            tail = ("| | | | |" if name == "serial" else
                    f"| {s['speedup']:.2f} | {s['efficiency']:.2f} | {s['cpu_efficiency']:.2f} | "
                    f"{'yes' if s['bit_identical'] else 'NO'} ({sum(s['bit_identical_per_seed'])}"
                    f"/{len(s['bit_identical_per_seed'])}) |")
            lines.append(f"| {route} | {w} | {e['load']['loadavg_before'][0]:.2f} / "
                         f"{e['load']['busy_cores_before']:.2f} | "
                         f"{e['other_cores_busy']:.2f} | "
                         f"{e['wall_s']:.1f} | {e['cpu_s']:.1f} | {thr / 1e6:.3f} {tail}")
    lines += ["", "Speed-up = parallel / serial throughput (wall clock), efficiency = speed-up "
              "/ workers: what this machine gave, with the other jobs on it. CPU efficiency = "
              "CPU seconds of the serial ensemble / CPU seconds of the parallel one (the same "
              "runs): 1 means running side by side costs nothing extra per collision, so with "
              f"{res['workers']} free cores the speed-up would be {res['workers']} x CPU "
              "efficiency (an estimate, not a measurement: "
              + ", ".join(f"{r} {d['summary']['speedup_with_free_cores_estimate']:.2f}"
                          for r, d in res["routes"].items()) + ").",
              "", "Routes:", "",
              f"* `sweep`: `chapman sweep {' '.join(res['sweep_command'])} --seeds K "
              "--workers W` (Dask LocalCluster, one `python -m chapman` process per run). "
              "Bit-identity: the run's whole JSON minus the timing keys "
              f"({', '.join(VOLATILE_KEYS)}), hashed, serial vs parallel.",
              f"* `pool`: `ProcessPoolExecutor` (spawn) on the `sim` API, an elastic periodic "
              f"box (3D, N = 4000, phi = 0.30, seed = 0..K-1, {res['box_collisions']:.0e} "
              "collisions each); workers warmed up (kernels loaded from the numba cache) "
              "before the clock starts. Bit-identity: SHA-256 of every `SimState` array "
              "after the run."]
    if "sweep" in res["routes"]:
        s = res["routes"]["sweep"]["summary"]
        lines += ["", "Overhead of the sweep route, per run: "
                  f"process start + import + set-up + analysis (run wall minus MD loop wall) "
                  f"{s['process_overhead_per_run_s_serial']:.2f} s serial, "
                  f"{s['process_overhead_per_run_s_parallel']:.2f} s parallel; sweep "
                  "(wall x workers not inside a run: `chapman sweep` start, Dask cluster "
                  "start, scheduling, idle tail) "
                  f"{s['dask_overhead_per_run_s_serial']:.2f} s serial, "
                  f"{s['dask_overhead_per_run_s_parallel']:.2f} s parallel."]
    lines += ["", "Machine (`lscpu | head -14`):", "", "```", *res["lscpu"], "```", ""]
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> None:
    a = parse_args(argv)
    import distributed

    res: dict[str, Any] = dict(
        script="benchmarks/md/ensembles.py", argv=sys.argv[1:] if argv is None else argv,
        date=time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()), runs=a.runs,
        workers=a.workers, python=platform.python_version(), numba=numba.__version__,
        distributed=distributed.__version__, lscpu=lscpu(),
        sweep_command=hcs_command(a.hcs_coll_per_particle), box_collisions=a.box_collisions,
        wait_load=a.wait_load, wait_max=a.wait_max,
        routes={})
    with tempfile.TemporaryDirectory(prefix="chapman_ens_") as tmp:
        for route in a.routes:
            desc: dict[str, Any] = {}
            for name, w in (("serial", 1), ("parallel", a.workers)):
                load = settle(a.wait_load, a.wait_max)
                print(f"{route} {name}: load {load['loadavg_before'][0]:.2f}, busy "
                      f"{load['busy_cores_before']:.2f} cores, waited {load['waited_s']:.0f} s",
                      file=sys.stderr)
                if route == "sweep":
                    folder = Path(tmp) / f"{route}_{name}"
                    folder.mkdir()
                    e = sweep_ensemble(res["sweep_command"], a.runs, w, folder)
                else:
                    e = pool_ensemble(a.runs, w, a.box_collisions)
                e["load"] = load
                # cores kept busy by everything else while this ensemble ran
                e["other_cores_busy"] = max(e["busy_s"] - e["cpu_s"], 0.0) / e["wall_s"]
                desc[name] = e
            key = "result_sha256" if route == "sweep" else "state_sha256"
            desc["summary"] = summarise(desc["serial"], desc["parallel"], a.workers, key)
            res["routes"][route] = desc
            print(json.dumps(desc["summary"], indent=1), file=sys.stderr)
    write_text_atomic(a.out + ".json", json.dumps(res, indent=1) + "\n")
    write_text_atomic(a.out + ".md", markdown(res))
    print(markdown(res))


if __name__ == "__main__":
    main()
