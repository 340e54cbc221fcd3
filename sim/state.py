"""Simulation state (flat float64/int64 arrays + parameters), validation and the run driver.

Units: mass m, length sigma and any time unit (scenes use m = sigma = 1, k_B = 1 so that
T = m <|v - u|^2> / d).  The vertical axis is the last one; gravity g acts along -z.
"""

from __future__ import annotations

import dataclasses
import math
import sys
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from sim import events as ev


class CollapseError(RuntimeError):
    """Raised when the inelastic-collapse detector fires."""


@dataclass
class SimState:
    """Complete, checkpointable state of one event-driven simulation.

    ``params`` holds the JSON-serialisable description (scene, seed, physical parameters);
    every array below is written to checkpoints so that a resumed run is bit-identical.
    """

    params: dict[str, Any]
    r: np.ndarray
    v: np.ndarray
    tp: np.ndarray
    img: np.ndarray
    m: np.ndarray
    sig: np.ndarray
    sp: np.ndarray
    alpha: np.ndarray
    cnt: np.ndarray
    tlast: np.ndarray
    evt: np.ndarray
    evtype: np.ndarray
    evp: np.ndarray
    evpc: np.ndarray
    ct: np.ndarray
    cp: np.ndarray
    cpc: np.ndarray
    # The former event heap: built at (re)scheduling and kept in the checkpoint format, but
    # the loop schedules with the calendar (cqh, ...) and leaves these arrays stale.
    heap: np.ndarray
    hpos: np.ndarray
    hk: np.ndarray
    cellc: np.ndarray
    cell: np.ndarray
    head: np.ndarray
    nxt: np.ndarray
    prv: np.ndarray
    L: np.ndarray
    w: np.ndarray
    nc: np.ndarray
    per: np.ndarray
    fp: np.ndarray
    ip: np.ndarray
    acc: np.ndarray
    hist_coll: np.ndarray
    hist_diss: np.ndarray
    r0: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))
    # Neighbour-list mode (ip[IP_NBL] = 1): list centres, lists, list lengths; in cell mode
    # one-row placeholders.
    ctr: np.ndarray = field(default_factory=lambda: np.zeros((1, 4)))
    nbl: np.ndarray = field(default_factory=lambda: np.zeros((1, 1), np.int32))
    nbn: np.ndarray = field(default_factory=lambda: np.zeros(1, np.int64))
    # Event calendar (:func:`sim.events.cal_min`): bucket heads (ring + overflow), per-particle
    # links (next, previous, bucket), [base, bucket width], [current bucket, ring size].
    # Empty in checkpoints written before it: rebuilt from ``evt`` by :func:`run_chunk`.
    cqh: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int64))
    cql: np.ndarray = field(default_factory=lambda: np.zeros((0, 3), np.int64))
    cqf: np.ndarray = field(default_factory=lambda: np.zeros(2))
    cqi: np.ndarray = field(default_factory=lambda: np.zeros(2, np.int64))

    ARRAYS = (
        "r", "v", "tp", "img", "m", "sig", "sp", "alpha", "cnt", "tlast", "evt", "evtype",
        "evp", "evpc", "ct", "cp", "cpc", "heap", "hpos", "hk", "cellc", "cell", "head", "nxt",
        "prv",
        "L", "w", "nc",
        "per", "fp", "ip", "acc", "hist_coll", "hist_diss", "r0", "ctr", "nbl", "nbn",
        "cqh", "cql", "cqf", "cqi",
    )

    @property
    def n(self) -> int:
        return int(self.r.shape[0])

    @property
    def d(self) -> int:
        return int(self.r.shape[1])

    @property
    def time(self) -> float:
        return float(self.acc[ev.AC_T])

    @property
    def n_pair(self) -> int:
        return int(self.acc[ev.AC_NPAIR])

    def copy(self) -> SimState:
        kw = {name: getattr(self, name).copy() for name in self.ARRAYS}
        return dataclasses.replace(self, params=dict(self.params), **kw)

    @property
    def neighbour_lists(self) -> bool:
        return bool(self.ip[ev.IP_NBL]) if self.ip.shape[0] > ev.IP_NBL else False

    def synced(self) -> tuple[np.ndarray, np.ndarray]:
        """Positions (periodic images folded) and velocities of all particles at ``time``."""
        r, v = ev.positions_at(self.time, self.r, self.v, self.tp, self.fp[ev.FP_G],
                               self.d - 1)
        if self.neighbour_lists:
            # Positions are folded at list rebuilds only: fold the copy here.
            r = r - self.L[None, :] * np.floor(r / self.L[None, :])
            r = np.where(r >= self.L[None, :], r - self.L[None, :], r)
        return r, v

    def unwrapped(self) -> np.ndarray:
        """Positions at ``time`` with periodic crossings undone (for displacements)."""
        r, _ = ev.positions_at(self.time, self.r, self.v, self.tp, self.fp[ev.FP_G],
                               self.d - 1)
        return r + self.img * self.L[None, :]


