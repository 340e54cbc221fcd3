"""Complete measurements of the named scenes (used by the CLI and the data scripts).

Units as in :mod:`sim.state` (m = sigma = k_B = 1 unless stated).
"""

from __future__ import annotations

import inspect
import math
import os
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from sim import events as ev
from sim.io import check_signature, load_checkpoint, load_extra, save_checkpoint
from sim.observables import (
    HCSSeries,
    Profiles,
    block_samples_needed,
    chi_contact,
    hcs_analysis,
    samples_after_transient,
    shear_length,
    temperature,
)
from sim.samplers import BED_DZ, BED_HIST_WINDOWS, BED_PHASES, BED_Z_MAX, VibratedBedSampler
from sim.scenes import build_column, build_compartments, build_hcs
from sim.state import SimState, overlap_gap, run, set_velocities


def _series_from(extra: dict[str, np.ndarray]) -> HCSSeries:
    s = HCSSeries()
    for k in s.arrays():
        getattr(s, k).extend(float(x) for x in extra.get(k, []))
    return s


class _Checkpointer:
    """Where and how often a sampled run saves itself, and its resumption.

    A save is due after ``every_s`` wall seconds or ``every_collisions`` pair collisions
    (0: no collision criterion) since the last one; it is checked after every chunk of the
    compiled loop, which never changes the trajectory, so a resumed run repeats the
    uninterrupted one bit for bit.  ``signature`` (every parameter of the measurement) is
    stored with the file and must match on resumption.
    """

    def __init__(self, path: str | os.PathLike[str] | None, signature: dict[str, Any],
                 every_s: float, every_collisions: int) -> None:
        if not every_s >= 0:
            raise ValueError(f"checkpoint_every_s must be >= 0, got {every_s}")
        if every_collisions < 0:
            raise ValueError(f"checkpoint_every_collisions must be >= 0, got {every_collisions}")
        self.path = None if path is None else Path(path)
        self.signature = signature
        self.every_s = float(every_s)
        self.every_collisions = int(every_collisions)
        self._wall = time.perf_counter()
        self._pairs = -1

    @property
    def active(self) -> bool:
        return self.path is not None

    def resume(self) -> tuple[SimState, dict[str, np.ndarray]] | None:
        """(state, extra) of an existing matching checkpoint; None if there is none."""
        if self.path is None or not self.path.exists():
            return None
        check_signature(self.path, self.signature)
        st = load_checkpoint(self.path)
        self._pairs = st.n_pair
        return st, load_extra(self.path)

    def due(self, st: SimState) -> bool:
        if self.path is None:
            return False
        if self._pairs < 0:
            self._pairs = st.n_pair
        if time.perf_counter() - self._wall >= self.every_s:
            return True
        return self.every_collisions > 0 and st.n_pair - self._pairs >= self.every_collisions

    def save(self, st: SimState, extra: dict[str, Any]) -> None:
        if self.path is None:
            return
        save_checkpoint(st, self.path, extra=extra, signature=self.signature)
        self._wall = time.perf_counter()
        self._pairs = st.n_pair


def _signature(experiment: str, build_fn: Callable[..., Any] | None, build: dict[str, Any],
               **run_args: Any) -> dict[str, Any]:
    """Every parameter of a measurement, the builder's defaults filled in."""
    sig: dict[str, Any] = dict(experiment=experiment, **run_args)
    if build_fn is not None:
        bound = inspect.signature(build_fn).bind(**build)
        bound.apply_defaults()
        args = dict(bound.arguments)
        if args.get("cell_width", 0) is None and "d" in args:
            # a default resolved by the builder: sign the value used, so checkpoints written
            # before the default moved from 4.0 to None still match
            from sim.scenes import column_cell_width

            args["cell_width"] = column_cell_width(args["d"])
        sig.update({f"build.{k}": v for k, v in args.items()})
    return sig


_BOOK_KEYS = ("stage", "k", "t_start", "e_inj0", "e_dis0", "c0", "wall_before")


