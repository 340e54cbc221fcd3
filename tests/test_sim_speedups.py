"""Neighbour-list path (periodic, no gravity) against the cell path."""

from __future__ import annotations

import math

import numpy as np
import pytest

from sim import events as ev
from sim.io import load_checkpoint, save_checkpoint
from sim.scenes import build_equilibrium
from sim.state import grow_lists, make_state, overlap_gap, run


def _equilibrium(nb: bool, **kw):
    return build_equilibrium(neighbour_lists=nb, **kw)


def test_neighbour_lists_match_cell_path() -> None:
    # Same start: the two paths give the same first collisions to round-off, then the same
    # statistics (Enskog rate), energy and no overlaps.
    a = _equilibrium(True, d=3, n=1000, phi=0.35, seed=3)
    b = _equilibrium(False, d=3, n=1000, phi=0.35, seed=3)
    assert a.neighbour_lists and not b.neighbour_lists
    run(a, n_collisions=200)
    run(b, n_collisions=200)
    assert abs(a.time - b.time) < 1e-9
    ra, _ = a.synced()
    rb, _ = b.synced()
    assert np.max(np.abs(ra - rb)) < 1e-8
    rates = []
    for st in (a, b):
        run(st, n_collisions=20_000)
        t0, c0 = st.time, st.n_pair
        run(st, n_collisions=60_000)
        rates.append(2 * (st.n_pair - c0) / st.n / (st.time - t0))
        assert overlap_gap(st) > -1e-9
        r, v = st.synced()
        assert overlap_gap(st) == ev.min_pair_gap(r, st.sig, st.L, st.per)[0]
        assert abs(ev.kinetic_energy(v, st.m) / (1.5 * st.n) - 1) < 0.05
    assert rates[0] == pytest.approx(rates[1], rel=0.03)


def test_neighbour_list_growth_and_resume(tmp_path) -> None:
    st = _equilibrium(True, d=2, n=600, phi=0.5, seed=9)
    st.nbl = np.zeros((st.n, 2), np.int32)  # far too small: lists must grow on the fly
    grow_lists(st)
    while st.acc[ev.AC_NBOVER] != 0:
        grow_lists(st)
    ref = st.copy()
    run(ref, n_collisions=30_000)
    run(st, n_collisions=12_000)
    ck = tmp_path / "nb.h5"
    save_checkpoint(st, ck)
    st2 = load_checkpoint(ck)
    run(st2, n_collisions=18_000)
    assert np.array_equal(st2.r, ref.r) and np.array_equal(st2.v, ref.v)
    assert st2.time == ref.time and st2.nbl.shape == ref.nbl.shape
    assert overlap_gap(st2) > -1e-9
    assert math.isfinite(st2.time)


def test_neighbour_lists_binary_mixture() -> None:
    # Two diameters (cutoff uses sigma_max): energy conserved, never overlapping.
    rng = np.random.default_rng(5)
    side, k = 12.0, 8
    g = (np.arange(k) + 0.5) * side / k
    pos = np.stack(np.meshgrid(g, g, g, indexing="ij"), -1).reshape(-1, 3)
    n = pos.shape[0]
    sig = np.where(np.arange(n) % 2 == 0, 1.0, 1.4)
    vel = rng.normal(size=(n, 3))
    vel -= vel.mean(0)
    st = make_state({"scene": "test"}, pos, vel, box=np.full(3, side), periodic=np.ones(3),
                    m=np.where(sig > 1, 2.0, 1.0), sig=sig, species=(sig > 1).astype(int),
                    alpha=np.ones((2, 2)), neighbour_lists=True)
    assert st.neighbour_lists
    e0 = ev.kinetic_energy(st.synced()[1], st.m)
    run(st, n_collisions=50_000)
    r, v = st.synced()
    assert abs(ev.kinetic_energy(v, st.m) / e0 - 1) < 1e-11
    assert overlap_gap(st) > -1e-9
    assert overlap_gap(st) == ev.min_pair_gap(r, st.sig, st.L, st.per)[0]


def test_checkpoint_from_before_the_lists_loads(tmp_path) -> None:
    # Checkpoints written before the neighbour lists / 4-ary heap (shorter ip, fp, acc, no
    # list arrays) load, get a valid heap and run on.
    import h5py

    # (cells: there were no lists then)
    st = build_equilibrium(d=3, n=300, phi=0.3, seed=1, neighbour_lists=False)
    run(st, n_collisions=3000)
    ck = tmp_path / "old.h5"
    save_checkpoint(st, ck)
    with h5py.File(ck, "a") as f:
        g = f["state"]
        for name in ("ctr", "nbl", "nbn"):
            del g[name]
        for name, size in (("ip", ev.IP_NBL), ("fp", ev.FP_SHELL), ("acc", ev.AC_NBOVER)):
            a = g[name][()][:size]
            del g[name]
            g.create_dataset(name, data=a)
        # A binary-heap layout: scramble it (only the event times matter).
        g["heap"][...] = g["heap"][()][::-1]
    st2 = load_checkpoint(ck)
    assert not st2.neighbour_lists and st2.ip.shape[0] == ev.IP_SIZE
    assert st2.evt[st2.heap[0]] == st2.evt.min()
    run(st2, n_collisions=3000)
    assert overlap_gap(st2) > -1e-9


def test_prefetch_intrinsic_compiles_to_a_prefetch_instruction():
    # the event loop's latency hiding relies on it (benchmarks/md/attempts.md); with the
    # name chosen for this LLVM (opaque pointers: "p0") it must reach the machine code
    from numba import njit

    from sim import events as ev

    @njit
    def touch(a, i):
        ev.prefetch(a, i)
        return a[i, 0]

    assert touch(np.zeros((4, 8)), 1) == 0.0
    asm = next(iter(touch.inspect_asm().values()))
    assert "prefetch" in asm


def test_kernels_run_without_reference_counting_on_this_numba():
    # the installed numba has the private option; if an upgrade drops it this fails as the
    # reminder (the kernels then fall back to reference counting with a RuntimeWarning)
    from sim import events as ev

    assert ev.kernel_options().get("_nrt") is False


def test_the_look_ahead_path_at_large_n_conserves_energy_without_overlaps():
    # From LOOKAHEAD_MIN_N particles the list path prefetches the guessed next event
    # (benchmarks/md/attempts.md, row 30); it only reads, so an elastic run must keep its
    # energy to round-off (1e-12: ~1e-15 per collision over 2e4 collisions, with margin)
    # and never overlap (-1e-9: the gap criterion of benchmarks/md/conservation.py).
    st = build_equilibrium(d=3, n=ev.LOOKAHEAD_MIN_N, phi=0.3, seed=2)
    assert st.neighbour_lists
    e0 = ev.kinetic_energy(st.v, st.m)
    run(st, n_collisions=20_000)
    _, v = st.synced()
    assert abs(ev.kinetic_energy(v, st.m) / e0 - 1.0) < 1e-12
    assert overlap_gap(st) > -1e-9
