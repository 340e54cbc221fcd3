"""Compiled event-driven kernel: event prediction, event calendar, cell lists, the event loop.

Units: any consistent set (the scenes use m = sigma = 1). Times, lengths and velocities
are in those units; the vertical axis is the last one (index d-1), gravity points to -z.

Design (after Smallenburg, "Efficient event-driven simulations of hard spheres",
Eur. Phys. J. E 45, 22 (2022), and Bannerman, Sargant & Lue, "DynamO", J. Comput. Chem.
32, 3329 (2011)): one scheduled event per particle (its earliest), kept in an event
calendar (bucket lists, :func:`cal_min`); a pair event is valid while the partner's
collision counter equals the value stored when it was scheduled (lazy invalidation,
nothing is deleted).  Particles carry their own time (lazy update): only the particles
involved in an event are advanced.  Pair prediction follows the stable algorithm of
Bannerman, Strobl, Formella & Poeschel, Comput. Part. Mech. 1, 191 (2014): approaching
pairs that overlap by round-off collide at once, and no negative time is ever scheduled.
Everything runs inside :func:`run_events`; nothing is allocated per event, no reference
count is touched (``kernel``), and the rows a prediction will read are prefetched first
(the loop is bound by memory latency).  Periodic boxes without gravity or walls can use
neighbour lists with a shell instead of cell crossings (``IP_NBL``, see the section
"Neighbour lists" below).
"""

from __future__ import annotations

import warnings

import numba
import numpy as np
from llvmlite import binding as llvm_binding
from llvmlite import ir
from numba import njit, types
from numba.core import cgutils
from numba.core.cpu import CPUTargetOptions
from numba.extending import intrinsic

# Event types stored in ``evtype``.
EV_NONE = 0
EV_PAIR = 1
EV_CELL = 2  # evp = 2*dim + (1 if upward)
EV_FLOOR = 3
EV_LID = 4
EV_SIDE = 5  # evp = 2*dim + (1 if the upper wall)
EV_WFACE = 6
EV_WTIP = 7
EV_SHELL = 8  # neighbour-list mode: the particle leaves its shell (list rebuild)

# Integer parameters ``ip``.
IP_D = 0
IP_N = 1
IP_FLOOR = 2  # 0 none, 1 elastic, 2 sawtooth (v_z' = 2 v_b - v_z), 3 sinusoidal
IP_LID = 3  # 0 none, 1 elastic, 2 sawtooth, 3 / 4 sinusoidal in phase / antiphase
IP_WALL = 4  # internal vertical wall x = wall_x for z >= wall_h (2D, g = 0)
IP_TC = 5
IP_WINDOW = 6  # events per window of the inelastic-collapse detector
IP_NHIST = 7
IP_NBL = 8  # 1: neighbour lists with a shell (periodic, no gravity, no walls)
IP_FLUX = 9  # collisional-transfer sums AC_W, AC_Q: 0 off, FLUX_RAW or FLUX_HCS
IP_SIZE = 10

# Collisional-transfer accumulation ``ip[IP_FLUX]`` (transport measurement, sim/md_transport.py).
FLUX_OFF = 0
FLUX_RAW = 1  # W[a, b] += r_ij[a] dp_i[b], Q[a] += r_ij[a] (dE_i - dE_j) / 2
FLUX_HCS = 2  # the same divided by sqrt(T) (W) and T (Q), T = 2 E_kin / (d N) at the collision:
#             the sums of the scaled (HCS) fluxes, continuous across a cooling gas

FLOOR_NONE = 0
FLOOR_ELASTIC = 1
FLOOR_SAWTOOTH = 2
FLOOR_SINE = 3

# Lid kinds ``ip[IP_LID]``; a sinusoidal lid shares the floor's FP_AMP and FP_OMEGA.
LID_NONE = 0
LID_ELASTIC = 1
LID_SAWTOOTH = 2
LID_SINE = 3  # z = FP_LID + A sin(omega t): in phase with the floor (a rigid, shaken box)
LID_SINE_ANTI = 4  # z = FP_LID - A sin(omega t): the mirror image of the floor

# Float parameters ``fp``.
FP_G = 0
FP_VB = 1
FP_LID = 2
FP_WALLX = 3
FP_WALLH = 4
FP_TC = 5
FP_COLLAPSE = 6  # window-duration ratio below which the run is declared collapsed
FP_HISTDZ = 7
FP_NU0C = 8  # nu0 = FP_NU0C * sqrt(T) (HCS scaled time), 0 disables it
FP_AMP = 9  # sinusoidal floor amplitude
FP_OMEGA = 10  # sinusoidal floor angular frequency
FP_VBTOP = 11  # sawtooth lid speed (moving down): v_z' = -2 v_top - v_z
FP_SHELL = 12  # neighbour-list shell width delta (lists hold centres closer than sigma + delta)
FP_SMAX = 13  # largest diameter (neighbour-list cutoff)
FP_SIZE = 14

# Accumulators ``acc`` (float64 so that the whole state is one kind of array).
AC_T = 0  # current time
AC_NPAIR = 1
AC_NWALL = 2
AC_NCELL = 3  # cell crossings (list rebuilds in neighbour-list mode)
AC_NEV = 4
AC_EDISS = 5  # energy dissipated in pair collisions
AC_EINJ = 6  # energy injected by the floor
AC_S = 7  # HCS scaled time s = int nu0 dt
AC_EKIN = 8  # running kinetic energy (exact at chunk starts)
AC_WSTART = 9  # time at the start of the current collapse window
AC_WPREV = 10  # duration of the previous window
AC_WCOUNT = 11
AC_NELASTIC_TC = 12  # collisions made elastic by the TC model
AC_NSTALE = 13  # invalidated pair events popped from the heap
AC_NBOVER = 14  # a neighbour list is full (the driver enlarges them and restarts)
AC_W = 15  # 9 entries, W[a, b] at AC_W + 3 a + b: collisional momentum transfer (IP_FLUX)
AC_Q = 24  # 3 entries, Q[a]: collisional energy transfer (IP_FLUX)
AC_SIZE = 27

STATUS_OK = 0
STATUS_COLLAPSE = 1
STATUS_NBOVER = 2

INF = np.inf
#: From this many particles the list path fetches the memory of the (guessed) next event
#: while processing the current one (``benchmarks/md/attempts.md``, row 30: 0.87 at N = 1e6,
#: 0.97 at 1.08e5, 1.04 at 3.2e4 where the state is in the L3 cache and the guess costs;
#: the cell path gained nothing, rows 24 and 30).
LOOKAHEAD_MIN_N = 100_000

# The kernels allocate nothing, so they are compiled without numba's reference counting
# (NRT, the private option ``_nrt``).  With it, every call of a helper that takes ~20
# arrays increments and decrements ~20 reference counts with locked (atomic) instructions,
# and each of those is a full memory barrier that stalls the neighbours' cache misses
# (benchmarks/md/results.md, "what was tried").


def kernel_options() -> dict[str, bool]:
    """Options of the event kernels: ``_nrt=False`` where this numba still has it.

    ``_nrt`` is private: if a numba release drops it, the kernels fall back to the default
    (reference counting on: same results, measured ~15 % slower, benchmarks/md/attempts.md)
    with a warning saying so, instead of failing at the first compilation.
    """
    if hasattr(CPUTargetOptions, "_nrt"):
        return {"cache": True, "_nrt": False}
    warnings.warn(f"numba {numba.__version__} has no private option _nrt: the event kernels "
                  "run with reference counting (correct, ~15 % slower)", RuntimeWarning,
                  stacklevel=2)
    return {"cache": True}


kernel = njit(**kernel_options())

#: The prefetch intrinsic's name: LLVM >= 15 has opaque pointers, where the overload is
#: mangled "p0"; the typed-pointer name "p0i8" is only accepted through LLVM's upgrade of
#: legacy names, which a later LLVM may drop.
PREFETCH_INTRINSIC = ("llvm.prefetch.p0" if llvm_binding.llvm_version_info >= (15,)
                      else "llvm.prefetch.p0i8")