#: Packing fraction from which 3D periodic boxes use neighbour lists by default.  Measured
#: (benchmarks/md/attempts.md, row 25; 3D elastic, shell 0.5 sigma): lists are 1.3x faster
#: at phi = 0.30 for N = 1e4 and 3.2e4, 1.05x at 1.08e5, even at 1e6; cells are faster at
#: phi = 0.25 (1.09x) and below (0.2: 1.2x, 0.1: 2.6x), where particles leave their shells
#: more often than they collide and the rebuilds cost more than the shorter lists save.
LIST_MIN_PACKING = 0.28


def _check(cond: bool, msg: str) -> None:
    if not cond:
        raise ValueError(msg)


def make_state(
    params: dict[str, Any],
    r: np.ndarray,
    v: np.ndarray,
    *,
    box: np.ndarray,
    periodic: np.ndarray,
    m: np.ndarray,
    sig: np.ndarray,
    species: np.ndarray,
    alpha: np.ndarray,
    gravity: float = 0.0,
    floor: int = ev.FLOOR_NONE,
    v_b: float = 0.0,
    lid: float | None = None,
    wall_x: float | None = None,
    wall_h: float = 0.0,
    tc: float = 0.0,
    cell_width: float | None = None,
    cell_height: float | None = None,
    hist_dz: float = 1.0,
    n_hist: int = 0,
    amp: float = 0.0,
    omega: float = 0.0,
    nu0_coef: float = 0.0,
    collapse_ratio: float = 1e-7,
    lid_v: float | None = None,
    neighbour_lists: bool | None = None,
    shell: float = 0.5,
) -> SimState:
    """Validate the input, build cells and schedule the first events.

    ``lid_v`` makes the lid a sawtooth wall moving down at that speed.
    ``neighbour_lists``: per-particle neighbour lists with a shell of ``shell`` sigma_max
    (rebuilt when a particle leaves its shell) instead of cell crossings; only for fully
    periodic boxes without gravity or walls.  ``None`` (default) uses them there when no
    ``cell_width`` is given, d = 3, the packing fraction is >= ``LIST_MIN_PACKING``
    and the box
    holds >= 3 list cells per side; the cell path is used otherwise.
    ``box`` holds the side lengths (for the vertical axis with a floor: the height of the
    cell grid, the top row of cells being open upward when there is no lid).
    """
    r = np.ascontiguousarray(r, dtype=np.float64)
    v = np.ascontiguousarray(v, dtype=np.float64)
    _check(r.ndim == 2 and r.shape[1] in (2, 3), "d must be 2 or 3 (positions of shape (N, d))")
    n, d = r.shape
    _check(n >= 2, f"N must be >= 2, got {n}")
    _check(v.shape == r.shape, "velocities must have the shape of the positions")
    _check(bool(np.all(np.isfinite(r)) and np.all(np.isfinite(v))), "positions and velocities "
           "must be finite")
    m = np.ascontiguousarray(np.broadcast_to(np.asarray(m, dtype=np.float64), (n,)))
    sig = np.ascontiguousarray(np.broadcast_to(np.asarray(sig, dtype=np.float64), (n,)))
    species = np.ascontiguousarray(np.broadcast_to(np.asarray(species, dtype=np.int64), (n,)))
    _check(bool(np.all(m > 0)), "masses m must be > 0")
    _check(bool(np.all(sig > 0)), "diameters sigma must be > 0")
    alpha = np.ascontiguousarray(np.atleast_2d(np.asarray(alpha, dtype=np.float64)))
    ns = alpha.shape[0]
    _check(alpha.shape == (ns, ns) and np.allclose(alpha, alpha.T), "alpha must be a symmetric "
           "(species x species) matrix")
    _check(bool(np.all((alpha > 0) & (alpha <= 1))), "alpha must be in (0, 1]")
    _check(bool(np.all((species >= 0) & (species < ns))), f"species must be in [0, {ns})")
    box = np.asarray(box, dtype=np.float64).copy()
    per = np.asarray(periodic, dtype=np.int64).copy()
    _check(box.shape == (d,) and per.shape == (d,), "box and periodic need d entries")
    _check(bool(np.all(box > 0)), "box sides must be > 0")
    _check(gravity >= 0, "gravity must be >= 0")
    _check(tc >= 0, "tc must be >= 0")
    vd = d - 1
    smax = float(sig.max())
    if floor != ev.FLOOR_NONE or lid is not None:
        _check(per[vd] == 0, "a floor or lid needs a non-periodic vertical axis")
    if gravity > 0:
        _check(per[vd] == 0 and floor != ev.FLOOR_NONE, "gravity needs a floor")
    if lid is not None:
        _check(lid > smax, f"lid height must be > sigma_max = {smax}")
        box[vd] = lid
    if cell_height is not None and lid is None and per[vd] == 0:
        box[vd] = cell_height
    # Neighbour lists: periodic everywhere, free flights, no walls.
    nb_ok = (bool(np.all(per == 1)) and gravity == 0 and floor == ev.FLOOR_NONE and lid is None
             and wall_x is None and shell > 0)
    dshell = shell * smax
    cw_nb = (smax + dshell) * (1.0 + 1e-9)
    if nb_ok:
        nb_ok = bool(np.all(np.floor(box / max(cw_nb, cell_width or 0.0)) >= 3))
    if neighbour_lists is None:
        frac = float(np.sum(sig ** d)) * math.pi ** (d / 2) / math.gamma(d / 2 + 1) / 2 ** d
        neighbour_lists = (nb_ok and cell_width is None and d == 3
                           and frac / float(np.prod(box)) >= LIST_MIN_PACKING)
    elif neighbour_lists:
        _check(nb_ok, "neighbour lists need a periodic box without gravity or walls, at "
               f"least 3 cells of width sigma_max + shell = {cw_nb:g} per side, shell > 0")
    # Cells: width >= largest diameter so that colliding pairs are in neighbouring cells
    # (in neighbour-list mode: >= sigma_max + shell, cells by list centre).
    cw = smax if cell_width is None else float(cell_width)
    _check(cw >= smax, f"cell_width must be >= sigma_max = {smax}")
    if neighbour_lists:
        cw = max(cw, cw_nb)
    nc = np.empty(d, dtype=np.int64)
    w = np.empty(d)
    for k in range(d):
        nk = int(math.floor(box[k] / cw))
        if per[k]:
            _check(nk >= 3, f"periodic box side L[{k}] = {box[k]:g} must be >= 3 cells of width "
                   f">= sigma_max (>= {3 * cw:g})")
        else:
            _check(nk >= 1, f"box side L[{k}] = {box[k]:g} is smaller than a cell ({cw:g})")
        nc[k] = nk
        w[k] = box[k] / nk
    _check(int(np.prod(nc)) <= 50_000_000, "too many cells; increase cell_width")
    rad = 0.5 * sig
    for k in range(d):
        if per[k]:
            _check(bool(np.all((r[:, k] >= 0) & (r[:, k] < box[k]))),
                   f"particles outside the periodic box along axis {k}: need 0 <= x < {box[k]:g}")
        elif k < vd or lid is not None:
            _check(bool(np.all((r[:, k] >= rad) & (r[:, k] <= box[k] - rad))),
                   f"particles outside the box along axis {k}: need sigma/2 <= x <= L - sigma/2")
        else:
            _check(bool(np.all(r[:, k] >= rad)), "particles below the floor: need z >= sigma/2")
    if wall_x is not None:
        _check(d == 2 and gravity == 0, "the internal wall is implemented for d = 2 without "
               "gravity")
        _check(0 < wall_x < box[0], "wall_x must be inside the box")
        above = r[:, 1] >= wall_h
        _check(bool(np.all(np.abs(r[above, 0] - wall_x) >= rad[above])),
               "particles overlapping the internal wall")
    if floor == ev.FLOOR_SINE:
        _check(amp >= 0 and omega > 0, "sinusoidal floor needs amplitude >= 0 and frequency > 0")
        _check(bool(np.all(r[:, vd] - rad >= amp)), "particles must start above the highest "
               "floor position A")

    ip = np.zeros(ev.IP_SIZE, dtype=np.int64)
    ip[ev.IP_D] = d
    ip[ev.IP_N] = n
    ip[ev.IP_FLOOR] = floor
    ip[ev.IP_LID] = 0 if lid is None else (1 if lid_v is None else 2)
    ip[ev.IP_WALL] = 0 if wall_x is None else 1
    ip[ev.IP_TC] = 1 if tc > 0 else 0
    ip[ev.IP_WINDOW] = max(20 * n, 200)
    ip[ev.IP_NHIST] = n_hist
    ip[ev.IP_NBL] = 1 if neighbour_lists else 0
    fp = np.zeros(ev.FP_SIZE)
    fp[ev.FP_G] = gravity
    fp[ev.FP_VB] = v_b
    fp[ev.FP_LID] = np.inf if lid is None else lid
    fp[ev.FP_WALLX] = 0.0 if wall_x is None else wall_x
    fp[ev.FP_WALLH] = wall_h
    fp[ev.FP_TC] = tc
    fp[ev.FP_COLLAPSE] = collapse_ratio
    fp[ev.FP_HISTDZ] = hist_dz
    fp[ev.FP_NU0C] = nu0_coef
    fp[ev.FP_AMP] = amp
    fp[ev.FP_OMEGA] = omega
    fp[ev.FP_VBTOP] = 0.0 if lid_v is None else lid_v
    fp[ev.FP_SHELL] = dshell if neighbour_lists else 0.0
    fp[ev.FP_SMAX] = smax
    acc = np.zeros(ev.AC_SIZE)
    acc[ev.AC_EKIN] = ev.kinetic_energy(v, m)
    st = SimState(
        params=dict(params), r=r.copy(), v=v.copy(), tp=np.zeros(n), img=np.zeros((n, d)),
        m=m.copy(), sig=sig.copy(), sp=species.copy(), alpha=alpha, cnt=np.zeros(n, np.int64),
        tlast=np.full(n, -np.inf), evt=np.zeros(n), evtype=np.zeros(n, np.int64),
        evp=np.zeros(n, np.int64), evpc=np.zeros(n, np.int64), ct=np.full(n, np.inf),
        cp=np.full(n, -1, np.int64), cpc=np.zeros(n, np.int64), heap=np.zeros(n, np.int64),
        hpos=np.zeros(n, np.int64), hk=np.zeros(n), cellc=np.zeros((n, d), np.int64),
        cell=np.zeros(n, np.int64),
        head=np.full(int(np.prod(nc)), -1, np.int64), nxt=np.zeros(n, np.int64),
        prv=np.zeros(n, np.int64), L=box, w=w, nc=nc, per=per, fp=fp, ip=ip, acc=acc,
        hist_coll=np.zeros(max(n_hist, 1)), hist_diss=np.zeros(max(n_hist, 1)),
    )
    st.r0 = st.r.copy()
    if neighbour_lists:
        # Capacity: 1.25 times the mean count, rounded up to 8 (a small footprint is
        # measurably faster); a full list makes the driver double it (:func:`grow_lists`).
        ball = math.pi ** (d / 2) / math.gamma(d / 2 + 1) * (smax + dshell) ** d
        cap = int(8 * math.ceil(1.25 * n / float(np.prod(box)) * ball / 8))
        st.ctr = np.zeros((n, 4))  # centre | next particle in the centre's cell (float)
        st.ctr[:, :d] = st.r
        st.nbl = aligned_zeros((n, min(cap, n)), np.int32)
        st.nbn = np.zeros(n, np.int64)
    ev.build_cells(st.r, st.cellc, st.cell, st.head, st.nxt, st.prv, st.w, st.nc)
    gap, i, j = ev.min_pair_gap_cells(st.r, st.sig, st.L, st.per, st.cellc, st.head, st.nxt,
                                      st.nc)
    _check(gap >= 0, f"overlapping initial particles {i} and {j} (gap {gap:.3g} < 0)")
    if n >= 10_000:
        sort_particles(st)
    init_events(st)
    while st.acc[ev.AC_NBOVER] != 0:
        grow_lists(st)
    return st