def _new_book(st: SimState) -> dict[str, float]:
    return dict(stage=0, k=0, t_start=st.time, e_inj0=float(st.acc[ev.AC_EINJ]),
                e_dis0=float(st.acc[ev.AC_EDISS]), c0=st.n_pair, wall_before=0.0)


def _prof_extra(prof: Profiles, prefix: str = "prof") -> dict[str, np.ndarray]:
    return {f"{prefix}_sums": prof.sums, f"{prefix}_samples_per_part": prof.samples_per_part,
            f"{prefix}_n_samples": np.int64(prof.n_samples)}


def _prof_restore(prof: Profiles, extra: dict[str, np.ndarray], prefix: str = "prof") -> None:
    sums = np.asarray(extra[f"{prefix}_sums"], dtype=float)
    if sums.shape != prof.sums.shape:
        raise ValueError(f"checkpoint profile arrays have shape {sums.shape}, "
                         f"expected {prof.sums.shape}")
    prof.sums = sums.copy()
    prof.samples_per_part = np.asarray(extra[f"{prefix}_samples_per_part"], float).copy()
    prof.n_samples = int(extra[f"{prefix}_n_samples"])


def _staged_run(st: SimState, ck: _Checkpointer, book: dict[str, float],
                stages: list[tuple[float | Callable[[int], float], int,
                                   Callable[[SimState], None] | None]],
                snapshot: Callable[[], dict[str, Any]], progress: bool = False,
                on_stage: Callable[[int, SimState], None] | None = None) -> None:
    """Run the stages (dt, steps, sample): step k of a stage ends at t_start + k dt (or at
    t_start + dt(k) when dt is a function, e.g. phase-locked times) and is followed by
    ``sample(st)``.  ``book`` records where the run is (stage, step, stage start
    and the energy/collision counters at the start of the last stage) and is updated in
    place; ``snapshot()`` gives the extra arrays of a checkpoint.  ``on_stage(i, st)`` is
    called when stage i > 0 starts (not again on resumption)."""

    def cb(state: SimState) -> None:
        if ck.due(state):
            ck.save(state, snapshot())

    kw: dict[str, Any] = {}
    if ck.active:
        kw = dict(callback=cb)
        if ck.every_collisions > 0:
            kw["chunk"] = ck.every_collisions
    while int(book["stage"]) < len(stages):
        i = int(book["stage"])
        dt, steps, sample = stages[i]
        while int(book["k"]) < steps:
            k = int(book["k"]) + 1
            t_end = book["t_start"] + (dt(k) if callable(dt) else k * dt)
            run(st, t_max=t_end, progress=progress and steps == 1, **kw)
            if sample is not None:
                sample(st)
            book["k"] = k
        if i + 1 < len(stages):
            book.update(stage=i + 1, k=0, t_start=st.time, e_inj0=float(st.acc[ev.AC_EINJ]),
                        e_dis0=float(st.acc[ev.AC_EDISS]), c0=st.n_pair)
            if on_stage is not None:
                on_stage(i + 1, st)
        else:
            book["stage"] = len(stages)
    ck.save(st, snapshot())


def _book_extra(book: dict[str, float]) -> dict[str, np.ndarray]:
    return {f"book_{k}": np.float64(book[k]) for k in _BOOK_KEYS}


def _book_restore(extra: dict[str, np.ndarray]) -> dict[str, float]:
    return {k: float(extra[f"book_{k}"]) for k in _BOOK_KEYS}


#: Centre-of-mass kinetic energy, as a fraction of the total, above which an HCS run removes
#: it. Momentum is conserved exactly but its round-off (~1e-16 of the thermal momentum)
#: does not cool while the peculiar motion does, so relative to it it grows as
#: exp(zeta* s / 2): after ~330 collisions per particle at alpha 0.7 the whole gas drifts,
#: T freezes at the drift energy, collisions stop and the loop crawls through cell
#: crossings. Runs that never reach this fraction are untouched (bit for bit).
DRIFT_TOLERANCE = 1e-12