@intrinsic
def prefetch(typingctx, arr, idx):
    """Hint the CPU to load element ``idx`` (a row of a 2D array) into the cache.

    The event loop is bound by memory latency: the rows of an event particle's neighbours
    are scattered, and the prediction loop has room for only a few misses in flight.
    Prefetching them all first lets the misses overlap (``llvm.prefetch``: read, high
    locality, data cache).
    """
    sig = types.void(arr, idx)

    def codegen(context, builder, signature, args):
        aryty, idxty = signature.args
        ary = context.make_array(aryty)(context, builder, args[0])
        i = context.cast(builder, args[1], idxty, types.intp)
        inds = [i] + [context.get_constant(types.intp, 0)] * (aryty.ndim - 1)
        ptr = cgutils.get_item_pointer2(
            context, builder, data=ary.data, shape=cgutils.unpack_tuple(builder, ary.shape),
            strides=cgutils.unpack_tuple(builder, ary.strides), layout=aryty.layout,
            inds=inds, wraparound=False)
        i8p = ir.IntType(8).as_pointer()
        i32 = ir.IntType(32)
        fnty = ir.FunctionType(ir.VoidType(), [i8p, i32, i32, i32])
        fn = cgutils.get_or_insert_function(builder.module, fnty, PREFETCH_INTRINSIC)
        builder.call(fn, [builder.bitcast(ptr, i8p), ir.Constant(i32, 0), ir.Constant(i32, 3),
                          ir.Constant(i32, 1)])
        return context.get_dummy_value()

    return sig, codegen


@kernel
def prefetch_cells(i, P, cellc, head, nxt, L, nc, per, d):
    """Prefetch the first particle row of each of the 3^d cells around i (cell path).

    The loads of ``head`` are independent, so this loop keeps many misses in flight; the
    prediction's walk of the cell lists then mostly hits the cache.
    """
    lo2, hi2 = (-1, 2) if d == 3 else (0, 1)
    for o2 in range(lo2, hi2):
        c2 = 0
        if d == 3:
            c2, _s2 = _nbr(cellc[i, 2], o2, nc[2], per[2], L[2])
            if c2 < 0:
                continue
        for o1 in range(-1, 2):
            c1, _s1 = _nbr(cellc[i, 1], o1, nc[1], per[1], L[1])
            if c1 < 0:
                continue
            base = nc[0] * (c1 + nc[1] * c2)
            for o0 in range(-1, 2):
                c0, _s0 = _nbr(cellc[i, 0], o0, nc[0], per[0], L[0])
                if c0 < 0:
                    continue
                j = head[c0 + base]
                if j >= 0:
                    prefetch(P, j)
                    prefetch(nxt, j)


@kernel
def prefetch_heads(i, cellc, head, L, nc, per, d):
    """Prefetch the lines of ``head`` that hold the 3^d cells around i (cell path).

    Issued for both particles of a pair before :func:`prefetch_cells`, whose loads of
    ``head`` then hit lines already in flight: the misses of the two particles overlap
    instead of queueing behind each other's address arithmetic.
    """
    lo2, hi2 = (-1, 2) if d == 3 else (0, 1)
    c0 = cellc[i, 0]
    for o2 in range(lo2, hi2):
        c2 = 0
        if d == 3:
            c2, _s2 = _nbr(cellc[i, 2], o2, nc[2], per[2], L[2])
            if c2 < 0:
                continue
        for o1 in range(-1, 2):
            c1, _s1 = _nbr(cellc[i, 1], o1, nc[1], per[1], L[1])
            if c1 < 0:
                continue
            base = nc[0] * (c1 + nc[1] * c2)
            # The run c0 - 1 .. c0 + 1 may cross a line: both ends (a hint, never a fault).
            prefetch(head, base + max(c0 - 1, 0))
            prefetch(head, base + min(c0 + 1, nc[0] - 1))


@kernel
def prefetch_neighbours(i, P, nbl, nbn, cnt):
    """Prefetch the particle rows and event rows (the counters the winner's is read from)
    of i's neighbour list (see :func:`prefetch`)."""
    for a in range(nbn[i]):
        j = nbl[i, a]
        prefetch(P, j)
        prefetch(cnt, j)


# The indexed 4-ary heap below was the scheduler before the calendar; it is kept for the
# ``run_kernel`` entry point and to rebuild the heap arrays of old checkpoints.
@kernel
def heap_up(heap, hpos, hk, k):
    """Sift up in the 4-ary heap; the keys hk are stored by heap position (contiguous reads).

    Four children per node: half the depth of a binary heap and the children's keys in one
    cache line.
    """
    i = heap[k]
    ti = hk[k]
    while k > 0:
        pk = (k - 1) >> 2
        if hk[pk] <= ti:
            break
        p = heap[pk]
        heap[k] = p
        hk[k] = hk[pk]
        hpos[p] = k
        k = pk
    heap[k] = i
    hk[k] = ti
    hpos[i] = k


@kernel
def heap_down(heap, hpos, hk, k, n):
    i = heap[k]
    ti = hk[k]
    while True:
        c = 4 * k + 1
        if c >= n:
            break
        # Smallest child (the first one on ties).
        cm = c
        tm = hk[c]
        last = min(c + 4, n)
        for cc in range(c + 1, last):
            if hk[cc] < tm:
                tm = hk[cc]
                cm = cc
        if tm >= ti:
            break
        q = heap[cm]
        heap[k] = q
        hk[k] = tm
        hpos[q] = k
        k = cm
    heap[k] = i
    hk[k] = ti
    hpos[i] = k


@kernel
def heap_update(heap, hpos, hk, evt, i, n):
    k = hpos[i]
    hk[k] = evt[i]
    heap_up(heap, hpos, hk, k)
    heap_down(heap, hpos, hk, hpos[i], n)


