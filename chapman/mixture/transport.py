r"""Navier–Stokes coefficients of a dilute binary granular mixture at Sonine order N.

Framework of Garzó & Dufty, Phys. Fluids 14, 1476 (2002): hydrodynamic fields x1, p, T, u;
f_i^(1) = A_i . grad x1 + B_i . grad p + C_i . grad T + D_i : grad u, and

    j1 = m1 int V f_1^(1) = -(m1 m2 n/rho) D grad x1 - (rho/p) D_p grad p - (rho/T) D' grad T,
    q  = sum_i int (m_i/2) V^2 V f_i^(1) = -T^2 D'' grad x1 - L grad p - lambda grad T,
    P  = p I - eta (grad u + grad u^T - (2/d) I div u).

Re-derived here (docs/mixture.md) from the first-order Chapman–Enskog equation with the
scalings A ~ T^0, B ~ 1/p, C ~ 1/T, D ~ T^(-1/2) (times the shape in V/v0) and the
time derivatives of the gradients in the HCS (d_t p = -zeta p, d_t T = -zeta T):

    A: (zeta/2) d.(V A)                          + L A = S_x + zeta dln(zeta)/dx1 (p B + T C)
    B: (zeta/2) d.(V B) - zeta B - (T zeta/p) C  + L B = S_p
    C: (zeta/2) d.(V C) + (zeta/2) C + (p zeta/2T) B + L C = S_T
    D: (zeta/2) d.(V D) + (zeta/2) D             + L D = S_u

with L_i X = -sum_j (J_ij[X_i, f_j0] + J_ij[f_i0, X_j]) and the sources from
-(D_t^(1) + V . grad) f_i^(0), including the x1-dependence of the HCS temperature ratio.
Reference states: Maxwellians at the HCS partial temperatures (Maxwellian order, as in
``chapman.mixture.hcs``). Sonine order N: vector unknowns V S_k^{(d/2)}(m_i V^2/2T_i),
k = 0..N, per species, with the total momentum constrained to zero (this holds the
first approximation of the heat flux and the (N+1)-th of diffusion); tensor unknowns
R(V) S_k^{(d/2+1)}, k = 0..N-1. Galerkin with the same functions. Physical units.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from fractions import Fraction
from functools import cached_property

import mpmath

from chapman.collision import X1, X1_POST, X2, tensor_contractions
from chapman.gaussian import maxwell_moment
from chapman.linalg import to_mpf
from chapman.mixture.hcs import BinaryMixture, hcs_state
from chapman.mixture.pair import PairMoments, sphere_area
from chapman.sonine import RANK_TENSOR, RANK_VECTOR, sonine, sonine_index, x_coefficients
from chapman.spec import check_choice, check_order

KEYS = ("D", "Dp", "Dprime", "Ddoubleprime", "L", "lambda", "eta")


@dataclass
class MixtureState:
    """The HCS of the mixture at (n, T) with the x1-derivatives the sources need."""

    mix: BinaryMixture
    n: mpmath.mpf
    temperature: mpmath.mpf
    temps: tuple
    zeta: mpmath.mpf
    dlog_gamma: tuple  # d ln(T_i/T)/dx1
    dlog_zeta: mpmath.mpf

    @staticmethod
    def build(mix: BinaryMixture, n, temperature) -> MixtureState:
        n, temperature = mpmath.mpf(n), mpmath.mpf(temperature)
        t1, t2, zeta = hcs_state(mix, n, temperature)

        def at(x1):
            return hcs_state(replace(mix, x1=x1), n, temperature)

        x1 = mpmath.mpf(mix.x1)
        h = mpmath.mpf(10) ** (-8)
        lo, hi = max(x1 - h, mpmath.mpf(0)), min(x1 + h, mpmath.mpf(1))
        a, b = at(lo), at(hi)
        step = hi - lo
        dlog_gamma = tuple((mpmath.log(b[i]) - mpmath.log(a[i])) / step for i in (0, 1))
        dlog_zeta = (mpmath.log(b[2]) - mpmath.log(a[2])) / step if zeta else mpmath.mpf(0)
        return MixtureState(mix, n, temperature, (t1, t2), zeta, dlog_gamma, dlog_zeta)

    def number(self, i: int):
        return self.n * self.mix.fraction(i)

    def beta(self, i: int):
        """m_i/(2 T_i): the species' reduced speed squared is beta_i V^2."""
        return self.mix.mass(i) / (2 * self.temps[i])


