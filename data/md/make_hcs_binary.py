"""Regenerate data/md/hcs_binary.json (+ .png): T1/T2 of a binary granular mixture in the HCS.

Event-driven MD of a dilute (packing fraction phi = 0.01) binary mixture of inelastic hard
spheres (d = 3) / disks (d = 2) in a periodic box, equal diameters, x1 = 1/2, a common
restitution alpha, mass ratios m1/m2 = 2 and 4, compared with the Maxwellian-order
Garzó–Dufty temperature ratio :func:`chapman.mixture.hcs.temperature_ratio`.

``sim/`` has no builder for a periodic two-species HCS box (``build_hcs`` is one species,
``build_binary_column`` needs a floor and gravity), so :func:`build_binary_hcs` below assembles
one with the general constructor :func:`sim.state.make_state` (per-particle masses, species
and a restitution matrix, all periodic, no floor, no gravity).

Measurement: both species start Maxwellian at T = 1 (gamma = 1); samples are taken every
0.5 collisions per particle; the first ``transient`` collisions per particle are dropped.
The stationary quantity is t1 = T1/T (T = x1 T1 + x2 T2 is the total granular temperature,
T_i = m_i <|v - u|^2>_i / d, u the mass-weighted mean velocity); gamma = x2 t1 / (1 - x1 t1).
Sampling at fixed numbers of collisions is sampling at (nearly) uniform HCS scaled time.
Errors (one standard deviation) are standard errors over independent runs (seeds
base_seed + 1000 case + j); the pooled within-run block error (10 contiguous blocks per run) is also
recorded as a check.  Homogeneity: the coarse-momentum energy ratio of
:func:`sim.observables.flow_energy_ratio` (as in the one-species HCS experiment, ~1 when
homogeneous, >> 1 for a shear/cluster mode) and the variance/mean of coarse-cell counts
(~1 for an ideal gas, >> 1 when clustering) are monitored.

The species fourth cumulants a2_i (finite-N corrected) are measured too; the first-Sonine
shift of gamma they imply (:func:`sonine_gamma`, exact pair integrals of
chapman.mixture.pair with Sonine-weighted Maxwellians) is recorded as ``gamma_sonine``.

For equal diameters the Enskog factors chi_ij are all equal, so gamma has no O(phi)
Enskog correction: the Boltzmann theory applies at phi = 0.01 without rescaling.

Usage (from the repository root): PYTHONPATH=. python data/md/make_hcs_binary.py [--quick]
(--quick: 2 short runs per case, output in the temporary directory)
"""

from __future__ import annotations

import json
import math
import platform
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

import mpmath
import numpy as np
from flint import fmpq

from chapman.atomic import write_text_atomic
from chapman.collision import X1, X1_POST, X2
from chapman.mixture.hcs import BinaryMixture, temperature_ratio
from chapman.mixture.pair import PairMoments, sphere_area
from sim.io import package_version
from sim.observables import flow_energy_ratio
from sim.scenes import sphere_volume
from sim.state import SimState, make_state, run

# Boxes: 3D N = 2000 is L = 47 sigma, 2D N = 500 is L = 198 sigma, below half the one-species
# shear-instability estimate (sim.observables.shear_length) at alpha >= 0.8 (2D N = 1000
# showed coarse density variance/mean ~ 1.2 at alpha = 0.8, the onset of clustering).  The last case
# (N = 4000) checks for a finite-N effect on gamma.  Case k uses seeds base_seed + 1000 k + j.
PARAMS: dict[str, Any] = dict(
    cases=[dict(d=3, mass_ratio=q, alpha=a) for q in (2.0, 4.0) for a in (0.9, 0.8)]
    + [dict(d=2, mass_ratio=q, alpha=a) for q in (2.0, 4.0) for a in (0.9, 0.8)]
    + [dict(d=3, mass_ratio=4.0, alpha=0.8, n=4000)],
    n={3: 2000, 2: 500}, runs={3: 32, 2: 64}, phi=0.01, x1=0.5, sigma=1.0,
    coll_per_particle=200.0, transient=20.0, samples_per_coll=2.0, n_blocks=10,
    base_seed=7000,
)