def remove_drift(st: SimState, tolerance: float = DRIFT_TOLERANCE) -> bool:
    """Remove the centre-of-mass velocity if its energy exceeds ``tolerance`` x the total.

    Returns whether it acted (then every event is re-predicted)."""
    mass = st.m[:, None]
    total = float((mass * st.v**2).sum())
    momentum = (mass * st.v).sum(axis=0)
    drift = float(momentum @ momentum) / float(st.m.sum())
    if not total > 0.0 or drift <= tolerance * total:
        return False
    set_velocities(st, st.v - momentum / float(st.m.sum()))
    return True


def _check_run_length(series: HCSSeries, coll_per_particle: float, transient: float,
                      samples_per_coll: float, n_blocks: int) -> None:
    """A run too short for the block analysis names the parameter to raise (the analysis
    itself only knows its series)."""
    kept, need = samples_after_transient(series, transient), block_samples_needed(n_blocks)
    if kept < need:
        raise ValueError(
            f"coll_per_particle = {coll_per_particle:g} leaves {kept} samples after the "
            f"transient of {transient:g} collisions per particle; the block analysis needs "
            f"{need}: raise coll_per_particle to {transient + need / samples_per_coll:g} or "
            "more (or lower the transient)")


def run_hcs(d: int = 3, alpha: float = 0.9, n: int = 2000, phi: float = 0.01,
            coll_per_particle: float = 60.0, samples_per_coll: float = 2.0,
            transient: float = 5.0, seed: int = 0, n_blocks: int = 10, tc: float = 0.0,
            checkpoint: str | os.PathLike[str] | None = None, checkpoint_every: int = 50,
            progress: bool = False) -> tuple[dict[str, Any], dict[str, np.ndarray], SimState]:
    """HCS run: returns (headline, series arrays, final state).

    zeta* and D* are Boltzmann-normalised (nu0 without the pair correlation) as
    measured; ``zeta_enskog_corrected`` = zeta/chi and ``D_enskog_corrected`` = D chi
    remove the leading finite-density (Enskog) factor chi(phi) for comparison with the
    dilute theory.  If ``checkpoint`` exists the run resumes from it.
    """
    if coll_per_particle <= transient:
        raise ValueError("coll_per_particle must exceed the transient")
    wall0 = time.perf_counter()
    # The collision budget and the analysis settings may change between sessions (a run
    # can be extended); the trajectory's parameters may not.
    sig = _signature("hcs", None, {}, d=d, alpha=alpha, n=n, phi=phi, seed=seed, tc=tc,
                     samples_per_coll=samples_per_coll)
    if checkpoint is not None and Path(checkpoint).exists():
        check_signature(checkpoint, sig, required=False)
        st = load_checkpoint(checkpoint)
        series = _series_from(load_extra(checkpoint))
    else:
        st = build_hcs(d=d, alpha=alpha, n=n, phi=phi, seed=seed, tc=tc)
        series = HCSSeries()
        series.sample(st)
    n_total = int(round(coll_per_particle * st.n / 2))
    every = max(int(round(st.n / (2 * samples_per_coll))), 1)
    calls = [0]

    def cb(state: SimState) -> None:
        series.sample(state)
        remove_drift(state)
        calls[0] += 1
        if checkpoint is not None and calls[0] % checkpoint_every == 0:
            save_checkpoint(state, checkpoint, extra=series.arrays(), signature=sig)

    remaining = n_total - st.n_pair
    t_run = time.perf_counter()
    c_run = st.n_pair
    if remaining > 0:
        run(st, n_collisions=remaining, chunk=every, callback=cb, progress=progress)
    elapsed = time.perf_counter() - t_run
    _check_run_length(series, coll_per_particle, transient, samples_per_coll, n_blocks)
    res = hcs_analysis(series, st.d, st.params["density"], transient=transient,
                       n_blocks=n_blocks)
    chi = chi_contact(st.d, st.params["phi"])
    # a2 is measured with each sample's own <c^2>; for a fixed sample energy this biases
    # it by -2/(dN+2) (exact for a microcanonical Maxwellian), removed here.
    dn = st.d * st.n
    res["a2_raw"] = res["a2"]
    res["a2"] = (1.0 + res["a2_raw"]) * (dn + 2) / dn - 1.0
    res["a2_err"] *= (dn + 2) / dn
    res["box_over_shear_length"] = st.params["box"] / shear_length(st.d, st.params["alpha"],
                                                                   st.params["density"])
    res["zeta_enskog_corrected"] = res["zeta"] / chi
    res["D_enskog_corrected"] = res["D"] * chi
    res["chi"] = chi
    res["collisions_per_second"] = (st.n_pair - c_run) / elapsed if elapsed > 0 else float("nan")
    res["wall_time_s"] = time.perf_counter() - wall0
    res["n_collisions"] = st.n_pair
    res["tc_elastic_collisions"] = int(st.acc[ev.AC_NELASTIC_TC])
    if checkpoint is not None:
        save_checkpoint(st, checkpoint, extra=series.arrays(), signature=sig)
    return res, series.arrays(), st


