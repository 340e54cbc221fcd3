"""Measurements: temperature, fourth cumulant, HCS fits with block errors, profiles.

Units as in :mod:`sim.state` (k_B = 1, T = m <c^2>/d).  HCS reduced quantities follow
Brey, Dufty, Kim & Santos, PRE 58, 4638 (1998): nu0 = n T / eta0, zeta* = zeta/nu0,
D* = n m D / eta0, scaled time ds = nu0(t) dt.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import cache
from typing import TYPE_CHECKING

import numpy as np

from sim import events as ev
from sim.scenes import eta0_coef
from sim.state import SimState

if TYPE_CHECKING:
    from coeffs_generated import Coefficients


def temperature(v: np.ndarray, m: np.ndarray) -> float:
    """Granular temperature m <|v - u|^2>/d with u the mass-weighted mean velocity."""
    u = (m[:, None] * v).sum(0) / m.sum()
    c = v - u
    return float((m * (c * c).sum(1)).sum() / (v.shape[0] * v.shape[1]))


def fourth_cumulant(v: np.ndarray) -> float:
    """a2 = d <c^4> / ((d+2) <c^2>^2) - 1 (velocities relative to the mean)."""
    d = v.shape[1]
    c2 = ((v - v.mean(0)) ** 2).sum(1)
    return float(d * np.mean(c2 * c2) / ((d + 2) * np.mean(c2) ** 2) - 1.0)


#: flow_energy_ratio above which an HCS run is taken to have sheared or clustered (a
#: homogeneous gas gives about 1-2.5 with the default binning).
FLOW_MAX = 3.0


def flow_energy_ratio(r: np.ndarray, v: np.ndarray, box: np.ndarray, nb: int = 2) -> float:
    """Kinetic energy of coarse-cell momenta over its value for uncorrelated velocities.

    The box is cut in nb^d cells; for a homogeneous gas the ratio is about 1 (pure noise),
    a growing shear or clustering mode makes it >> 1.
    """
    n, d = r.shape
    idx = np.zeros(n, dtype=np.int64)
    for k in range(d):
        ck = np.clip((r[:, k] % box[k]) / box[k] * nb, 0, nb - 1).astype(np.int64)
        idx = idx * nb + ck
    c = v - v.mean(0)
    ncell = nb**d
    cnt = np.bincount(idx, minlength=ncell).astype(float)
    flow = 0.0
    for k in range(d):
        p = np.bincount(idx, weights=c[:, k], minlength=ncell)
        ok = cnt > 0
        flow += float((p[ok] ** 2 / cnt[ok]).sum())
    thermal = float((c * c).sum())
    occupied = int((cnt > 0).sum())
    return flow / thermal * n / (d * occupied) * d


@dataclass
class HCSSeries:
    """Time series sampled every fixed number of collisions during an HCS run."""

    coll_per_particle: list[float] = field(default_factory=list)
    t: list[float] = field(default_factory=list)
    s: list[float] = field(default_factory=list)
    T: list[float] = field(default_factory=list)
    a2: list[float] = field(default_factory=list)
    msd: list[float] = field(default_factory=list)
    flow: list[float] = field(default_factory=list)

    def sample(self, st: SimState) -> None:
        r, v = st.synced()
        self.coll_per_particle.append(2.0 * st.acc[ev.AC_NPAIR] / st.n)
        self.t.append(st.time)
        self.s.append(float(st.acc[ev.AC_S]))
        self.T.append(temperature(v, st.m))
        self.a2.append(fourth_cumulant(v))
        dr = st.unwrapped() - st.r0
        self.msd.append(float(np.mean((dr * dr).sum(1))))
        self.flow.append(flow_energy_ratio(r, v, st.L))

    def arrays(self) -> dict[str, np.ndarray]:
        return {k: np.asarray(getattr(self, k)) for k in
                ("coll_per_particle", "t", "s", "T", "a2", "msd", "flow")}


def block_mean(x: np.ndarray, n_blocks: int) -> tuple[float, float]:
    """Mean and one-standard-deviation error from n_blocks contiguous block means."""
    x = np.asarray(x, dtype=float)
    nb = min(n_blocks, len(x))
    if nb < 2:
        return float(x.mean()), float("nan")
    blocks = np.array([b.mean() for b in np.array_split(x, nb)])
    return float(blocks.mean()), float(blocks.std(ddof=1) / math.sqrt(nb))


def block_samples_needed(n_blocks: int) -> int:
    """Samples after the transient that :func:`hcs_analysis` needs: two per block (a slope
    each) and one more."""
    return 2 * n_blocks + 1


def samples_after_transient(series: HCSSeries, transient: float) -> int:
    """Samples of ``series`` taken at or after ``transient`` collisions per particle (the ones
    :func:`hcs_analysis` keeps)."""
    return int((np.asarray(series.coll_per_particle) >= transient).sum())


def hcs_analysis(series: HCSSeries, d: int, density: float, m: float = 1.0,
                 sigma: float = 1.0, transient: float = 5.0, n_blocks: int = 10) -> dict:
    """zeta*, a2 and D* of an HCS series, each with a block-average error.

    Samples before ``transient`` collisions per particle are dropped.  zeta* is the
    slope -d ln T/ds per block, a2 the block mean, D* from the slope of the MSD in s:
    d<dr^2>/ds = 2 d D* T/(m nu0^2) (T/nu0^2 is constant in the HCS).
    """
    a = series.arrays()
    keep = a["coll_per_particle"] >= transient
    kept, need = samples_after_transient(series, transient), block_samples_needed(n_blocks)
    if kept < need:
        raise ValueError(f"too few samples after the transient for the block analysis: {kept} "
                         f"after {transient:g} collisions per particle, {need} needed (a "
                         "longer run or a shorter transient)")
    s = a["s"][keep]
    lt = np.log(a["T"][keep])
    msd = a["msd"][keep]
    nu0 = density * sigma ** (d - 1) * np.sqrt(a["T"][keep] / m) / eta0_coef(d)
    scale = a["T"][keep] / (m * nu0**2)
    edges = np.linspace(0, len(s) - 1, n_blocks + 1).round().astype(int)
    zb, db = [], []
    for b in range(n_blocks):
        i0, i1 = edges[b], edges[b + 1]
        zb.append(-(lt[i1] - lt[i0]) / (s[i1] - s[i0]))
        db.append((msd[i1] - msd[i0]) / (s[i1] - s[i0]) / (2 * d * scale[i0:i1 + 1].mean()))
    zb = np.array(zb)
    db = np.array(db)
    a2m, a2e = block_mean(a["a2"][keep], n_blocks)
    return dict(
        zeta=float(zb.mean()), zeta_err=float(zb.std(ddof=1) / math.sqrt(n_blocks)),
        a2=a2m, a2_err=a2e,
        D=float(db.mean()), D_err=float(db.std(ddof=1) / math.sqrt(n_blocks)),
        flow_max=float(a["flow"].max()),
    )


def chi_contact(d: int, phi: float) -> float:
    """Pair correlation at contact: Carnahan-Starling (3D), Henderson (2D)."""
    if d == 3:
        return (1 - phi / 2) / (1 - phi) ** 3
    return (1 - 7 * phi / 16) / (1 - phi) ** 2


@cache
def _first_sonine(d: int) -> Coefficients:
    """The generated first-Sonine (order 1, Maxwellian reference) coefficients of dimension d.

    Imported on first use: compiling the numba module is not needed to run the MD."""
    import coeffs_generated

    return coeffs_generated.mono(d=d, order=1, weight="maxwell")


def a2_sonine(d: int, alpha: float) -> float:
    """First-Sonine a2 of the HCS (van Noije & Ernst, Granular Matter 1, 57 (1998)), from the
    generated code (``coeffs_generated.mono_d{d}_o1_maxwell``); d = 2 or 3."""
    return float(_first_sonine(d).hcs_a2(float(alpha)))


def zeta_sonine(d: int, alpha: float) -> float:
    """zeta* = (d+2)/(4d) (1 - alpha^2) (1 + 3 a2/16), same approximation, reference and
    source as :func:`a2_sonine`."""
    return float(_first_sonine(d).cooling_rate(float(alpha)))


def shear_length(d: int, alpha: float, density: float, sigma: float = 1.0) -> float:
    """Conservative estimate of the box side above which the HCS shear mode is unstable.

    Linear hydrodynamics: transverse modes grow if zeta/2 > nu k^2 with nu = eta/(m n);
    in BDKS units k_c = n sigma^(d-1) sqrt(zeta*/(2 eta*)) / K (eta0 = K sqrt(mT)/
    sigma^(d-1)).  eta* = 1 is used: the inelastic eta* > 1, so the true length is longer.
    """
    if alpha >= 1:
        return float("inf")
    kc = density * sigma ** (d - 1) * math.sqrt(zeta_sonine(d, alpha) / 2) / eta0_coef(d)
    return 2 * math.pi / kc


@dataclass
class Profiles:
    """Time-averaged profiles along the vertical axis, optionally split into parts.

    Parts: compartments (``split_x``: left/right of x = split_x), species
    (``by_species``) or any labelling passed to :meth:`sample` (e.g. phase bins).
    """

    dz: float
    nbins: int
    area: float
    split_x: float | None = None
    by_species: bool = False
    n_parts: int = 1
    z0: float = 0.0
    n_samples: int = 0
    sums: np.ndarray = field(default_factory=lambda: np.zeros(0))
    samples_per_part: np.ndarray = field(default_factory=lambda: np.zeros(0))

    def __post_init__(self) -> None:
        # Per part and bin: count, m, m v_x, m v_z, m v_x^2, m v_z^2, m v_x v_z, m v^2, m v_y^2
        if self.split_x is not None:
            self.n_parts = max(self.n_parts, 2)
        self.sums = np.zeros((self.n_parts, self.nbins, 9))
        self.samples_per_part = np.zeros(self.n_parts)

    def sample(self, st: SimState, part: np.ndarray | int | None = None) -> None:
        """Add the configuration at ``st.time``; ``part``: label per particle or one label."""
        r, v = st.synced()
        d = st.d
        z = r[:, d - 1]
        b = np.floor((z - self.z0) / self.dz).astype(np.int64)
        ok = (b >= 0) & (b < self.nbins)
        if part is None:
            if self.split_x is not None:
                part = (r[:, 0] >= self.split_x).astype(np.int64)
            elif self.by_species:
                part = st.sp
            else:
                part = 0
        if np.isscalar(part):
            self.samples_per_part[int(part)] += 1
            part = np.full(st.n, int(part), np.int64)
        else:
            self.samples_per_part += 1
        m = st.m
        vx = v[:, 0]
        vz = v[:, d - 1]
        vy2 = v[:, 1] ** 2 if d == 3 else np.zeros(st.n)
        cols = [np.ones(st.n), m, m * vx, m * vz, m * vx * vx, m * vz * vz, m * vx * vz,
                m * (v * v).sum(1), m * vy2]
        for c, col in enumerate(cols):
            np.add.at(self.sums[:, :, c], (part[ok], b[ok]), col[ok])
        self.n_samples += 1

    def result(self, d: int) -> dict[str, np.ndarray]:
        """n, u_z, T, T_x, T_z, P_xx, P_zz, P_xz per bin (arrays of shape (parts, bins))."""
        s = self.sums / np.maximum(self.samples_per_part, 1)[:, None, None]
        vol = self.area * self.dz
        with np.errstate(invalid="ignore", divide="ignore"):
            cnt = s[..., 0]
            mass = s[..., 1]
            ux = s[..., 2] / mass
            uz = s[..., 3] / mass
            pxx = (s[..., 4] - mass * ux * ux) / vol
            pzz = (s[..., 5] - mass * uz * uz) / vol
            pxz = (s[..., 6] - mass * ux * uz) / vol
            n = cnt / vol
            tx = pxx / n
            tz = pzz / n
            e = (s[..., 7] - mass * (ux * ux + uz * uz)) / vol
            temp = e / (d * n)
        z = self.z0 + (np.arange(self.nbins) + 0.5) * self.dz
        return dict(z=z, n=n, u_z=uz, T=temp, T_x=tx, T_z=tz, P_xx=pxx, P_zz=pzz, P_xz=pxz)