DESCRIPTION = (
    "HCS of a dilute binary mixture of inelastic hard spheres/disks (equal diameters, "
    "x1 = 1/2, common alpha, phi = 0.01): gamma = T1/T2 from event-driven MD (mean over "
    "independent runs, gamma_err = one standard deviation of that mean; gamma_err_blocks = "
    "pooled 10-block error) vs gamma_theory, the Maxwellian-order theory of Garzó & Dufty, "
    "PRE 60, 5706 (1999) (chapman.mixture.hcs.temperature_ratio); a2_i = species fourth "
    "cumulants (finite-N corrected), neglected by that theory; gamma_sonine = first-Sonine "
    "gamma at the measured a2_i; flow_max, density_ratio_* = homogeneity checks")


def build_binary_hcs(d: int, n: int, m1: float, m2: float, x1: float, alpha: float,
                     phi: float, seed: int, sigma: float = 1.0) -> SimState:
    """Periodic HCS box of n1 = round(x1 n) spheres of mass m1 and n - n1 of mass m2.

    Equal diameters ``sigma``, one restitution ``alpha`` for all pairs, packing fraction
    ``phi``; particles on a random subset of a simple-cubic lattice (jittered), species
    assigned at random, Maxwellian velocities at T1 = T2 = 1, zero total momentum.
    """
    rng = np.random.default_rng(seed)
    n1 = int(round(x1 * n))
    side = (n * sphere_volume(d, sigma) / phi) ** (1.0 / d)
    per_side = int(math.ceil(n ** (1.0 / d)))
    spacing = side / per_side
    if spacing < 1.5 * sigma:
        raise ValueError("packing too high for the lattice start")
    grids = np.meshgrid(*[(np.arange(per_side) + 0.5) * spacing] * d, indexing="ij")
    sites = np.stack([g.ravel() for g in grids], axis=1)
    pos = sites[np.sort(rng.choice(len(sites), size=n, replace=False))]
    pos += rng.uniform(-1, 1, size=pos.shape) * 0.499 * (spacing - sigma)
    species = rng.permutation(np.r_[np.zeros(n1, np.int64), np.ones(n - n1, np.int64)])
    mass = np.where(species == 0, m1, m2)
    vel = rng.normal(size=(n, d)) / np.sqrt(mass)[:, None]
    vel -= (mass[:, None] * vel).sum(0) / mass.sum()
    dens = n / side**d
    params = dict(scene="hcs-binary", d=d, n=n, n1=n1, m1=m1, m2=m2, s1=sigma, s2=sigma,
                  alpha=alpha, phi=phi, seed=seed, box=side, density=dens)
    # Cell width as in build_hcs: about two particles per cell.
    cw = min(max(sigma, (2.0 / dens) ** (1.0 / d)), side / 3)
    return make_state(params, pos, vel, box=np.full(d, side), periodic=np.ones(d, np.int64),
                      m=mass, sig=sigma, species=species, alpha=np.full((2, 2), alpha),
                      cell_width=cw)


def density_fluctuation_ratio(r: np.ndarray, box: float, nb: int = 4) -> float:
    """Variance/mean of the particle counts in nb^d coarse cells (~1 homogeneous)."""
    n, d = r.shape
    idx = np.zeros(n, dtype=np.int64)
    for k in range(d):
        idx = idx * nb + np.clip((r[:, k] % box) / box * nb, 0, nb - 1).astype(np.int64)
    cnt = np.bincount(idx, minlength=nb**d).astype(float)
    return float(cnt.var() / cnt.mean())


def species_cumulant(c: np.ndarray) -> float:
    """a2 = d <c^4> / ((d+2) <c^2>^2) - 1 of one species (c relative to the mixture flow)."""
    d = c.shape[1]
    c2 = (c * c).sum(1)
    return float(d * np.mean(c2 * c2) / ((d + 2) * np.mean(c2) ** 2) - 1.0)