_CK_DOC = """
    ``checkpoint``: HDF5 file written every ``checkpoint_every_s`` wall seconds and/or
    ``checkpoint_every_collisions`` pair collisions (0: off) and at the end, holding the
    state and the accumulated observables; if it exists the run resumes from it (it must
    have been written with the same parameters, else ValueError naming the differences)
    and gives bit-identical outputs (``wall_time_s`` sums the sessions)."""


def _resume_or_build(ck: _Checkpointer, build: Callable[[], SimState]
                     ) -> tuple[SimState, dict[str, np.ndarray] | None, dict[str, float]]:
    got = ck.resume()
    if got is None:
        st = build()
        return st, None, _new_book(st)
    st, extra = got
    return st, extra, _book_restore(extra)


def run_column(alpha: float = 0.95, n_x: float = 6.0, width: float = 50.0, v_b: float = 6.0,
               g: float = 1.0, seed: int = 0, t_equil: float = 500.0, t_run: float = 2000.0,
               dt_sample: float = 1.0, dz: float = 2.5, z_max: float = 1000.0,
               lid: float | None = None, progress: bool = False,
               checkpoint: str | os.PathLike[str] | None = None,
               checkpoint_every_s: float = 300.0, checkpoint_every_collisions: int = 0
               ) -> tuple[dict[str, Any], dict[str, np.ndarray], SimState]:
    """Steady vibrated column: time-averaged profiles and the energy balance.

    Returns (headline, profiles, state).  Power per unit floor length: injected by the
    floor and dissipated in collisions, averaged over the sampling period.
    """
    wall0 = time.perf_counter()
    nb = int(math.ceil(z_max / dz))
    build = dict(alpha=alpha, n_x=n_x, width=width, v_b=v_b, g=g, seed=seed, lid=lid,
                 n_hist=nb, hist_dz=dz)
    ck = _Checkpointer(checkpoint, _signature("column", build_column, build, t_equil=t_equil,
                                              t_run=t_run, dt_sample=dt_sample, dz=dz,
                                              z_max=z_max),
                       checkpoint_every_s, checkpoint_every_collisions)
    st, extra, book = _resume_or_build(ck, lambda: build_column(**build))
    area = width ** (st.d - 1)
    prof = Profiles(dz=dz, nbins=nb, area=area)
    if extra is not None:
        _prof_restore(prof, extra)
    nsamp = int(round(t_run / dt_sample))

    def reset_hist(_i: int, state: SimState) -> None:
        state.hist_coll[:] = 0.0
        state.hist_diss[:] = 0.0

    def snapshot() -> dict[str, Any]:
        return {**_book_extra({**book, "wall_before": book["wall_before"]
                               + time.perf_counter() - wall0}), **_prof_extra(prof)}

    _staged_run(st, ck, book, [(t_equil, 1, None), (dt_sample, nsamp, prof.sample)],
                snapshot, progress=progress, on_stage=reset_hist)
    res = prof.result(st.d)
    out = {k: v[0] for k, v in res.items() if k != "z"}
    out["z"] = res["z"]
    t0 = book["t_start"]
    dur = st.time - t0
    out["collision_rate"] = st.hist_coll[:nb] / (dur * area * dz)
    out["dissipation_rate"] = st.hist_diss[:nb] / (dur * area * dz)
    n = out["n"]
    temp = out["T"]
    good = n * dz * area * nsamp > 50  # bins with enough samples for T
    i_nmax = int(np.nanargmax(np.where(good, n, np.nan)))
    above = np.where(good & (np.arange(nb) > i_nmax), temp, np.nan)
    i_tmin = int(np.nanargmin(above)) if np.any(np.isfinite(above)) else -1
    head = dict(
        n=st.n, z_density_max=float(out["z"][i_nmax]), n_max=float(n[i_nmax]),
        z_T_min=float(out["z"][i_tmin]) if i_tmin >= 0 else float("nan"),
        T_min=float(temp[i_tmin]) if i_tmin >= 0 else float("nan"),
        T_top=float(np.nanmax(np.where(good, temp, np.nan)[i_tmin:])) if i_tmin >= 0
        else float("nan"),
        power_injected=float((st.acc[ev.AC_EINJ] - book["e_inj0"]) / (dur * area)),
        power_dissipated=float((st.acc[ev.AC_EDISS] - book["e_dis0"]) / (dur * area)),
        collisions=int(st.n_pair - book["c0"]), sim_time=float(dur),
        wall_time_s=book["wall_before"] + time.perf_counter() - wall0, min_gap=overlap_gap(st),
    )
    return head, out, st