class MixtureSystem:
    """Galerkin matrices of the mixture at one state, for one tensor rank."""

    def __init__(self, state: MixtureState, rank: int, terms: int) -> None:
        self.state, self.rank, self.terms = state, rank, terms
        d = state.mix.d
        self.polys = [x_coefficients(sonine(k, sonine_index(d, rank))) for k in range(terms)]

    @cached_property
    def _pairs(self):
        st, mix = self.state, self.state.mix
        out = {}
        for i in (0, 1):
            for j in (0, 1):
                mi, mj = mix.mass(i), mix.mass(j)
                lam = mj / (mi + mj) * (1 + mix.restitution(i, j))
                out[i, j] = PairMoments(st.temps[i] / mi, st.temps[j] / mj, lam, mix.d)
        return out

    def _monomials(self, i: int, j: int, trial_on: int):
        """E[g Theta (trial x^a)(test contraction with x^b)] for the ordered pair (i, j)."""
        key = (i, j, trial_on)
        cache = self.__dict__.setdefault("_mono", {})
        if key not in cache:
            gain, loss = tensor_contractions(self.rank, self.state.mix.d, trial_on)
            base = X1 if trial_on == 1 else X2
            pair = self._pairs[i, j]
            cache[key] = [
                [
                    pair.expectation(base**a * (gain * X1_POST**b - loss * X1**b))
                    for b in range(self.terms)
                ]
                for a in range(self.terms)
            ]
        return cache[key]

    def _element(self, i, j, trial_on, k, l, trial_species):
        """sum over monomials of S_k(beta_t x_t) S_l(beta_i x1): one collision integral."""
        table = self._monomials(i, j, trial_on)
        beta_trial = self.state.beta(trial_species)
        beta_test = self.state.beta(i)
        total = mpmath.mpf(0)
        for a, pa in enumerate(self.polys[k]):
            for b, qb in enumerate(self.polys[l]):
                if pa and qb:
                    total += to_mpf(pa * qb) * beta_trial**a * beta_test**b * table[a][b]
        return total

    @cached_property
    def collision(self) -> mpmath.matrix:
        """int psi_{i,l} . (L X)_i for X the trial function (j, k): blocks [i][j]."""
        st, mix = self.state, self.state.mix
        t = self.terms
        out = mpmath.matrix(2 * t, 2 * t)
        area = sphere_area(mix.d)
        for i in (0, 1):
            for l in range(t):
                for k in range(t):
                    own = mpmath.mpf(0)
                    for j in (0, 1):  # J_ij[X_i, f_j0]
                        weight = st.number(i) * st.number(j) * mix.diameter(i, j) ** (mix.d - 1)
                        own += weight * area * self._element(i, j, 1, k, l, i)
                    weight_ii = st.number(i) ** 2 * mix.diameter(i, i) ** (mix.d - 1)
                    own += weight_ii * area * self._element(i, i, 2, k, l, i)  # J_ii[f_i0, X_i]
                    out[i * t + l, i * t + k] = -own
                    j = 1 - i  # J_ij[f_i0, X_j]
                    weight = st.number(i) * st.number(j) * mix.diameter(i, j) ** (mix.d - 1)
                    out[i * t + l, j * t + k] = -weight * area * self._element(i, j, 2, k, l, j)
        return out

    def _average(self, i, weight_power, poly_l, poly_k, factor=None):
        """<c^(2 weight_power) p_l p_k>_M (factor(b) multiplies the test monomial b)."""
        d = self.state.mix.d
        total = mpmath.mpf(0)
        for a, pa in enumerate(poly_k):
            for b, qb in enumerate(poly_l):
                if pa and qb:
                    f = 1 if factor is None else factor(b)
                    total += to_mpf(pa * qb) * f * to_mpf(maxwell_moment(weight_power + a + b, d))
        return total

    def _scale(self, i):
        """n_i v0i^(2 r) with v0i^2 = 1/beta_i: the dimension of int psi . X."""
        return self.state.number(i) * (1 / self.state.beta(i)) ** self.rank

    def _block_diagonal(self, test_factor=None) -> mpmath.matrix:
        """sum over species of <T:T S_l S_k (test_factor)> n_i v0i^(2r): per-species blocks."""
        t = self.terms
        out = mpmath.matrix(2 * t, 2 * t)
        d = self.state.mix.d
        tt = Fraction(1) if self.rank == RANK_VECTOR else Fraction(d - 1, d)
        for i in (0, 1):
            for l in range(t):
                for k in range(t):
                    avg = self._average(i, self.rank, self.polys[l], self.polys[k], test_factor)
                    out[i * t + l, i * t + k] = to_mpf(tt) * self._scale(i) * avg
        return out

    @cached_property
    def mass(self) -> mpmath.matrix:
        """int psi . X."""
        return self._block_diagonal()

    @cached_property
    def drift(self) -> mpmath.matrix:
        """int psi . d/dV.(V X) = -int X (V . d/dV) psi, with (V . d/dV) V^r x^b = (r + 2b)."""
        return -self._block_diagonal(lambda b: self.rank + 2 * b)

    def moment(self, i: int, power: int, l: int):
        """<c^(2 power) S_l>_M of species i (power counts the tensor factor)."""
        return self._average(i, power, [Fraction(1)], self.polys[l])