def _a2_finite_n(a2_raw: float, dn: int) -> float:
    """Remove the -2/(dN_i + 2) bias of a cumulant measured with each sample's own <c^2>
    (exact for a Gaussian sample; as in sim.experiments.run_hcs)."""
    return (1.0 + a2_raw) * (dn + 2) / dn - 1.0


def one_run(d: int, n: int, m1: float, m2: float, x1: float, alpha: float, phi: float,
            seed: int, coll_per_particle: float, transient: float,
            samples_per_coll: float = 2.0, n_blocks: int = 10) -> dict[str, Any]:
    """One MD run; returns the post-transient means (t1, gamma, a2 per species) and checks."""
    wall0 = time.perf_counter()
    st = build_binary_hcs(d, n, m1, m2, x1, alpha, phi, seed)
    sp0 = st.sp == 0
    xs = float(sp0.mean())
    rows: list[tuple[float, ...]] = []

    def sample(state: SimState) -> None:
        r, v = state.synced()
        m = state.m
        c = v - (m[:, None] * v).sum(0) / m.sum()
        e = m * (c * c).sum(1) / d
        t1, t2 = float(e[sp0].mean()), float(e[~sp0].mean())
        temp = xs * t1 + (1 - xs) * t2
        rows.append((2.0 * state.n_pair / state.n, t1 / temp, species_cumulant(c[sp0]),
                     species_cumulant(c[~sp0]), flow_energy_ratio(r, v, state.L),
                     density_fluctuation_ratio(r, float(state.L[0]))))

    sample(st)
    every = max(int(round(n / (2 * samples_per_coll))), 1)
    run(st, n_collisions=int(round(coll_per_particle * n / 2)), chunk=every, callback=sample)
    a = np.array(rows)
    keep = a[:, 0] >= transient
    t1s = a[keep, 1]
    blocks = np.array([b.mean() for b in np.array_split(t1s, n_blocks)])
    half = len(t1s) // 2
    # gamma(t1) = x2 t1 / (1 - x1 t1); its derivative propagates errors of t1.
    return dict(
        seed=seed, n1=int(sp0.sum()), t1=float(t1s.mean()),
        t1_block_err=float(blocks.std(ddof=1) / math.sqrt(n_blocks)),
        t1_first_half=float(t1s[:half].mean()), t1_second_half=float(t1s[half:].mean()),
        a2_1=_a2_finite_n(float(a[keep, 2].mean()), d * int(sp0.sum())),
        a2_2=_a2_finite_n(float(a[keep, 3].mean()), d * int((~sp0).sum())),
        flow_max=float(a[:, 4].max()), density_ratio_max=float(a[:, 5].max()),
        density_ratio_mean=float(a[keep, 5].mean()), samples=int(keep.sum()),
        n_collisions=int(st.n_pair), x1=xs, wall_time_s=time.perf_counter() - wall0,
    )


def gamma_of_t1(t1: float, x1: float) -> float:
    return (1 - x1) * t1 / (1 - x1 * t1)


def dgamma_dt1(t1: float, x1: float) -> float:
    return (1 - x1) / (1 - x1 * t1) ** 2


def theory_gamma(d: int, mass_ratio: float, alpha: float, x1: float = 0.5) -> float:
    """Maxwellian-order Garzó–Dufty T1/T2 for equal diameters and a common alpha."""
    return temperature_ratio(BinaryMixture(d, mass_ratio, 1.0, 1.0, 1.0, x1, alpha, alpha,
                                           alpha)).gamma


def _s2_poly(c2: Any, s: fmpq, d: int) -> Any:
    """Sonine S2(y) = y^2/2 - (d+2) y/2 + d(d+2)/8 at y = c^2/(2 s) (s = T_i/m_i)."""
    y = c2 * (fmpq(1) / (2 * s))
    return y * y * fmpq(1, 2) - y * fmpq(d + 2, 2) + fmpq(d * (d + 2), 8)