def run_compartments(alpha: float = 0.95, n: int = 700, half_width: float = 50.0,
                     height: float = 140.0, gap: float = 50.0, v_b: float = 1.0,
                     seed: int = 2, t_equil: float = 2000.0, t_run: float = 20000.0,
                     dt_sample: float = 10.0, dz: float = 2.5, progress: bool = False,
                     checkpoint: str | os.PathLike[str] | None = None,
                     checkpoint_every_s: float = 300.0, checkpoint_every_collisions: int = 0
                     ) -> tuple[dict[str, Any], dict[str, np.ndarray], SimState]:
    """Two compartments: populations vs time, asymmetry eps = (N - 2 <N_left>)/(2N),
    and profiles per compartment."""
    wall0 = time.perf_counter()
    nb = int(math.ceil(height / dz))
    build = dict(alpha=alpha, n=n, half_width=half_width, height=height, gap=gap, v_b=v_b,
                 seed=seed, n_hist=nb, hist_dz=dz)
    ck = _Checkpointer(checkpoint, _signature("compartments", build_compartments, build,
                                              t_equil=t_equil, t_run=t_run,
                                              dt_sample=dt_sample, dz=dz),
                       checkpoint_every_s, checkpoint_every_collisions)
    st, extra, book = _resume_or_build(ck, lambda: build_compartments(**build))
    prof = Profiles(dz=dz, nbins=nb, area=half_width, split_x=half_width)
    times: list[float] = []
    nleft: list[int] = []
    temps: list[float] = []
    if extra is not None:
        _prof_restore(prof, extra)
        times = [float(x) for x in extra["pop_t"]]
        nleft = [int(x) for x in extra["pop_n_left"]]
        temps = [float(x) for x in extra["pop_T"]]

    def sample_pop(state: SimState) -> None:
        r, vv = state.synced()
        times.append(state.time)
        nleft.append(int((r[:, 0] < half_width).sum()))
        temps.append(temperature(vv, state.m))

    def sample_all(state: SimState) -> None:
        sample_pop(state)
        prof.sample(state)

    def snapshot() -> dict[str, Any]:
        return {**_book_extra({**book, "wall_before": book["wall_before"]
                               + time.perf_counter() - wall0}), **_prof_extra(prof),
                "pop_t": np.array(times, float), "pop_n_left": np.array(nleft, np.int64),
                "pop_T": np.array(temps, float)}

    nsamp_eq = int(round(t_equil / dt_sample))
    nsamp = int(round(t_run / dt_sample))
    _staged_run(st, ck, book, [(dt_sample, nsamp_eq, sample_pop),
                               (dt_sample, nsamp, sample_all)], snapshot)
    res = prof.result(2)
    nl = np.array(nleft[nsamp_eq:], dtype=float)
    t0 = book["t_start"]
    # Asymmetry |eps| (the sign is a spontaneous choice): mean over the sampling period.
    eps_t = (n - 2 * nl) / (2 * n)
    head = dict(
        n=n, eps=float(np.mean(eps_t)), abs_eps=float(abs(np.mean(eps_t))),
        eps_err=float(np.std([b.mean() for b in np.array_split(eps_t, 10)], ddof=1)
                      / math.sqrt(10)),
        power_injected=float((st.acc[ev.AC_EINJ] - book["e_inj0"]) / (st.time - t0)),
        power_dissipated=float((st.acc[ev.AC_EDISS] - book["e_dis0"]) / (st.time - t0)),
        collisions=int(st.n_pair), sim_time=float(st.time),
        wall_time_s=book["wall_before"] + time.perf_counter() - wall0, min_gap=overlap_gap(st),
    )
    data = dict(t=np.array(times), n_left=np.array(nleft), T_total=np.array(temps),
                z=res["z"], n_l=res["n"][0], n_r=res["n"][1], T_l=res["T"][0],
                T_r=res["T"][1], T_x_l=res["T_x"][0], T_x_r=res["T_x"][1],
                T_z_l=res["T_z"][0], T_z_r=res["T_z"][1])
    return head, data, st


