"""Independent MD runs in parallel processes, and the committed ensemble/conservation data."""

from __future__ import annotations

import hashlib
import json
import os
from concurrent.futures import ProcessPoolExecutor
from multiprocessing import get_context
from pathlib import Path

import pytest

from sim.scenes import build_equilibrium
from sim.state import SimState, run

ROOT = Path(__file__).resolve().parents[1]
BENCH = ROOT / "benchmarks" / "md"


def state_hash(seed: int) -> tuple[str, int]:
    """SHA-256 of every state array after 20,000 collisions of a small elastic box."""
    st = build_equilibrium(d=3, n=500, phi=0.3, seed=seed)
    run(st, n_collisions=20_000)
    h = hashlib.sha256()
    for name in SimState.ARRAYS:
        h.update(getattr(st, name).tobytes())
    return h.hexdigest(), os.getpid()


def test_runs_in_parallel_processes_equal_runs_made_alone() -> None:
    # Seeds 0, 1, 0, 1 on two spawned workers: each worker runs one seed after another, so
    # a run that left state behind (module globals, RNG, caches) would change the next one.
    alone = {s: state_hash(s)[0] for s in (0, 1)}
    assert alone[0] != alone[1]
    with ProcessPoolExecutor(max_workers=2, mp_context=get_context("spawn")) as pool:
        out = list(pool.map(state_hash, [0, 1, 0, 1]))
    assert [h for h, _ in out] == [alone[s] for s in (0, 1, 0, 1)]
    assert os.getpid() not in {pid for _, pid in out}


def test_committed_ensembles_are_bit_identical() -> None:
    res = json.loads((BENCH / "ensembles.json").read_text())
    assert set(res["routes"]) == {"sweep", "pool"}
    for route in res["routes"].values():
        serial, parallel = route["serial"]["runs"], route["parallel"]["runs"]
        assert len(serial) == len(parallel) == res["runs"] >= 2
        assert route["summary"]["bit_identical"]
        assert [r["seed"] for r in serial] == list(range(res["runs"]))
        # distinct seeds must give distinct results, else identity would prove nothing
        key = "result_sha256" if "result_sha256" in serial[0] else "state_sha256"
        assert len({r[key] for r in serial}) == len(serial)


@pytest.mark.parametrize("case", ["3d-0.30", "3d-0.45"])
def test_committed_conservation_1e8(case: str) -> None:
    rows = {r["case"]: r for r in
            json.loads((BENCH / "conservation_1e8.json").read_text())["rows"]}
    r = rows[case]
    assert r["collisions"] == 100_000_000
    assert r["path"] == ("lists" if case == "3d-0.45" else "cells")
    # Issue 18, item 6: energy drift < 1e-10 over 1e8 elastic collisions, zero overlaps
    # (gap > -1e-9 sigma: round-off of contact positions, ~1e-13 here, is not an overlap).
    assert r["max_abs_energy_drift_over_checks"] < 1e-10
    assert r["min_gap_over_checks"] > -1e-9
    # momentum is conserved per collision to round-off: 1e-12 of N sqrt(m T) leaves ~1e4
    # margin over the ~1e-16 measured at 1e7 (conservation_1e7.json)
    assert r["max_momentum_drift_over_checks"] < 1e-12
    assert r["checks"] == 100_000_000 // r["check_every"]