def sonine_cooling_rates(mix: BinaryMixture, temps: Any, a2: Any) -> list[Any]:
    """Partial cooling rates with f_i = f_M,i [1 + a2_i S2(m_i c^2 / 2T_i)], linear in a2_i.

    The same pair integrals as chapman.mixture.hcs.partial_cooling_rates (n = 1), with the
    first-Sonine weights of both partners; terms a2_i a2_j are dropped (Garzó & Dufty,
    PRE 60, 5706 (1999), first Sonine approximation).  a2 = (0, 0) gives the Maxwellian
    rates; for equal species it gives zeta (1 + 3 a2/16).
    """
    area = sphere_area(mix.d)
    out = []
    for i in (0, 1):
        total = mpmath.mpf(0)
        for j in (0, 1):
            mi, mj = mix.mass(i), mix.mass(j)
            lam = mj / (mi + mj) * (1 + mix.restitution(i, j))
            pm = PairMoments(temps[i] / mi, temps[j] / mj, lam, mix.d)
            delta = X1_POST - X1
            e = (pm.expectation(delta)
                 + a2[i] * pm.expectation(delta * _s2_poly(X1, pm.s1, mix.d))
                 + a2[j] * pm.expectation(delta * _s2_poly(X2, pm.s2, mix.d)))
            total += mix.fraction(j) * mix.diameter(i, j) ** (mix.d - 1) * area * mi * e
        out.append(-total / (mix.d * temps[i]))
    return out


def sonine_gamma(d: int, mass_ratio: float, alpha: float, a2_1: float, a2_2: float,
                 x1: float = 0.5) -> float:
    """T1/T2 from zeta_1 = zeta_2 with the first-Sonine corrections at given cumulants a2_i.

    With the cumulants measured in the MD this quantifies the shift of gamma neglected at
    Maxwellian order (the theory's own a2_i would need the coupled Sonine equations).
    """
    mix = BinaryMixture(d, mass_ratio, 1.0, 1.0, 1.0, x1, alpha, alpha, alpha)
    with mpmath.workdps(30):
        xa, xb = mix.fraction(0), mix.fraction(1)
        a2 = (mpmath.mpf(a2_1), mpmath.mpf(a2_2))

        def temps(log_gamma: Any) -> tuple[Any, Any]:
            g = mpmath.exp(log_gamma)
            t2 = 1 / (xa * g + xb)
            return g * t2, t2

        def mismatch(log_gamma: Any) -> Any:
            z1, z2 = sonine_cooling_rates(mix, temps(log_gamma), a2)
            return z1 - z2

        start = math.log(theory_gamma(d, mass_ratio, alpha, x1))
        lg = mpmath.findroot(mismatch, (mpmath.mpf(start) - mpmath.mpf("0.05"),
                                        mpmath.mpf(start) + mpmath.mpf("0.05")),
                             solver="illinois")
        return float(mpmath.exp(lg))