def _steady_profiles(experiment: str, build_fn: Callable[..., SimState],
                     build: dict[str, Any], make_prof: Callable[[SimState], Profiles],
                     t_equil: float | Callable[[SimState], float],
                     t_run: float | Callable[[SimState], float],
                     dt_sample: float | Callable[[SimState], float],
                     part_of: Any = None, progress: bool = False,
                     checkpoint: str | os.PathLike[str] | None = None,
                     checkpoint_every_s: float = 300.0, checkpoint_every_collisions: int = 0,
                     sig_args: dict[str, Any] | None = None
                     ) -> tuple[dict[str, Any], dict[str, np.ndarray], SimState]:
    """Build (or resume), equilibrate, then sample the profiles every dt_sample; power
    balance per unit time.  Times may be functions of the built state (phase-locked
    sampling).  Returns (headline, profiles, state)."""
    wall0 = time.perf_counter()
    ck = _Checkpointer(checkpoint, _signature(experiment, build_fn, build, **(sig_args or {})),
                       checkpoint_every_s, checkpoint_every_collisions)
    st, extra, book = _resume_or_build(ck, lambda: build_fn(**build))

    def value(x: float | Callable[[SimState], float]) -> float:
        return float(x(st)) if callable(x) else float(x)

    t_eq, t_rn, dt_s = value(t_equil), value(t_run), value(dt_sample)
    prof = make_prof(st)
    if extra is not None:
        _prof_restore(prof, extra)

    def sample(state: SimState) -> None:
        prof.sample(state, None if part_of is None else part_of(state))

    def snapshot() -> dict[str, Any]:
        return {**_book_extra({**book, "wall_before": book["wall_before"]
                               + time.perf_counter() - wall0}), **_prof_extra(prof)}

    nsamp = int(round(t_rn / dt_s))
    _staged_run(st, ck, book, [(t_eq, 1, None), (dt_s, nsamp, sample)], snapshot,
                progress=progress)
    dur = st.time - book["t_start"]
    res = prof.result(st.d)
    head = dict(n=st.n, power_injected=float((st.acc[ev.AC_EINJ] - book["e_inj0"]) / dur),
                power_dissipated=float((st.acc[ev.AC_EDISS] - book["e_dis0"]) / dur),
                collisions=int(st.n_pair - book["c0"]), sim_time=float(dur),
                tc_elastic_collisions=int(st.acc[ev.AC_NELASTIC_TC]), min_gap=overlap_gap(st),
                wall_time_s=book["wall_before"] + time.perf_counter() - wall0)
    return head, res, st


