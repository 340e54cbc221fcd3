r"""Tracer diffusion in a granular gas at Sonine order N (the x1 -> 0 limit of a mixture).

A tracer species 1 (mass m1, diameter s1) diffuses through a host gas 2 (m2, s2) in its
homogeneous cooling state; restitution a12 (tracer-host) and a22 (host-host). Reference
states are Maxwellian at the HCS temperatures T1 = gamma T and T (Maxwellian order, as in
``chapman.mixture.hcs``). With f1^(1) = D_vec . grad ln n1 (host uniform),

    (zeta/2) d/dV . (V D_vec) - J_12[D_vec, f2^(0)] = -V f1^(0),   j1 = -D grad n1,

(the drift term is the temperature scaling of D_vec in the cooling state). D_vec =
f1M(V) V sum_k x_k S_k^{(d/2)}(m1 V^2/(2 T1)), k = 0..N-1, Galerkin with V S_l. Physical
units (n, T, masses, diameters as given); D is returned in units of length^2/time.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import mpmath

from chapman.collision import DOT_11POST, X1, X1_POST
from chapman.gaussian import maxwell_moment
from chapman.linalg import to_mpf
from chapman.mixture.hcs import BinaryMixture, temperature_ratio
from chapman.mixture.pair import PairMoments, sphere_area
from chapman.sonine import RANK_VECTOR, sonine, sonine_index, x_coefficients
from chapman.spec import check_order


@dataclass
class TracerDiffusion:
    D: float  # tracer diffusion coefficient at order N
    sequence: list[float] = field(default_factory=list)  # orders 1..N
    gamma: float = 1.0  # T1/T
    zeta: float = 0.0  # cooling rate of the host


def tracer_diffusion(
    d: int,
    m1: float,
    m2: float,
    s1: float,
    s2: float,
    a12: float,
    a22: float,
    order: int,
    n: float = 1.0,
    temperature: float = 1.0,
) -> TracerDiffusion:
    """Tracer diffusion coefficient D (and its sequence in N) in a host at density n, T."""
    check_order(order)
    mix = BinaryMixture(d, m1, m2, s1, s2, 0.0, 1.0, a22, a12)
    hcs = temperature_ratio(mix, n, temperature)
    with mpmath.workdps(30):
        return _solve(mix, hcs, order, mpmath.mpf(n), mpmath.mpf(temperature))


def _solve(mix: BinaryMixture, hcs, order: int, n, temperature) -> TracerDiffusion:
    d = mix.d
    m1, m2 = mix.mass(0), mix.mass(1)
    t1 = hcs.temperature_ratios[0] * temperature
    beta = m1 / (2 * t1)  # x = beta V^2 is the tracer's reduced speed squared
    v01_sq = 1 / beta
    lam = m2 / (m1 + m2) * (1 + mix.restitution(0, 1))
    pair = PairMoments(t1 / m1, temperature / m2, lam, d)
    rate = n * mix.diameter(0, 1) ** (d - 1) * sphere_area(d)  # host density x cross section

    polys = [x_coefficients(sonine(k, sonine_index(d, RANK_VECTOR))) for k in range(order)]
    top = order  # highest power of x in the basis is order - 1
    monomial = [
        [pair.expectation(X1**i * (DOT_11POST * X1_POST**l - X1 * X1**l)) for l in range(top)]
        for i in range(top)
    ]

    def maxwell(power):  # <c^(2 power)>_M of the tracer's reduced Maxwellian
        return to_mpf(maxwell_moment(power, d))

    size = order
    collision = mpmath.matrix(size, size)
    drift = mpmath.matrix(size, size)
    source = mpmath.matrix(size, 1)
    moment = mpmath.matrix(size, 1)
    for l, q in enumerate(polys):
        for k, p in enumerate(polys):
            total = mpmath.mpf(0)
            for i, pi in enumerate(p):
                for j, qj in enumerate(q):
                    if pi and qj:
                        total += to_mpf(pi * qj) * beta ** (i + j) * monomial[i][j]
            collision[l, k] = rate * total
            # -<c^2 (q + 2 c^2 q') p> v01^2 : the drift projected on the test function
            dr = mpmath.mpf(0)
            for i, pi in enumerate(p):
                for j, qj in enumerate(q):
                    if pi and qj:
                        dr -= to_mpf(pi * qj) * (1 + 2 * j) * maxwell(1 + i + j)
            drift[l, k] = dr * v01_sq
        source[l] = -v01_sq * sum((to_mpf(qj) * maxwell(1 + j) for j, qj in enumerate(q)), 0)
    for k, p in enumerate(polys):
        moment[k] = v01_sq * sum((to_mpf(pi) * maxwell(1 + i) for i, pi in enumerate(p)), 0)

    zeta = mpmath.mpf(hcs.zeta)
    sequence = []
    for size_n in range(1, order + 1):
        op = zeta / 2 * drift[:size_n, :size_n] - collision[:size_n, :size_n]
        x = mpmath.lu_solve(op, source[:size_n, 0])
        value = -sum((x[k] * moment[k] for k in range(size_n)), mpmath.mpf(0)) / d
        sequence.append(float(value))
    return TracerDiffusion(sequence[-1], sequence, hcs.temperature_ratios[0], hcs.zeta)