def grow_lists(st: SimState) -> None:
    """Double the neighbour-list capacity, rebuild all lists and reschedule every event."""
    n = st.n
    st.nbl = aligned_zeros((n, min(2 * st.nbl.shape[1], n)), np.int32)
    st.acc[ev.AC_NBOVER] = 0.0
    init_events(st)


PER_PARTICLE = ("r", "v", "tp", "img", "m", "sig", "sp", "cnt", "tlast", "evt", "evtype", "evp",
                "evpc", "ct", "cp", "cpc", "cellc", "cell", "nxt", "prv", "r0")
PER_PARTICLE_NB = ("ctr", "nbl", "nbn")


def sort_particles(st: SimState) -> None:
    """Renumber particles in cell order (memory locality); the dynamics is unchanged.

    Every per-particle array is permuted and every stored particle index (partners, cell
    lists, heap) remapped, so the same events follow in the same order, bit for bit.
    Particle numbering is therefore not stable across runs of N >= 10,000.
    """
    perm = np.argsort(st.cell, kind="stable")
    inv = np.empty_like(perm)
    inv[perm] = np.arange(st.n)
    nb = st.neighbour_lists
    for name in PER_PARTICLE + (PER_PARTICLE_NB if nb else ()):
        setattr(st, name, np.ascontiguousarray(getattr(st, name)[perm]))
    if nb:
        used = np.arange(st.nbl.shape[1])[None, :] < st.nbn[:, None]
        st.nbl[used] = inv[st.nbl[used]].astype(np.int32)
    pair = st.evtype == ev.EV_PAIR
    st.evp[pair] = inv[st.evp[pair]]
    for name in ("cp", "nxt", "prv"):
        a = getattr(st, name)
        ok = a >= 0
        a[ok] = inv[a[ok]]
    ok = st.head >= 0
    st.head[ok] = inv[st.head[ok]]
    st.hpos = np.ascontiguousarray(st.hpos[perm])
    if nb:
        st.ctr[:, 3] = st.nxt  # the cell-list mirror
    st.heap = np.ascontiguousarray(inv[st.heap])
    if st.cql.shape[0] == st.n:
        st.cql = np.ascontiguousarray(st.cql[perm])
        for k in (0, 1):
            col = st.cql[:, k]
            ok = col >= 0
            col[ok] = inv[col[ok]]
        ok = st.cqh >= 0
        st.cqh[ok] = inv[st.cqh[ok]]