@dataclass
class MixtureTransport:
    values: dict
    gamma: float
    zeta: float
    order: int
    converged: bool | None = None
    reasons: list | None = None


def mixture_transport(
    mix: BinaryMixture,
    order: int,
    n: float = 1.0,
    temperature: float = 1.0,
    rtol: float | None = None,
    scheme: str = "galerkin",
) -> MixtureTransport:
    """D, D_p, D', D'', L, lambda, eta (physical units, Garzó–Dufty definitions).

    ``scheme='first-sonine'`` (order 1 only) decouples the mass flux (k = 0) from the heat
    flux (k = 1): the first Sonine approximation of the literature, in which elastic thermal
    diffusion vanishes; 'galerkin' (default) solves the full coupled system at order N.

    With ``rtol``, the order-N values are compared with order N+1 (N = 1) or N-1 and
    ``converged`` says whether every coefficient changed by less than rtol (relative to the
    largest of the diffusion or heat coefficients, so that vanishing ones do not count).
    """
    check_order(order)
    check_choice(scheme, SCHEMES, "scheme")
    if scheme == "first-sonine" and order != 1:
        raise ValueError(f"scheme='first-sonine' is the order-1 approximation; got order={order}")
    with mpmath.workdps(30):
        state = MixtureState.build(mix, n, temperature)
        values = _solve(state, order, scheme)
        other = _solve(state, order + 1 if order == 1 else order - 1) if rtol else None
    t1, t2 = state.temps
    result = MixtureTransport(
        {k: float(v) for k, v in values.items()}, float(t1 / t2), float(state.zeta), order
    )
    if other is not None:
        result.reasons = []
        groups = (("D", "Dp", "Dprime"), ("Ddoubleprime", "L", "lambda"), ("eta",))
        for group in groups:
            scale = max(abs(values[k]) for k in group)
            for key in group:
                change = abs(values[key] - other[key]) / scale if scale else 0
                if change > rtol:
                    result.reasons.append(f"{key}: relative change {float(change):.2g}")
        result.converged = not result.reasons
    return result


SCHEMES = ("galerkin", "first-sonine")


def _linear_solve(op, rhs, terms: int, scheme: str):
    """Solve op x = rhs; 'first-sonine' (order 1 only): the mass-flux part (k = 0 rows and
    columns) alone, then the k = 1 part with the k = 0 solution as a given source - the
    first approximation of Chapman–Cowling / Garzó–Dufty for diffusion and heat flux."""
    if scheme == "galerkin":
        return mpmath.lu_solve(op, rhs)
    first = [r for r in range(op.rows) if r % terms == 0]
    second = [r for r in range(op.rows) if r % terms != 0]

    def sub(matrix, rows, cols):
        return mpmath.matrix([[matrix[r, c] for c in cols] for r in rows])

    x0 = mpmath.lu_solve(sub(op, first, first), sub(rhs, first, [0]))
    rhs1 = sub(rhs, second, [0]) - sub(op, second, first) * x0
    x1 = mpmath.lu_solve(sub(op, second, second), rhs1)
    out = mpmath.matrix(op.rows, 1)
    for i, r in enumerate(first):
        out[r] = x0[i]
    for i, r in enumerate(second):
        out[r] = x1[i]
    return out