def run_binary_column(t_equil: float = 300.0, t_run: float = 1000.0, dt_sample: float = 0.5,
                      dz: float = 2.0, z_max: float = 300.0, progress: bool = False,
                      checkpoint: str | os.PathLike[str] | None = None,
                      checkpoint_every_s: float = 300.0, checkpoint_every_collisions: int = 0,
                      **build: Any) -> tuple[dict[str, Any], dict[str, np.ndarray], SimState]:
    """Binary mixture column: profiles per species (arrays of shape (2, bins)) and the
    centre of mass height of each species (segregation).  With a sinusoidal floor the
    bins start at z = -A (the floor's lowest position)."""
    from sim.scenes import build_binary_column

    def make_prof(st: SimState) -> Profiles:
        amp = float(st.params.get("amplitude", 0.0) or 0.0)
        nb = int(math.ceil((z_max + amp) / dz))
        return Profiles(dz=dz, nbins=nb, area=st.params["width"] ** (st.d - 1),
                        by_species=True, n_parts=2, z0=-amp)

    head, res, st = _steady_profiles(
        "binary-column", build_binary_column, build, make_prof, t_equil, t_run, dt_sample,
        progress=progress, checkpoint=checkpoint, checkpoint_every_s=checkpoint_every_s,
        checkpoint_every_collisions=checkpoint_every_collisions,
        sig_args=dict(t_equil=t_equil, t_run=t_run, dt_sample=dt_sample, dz=dz, z_max=z_max))
    z = res["z"]
    for s_ in (0, 1):
        w = np.nan_to_num(res["n"][s_])
        head[f"z_mean_{s_ + 1}"] = float((w * z).sum() / max(w.sum(), 1e-300))
    return head, res, st