def aligned_zeros(shape: tuple[int, ...], dtype: Any = np.float64,
                  align: int = 64) -> np.ndarray:
    """Zeroed array whose data start on an ``align``-byte boundary.

    numpy's large allocations start 16 bytes past a page boundary, so every 64-byte row of
    the particle table (or of the neighbour lists) would straddle two cache lines.
    """
    dt = np.dtype(dtype)
    count = int(np.prod(shape))
    buf = np.zeros(count + align // dt.itemsize, dt)
    off = (-buf.ctypes.data % align) // dt.itemsize
    return buf[off:off + count].reshape(shape)


def _aligned_copy(a: np.ndarray) -> np.ndarray:
    if a.ctypes.data % 64 == 0:
        return a
    out = aligned_zeros(a.shape, a.dtype)
    out[...] = a
    return out


def pack(st: SimState) -> np.ndarray:
    """Per-particle rows for the kernel: x y z | vx vy vz | own time | diameter."""
    n, d = st.r.shape
    p = aligned_zeros((n, 8))
    p[:, :d] = st.r
    p[:, 3:3 + d] = st.v
    p[:, 6] = st.tp
    p[:, 7] = st.sig
    return p


def unpack(st: SimState, p: np.ndarray) -> None:
    d = st.d
    st.r[:] = p[:, :d]
    st.v[:] = p[:, 3:3 + d]
    st.tp[:] = p[:, 6]


def init_events(st: SimState) -> None:
    """Bring all particles to the current time and schedule every event."""
    p = pack(st)
    ev.init_events(p, st.cnt, st.evt, st.evtype, st.evp, st.evpc, st.ct, st.cp, st.cpc,
                   st.cellc, st.head, st.nxt, st.heap, st.hpos, st.hk, st.L, st.w, st.nc,
                   st.per,
                   st.fp, st.ip, st.acc, st.ctr, st.nbl, st.nbn)
    unpack(st, p)
    build_calendar(st)


def set_velocities(st: SimState, v: np.ndarray) -> None:
    """Give every particle the velocity ``v`` now (no gravity: HCS boxes) and re-predict.

    Positions are first brought to the present time (each particle's ``r`` is at its own
    ``tp``); every event is re-predicted, since cell crossings depend on the velocities."""
    r, _ = ev.positions_at(st.time, st.r, st.v, st.tp, 0.0, st.d - 1)
    st.r[:] = r
    st.tp[:] = st.time
    st.v[:] = v
    st.acc[ev.AC_EKIN] = ev.kinetic_energy(st.v, st.m)
    init_events(st)


def build_calendar(st: SimState) -> None:
    """Schedule every particle's event time ``evt`` in a fresh calendar (ring from now)."""
    nb = int(ev.calendar_size_nb(st.n))
    st.cqh = np.full(nb + 1, -1, np.int64)
    st.cql = np.zeros((st.n, 3), np.int64)
    st.cqf = np.zeros(2)
    st.cqi = np.array([0, nb], np.int64)
    ev.cal_build(st.evt, st.time, st.cqh, st.cql, st.cqf, st.cqi)


# Per-particle bookkeeping that one event touches, packed into one 64-byte row of ``EI``
# (ints) and one 32-byte row of ``EF`` (floats) for the compiled loop: the kernel indexes
# strided column views, so a particle's event fields share one cache line instead of one
# line per array.  The state keeps one array per field (checkpoint format).
EI_FIELDS = ("evtype", "evp", "evpc", "cnt", "hpos", "cp", "cpc", "sp")
EF_FIELDS = ("evt", "ct", "tlast", "m")


def pack_events(st: SimState) -> tuple[np.ndarray, np.ndarray]:
    n = st.n
    ei = np.empty((n, 8), np.int64)
    for k, name in enumerate(EI_FIELDS):
        ei[:, k] = getattr(st, name)
    ef = aligned_zeros((n, 4))
    for k, name in enumerate(EF_FIELDS):
        ef[:, k] = getattr(st, name)
    return ei, ef


def unpack_events(st: SimState, ei: np.ndarray, ef: np.ndarray) -> None:
    for k, name in enumerate(EI_FIELDS):
        getattr(st, name)[:] = ei[:, k]
    for k, name in enumerate(EF_FIELDS[:3]):  # m is not changed by the kernel
        getattr(st, name)[:] = ef[:, k]


def run_chunk(st: SimState, stop_pair: float, t_stop: float = np.inf) -> int:
    """One call of the compiled loop (see :func:`sim.events.run_kernel`)."""
    p = pack(st)
    ei, ef = pack_events(st)
    c = [ei[:, k] for k in range(8)]
    f = [ef[:, k] for k in range(4)]
    if st.cql.shape[0] != st.n:
        build_calendar(st)  # a checkpoint from before the calendar
    if st.neighbour_lists:
        st.nbl = _aligned_copy(st.nbl)  # rows of 16 entries = one cache line
    # c: evtype evp evpc cnt hpos cp cpc sp; f: evt ct tlast m
    status = int(ev.run_events(
        p, st.img, f[3], c[7], st.alpha, c[3], f[2], f[0], c[0], c[1], c[2], f[1], c[5], c[6],
        st.cellc, st.cell, st.head, st.nxt, st.prv, st.L, st.w, st.nc, st.per, st.fp, st.ip,
        st.acc, st.hist_coll, st.hist_diss, float(stop_pair), float(t_stop), st.ctr, st.nbl,
        st.nbn, st.cqh, st.cql, st.cqf, st.cqi))
    unpack(st, p)
    unpack_events(st, ei, ef)
    return status


def run(
    st: SimState,
    n_collisions: int | None = None,
    t_max: float | None = None,
    *,
    chunk: int = 100_000,
    progress: bool = False,
    callback: Any = None,
    resort_every: int | None = None,
) -> SimState:
    """Advance ``st`` in place by ``n_collisions`` pair collisions and/or up to time ``t_max``.

    The compiled loop runs in chunks of ``chunk`` pair collisions; ``callback(st)`` is
    called after each chunk (checkpoints, progress).  Chunking never changes the
    trajectory.  Raises :class:`CollapseError` if inelastic collapse is detected.
    Particles are renumbered in cell order (:func:`sort_particles`) whenever the pair
    collision count reaches a multiple of ``resort_every`` (default 5 N for N >= 10,000,
    never below), so that the trajectory does not depend on the chunking either.
    """
    if resort_every is None:
        resort_every = 5 * st.n if st.n >= 10_000 else 0
    if n_collisions is None and t_max is None:
        raise ValueError("give n_collisions or t_max")
    if n_collisions is not None and n_collisions < 0:
        raise ValueError("n_collisions must be >= 0")
    target = np.inf if n_collisions is None else st.acc[ev.AC_NPAIR] + n_collisions
    t_stop = np.inf if t_max is None else float(t_max)
    bar = None
    if progress:
        from tqdm import tqdm

        total = None if n_collisions is None else int(n_collisions)
        bar = tqdm(total=total, unit="coll", file=sys.stderr, disable=not sys.stderr.isatty())
    try:
        while True:
            start = st.acc[ev.AC_NPAIR]
            stop = min(target, start + chunk)
            if resort_every > 0:
                stop = min(stop, (start // resort_every + 1) * resort_every)
            status = run_chunk(st, stop, t_stop)
            while status == ev.STATUS_NBOVER:
                grow_lists(st)
                status = run_chunk(st, stop, t_stop)
            if bar is not None:
                bar.update(int(st.acc[ev.AC_NPAIR] - start))
            if resort_every > 0 and st.acc[ev.AC_NPAIR] % resort_every == 0:
                sort_particles(st)
            if status == ev.STATUS_COLLAPSE:
                raise CollapseError(
                    f"inelastic collapse detected at t = {st.time:.6g} after {st.n_pair} "
                    "collisions (event windows shrinking geometrically); use the TC model "
                    "(tc > 0) or a larger alpha")
            # Re-synchronise the running kinetic energy (drift from incremental updates).
            _, vs = st.synced()
            st.acc[ev.AC_EKIN] = ev.kinetic_energy(vs, st.m)
            if callback is not None:
                callback(st)
            if st.acc[ev.AC_NPAIR] >= target:
                break
            nxt = float(st.evt.min())
            if nxt > t_stop or not np.isfinite(nxt):
                break
    finally:
        if bar is not None:
            bar.close()
    if t_max is not None and st.acc[ev.AC_NPAIR] < target and st.time < t_stop:
        # The state's clock advances to t_max; particles keep their own times (lazy).
        nu0c = st.fp[ev.FP_NU0C]
        if nu0c != 0.0:
            tk = 2.0 * st.acc[ev.AC_EKIN] / (st.d * st.n)
            st.acc[ev.AC_S] += nu0c * math.sqrt(max(tk, 0.0)) * (t_stop - st.time)
        st.acc[ev.AC_T] = t_stop
    return st


def overlap_gap(st: SimState) -> float:
    """Smallest pair gap (distance minus contact distance) at the current time; < 0 = overlap."""
    r, _ = st.synced()
    gap, _, _ = ev.min_pair_gap_cells(r, st.sig, st.L, st.per, st.cellc, st.head, st.nxt,
                                      st.nc)
    return float(gap)