def _solve(state: MixtureState, order: int, scheme: str = "galerkin") -> dict:
    mix, d = state.mix, state.mix.d
    vec = MixtureSystem(state, RANK_VECTOR, order + 1)
    ten = MixtureSystem(state, RANK_TENSOR, order)
    t = vec.terms
    zeta, p, temp = state.zeta, state.n * state.temperature, state.temperature
    rho = state.number(0) * mix.mass(0) + state.number(1) * mix.mass(1)
    big = 2 * t

    def projected(i, func):
        """Sources: sum of <c^2 c^(2b) ...> terms for each test l of species i."""
        return [func(l) for l in range(t)]

    src_x, src_p, src_t = mpmath.matrix(big, 1), mpmath.matrix(big, 1), mpmath.matrix(big, 1)
    for i in (0, 1):
        ni, v2 = state.number(i), 1 / state.beta(i)
        dn = state.n if i == 0 else -state.n
        for l in range(t):
            c2 = vec.moment(i, 1, l)  # <c^2 S_l>
            c4 = vec.moment(i, 2, l)  # <c^4 S_l>
            # S_x = -V [dn_i/dx1 F - (1/2) n_i dln gamma_i/dx1 d.(V F)], d.(V F) = (d - 2c^2) F
            src_x[i * t + l] = -v2 * (dn * c2 - ni * state.dlog_gamma[i] / 2 * (d * c2 - 2 * c4))
            # S_p = -V f_i (1/p - m_i/(T_i rho))
            src_p[i * t + l] = -ni * v2 * c2 * (1 / p - mix.mass(i) / (state.temps[i] * rho))
            # S_T = (V/T) f_i (1 + (d - 2c^2)/2)
            src_t[i * t + l] = ni * v2 / temp * ((1 + mpmath.mpf(d) / 2) * c2 - c4)
    lin = vec.collision + zeta / 2 * vec.drift
    mass = vec.mass
    # B and C together: [[lin - zeta M, -(T zeta/p) M], [(p zeta/2T) M, lin + zeta/2 M]]
    op_bc = mpmath.matrix(2 * big, 2 * big)
    for r in range(big):
        for c in range(big):
            op_bc[r, c] = lin[r, c] - zeta * mass[r, c]
            op_bc[r, big + c] = -(temp * zeta / p) * mass[r, c]
            op_bc[big + r, c] = (p * zeta / (2 * temp)) * mass[r, c]
            op_bc[big + r, big + c] = lin[r, c] + zeta / 2 * mass[r, c]
    rhs_bc = mpmath.matrix(2 * big, 1)
    for r in range(big):
        rhs_bc[r], rhs_bc[big + r] = src_p[r], src_t[r]
    constraint_rows = (t, big + t)  # species 2, k = 0 of B and of C
    _impose_momentum(op_bc, rhs_bc, state, vec, constraint_rows, blocks=(0, big))
    sol_bc = _linear_solve(op_bc, rhs_bc, t, scheme)
    x_b = mpmath.matrix([sol_bc[r] for r in range(big)])
    x_c = mpmath.matrix([sol_bc[big + r] for r in range(big)])
    rhs_a = src_x + zeta * state.dlog_zeta * (p * (mass * x_b) + temp * (mass * x_c))
    op_a = lin.copy()
    _impose_momentum(op_a, rhs_a, state, vec, (t,), blocks=(0,))
    x_a = _linear_solve(op_a, rhs_a, t, scheme)

    # tensor
    ten_op = ten.collision + zeta / 2 * ten.drift + zeta / 2 * ten.mass
    tt = ten.terms
    src_u = mpmath.matrix(2 * tt, 1)
    for i in (0, 1):
        for l in range(tt):
            # S_u = -2 beta_i f_i R(V): projection -2 beta_i n_i v0^4 (d-1)/d <c^4 S_l>
            src_u[i * tt + l] = (
                -2
                * state.beta(i)
                * state.number(i)
                / state.beta(i) ** 2
                * mpmath.mpf(d - 1)
                / d
                * ten.moment(i, 2, l)
            )
    x_d = mpmath.lu_solve(ten_op, src_u)

    def flux_mass(x):  # m1 int V . X_1 (only k = 0 carries momentum)
        return mix.mass(0) * state.number(0) / state.beta(0) * vec.moment(0, 1, 0) * x[0]

    def flux_heat(x):  # sum_i int (m_i/2) V^2 V . X_i = sum_i n_i T_i v0i^2 <c^4 S_k> x_ik
        total = mpmath.mpf(0)
        for i in (0, 1):
            for k in range(t):
                total += (
                    state.number(i)
                    * state.temps[i]
                    / state.beta(i)
                    * vec.moment(i, 2, k)
                    * x[i * t + k]
                )
        return total

    eta = mpmath.mpf(0)
    for i in (0, 1):
        for k in range(tt):
            eta += (
                mix.mass(i)
                * state.number(i)
                / state.beta(i) ** 2
                * mpmath.mpf(d - 1)
                / d
                * ten.moment(i, 2, k)
                * x_d[i * tt + k]
            )
    n, m1, m2 = state.n, mix.mass(0), mix.mass(1)
    return {
        "D": -flux_mass(x_a) * rho / (d * m1 * m2 * n),
        "Dp": -flux_mass(x_b) * p / (d * rho),
        "Dprime": -flux_mass(x_c) * temp / (d * rho),
        "Ddoubleprime": -flux_heat(x_a) / (d * temp**2),
        "L": -flux_heat(x_b) / d,
        "lambda": -flux_heat(x_c) / d,
        "eta": -eta / ((d - 1) * (d + 2)),
    }


def _impose_momentum(op, rhs, state, vec, rows, blocks) -> None:
    """Replace the species-2 k = 0 equation of each block by sum_i m_i int V . X_i = 0.

    The two k = 0 equations are dependent (collisions conserve momentum), so one of them
    carries no information and is exchanged for the solubility condition.
    """
    t = vec.terms
    for row, offset in zip(rows, blocks, strict=True):
        for c in range(op.cols):
            op[row, c] = 0
        for i in (0, 1):
            weight = state.mix.mass(i) * state.number(i) / state.beta(i) * vec.moment(i, 1, 0)
            op[row, offset + i * t] = weight
        rhs[row] = 0