def run_case(d: int, mass_ratio: float, alpha: float, p: dict[str, Any], seed0: int,
             n: int | None = None, n_runs: int | None = None) -> dict[str, Any]:
    """All independent runs (seeds seed0 + j) of one (d, m1/m2, alpha); gamma vs theory."""
    t0 = time.perf_counter()
    n = p["n"][d] if n is None else n
    n_runs = p["runs"][d] if n_runs is None else n_runs
    runs = [one_run(d, n, mass_ratio, 1.0, p["x1"], alpha, p["phi"], seed0 + k,
                    p["coll_per_particle"], p["transient"], p["samples_per_coll"],
                    p["n_blocks"]) for k in range(n_runs)]
    x1 = runs[0]["x1"]
    t1 = np.array([r["t1"] for r in runs])
    t1m = float(t1.mean())
    t1e_runs = float(t1.std(ddof=1) / math.sqrt(len(t1)))
    t1e_blocks = float(math.sqrt(sum(r["t1_block_err"] ** 2 for r in runs)) / len(runs))
    jac = dgamma_dt1(t1m, x1)
    first = float(np.mean([r["t1_first_half"] for r in runs]))
    second = float(np.mean([r["t1_second_half"] for r in runs]))
    theory = theory_gamma(d, mass_ratio, alpha, x1)
    gamma = gamma_of_t1(t1m, x1)
    gerr = jac * t1e_runs
    a2s = np.array([[r["a2_1"], r["a2_2"]] for r in runs])
    a2m = a2s.mean(0)
    a2e = a2s.std(0, ddof=1) / math.sqrt(len(runs))
    g_son = sonine_gamma(d, mass_ratio, alpha, float(a2m[0]), float(a2m[1]), x1)
    # Error of the Sonine-corrected gamma from the a2_i errors (finite differences).
    dg = [sonine_gamma(d, mass_ratio, alpha, float(a2m[0] + a2e[0] * (k == 0)),
                       float(a2m[1] + a2e[1] * (k == 1)), x1) - g_son for k in (0, 1)]
    return dict(
        d=d, mass_ratio=mass_ratio, m1=mass_ratio, m2=1.0, s1=1.0, s2=1.0, x1=x1,
        alpha=alpha, n=n, phi=p["phi"], runs=len(runs),
        seeds=[r["seed"] for r in runs],
        gamma=gamma, gamma_err=gerr, gamma_err_blocks=jac * t1e_blocks,
        gamma_first_half=gamma_of_t1(first, x1), gamma_second_half=gamma_of_t1(second, x1),
        gamma_theory=theory, rel_dev=gamma / theory - 1.0, dev_sigma=(gamma - theory) / gerr,
        a2_1=float(a2m[0]), a2_1_err=float(a2e[0]), a2_2=float(a2m[1]), a2_2_err=float(a2e[1]),
        gamma_sonine=g_son, gamma_sonine_err=float(math.hypot(*dg)),
        cumulant_shift=g_son - theory, rel_dev_sonine=gamma / g_son - 1.0,
        flow_max=max(r["flow_max"] for r in runs),
        density_ratio_max=max(r["density_ratio_max"] for r in runs),
        density_ratio_mean=float(np.mean([r["density_ratio_mean"] for r in runs])),
        collisions=int(sum(r["n_collisions"] for r in runs)),
        per_run=[dict(seed=r["seed"], gamma=gamma_of_t1(r["t1"], x1),
                      gamma_block_err=dgamma_dt1(r["t1"], x1) * r["t1_block_err"],
                      a2_1=r["a2_1"], a2_2=r["a2_2"], flow_max=r["flow_max"],
                      density_ratio_max=r["density_ratio_max"],
                      wall_time_s=r["wall_time_s"]) for r in runs],
        wall_time_s=time.perf_counter() - t0,
    )