def run_two_walls(t_equil: float = 500.0, t_run: float = 2000.0, dt_sample: float = 1.0,
                  progress: bool = False, checkpoint: str | os.PathLike[str] | None = None,
                  checkpoint_every_s: float = 300.0, checkpoint_every_collisions: int = 0,
                  **build: Any) -> tuple[dict[str, Any], dict[str, np.ndarray], SimState]:
    """Gas between two vibrating walls without gravity: profiles across the gap
    (n, T_x, T_z, P_xx, P_zz; the excited axis is z here)."""
    from sim.scenes import build_two_walls

    nb = 50

    def make_prof(st: SimState) -> Profiles:
        gap = st.params["gap"]
        # sinusoidal walls reach z = -A and gap + A: bin the whole accessible range
        amp = float(st.params.get("amplitude", 0.0) or 0.0)
        return Profiles(dz=(gap + 2 * amp) / nb, nbins=nb, area=st.params["width"], z0=-amp)

    head, res, st = _steady_profiles(
        "two-walls", build_two_walls, build, make_prof, t_equil, t_run, dt_sample,
        progress=progress, checkpoint=checkpoint, checkpoint_every_s=checkpoint_every_s,
        checkpoint_every_collisions=checkpoint_every_collisions,
        sig_args=dict(t_equil=t_equil, t_run=t_run, dt_sample=dt_sample))
    res = {k: (v[0] if v.ndim == 2 else v) for k, v in res.items()}
    mid = slice(nb // 4, 3 * nb // 4)
    # Normal stress along the excited axis is uniform in the steady state (momentum balance).
    head["P_zz_bulk"] = float(np.nanmean(res["P_zz"][mid]))
    head["P_zz_rel_spread"] = float(np.nanstd(res["P_zz"][mid]) / head["P_zz_bulk"])
    head["anisotropy_bulk"] = float(np.nanmean(res["T_z"][mid] / res["T_x"][mid]))
    return head, res, st


def run_vibrated_bed(t_equil: float = 200.0, t_run: float = 400.0, n_phase: int = BED_PHASES,
                     dz: float = BED_DZ, z_max: float = BED_Z_MAX,
                     v_edges: np.ndarray | None = None,
                     hist_windows: tuple[tuple[float, float], ...] = BED_HIST_WINDOWS,
                     progress: bool = False, checkpoint: str | os.PathLike[str] | None = None,
                     checkpoint_every_s: float = 300.0, checkpoint_every_collisions: int = 0,
                     **build: Any) -> tuple[dict[str, Any], dict[str, np.ndarray], SimState]:
    """Sinusoidally vibrated bed (``sim.scenes.build_vibrated_bed``): phase-resolved profiles
    in the shaker frame and v_z histograms near the floor (:class:`sim.samplers.
    VibratedBedSampler`; arrays (n_phase, bins), histograms (windows, n_phase, v)).

    The one vibrated-bed measurement, for the CLI and data/md/make_vibrated_bed.py alike.
    ``t_equil`` and ``t_run`` are rounded up to whole periods; then the state is read at the
    exact phase times t = t_equil + (k + j / n_phase) / f (k = 0.. cycles - 1), phase 0 = the
    floor at its mean position moving up.  Defaults: the sampling grid (12 phases, dz = 1/4,
    z_max = 16, histogram windows [0, 1), [1, 2), [2, 3) above the floor) is the seed 003
    comparison's, because that is the measurement the solver is judged by; the durations
    (200 + 400 time units, ~330 cycles) are a quick look, the data script passes its own.
    """
    from sim.scenes import build_vibrated_bed

    wall0 = time.perf_counter()
    ck = _Checkpointer(checkpoint, _signature(
        "vibrated-bed", build_vibrated_bed, build, t_equil=t_equil, t_run=t_run,
        n_phase=n_phase, dz=dz, z_max=z_max,
        v_edges=None if v_edges is None else [float(x) for x in v_edges],
        hist_windows=[list(w) for w in hist_windows]),
        checkpoint_every_s, checkpoint_every_collisions)
    st, extra, book = _resume_or_build(ck, lambda: build_vibrated_bed(**build))
    p = st.params
    smp = VibratedBedSampler(side=p["side"], amplitude=p["amplitude"], frequency=p["frequency"],
                             n_phases=n_phase, dz=dz, z_max=z_max, v_edges=v_edges,
                             hist_windows=hist_windows)
    if extra is not None:
        smp.arrays = {k: np.asarray(extra[f"bed_{k}"], float).copy() for k in smp.arrays}
    period = 1.0 / p["frequency"]
    # 1e-9: a duration given as a whole number of periods (cycles * period) stays that many.
    equil_cycles = math.ceil(t_equil / period - 1e-9)
    cycles = max(math.ceil(t_run / period - 1e-9), 1)

    def offset(k: int) -> float:
        c, j = divmod(k - 1, n_phase)
        return (c + j / n_phase) * period

    def sample(state: SimState) -> None:
        r, v = state.synced()
        k = int(book["k"]) + 1  # the step being completed (book is updated after this)
        smp.sample(r, v, state.time, (k - 1) % n_phase)

    def snapshot() -> dict[str, Any]:
        return {**_book_extra({**book, "wall_before": book["wall_before"]
                               + time.perf_counter() - wall0}),
                **{f"bed_{k}": a for k, a in smp.arrays.items()}}

    _staged_run(st, ck, book, [(equil_cycles * period, 1, None),
                               (offset, cycles * n_phase, sample)], snapshot, progress=progress)
    dur = st.time - book["t_start"]
    head = dict(n=st.n, power_injected=float((st.acc[ev.AC_EINJ] - book["e_inj0"]) / dur),
                power_dissipated=float((st.acc[ev.AC_EDISS] - book["e_dis0"]) / dur),
                collisions=int(st.n_pair - book["c0"]), sim_time=float(dur), cycles=cycles,
                tc_elastic_collisions=int(st.acc[ev.AC_NELASTIC_TC]), min_gap=overlap_gap(st),
                wall_time_s=book["wall_before"] + time.perf_counter() - wall0)
    return head, smp.result(), st


for _fn in (run_column, run_compartments, run_binary_column, run_two_walls, run_vibrated_bed):
    _fn.__doc__ = (_fn.__doc__ or "") + "\n" + _CK_DOC