@kernel
def heap_build(heap, hpos, hk, evt, n):
    for k in range(n):
        heap[k] = k
        hpos[k] = k
        hk[k] = evt[k]
    for k in range((n - 2) // 4, -1, -1):
        heap_down(heap, hpos, hk, k, n)


# ---------------------------------------------------------------------------------------
# Event calendar (the scheduler of the event loop).
#
# A ring of ``nb`` time buckets of width dtb starting at ``base`` (cqf = [base, dtb],
# cqi = [current bucket, nb]); each bucket is a doubly linked list of particles
# (cql[i] = next, previous, bucket), bucket nb is the overflow list (events beyond the
# ring, and infinite times).  Scheduling and unscheduling are O(1); the next event is the
# earliest of the current bucket (a few events: nb is the power of two >= N and the ring
# spans three mean event times), found by a scan.  When the ring is used up, the calendar
# is rebuilt from the event times (base = now, dtb from the present mean event time), so
# it follows a cooling or heating gas.  The idea (buckets for the future, a small sorted
# set for the present) is Smallenburg's, Eur. Phys. J. E 45, 22 (2022); the 4-ary heap
# it replaces costs O(log N) dependent cache misses per update, which dominate for large N.
# ---------------------------------------------------------------------------------------


@kernel
def cal_insert(i, t, cqh, cql, cqf, cqi):
    nb = cqi[1]
    b = nb
    if t < INF:
        x = (t - cqf[0]) / cqf[1]
        if x < nb:
            b = int(x) if x > 0.0 else 0
            if b < cqi[0]:
                b = cqi[0]  # round-off at the current bucket's start
    h = cqh[b]
    cql[i, 0] = h
    cql[i, 1] = -1
    cql[i, 2] = b
    if h >= 0:
        cql[h, 1] = i
    cqh[b] = i


@kernel
def cal_remove(i, cqh, cql):
    b = cql[i, 2]
    if b < 0:
        return
    nx = cql[i, 0]
    pv = cql[i, 1]
    if pv >= 0:
        cql[pv, 0] = nx
    else:
        cqh[b] = nx
    if nx >= 0:
        cql[nx, 1] = pv
    cql[i, 2] = -1


@kernel
def cal_update(i, evt, cqh, cql, cqf, cqi):
    cal_remove(i, cqh, cql)
    cal_insert(i, evt[i], cqh, cql, cqf, cqi)


@kernel
def cal_build(evt, t, cqh, cql, cqf, cqi):
    """(Re)build the calendar from the event times, the ring starting at time t.

    Returns the number of finite event times."""
    n = evt.shape[0]
    nb = cqi[1]
    s = 0.0
    c = 0
    for i in range(n):
        if evt[i] < INF:
            s += evt[i] - t
            c += 1
    span = 3.0 * s / c if c > 0 else 0.0
    if not span > 0.0:
        span = 1.0
    cqf[0] = t
    cqf[1] = span / nb
    cqi[0] = 0
    for b in range(nb + 1):
        cqh[b] = -1
    for i in range(n):
        cal_insert(i, evt[i], cqh, cql, cqf, cqi)
    return c


@kernel
def cal_min(evt, t, cqh, cql, cqf, cqi):
    """The particle with the earliest event (first in list order on ties); t = now."""
    nb = cqi[1]
    while True:
        b = cqi[0]
        if b >= nb:
            if cal_build(evt, t, cqh, cql, cqf, cqi) == 0:
                return cqh[nb]  # only infinite times are left
            b = 0
        j = cqh[b]
        if j >= 0:
            best = j
            tb = evt[j]
            j = cql[j, 0]
            while j >= 0:
                if evt[j] < tb:
                    tb = evt[j]
                    best = j
                j = cql[j, 0]
            return best
        cqi[0] = b + 1


@kernel
def cal_peek(i, q, evt, cqh, cql, cqi):
    """The particle with the earliest event after i's, as the calendar holds them now, other
    than i's partner q (whose event is usually the same collision; -1: none in the current
    or the next bucket).  Read-only: a guess of the next event, made while i's event is
    processed, so that its memory can be fetched in the meantime (right ~80 % of the
    time: the events of i and its partner may come before it)."""
    nb = cqi[1]
    b = cqi[0]
    stop = min(b + 2, nb + 1)
    while b < stop:
        j = cqh[b]
        best = -1
        tb = INF
        while j >= 0:
            if j != i and j != q and evt[j] < tb:
                tb = evt[j]
                best = j
            j = cql[j, 0]
        if best >= 0:
            return best
        b += 1
    return -1


@kernel
def advance(i, t, P, d, g, vd):
    """Move particle i along its (parabolic if g > 0) flight to time t."""
    dt = t - P[i, 6]
    if dt != 0.0:
        for k in range(d):
            P[i, k] += P[i, 3 + k] * dt
        if g != 0.0:
            P[i, vd] -= 0.5 * g * dt * dt
            P[i, 3 + vd] -= g * dt
        P[i, 6] = t


@kernel
def first_up_crossing(h, vz, g):
    """Smallest t >= 0 with h + vz t - g t^2/2 = 0 crossing upward (h > 0 the gap); inf if none."""
    if g == 0.0:
        if vz > 0.0:
            return max(h, 0.0) / vz
        return INF
    if vz <= 0.0:
        return INF
    disc = vz * vz - 2.0 * g * h
    if disc < 0.0:
        return INF
    if h <= 0.0:
        return 0.0
    return 2.0 * h / (vz + np.sqrt(disc))


@kernel
def first_down_crossing(h, vz, g):
    """Smallest t >= 0 at which a point h above a level (h >= 0) reaches it moving down."""
    if g == 0.0:
        if vz < 0.0:
            return max(h, 0.0) / (-vz)
        return INF
    hh = max(h, 0.0)
    disc = vz * vz + 2.0 * g * hh
    sq = np.sqrt(disc)
    if vz < 0.0:
        if h <= 0.0:
            return 0.0
        return 2.0 * hh / (sq - vz)  # no cancellation for vz < 0
    return (vz + sq) / g


@kernel
def sine_floor_time(t0, z, vz, g, amp, omega, rad):
    """First time >= t0 at which the particle (at z, vz at t0) touches the wall A sin(omega t)
    (the unbounded search of :func:`sine_floor_time_bounded`)."""
    return sine_floor_time_bounded(t0, z, vz, g, amp, omega, rad, INF)


@kernel
def sine_floor_time_bounded(t0, z, vz, g, amp, omega, rad, tmax):
    """First time >= t0 at which the particle (at z, vz at t0) touches the wall A sin(omega t),
    or inf once the search passes t0 + tmax.

    Bracketed search: the gap h(t) = z(t) - rad - A sin(omega t) is sampled on steps much
    shorter than the wall period and the free-flight scale, and the first sign change is
    refined by bisection to round-off.  The particle is above the wall's top A while
    h_top(t) = z(t) - rad - A > 0, which bounds the search from below.  ``predict`` passes
    the earliest other event as tmax, so long searches for slow particles moving towards
    the floor stop at the next cell crossing.
    """
    htop = z - rad - amp
    t_start = t0 if htop <= 0.0 else t0 + first_down_crossing(htop, vz, g)
    if t_start == INF:
        return INF
    period = 2.0 * np.pi / omega
    step = period / 64.0
    ta = t0 if t_start <= t0 else t_start
    dta = ta - t0
    ha = z + vz * dta - 0.5 * g * dta * dta - rad - amp * np.sin(omega * ta)
    if ha <= 0.0:
        vrel = vz - g * dta - amp * omega * np.cos(omega * ta)
        if vrel < 0.0:
            return ta
    for _ in range(100000):
        if ta - t0 >= tmax:
            return INF
        tb = ta + step
        dtb = tb - t0
        hb = z + vz * dtb - 0.5 * g * dtb * dtb - rad - amp * np.sin(omega * tb)
        if hb <= 0.0 and ha > 0.0:
            lo = ta
            hi = tb
            for _ in range(200):
                mid = 0.5 * (lo + hi)
                if mid == lo or mid == hi:
                    break
                dtm = mid - t0
                hm = z + vz * dtm - 0.5 * g * dtm * dtm - rad - amp * np.sin(omega * mid)
                if hm > 0.0:
                    lo = mid
                else:
                    hi = mid
            return hi
        ta = tb
        ha = hb
    return INF


@kernel
def _wall_gap(t, t0, z, vz, g, amp, omega, rad, zw, sgn, side):
    """Gap between particle surface and a wall zw + sgn A sin(omega t); side +1: the wall
    is above the particle (lid), -1: below (floor)."""
    dt = t - t0
    zp = z + vz * dt - 0.5 * g * dt * dt
    return side * (zw + sgn * amp * np.sin(omega * t) - zp) - rad


@kernel
def _wall_approach(t, t0, vz, g, amp, omega, sgn, side):
    """Approach speed of the particle towards the wall at t (> 0: approaching)."""
    vp = vz - g * (t - t0)
    return side * (vp - sgn * amp * omega * np.cos(omega * t))


@kernel
def _wall_root(t0, z, vz, g, amp, omega, rad, zw, sgn, side, lo, hi):
    """Bisection to round-off of a bracket with gap(lo) > 0 >= gap(hi)."""
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if mid == lo or mid == hi:
            break
        if _wall_gap(mid, t0, z, vz, g, amp, omega, rad, zw, sgn, side) > 0.0:
            lo = mid
        else:
            hi = mid
    return hi


@kernel
def sine_wall_time(t0, z, vz, g, amp, omega, rad, zw, sgn, side, tmax):
    """First time >= t0 at which the particle touches the wall zw + sgn A sin(omega t)
    (side +1: a lid above, -1: a floor below); inf if none before t0 + tmax.

    Used for sinusoidal lids (and for the floor when the lid is sinusoidal, so that the
    two walls of scene 004 are treated alike).  Sampled on 1/64 of the period from the
    moment the particle can reach the wall's range; a step whose end values are positive
    but closer to zero than the curvature bound (A omega^2 + g) step^2/8 (a possible graze
    inside the step) is resampled on 16 sub-steps; the first sign change is refined by
    bisection.  A particle found inside the wall (a graze missed below the sub-step
    resolution) collides as soon as it approaches it, so it can never cross the wall.
    """
    if side > 0.0:
        h0 = zw - amp - rad - z  # below the lid's lowest position
        t_start = t0 if h0 <= 0.0 else t0 + first_up_crossing(h0, vz, g)
    else:
        h0 = z - rad - zw - amp  # above the floor's highest position
        t_start = t0 if h0 <= 0.0 else t0 + first_down_crossing(h0, vz, g)
    if t_start == INF:
        return INF
    period = 2.0 * np.pi / omega
    step = period / 64.0
    curv = (amp * omega * omega + g) * step * step / 8.0
    ta = t0 if t_start <= t0 else t_start
    ha = _wall_gap(ta, t0, z, vz, g, amp, omega, rad, zw, sgn, side)
    for _ in range(100000):
        if ha <= 0.0 and _wall_approach(ta, t0, vz, g, amp, omega, sgn, side) > 0.0:
            return ta
        if ta - t0 >= tmax:
            return INF
        tb = ta + step
        hb = _wall_gap(tb, t0, z, vz, g, amp, omega, rad, zw, sgn, side)
        if hb <= 0.0 and ha > 0.0:
            return _wall_root(t0, z, vz, g, amp, omega, rad, zw, sgn, side, ta, tb)
        if ha > 0.0 and hb > 0.0 and min(ha, hb) <= curv:
            sa = ta
            for k in range(1, 17):
                sb = ta + step * k / 16.0
                if _wall_gap(sb, t0, z, vz, g, amp, omega, rad, zw, sgn, side) <= 0.0:
                    return _wall_root(t0, z, vz, g, amp, omega, rad, zw, sgn, side, sa, sb)
                sa = sb
        ta = tb
        ha = hb
    return INF


@kernel
def _nbr(c, off, n, periodic, length):
    """Neighbour cell index along one axis and the periodic image shift (-1: none)."""
    c += off
    if c < 0:
        if periodic == 0:
            return -1, 0.0
        return c + n, -length
    if c >= n:
        if periodic == 0:
            return -1, 0.0
        return c - n, length
    return c, 0.0


@kernel
def predict(i, t, P, cnt, evt, evtype, evp, evpc, ct, cp, cpc, cellc, head, nxt,
            L, w, nc, per, fp, ip, only_dim, only_off):
    """Schedule the earliest event of particle i (which is at time t)."""
    d = ip[IP_D]
    vd = d - 1
    g = fp[FP_G]
    best = INF
    btype = EV_NONE
    bp = -1
    bpc = 0
    rad = 0.5 * P[i, 7]
    # Cell crossings.
    for k in range(d):
        c = cellc[i, k]
        lo = c * w[k]
        hi = (c + 1) * w[k]
        if per[k] == 0:
            if c == 0:
                lo = -INF
            if c == nc[k] - 1:
                hi = INF
        gk = g if k == vd else 0.0
        tc = INF
        dirn = 0
        if hi < INF:
            tu = first_up_crossing(hi - P[i, k], P[i, 3 + k], gk)
            if tu < tc:
                tc = tu
                dirn = 1
        if lo > -INF:
            tdn = first_down_crossing(P[i, k] - lo, P[i, 3 + k], gk)
            if tdn < tc:
                tc = tdn
                dirn = 0
        if tc < best:
            best = tc
            btype = EV_CELL
            bp = 2 * k + dirn
    # Lateral hard walls.
    for k in range(vd):
        if per[k] == 0:
            if P[i, 3 + k] < 0.0:
                tw = max(P[i, k] - rad, 0.0) / (-P[i, 3 + k])
                if tw < best:
                    best = tw
                    btype = EV_SIDE
                    bp = 2 * k
            elif P[i, 3 + k] > 0.0:
                tw = max(L[k] - rad - P[i, k], 0.0) / P[i, 3 + k]
                if tw < best:
                    best = tw
                    btype = EV_SIDE
                    bp = 2 * k + 1
    if per[vd] == 0:
        fl = ip[IP_FLOOR]
        if fl == FLOOR_SINE and ip[IP_LID] >= LID_SINE:
            tw = sine_wall_time(t, P[i, vd], P[i, 3 + vd], g, fp[FP_AMP], fp[FP_OMEGA], rad,
                                0.0, 1.0, -1.0, best) - t
            if tw < best:
                best = tw
                btype = EV_FLOOR
        elif fl == FLOOR_SINE:
            tw = sine_floor_time_bounded(t, P[i, vd], P[i, 3 + vd], g, fp[FP_AMP],
                                         fp[FP_OMEGA], rad, best) - t
            if tw < best:
                best = tw
                btype = EV_FLOOR
        elif fl != FLOOR_NONE:
            tw = first_down_crossing(P[i, vd] - rad, P[i, 3 + vd], g)
            if tw < best:
                best = tw
                btype = EV_FLOOR
        lk = ip[IP_LID]
        if lk >= LID_SINE:
            sgn = 1.0 if lk == LID_SINE else -1.0
            tw = sine_wall_time(t, P[i, vd], P[i, 3 + vd], g, fp[FP_AMP], fp[FP_OMEGA], rad,
                                fp[FP_LID], sgn, 1.0, best) - t
            if tw < best:
                best = tw
                btype = EV_LID
        elif lk != 0:
            tw = first_up_crossing(fp[FP_LID] - rad - P[i, vd], P[i, 3 + vd], g)
            if tw < best:
                best = tw
                btype = EV_LID
    if ip[IP_WALL] != 0:
        # Zero-thickness wall x = xw for z >= hw (2D, free flight).
        xw = fp[FP_WALLX]
        hw = fp[FP_WALLH]
        x = P[i, 0]
        z = P[i, 1]
        vx = P[i, 3]
        vz = P[i, 4]
        side = 1.0 if x < xw else -1.0
        gap = side * (xw - x) - rad  # distance of the surface to the wall plane
        vn = side * vx  # velocity towards the wall plane
        if vn > 0.0:
            if gap >= 0.0:
                tw = gap / vn
                if z + vz * tw >= hw and tw < best:
                    best = tw
                    btype = EV_WFACE
            elif z >= hw and gap > -rad and 0.0 < best:
                best = 0.0
                btype = EV_WFACE
        dx = x - xw
        dz = z - hw
        b = dx * vx + dz * vz
        if b < 0.0:
            cc = dx * dx + dz * dz - rad * rad
            if cc <= 0.0:
                tw = 0.0
            else:
                vv = vx * vx + vz * vz
                disc = b * b - vv * cc
                tw = cc / (-b + np.sqrt(disc)) if disc >= 0.0 else INF
            if tw < best and z + vz * tw < hw:
                best = tw
                btype = EV_WTIP
    # Pair collisions.  A full scan covers the 3^d neighbouring cells.  After a cell
    # crossing (only_dim >= 0) the stored best pair prediction is still exact if its
    # partner is unchanged (particles that changed since hold their own, earlier events),
    # so only the new layer of cells (offset only_off along only_dim) is scanned.
    restrict = False
    if only_dim >= 0:
        q = cp[i]
        if q < 0 or cnt[q] == cpc[i]:
            restrict = True
    if restrict:
        pbest = ct[i] - t
        pp = cp[i]
        ppc = cpc[i]
    else:
        pbest = INF
        pp = -1
        ppc = 0
    found = False
    lo0, hi0, lo1, hi1 = -1, 2, -1, 2
    lo2, hi2 = (-1, 2) if d == 3 else (0, 1)
    if restrict:
        if only_dim == 0:
            lo0, hi0 = only_off, only_off + 1
        elif only_dim == 1:
            lo1, hi1 = only_off, only_off + 1
        else:
            lo2, hi2 = only_off, only_off + 1
    ri0 = P[i, 0]
    ri1 = P[i, 1]
    ri2 = P[i, 2] if d == 3 else 0.0
    vi0 = P[i, 3]
    vi1 = P[i, 4]
    vi2 = P[i, 5] if d == 3 else 0.0
    si = P[i, 7]
    for o2 in range(lo2, hi2):
        if d == 3:
            c2, s2 = _nbr(cellc[i, 2], o2, nc[2], per[2], L[2])
            if c2 < 0:
                continue
        else:
            c2 = 0
            s2 = 0.0
        for o1 in range(lo1, hi1):
            c1, s1 = _nbr(cellc[i, 1], o1, nc[1], per[1], L[1])
            if c1 < 0:
                continue
            base = nc[0] * (c1 + nc[1] * c2)
            for o0 in range(lo0, hi0):
                c0, s0 = _nbr(cellc[i, 0], o0, nc[0], per[0], L[0])
                if c0 < 0:
                    continue
                j = head[c0 + base]
                while j >= 0:
                    if j != i:
                        dtj = t - P[j, 6]
                        # Relative motion is free even under gravity; j at time t:
                        dx0 = ri0 - (P[j, 0] + P[j, 3] * dtj + s0)
                        dv0 = vi0 - P[j, 3]
                        dx1 = ri1 - (P[j, 1] + P[j, 4] * dtj + s1)
                        dv1 = vi1 - P[j, 4]
                        if d == 3:
                            dx2 = ri2 - (P[j, 2] + P[j, 5] * dtj + s2)
                            dv2 = vi2 - P[j, 5]
                        else:
                            dx2 = 0.0
                            dv2 = 0.0
                        if g != 0.0:
                            # z_j - g dt^2/2 and v_zj - g dt (i is already at t).
                            if vd == 1:
                                dx1 += 0.5 * g * dtj * dtj
                                dv1 += g * dtj
                            else:
                                dx2 += 0.5 * g * dtj * dtj
                                dv2 += g * dtj
                        b = dx0 * dv0 + dx1 * dv1 + dx2 * dv2
                        sij = 0.5 * (si + P[j, 7])
                        cc = dx0 * dx0 + dx1 * dx1 + dx2 * dx2 - sij * sij
                        # Receding, or t_ij >= cc / (-2 b) is later than the best so far:
                        # rejected before the square root.
                        if b < 0.0 and cc <= -2.0 * b * pbest:
                            if cc <= 0.0:
                                tij = 0.0  # overlapping by round-off and approaching
                            else:
                                vv = dv0 * dv0 + dv1 * dv1 + dv2 * dv2
                                disc = b * b - vv * cc
                                if disc < 0.0:
                                    tij = INF
                                else:
                                    tij = cc / (-b + np.sqrt(disc))
                            if tij < pbest:
                                pbest = tij
                                pp = j
                                found = True
                    j = nxt[j]
    if found:
        # The partner's counter is read once, for the winner: reading it at every
        # improvement cost a load from another array (the packed event rows) each time
        # (attempts.md, row 21).
        ppc = cnt[pp]
    ct[i] = t + pbest
    cp[i] = pp
    cpc[i] = ppc
    if pbest < best:
        best = pbest
        btype = EV_PAIR
        bp = pp
        bpc = ppc
    evt[i] = t + best
    evtype[i] = btype
    evp[i] = bp
    evpc[i] = bpc


@kernel
def cell_insert(i, lin, head, nxt, prv, cell):
    cell[i] = lin
    prv[i] = -1
    h = head[lin]
    nxt[i] = h
    if h >= 0:
        prv[h] = i
    head[lin] = i


@kernel
def cell_remove(i, head, nxt, prv, cell):
    p = prv[i]
    q = nxt[i]
    if p >= 0:
        nxt[p] = q
    else:
        head[cell[i]] = q
    if q >= 0:
        prv[q] = p


@kernel
def build_cells(r, cellc, cell, head, nxt, prv, w, nc):
    n, d = r.shape
    for c in range(head.shape[0]):
        head[c] = -1
    for i in range(n):
        lin = 0
        stride = 1
        for k in range(d):
            c = int(np.floor(r[i, k] / w[k]))
            c = min(max(c, 0), nc[k] - 1)
            cellc[i, k] = c
            lin += c * stride
            stride *= nc[k]
        cell_insert(i, lin, head, nxt, prv, cell)


@kernel
def kinetic_energy(v, m):
    e = 0.0
    for i in range(v.shape[0]):
        s = 0.0
        for k in range(v.shape[1]):
            s += v[i, k] * v[i, k]
        e += 0.5 * m[i] * s
    return e


# ---------------------------------------------------------------------------------------
# Neighbour lists with a shell (periodic boxes without gravity or walls).
#
# Each particle i has a centre c_i (its position when its list was last built) and stays
# within delta/2 of it: leaving that sphere is an event (EV_SHELL) that rebuilds its list.
# Lists are symmetric and hold every j with |c_i - c_j| < sigma_ij + delta (minimum image),
# so a pair that can touch before either particle leaves its shell is listed.  Rebuilds do
# not change trajectories: no collision counter changes and stored predictions stay valid.
# Cells hold particles by centre (width >= sigma_max + delta) and are only used to build
# lists.  Positions are folded into the box at rebuilds only (|r - c| <= delta/2 between).
# ---------------------------------------------------------------------------------------


@kernel
def _fold(dx, h, lk):
    """dx taken to the minimum image when it is beyond the half side h = lk / 2."""
    if dx > h:
        return dx - lk
    if dx < -h:
        return dx + lk
    return dx


@kernel
def nb_unlink(i, j, nbl, nbn):
    """Remove j from the list of i (swap with the last entry)."""
    n_i = nbn[i]
    for a in range(n_i):
        if nbl[i, a] == j:
            nbl[i, a] = nbl[i, n_i - 1]
            nbn[i] = n_i - 1
            return


@kernel
def _wrap(c, n):
    """Cell index c (off by at most one cell) folded into 0 .. n - 1 (periodic axis)."""
    if c < 0:
        return c + n
    if c >= n:
        return c - n
    return c


@kernel
def nb_prefetch_cells(i, ctr, cellc, head, nc, d):
    """Prefetch the centre row of the first particle of each of the 3^d cells around i.

    The cheap form of :func:`prefetch_cells` for the periodic list cells: no image shifts,
    no open walls."""
    lo2, hi2 = (-1, 2) if d == 3 else (0, 1)
    for o2 in range(lo2, hi2):
        c2 = _wrap(cellc[i, 2] + o2, nc[2]) if d == 3 else 0
        for o1 in range(-1, 2):
            base = nc[0] * (_wrap(cellc[i, 1] + o1, nc[1]) + nc[1] * c2)
            for o0 in range(-1, 2):
                j = head[base + _wrap(cellc[i, 0] + o0, nc[0])]
                if j >= 0:
                    prefetch(ctr, j)


@kernel
def nb_scan(i, ctr, P, nbl, nbn, cellc, head, L, nc, d, shell, only_greater, fp, acc):
    """Link i with every j (j > i if only_greater) whose centre is within sigma_ij + delta."""
    lo2, hi2 = (-1, 2) if d == 3 else (0, 1)
    c0i = ctr[i, 0]
    c1i = ctr[i, 1]
    c2i = ctr[i, 2] if d == 3 else 0.0
    # Cutoff sigma_i/2 + sigma_max/2 + delta (a superset for mixtures), with a relative
    # margin against round-off in the escape times.
    rc = (0.5 * (P[i, 7] + fp[FP_SMAX]) + shell) * (1.0 + 1e-9)
    rc2 = rc * rc
    cap = nbl.shape[1]
    # Box sides and half sides held in locals: the loop stores into the lists, after
    # which every load from an array would otherwise be repeated.  A centre in an
    # interior cell sees its 3^d cells without wrapping (``edge`` false: no image test).
    lx = L[0]
    ly = L[1]
    lz = L[2] if d == 3 else INF
    hx = 0.5 * lx
    hy = 0.5 * ly
    hz = 0.5 * lz
    ci0 = cellc[i, 0]
    ci1 = cellc[i, 1]
    ci2 = cellc[i, 2] if d == 3 else 1
    n0 = nc[0]
    n1 = nc[1]
    n2 = nc[2] if d == 3 else 3
    edge = (ci0 == 0 or ci0 == n0 - 1 or ci1 == 0 or ci1 == n1 - 1 or ci2 == 0
            or ci2 == n2 - 1)
    ni = nbn[i]
    for o2 in range(lo2, hi2):
        c2 = _wrap(ci2 + o2, n2) if d == 3 else 0
        for o1 in range(-1, 2):
            base = n0 * (_wrap(ci1 + o1, n1) + n1 * c2)
            for o0 in range(-1, 2):
                j = head[base + _wrap(ci0 + o0, n0)]
                while j >= 0:
                    # ctr[j, 3] mirrors nxt[j]: one row per candidate.
                    jn = int(ctr[j, 3])
                    if j != i and (j > i or not only_greater):
                        dx = c0i - ctr[j, 0]
                        dy = c1i - ctr[j, 1]
                        dz = c2i - ctr[j, 2]
                        if edge:  # loop-invariant: two instructions when false
                            dx = _fold(dx, hx, lx)
                            dy = _fold(dy, hy, ly)
                            dz = _fold(dz, hz, lz)
                        if dx * dx + dy * dy + dz * dz < rc2:
                            nj = nbn[j]
                            if ni >= cap or nj >= cap:
                                acc[AC_NBOVER] = 1.0  # lists are rebuilt larger
                            else:
                                nbl[i, ni] = j
                                ni += 1
                                nbl[j, nj] = i
                                nbn[j] = nj + 1
                    j = jn
    nbn[i] = ni


@kernel
def nb_build_all(P, ctr, nbl, nbn, cellc, head, nxt, L, nc, fp, ip, acc):
    """All lists from the current centres (cells must hold the particles by centre)."""
    n = P.shape[0]
    d = ip[IP_D]
    for i in range(n):
        nbn[i] = 0
    for i in range(n):
        ctr[i, 3] = nxt[i]
    for i in range(n):
        nb_scan(i, ctr, P, nbl, nbn, cellc, head, L, nc, d, fp[FP_SHELL], True, fp, acc)


@kernel
def nb_rebuild(i, P, img, ctr, nbl, nbn, cellc, cell, head, nxt, prv, L, w, nc, per, fp, ip,
               acc):
    """New centre (the folded position, particle i already at the event time) and list."""
    d = ip[IP_D]
    for a in range(nbn[i]):
        prefetch(nbl, nbl[i, a])
    for a in range(nbn[i]):
        nb_unlink(nbl[i, a], i, nbl, nbn)
    nbn[i] = 0
    lin = 0
    stride = 1
    for k in range(d):
        x = P[i, k]
        if x >= L[k]:
            x -= L[k]
            img[i, k] += 1.0
        elif x < 0.0:
            x += L[k]
            img[i, k] -= 1.0
        P[i, k] = x
        ctr[i, k] = x
        c = int(np.floor(x / w[k]))
        c = min(max(c, 0), nc[k] - 1)
        cellc[i, k] = c
        lin += c * stride
        stride *= nc[k]
    if lin != cell[i]:
        p = prv[i]
        cell_remove(i, head, nxt, prv, cell)
        if p >= 0:
            ctr[p, 3] = nxt[p]
        cell_insert(i, lin, head, nxt, prv, cell)
        ctr[i, 3] = nxt[i]
    # The rows of the cells' first particles (by centre) load in parallel before the walk.
    nb_prefetch_cells(i, ctr, cellc, head, nc, d)
    nb_scan(i, ctr, P, nbl, nbn, cellc, head, L, nc, d, fp[FP_SHELL], False, fp, acc)


@kernel
def predict_nb(i, t, P, cnt, evt, evtype, evp, evpc, ct, cp, cpc, ctr, nbl, nbn, L, w, fp, ip):
    """Earliest event of particle i (at time t) in neighbour-list mode: shell escape or pair.

    One code for d = 2 and 3: the unused z columns of ``P`` and ``ctr`` are zero in 2D, so
    the pair loop carries no branch on d.  Periodic images are only taken for a particle
    whose list centre lies in a boundary cell (as in Smallenburg's code): the centres of an
    interior particle's neighbours are in the adjacent cells without wrapping, and positions
    stay within delta/2 of the centres, so raw differences are the minimum images.
    """
    d = ip[IP_D]
    ri0 = P[i, 0]
    ri1 = P[i, 1]
    ri2 = P[i, 2]
    vi0 = P[i, 3]
    vi1 = P[i, 4]
    vi2 = P[i, 5]
    c0 = ctr[i, 0]
    c1 = ctr[i, 1]
    c2 = ctr[i, 2]
    lx = L[0]
    ly = L[1]
    lz = L[2] if d == 3 else INF
    # Half box sides for the image test, which only a centre in a boundary cell needs.
    hx = 0.5 * lx
    hy = 0.5 * ly
    hz = 0.5 * lz
    edge = (c0 < w[0] or c0 >= lx - w[0] or c1 < w[1] or c1 >= ly - w[1]
            or (d == 3 and (c2 < w[2] or c2 >= lz - w[2])))
    # Shell escape: |r - c + v t| = delta/2, first root (the particle is inside).
    e0 = ri0 - c0
    e1 = ri1 - c1
    e2 = ri2 - c2
    rr = 0.5 * fp[FP_SHELL]
    vv = vi0 * vi0 + vi1 * vi1 + vi2 * vi2
    best = INF
    if vv > 0.0:
        bb = e0 * vi0 + e1 * vi1 + e2 * vi2
        cc = e0 * e0 + e1 * e1 + e2 * e2 - rr * rr
        if cc >= 0.0:
            # On or outside the sphere by round-off: rebuild now unless it is moving in
            # and will cross the sphere (then at the far root).
            best = 0.0
            if bb <= 0.0 and bb * bb >= vv * cc:
                best = (-bb + np.sqrt(bb * bb - vv * cc)) / vv
        else:
            sq = np.sqrt(bb * bb - vv * cc)
            best = -cc / (bb + sq) if bb > 0.0 else (sq - bb) / vv
    btype = EV_SHELL
    bp = -1
    bpc = 0
    pbest = INF
    pp = -1
    si = P[i, 7]
    for a in range(nbn[i]):
        j = nbl[i, a]
        dtj = t - P[j, 6]
        dx0 = ri0 - (P[j, 0] + P[j, 3] * dtj)
        dx1 = ri1 - (P[j, 1] + P[j, 4] * dtj)
        dx2 = ri2 - (P[j, 2] + P[j, 5] * dtj)
        if edge:  # loop-invariant: two instructions when false
            dx0 = _fold(dx0, hx, lx)
            dx1 = _fold(dx1, hy, ly)
            dx2 = _fold(dx2, hz, lz)
        dv0 = vi0 - P[j, 3]
        dv1 = vi1 - P[j, 4]
        dv2 = vi2 - P[j, 5]
        # The pair-time formula is written out here and in the cell path on purpose: a shared
        # njit(inline="always") helper measured 0.21 vs 0.31 M coll/s (3D, N = 32k, phi 0.3).
        b = dx0 * dv0 + dx1 * dv1 + dx2 * dv2
        if b < 0.0:
            sij = 0.5 * (si + P[j, 7])
            cc = dx0 * dx0 + dx1 * dx1 + dx2 * dx2 - sij * sij
            # Cheap reject before the square root: t_ij >= cc / (-2 b), so a pair that
            # cannot beat the best so far is dropped (Smallenburg 2022).
            if cc > -2.0 * b * pbest:
                continue
            if cc <= 0.0:
                tij = 0.0  # overlapping by round-off and approaching
            else:
                vvp = dv0 * dv0 + dv1 * dv1 + dv2 * dv2
                disc = b * b - vvp * cc
                if disc < 0.0:
                    continue
                tij = cc / (-b + np.sqrt(disc))
            if tij < pbest:
                pbest = tij
                pp = j
    ppc = cnt[pp] if pp >= 0 else 0
    # ct, cp, cpc (the best pair kept for the cell path's partial rescans) are not used in
    # this mode: not writing them saves three cache misses per prediction.
    if pbest < best:
        best = pbest
        btype = EV_PAIR
        bp = pp
        bpc = ppc
    evt[i] = t + best
    evtype[i] = btype
    evp[i] = bp
    evpc[i] = bpc


@kernel
def init_events(P, cnt, evt, evtype, evp, evpc, ct, cp, cpc, cellc, head, nxt,
                heap, hpos, hk, L, w, nc, per, fp, ip, acc, ctr, nbl, nbn):
    """Bring every particle to the current time and schedule all events (start or restart).

    In neighbour-list mode the centres ``ctr`` and the cells (by centre) must be set; the
    lists are built here.
    """
    n = P.shape[0]
    t = acc[AC_T]
    for i in range(n):
        advance(i, t, P, ip[IP_D], fp[FP_G], ip[IP_D] - 1)
    if ip[IP_NBL] != 0:
        nb_build_all(P, ctr, nbl, nbn, cellc, head, nxt, L, nc, fp, ip, acc)
        for i in range(n):
            predict_nb(i, t, P, cnt, evt, evtype, evp, evpc, ct, cp, cpc, ctr, nbl, nbn, L,
                       w, fp, ip)
    else:
        for i in range(n):
            predict(i, t, P, cnt, evt, evtype, evp, evpc, ct, cp, cpc, cellc, head,
                    nxt, L, w, nc, per, fp, ip, -1, 0)
    heap_build(heap, hpos, hk, evt, n)


@njit(cache=True)
def run_kernel(P, img, m, sp, alpha, cnt, tlast, evt, evtype, evp, evpc,
               ct, cp, cpc, heap, hpos, hk, cellc, cell, head, nxt, prv, L, w, nc, per, fp, ip,
               acc,
               hist_coll, hist_diss, stop_pair, t_stop, ctr, nbl, nbn):
    """:func:`run_events` with a calendar built here from ``evt`` and the heap rebuilt at
    the end (for callers that keep only the heap; :func:`sim.state.run_chunk` keeps the
    calendar in the state instead)."""
    n = P.shape[0]
    nb = calendar_size_nb(n)
    cqh = np.empty(nb + 1, np.int64)
    cql = np.empty((n, 3), np.int64)
    cqf = np.zeros(2)
    cqi = np.zeros(2, np.int64)
    cqi[1] = nb
    cal_build(evt, acc[AC_T], cqh, cql, cqf, cqi)
    status = run_events(P, img, m, sp, alpha, cnt, tlast, evt, evtype, evp, evpc, ct, cp, cpc,
                        cellc, cell, head, nxt, prv, L, w, nc, per, fp, ip, acc, hist_coll,
                        hist_diss, stop_pair, t_stop, ctr, nbl, nbn, cqh, cql, cqf, cqi)
    heap_build(heap, hpos, hk, evt, n)
    return status


@kernel
def collision_flux(i, j, P, m, nx0, nx1, nx2, dist, imp, ci, cj, d, flux, acc, ndof):
    """Add one pair collision's collisional transfer to W = acc[AC_W:], Q = acc[AC_Q:].

    Called after the velocity update with the unit normal n = r_ij/|r_ij| (minimum image),
    the impulse magnitude ``imp`` (dp_i = -imp n) and the velocity changes ci = imp/m_i,
    cj = imp/m_j along n.  W[a, b] += r_ij[a] dp_i[b] (the time integral of V times the
    collisional stress); Q[a] += r_ij[a] (dE_i - dE_j)/2 (the collisional energy flux with
    the pair's midpoint as the place where dE_i + dE_j is dissipated).  With FLUX_HCS both
    are divided by the temperature scale at the collision (sqrt(T) for W, T for Q), so
    that sums over a cooling gas are sums of the scaled fluxes.
    """
    vin = P[i, 3] * nx0 + P[i, 4] * nx1  # normal velocities after the collision
    vjn = P[j, 3] * nx0 + P[j, 4] * nx1
    if d == 3:
        vin += P[i, 5] * nx2
        vjn += P[j, 5] * nx2
    # tangential parts are unchanged: dE = m/2 ((v_n')^2 - v_n^2) with v_n = v_n' +- c
    dei = -0.5 * m[i] * ci * (2.0 * vin + ci)
    dej = 0.5 * m[j] * cj * (2.0 * vjn - cj)
    ww = -imp * dist
    wq = 0.5 * (dei - dej) * dist
    if flux == FLUX_HCS:
        tk = 2.0 * acc[AC_EKIN] / ndof
        ww /= np.sqrt(tk)
        wq /= tk
    acc[AC_W] += ww * nx0 * nx0
    acc[AC_W + 1] += ww * nx0 * nx1
    acc[AC_W + 3] += ww * nx1 * nx0
    acc[AC_W + 4] += ww * nx1 * nx1
    acc[AC_Q] += wq * nx0
    acc[AC_Q + 1] += wq * nx1
    if d == 3:
        acc[AC_W + 2] += ww * nx0 * nx2
        acc[AC_W + 5] += ww * nx1 * nx2
        acc[AC_W + 6] += ww * nx2 * nx0
        acc[AC_W + 7] += ww * nx2 * nx1
        acc[AC_W + 8] += ww * nx2 * nx2
        acc[AC_Q + 2] += wq * nx2


@kernel
def calendar_size_nb(n):
    nb = 16
    while nb < n:
        nb *= 2
    return nb


@kernel
def run_events(P, img, m, sp, alpha, cnt, tlast, evt, evtype, evp, evpc, ct, cp, cpc,
               cellc, cell, head, nxt, prv, L, w, nc, per, fp, ip, acc, hist_coll, hist_diss,
               stop_pair, t_stop, ctr, nbl, nbn, cqh, cql, cqf, cqi):
    """Process events until ``acc[AC_NPAIR] >= stop_pair`` or the next event is after t_stop.

    ``P`` packs each particle in one row (x, y, z | vx, vy, vz | own time | diameter;
    unused z columns in 2D) so that a neighbour costs one cache line; the per-particle
    event fields may be strided column views of packed rows (:func:`sim.state.run_chunk`).
    The next event comes from the calendar ``cqh, cql, cqf, cqi`` (:func:`cal_min`).
    Returns a status code (STATUS_OK, STATUS_COLLAPSE or STATUS_NBOVER).
    """
    n = P.shape[0]
    d = ip[IP_D]
    vd = d - 1
    g = fp[FP_G]
    nu0c = fp[FP_NU0C]
    window = ip[IP_WINDOW]
    nhist = ip[IP_NHIST]
    histdz = fp[FP_HISTDZ]
    tc_on = ip[IP_TC] != 0
    tcm = fp[FP_TC]
    # Degrees of freedom for the HCS scaled time; momentum is conserved there (zero total).
    ndof = d * n
    use_nb = ip[IP_NBL] != 0
    flux = ip[IP_FLUX]
    lookahead = use_nb and n >= LOOKAHEAD_MIN_N
    nexti = -1
    while acc[AC_NPAIR] < stop_pair:
        i = nexti if nexti >= 0 else cal_min(evt, acc[AC_T], cqh, cql, cqf, cqi)
        nexti = -1
        tev = evt[i]
        if tev > t_stop or tev == INF:
            break
        # List path at large N (the state beyond the L3 cache): the event after this one is
        # guessed now (right ~80 % of the time) and its rows fetched while this one is
        # processed; at its end, its neighbours' rows.
        la = -1
        if lookahead:
            la = cal_peek(i, evp[i] if evtype[i] == EV_PAIR else -1, evt, cqh, cql, cqi)
            if la >= 0:
                prefetch(P, la)
                prefetch(cnt, la)
                prefetch(evt, la)
                prefetch(cql, la)
                prefetch(nbl, la)
                prefetch(nbn, la)
        tnow = acc[AC_T]
        if nu0c != 0.0:
            tkin = 2.0 * acc[AC_EKIN] / ndof
            acc[AC_S] += nu0c * np.sqrt(max(tkin, 0.0)) * (tev - tnow)
        acc[AC_T] = tev
        acc[AC_NEV] += 1.0
        et = evtype[i]
        if et == EV_PAIR:
            j = evp[i]
            if cnt[j] != evpc[i]:
                if use_nb:
                    prefetch_neighbours(i, P, nbl, nbn, cnt)
                else:
                    prefetch_cells(i, P, cellc, head, nxt, L, nc, per, d)
                advance(i, tev, P, d, g, vd)
                if use_nb:
                    predict_nb(i, tev, P, cnt, evt, evtype, evp, evpc, ct, cp, cpc, ctr, nbl,
                               nbn, L, w, fp, ip)
                else:
                    predict(i, tev, P, cnt, evt, evtype, evp, evpc, ct, cp, cpc, cellc,
                            head, nxt, L, w, nc, per, fp, ip, -1, 0)
                cal_update(i, evt, cqh, cql, cqf, cqi)
                acc[AC_NEV] -= 1.0  # stale events are not events
                acc[AC_NSTALE] += 1.0
                continue
            if use_nb:
                prefetch_neighbours(i, P, nbl, nbn, cnt)
                prefetch_neighbours(j, P, nbl, nbn, cnt)
            else:
                prefetch_heads(i, cellc, head, L, nc, per, d)
                prefetch_heads(j, cellc, head, L, nc, per, d)
                prefetch_cells(i, P, cellc, head, nxt, L, nc, per, d)
                prefetch_cells(j, P, cellc, head, nxt, L, nc, per, d)
            advance(i, tev, P, d, g, vd)
            advance(j, tev, P, d, g, vd)
            # The impulse along r_ij = r_i - r_j (minimum image) is written with r_ij
            # itself and bij = g . r_ij, dp_i = -(1 + a) mu (bij / r^2) r_ij: no unit normal, whose
            # rounded length (r / sqrt(r^2) squared is 1 + 1e-16 on average) made elastic
            # runs gain energy linearly, 8e-13 of E per 1e7 collisions (conservation.md).
            dr2 = 0.0
            dx0 = 0.0
            dx1 = 0.0
            dx2 = 0.0
            for k in range(d):
                dx = P[i, k] - P[j, k]
                if per[k] != 0:
                    dx -= L[k] * np.rint(dx / L[k])
                if k == 0:
                    dx0 = dx
                elif k == 1:
                    dx1 = dx
                else:
                    dx2 = dx
                dr2 += dx * dx
            bij = (P[i, 3] - P[j, 3]) * dx0 + (P[i, 4] - P[j, 4]) * dx1
            if d == 3:
                bij += (P[i, 5] - P[j, 5]) * dx2
            a = alpha[sp[i], sp[j]]
            if tc_on and (tev - tlast[i] < tcm or tev - tlast[j] < tcm):
                a = 1.0
                acc[AC_NELASTIC_TC] += 1.0
            mi = m[i]
            mj = m[j]
            mu = mi * mj / (mi + mj)
            if bij < 0.0:
                sij = bij / dr2
                kr = (1.0 + a) * mu * sij  # dp_i = -kr r_ij
                ci = kr / mi
                cj = kr / mj
                P[i, 3] -= ci * dx0
                P[i, 4] -= ci * dx1
                P[j, 3] += cj * dx0
                P[j, 4] += cj * dx1
                if d == 3:
                    P[i, 5] -= ci * dx2
                    P[j, 5] += cj * dx2
                if flux != 0:
                    dist = np.sqrt(dr2)
                    collision_flux(i, j, P, m, dx0 / dist, dx1 / dist, dx2 / dist, dist,
                                   kr * dist, ci * dist, cj * dist, d, flux, acc, ndof)
                de = 0.5 * mu * (1.0 - a * a) * bij * sij  # mu (1 - a^2) g_n^2 / 2
                acc[AC_EDISS] += de
                acc[AC_EKIN] -= de
                if nhist > 0:
                    zc = 0.5 * (P[i, vd] + P[j, vd])
                    b = int(zc / histdz)
                    if 0 <= b < nhist:
                        hist_coll[b] += 1.0
                        hist_diss[b] += de
            cnt[i] += 1
            cnt[j] += 1
            if tc_on:
                tlast[i] = tev
                tlast[j] = tev
            acc[AC_NPAIR] += 1.0
            if use_nb:
                predict_nb(i, tev, P, cnt, evt, evtype, evp, evpc, ct, cp, cpc, ctr, nbl,
                           nbn, L, w, fp, ip)
                cal_update(i, evt, cqh, cql, cqf, cqi)
                predict_nb(j, tev, P, cnt, evt, evtype, evp, evpc, ct, cp, cpc, ctr, nbl,
                           nbn, L, w, fp, ip)
                cal_update(j, evt, cqh, cql, cqf, cqi)
            else:
                predict(i, tev, P, cnt, evt, evtype, evp, evpc, ct, cp, cpc, cellc,
                        head, nxt, L, w, nc, per, fp, ip, -1, 0)
                cal_update(i, evt, cqh, cql, cqf, cqi)
                predict(j, tev, P, cnt, evt, evtype, evp, evpc, ct, cp, cpc, cellc,
                        head, nxt, L, w, nc, per, fp, ip, -1, 0)
                cal_update(j, evt, cqh, cql, cqf, cqi)
        elif et == EV_SHELL:
            advance(i, tev, P, d, g, vd)
            nb_rebuild(i, P, img, ctr, nbl, nbn, cellc, cell, head, nxt, prv, L, w, nc, per, fp,
                       ip, acc)
            acc[AC_NCELL] += 1.0
            predict_nb(i, tev, P, cnt, evt, evtype, evp, evpc, ct, cp, cpc, ctr, nbl, nbn, L,
                       w, fp, ip)
            cal_update(i, evt, cqh, cql, cqf, cqi)
            if acc[AC_NBOVER] != 0.0:
                # A list is full: the driver enlarges all lists, rebuilds them from the
                # centres and reschedules every particle (deterministic, same in a resume).
                return STATUS_NBOVER
        elif et == EV_CELL:
            advance(i, tev, P, d, g, vd)
            k = evp[i] >> 1
            up = evp[i] & 1
            c = cellc[i, k]
            if up == 1:
                c += 1
                if c >= nc[k]:
                    c = 0
                    P[i, k] -= L[k]
                    img[i, k] += 1.0
            else:
                c -= 1
                if c < 0:
                    c = nc[k] - 1
                    P[i, k] += L[k]
                    img[i, k] -= 1.0
            cellc[i, k] = c
            lin = 0
            stride = 1
            for kk in range(d):
                lin += cellc[i, kk] * stride
                stride *= nc[kk]
            cell_remove(i, head, nxt, prv, cell)
            cell_insert(i, lin, head, nxt, prv, cell)
            acc[AC_NCELL] += 1.0
            predict(i, tev, P, cnt, evt, evtype, evp, evpc, ct, cp, cpc, cellc,
                    head, nxt, L, w, nc, per, fp, ip, k, 1 if up == 1 else -1)
            cal_update(i, evt, cqh, cql, cqf, cqi)
        elif et == EV_NONE:
            break
        else:
            advance(i, tev, P, d, g, vd)
            e0 = 0.0
            for k in range(d):
                e0 += P[i, 3 + k] * P[i, 3 + k]
            if et == EV_FLOOR:
                fl = ip[IP_FLOOR]
                if fl == FLOOR_SAWTOOTH:
                    P[i, 3 + vd] = 2.0 * fp[FP_VB] - P[i, 3 + vd]
                elif fl == FLOOR_SINE:
                    vw = fp[FP_AMP] * fp[FP_OMEGA] * np.cos(fp[FP_OMEGA] * tev)
                    P[i, 3 + vd] = 2.0 * vw - P[i, 3 + vd]
                else:
                    P[i, 3 + vd] = -P[i, 3 + vd]
            elif et == EV_LID:
                lk = ip[IP_LID]
                if lk == LID_SAWTOOTH:
                    P[i, 3 + vd] = -2.0 * fp[FP_VBTOP] - P[i, 3 + vd]
                elif lk >= LID_SINE:
                    sgn = 1.0 if lk == LID_SINE else -1.0
                    vw = sgn * fp[FP_AMP] * fp[FP_OMEGA] * np.cos(fp[FP_OMEGA] * tev)
                    P[i, 3 + vd] = 2.0 * vw - P[i, 3 + vd]
                else:
                    P[i, 3 + vd] = -P[i, 3 + vd]
            elif et == EV_SIDE:
                k = evp[i] >> 1
                P[i, 3 + k] = -P[i, 3 + k]
            elif et == EV_WFACE:
                P[i, 3] = -P[i, 3]
            elif et == EV_WTIP:
                dx = P[i, 0] - fp[FP_WALLX]
                dz = P[i, 1] - fp[FP_WALLH]
                inv = 1.0 / np.sqrt(dx * dx + dz * dz)
                dx *= inv
                dz *= inv
                vn = P[i, 3] * dx + P[i, 4] * dz
                if vn < 0.0:
                    P[i, 3] -= 2.0 * vn * dx
                    P[i, 4] -= 2.0 * vn * dz
            e1 = 0.0
            for k in range(d):
                e1 += P[i, 3 + k] * P[i, 3 + k]
            de = 0.5 * m[i] * (e1 - e0)
            acc[AC_EINJ] += de
            acc[AC_EKIN] += de
            cnt[i] += 1
            acc[AC_NWALL] += 1.0
            predict(i, tev, P, cnt, evt, evtype, evp, evpc, ct, cp, cpc, cellc,
                    head, nxt, L, w, nc, per, fp, ip, -1, 0)
            cal_update(i, evt, cqh, cql, cqf, cqi)
        # The next event's particles, while this one's bookkeeping finishes.
        k = cal_min(evt, tev, cqh, cql, cqf, cqi)
        nexti = k
        prefetch(P, k)
        if use_nb:
            prefetch(nbl, k)
            prefetch(nbn, k)
        else:
            prefetch(cellc, k)
        if evtype[k] == EV_PAIR:
            prefetch(P, evp[k])
            prefetch(cnt, evp[k])
            if use_nb:
                prefetch(nbl, evp[k])
                prefetch(nbn, evp[k])
            else:
                prefetch(cellc, evp[k])
        if la >= 0 and k == la:
            prefetch_neighbours(k, P, nbl, nbn, cnt)
        # Inelastic-collapse detector: the duration of successive windows of events
        # shrinks geometrically when a cluster collapses.
        acc[AC_WCOUNT] += 1.0
        if acc[AC_WCOUNT] >= window:
            dur = tev - acc[AC_WSTART]
            prev = acc[AC_WPREV]
            acc[AC_WCOUNT] = 0.0
            acc[AC_WSTART] = tev
            acc[AC_WPREV] = dur
            if prev > 0.0 and dur < fp[FP_COLLAPSE] * prev:
                return STATUS_COLLAPSE
            if dur <= 1e-14 * abs(tev) and prev > 0.0:
                return STATUS_COLLAPSE
    return STATUS_OK


@njit(cache=True)
def positions_at(t, r, v, tp, g, vd):
    """Positions and velocities of all particles at time t (the state is not modified)."""
    n, d = r.shape
    ro = np.empty((n, d))
    vo = np.empty((n, d))
    for i in range(n):
        dt = t - tp[i]
        for k in range(d):
            ro[i, k] = r[i, k] + v[i, k] * dt
            vo[i, k] = v[i, k]
        if g != 0.0:
            ro[i, vd] -= 0.5 * g * dt * dt
            vo[i, vd] -= g * dt
    return ro, vo


@kernel
def min_pair_gap(r, sig, L, per):
    """Smallest (distance - contact distance) over all pairs, minimum image in periodic dims.

    O(N^2): meant for tests and checks after runs.
    """
    n, d = r.shape
    best = INF
    bi = -1
    bj = -1
    for i in range(n):
        for j in range(i + 1, n):
            s = 0.0
            for k in range(d):
                dx = r[i, k] - r[j, k]
                if per[k] != 0:
                    dx -= L[k] * np.rint(dx / L[k])
                s += dx * dx
            gap = np.sqrt(s) - 0.5 * (sig[i] + sig[j])
            if gap < best:
                best = gap
                bi = i
                bj = j
    return best, bi, bj


@kernel
def min_pair_gap_cells(r, sig, L, per, cellc, head, nxt, nc):
    """As :func:`min_pair_gap` but over neighbouring cells only: O(N).

    Valid when every particle lies in its cell (true at the state's time: a particle
    cannot leave its cell without a processed crossing event) and the cell width is at
    least the largest diameter.
    """
    n, d = r.shape
    best = INF
    bi = -1
    bj = -1
    for i in range(n):
        lo2, hi2 = (-1, 2) if d == 3 else (0, 1)
        for o2 in range(lo2, hi2):
            if d == 3:
                c2, _s2 = _nbr(cellc[i, 2], o2, nc[2], per[2], L[2])
                if c2 < 0:
                    continue
            else:
                c2 = 0
            for o1 in range(-1, 2):
                c1, _s1 = _nbr(cellc[i, 1], o1, nc[1], per[1], L[1])
                if c1 < 0:
                    continue
                for o0 in range(-1, 2):
                    c0, _s0 = _nbr(cellc[i, 0], o0, nc[0], per[0], L[0])
                    if c0 < 0:
                        continue
                    j = head[c0 + nc[0] * (c1 + nc[1] * c2)]
                    while j >= 0:
                        if j > i:
                            s = 0.0
                            for k in range(d):
                                dx = r[i, k] - r[j, k]
                                if per[k] != 0:
                                    dx -= L[k] * np.rint(dx / L[k])
                                s += dx * dx
                            gap = np.sqrt(s) - 0.5 * (sig[i] + sig[j])
                            if gap < best:
                                best = gap
                                bi = i
                                bj = j
                        j = nxt[j]
    return best, bi, bj