def plot(rows: list[dict[str, Any]], path: Path) -> None:
    """Top: gamma vs alpha (theory lines, MD points); bottom: gamma/gamma_Maxwell - 1."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    dims = sorted({r["d"] for r in rows}, reverse=True)
    fig, axes = plt.subplots(2, len(dims), figsize=(5.5 * len(dims), 7), squeeze=False,
                             sharex=True, height_ratios=[3, 2])
    al = np.linspace(0.7, 1.0, 61)
    for col_k, d in enumerate(dims):
        ax, bx = axes[0, col_k], axes[1, col_k]
        for q, col, dx in ((2.0, "C0", -0.004), (4.0, "C1", 0.004)):
            ax.plot(al, [theory_gamma(d, q, a) for a in al], color=col,
                    label=f"Maxwellian theory, m1/m2 = {q:g}")
            sel = [r for r in rows if r["d"] == d and r["mass_ratio"] == q
                   and r["n"] == PARAMS["n"][d]]
            if not sel:
                continue
            x = np.array([r["alpha"] for r in sel])
            g = np.array([r["gamma"] for r in sel])
            ge = np.array([r["gamma_err"] for r in sel])
            th = np.array([r["gamma_theory"] for r in sel])
            gs = np.array([r["gamma_sonine"] for r in sel])
            ax.errorbar(x, g, yerr=ge, fmt="o", color=col, capsize=3,
                        label=f"MD, N = {sel[0]['n']}, m1/m2 = {q:g}")
            bx.errorbar(x + dx, 100 * (g / th - 1), yerr=100 * ge / th, fmt="o", color=col,
                        capsize=3, label=f"MD, m1/m2 = {q:g}")
            bx.plot(x + dx, 100 * (gs / th - 1), "x", color=col, ms=8,
                    label=f"first Sonine at MD a2_i, m1/m2 = {q:g}")
        for r in rows:
            if r["d"] == d and r["n"] != PARAMS["n"][d]:
                bx.errorbar(r["alpha"] + 0.012, 100 * (r["gamma"] / r["gamma_theory"] - 1),
                            yerr=100 * r["gamma_err"] / r["gamma_theory"], fmt="s",
                            mfc="none", color="C1", capsize=3,
                            label=f"MD, N = {r['n']}, m1/m2 = {r['mass_ratio']:g}")
        bx.axhline(0, color="k", lw=0.8)
        ax.set_ylabel("gamma = T1/T2")
        ax.set_title(f"binary HCS, d = {d}, x1 = 1/2, equal sizes, phi = 0.01")
        ax.legend(fontsize=7)
        bx.set_xlabel("alpha")
        bx.set_ylabel("100 (gamma / gamma_Maxwell - 1)")
        bx.legend(fontsize=6, ncol=2)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def dump(out: dict[str, Any]) -> str:
    """The output JSON: one line per header item and per case; per-run values rounded to
    6 significant digits (their errors are ~0.5%)."""
    def short(x: Any) -> Any:
        return float(f"{x:.6g}") if isinstance(x, float) else x

    rows = []
    for r in out["rows"]:
        r = dict(r)
        r["per_run"] = [{k: short(v) for k, v in pr.items()} for pr in r["per_run"]]
        rows.append("  " + json.dumps(r))
    head = [f' "{k}": {json.dumps(v)}' for k, v in out.items() if k != "rows"]
    return "{\n" + ",\n".join(head) + ',\n "rows": [\n' + ",\n".join(rows) + "\n ]\n}\n"


def main(quick: bool = False) -> None:
    p = dict(PARAMS)
    if quick:
        p.update(coll_per_particle=60.0, runs={3: 2, 2: 2})
    t_all = time.perf_counter()
    rows = []
    for k, c in enumerate(p["cases"]):
        # N = 4000: half the runs, the same number of collisions
        n_runs = max(p["runs"][c["d"]] // 2, 2) if "n" in c else None
        row = run_case(c["d"], c["mass_ratio"], c["alpha"], p, p["base_seed"] + 1000 * k,
                       n=c.get("n"), n_runs=n_runs)
        rows.append(row)
        print(json.dumps({key: v for key, v in row.items() if key not in ("per_run", "seeds")}),
              file=sys.stderr)
    out = dict(
        description=DESCRIPTION, script="data/md/make_hcs_binary.py", params=p, quick=quick,
        version=package_version(), python=platform.python_version(),
        machine=platform.processor() or platform.machine(),
        wall_time_s=time.perf_counter() - t_all, rows=rows,
    )
    # --quick (plumbing check) writes to the temporary directory, never over the data.
    here = Path(tempfile.gettempdir()) / "x" if quick else Path(__file__)
    write_text_atomic(here.with_name("hcs_binary.json"), dump(out))
    plot(rows, here.with_name("hcs_binary.png"))
    print(f"wrote {here.with_name('hcs_binary.json')}", file=sys.stderr)


if __name__ == "__main__":
    main(quick="--quick" in sys.argv)
