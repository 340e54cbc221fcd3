r"""Weak-form collision integrals of the inelastic Boltzmann operator (smooth hard disks/spheres).

For test functions psi and one-particle functions phi_M P1, phi_M P2 (P1, P2 polynomials)

    K[P1, P2; psi] = sqrt(2 pi) E_M[ P1(c1) P2(c2) (g.s) Theta(g.s) (psi(c1') - psi(c1)) ],
    c1' = c1 - (1+alpha)/2 (g.s) s,  g = c1 - c2,

with c1, c2 independent reduced Maxwellians and the impact direction fixed to s = e_1
(the integrand is rotationally invariant once tensor indices are contracted, so the
sigma-integral is the constant S_d = 2 pi^(d/2)/Gamma(d/2)). In these units the
collision integral over the BDKS collision frequency nu0 = n T/eta0 is

    int dc psi(c) J*[phi_M P1, phi_M P2](c) = (d+2)/4 K[P1, P2; psi]

(checked by the cooling rate: zeta* = (d+2)(1-alpha^2)/(4d) for the Maxwellian).
Each integral is exact: a polynomial in alpha with rational coefficients, returned as
{power of a2: flint.fmpq_poly in alpha}. The tensor structures use the contractions
c.c' (vectors) and (c.c')^2 - c^2 c'^2/d (traceless tensors).
"""

from __future__ import annotations

from fractions import Fraction
from functools import cache

from flint import fmpq, fmpq_mpoly, fmpq_poly

from chapman.gaussian import parallel_moment, perpendicular_moment
from chapman.sonine import AP, RANK_SCALAR, RANK_VECTOR, A, B, U, V, W

Series = dict[int, fmpq_poly]
"""A quantity polynomial in the fourth cumulant a2: {power of a2: polynomial in alpha}."""

# Squares and dot products of the velocities in the (parallel, perpendicular) split.
X1 = A**2 + U  # c1^2
X2 = B**2 + V  # c2^2
X1_POST = AP**2 + U  # c1'^2
DOT_11POST = A * AP + U  # c1 . c1'
DOT_21POST = B * AP + W  # c2 . c1'
DOT_21 = A * B + W  # c2 . c1


def expectation(integrand: fmpq_mpoly, d: int) -> Series:
    """sqrt(2 pi) E[integrand g Theta(g)] over the reduced Maxwellian pair, sigma = e_1."""
    grouped: dict[tuple[int, int, int, int], fmpq] = {}
    perp_table = _perpendicular_table(d)
    for raw, coeff in zip(integrand.monoms(), integrand.coeffs(), strict=True):
        ea, eb, eap, eu, ev, ew, ex, ea2 = (int(e) for e in raw)
        if ex:
            raise ValueError("collision integrand still contains the one-particle variable x")
        if ew % 2 or (ea + eb + eap) % 2:
            continue  # odd moments vanish
        key = (ea, eb, eap, ea2)
        weight = coeff * perp_table(eu, ev, ew)
        grouped[key] = grouped[key] + weight if key in grouped else weight
    out: Series = {}
    for (ea, eb, eap, ea2), weight in grouped.items():
        if weight != 0:
            term = parallel_moment(ea, eb, eap) * weight
            out[ea2] = out[ea2] + term if ea2 in out else term
    return {k: v for k, v in out.items() if v != 0}


@cache
def _perpendicular_table(d: int):
    @cache
    def moment(i: int, j: int, k: int) -> fmpq:
        value = perpendicular_moment(i, j, k, d)
        return fmpq(value.numerator, value.denominator)

    return moment


def tensor_contractions(rank: int, d: int, trial_on: int) -> tuple[fmpq_mpoly, fmpq_mpoly]:
    """Contracted tensor factors (gain, loss) of trial(c_j) with test(c1'), test(c1)."""
    if rank == RANK_SCALAR:
        return fmpq_mpoly_one(), fmpq_mpoly_one()
    inv_d = fmpq(1, d)
    if trial_on == 1:
        if rank == RANK_VECTOR:
            return DOT_11POST, X1
        return DOT_11POST**2 - inv_d * X1 * X1_POST, (1 - inv_d) * X1**2
    if rank == RANK_VECTOR:
        return DOT_21POST, DOT_21
    return DOT_21POST**2 - inv_d * X2 * X1_POST, DOT_21**2 - inv_d * X2 * X1


def fmpq_mpoly_one() -> fmpq_mpoly:
    return X1 * 0 + 1


@cache
def monomial_integral(i: int, j: int, l: int, rank: int, d: int, trial_on: int) -> fmpq_poly:
    """K[x^i, x^j; T x^l]: the collision integral of monomials in c1^2, c2^2 and c^2.

    Every integral is a combination of these; computing them once per (i, j, l) keeps the
    expansions small (Sonine polynomials would multiply the number of terms per element).
    """
    gain_tensor, loss_tensor = tensor_contractions(rank, d, trial_on)
    weight = X1**i * X2**j
    integrand = weight * (gain_tensor * X1_POST**l - loss_tensor * X1**l)
    return expectation(integrand, d).get(0, fmpq_poly(0))


def _x_terms(poly: fmpq_mpoly) -> list[tuple[int, int, fmpq]]:
    """(power of x, power of a2, coefficient) of a polynomial in x and a2."""
    out = []
    for raw, coeff in poly.terms():
        exps = [int(e) for e in raw]
        if any(e for k, e in enumerate(exps) if k not in (6, 7)):
            raise ValueError("expected a polynomial in x and a2 only")
        out.append((exps[6], exps[7], coeff))
    return out


def collision_integral(
    p1: fmpq_mpoly, p2: fmpq_mpoly, test: fmpq_mpoly, rank: int, d: int, trial_on: int
) -> Series:
    """K[P1, P2; psi] with psi = (rank tensor)(c) test(c^2) and the tensor factor on particle
    ``trial_on`` (1 or 2). p1, p2, test are polynomials in x = c^2 (and a2)."""
    out: Series = {}
    terms2 = _x_terms(p2)
    terms_test = _x_terms(test)
    for i, e1, c1 in _x_terms(p1):
        for j, e2, c2 in terms2:
            for l, e3, c3 in terms_test:
                value = monomial_integral(i, j, l, rank, d, trial_on)
                if value != 0:
                    e = e1 + e2 + e3
                    out[e] = out.get(e, fmpq_poly(0)) + value * (c1 * c2 * c3)
    return {k: v for k, v in out.items() if v != 0}


def series_add(*terms: Series) -> Series:
    out: Series = {}
    for term in terms:
        for k, v in term.items():
            out[k] = out.get(k, fmpq_poly(0)) + v
    return {k: v for k, v in out.items() if v != 0}


def series_scale(term: Series, factor: Fraction | int) -> Series:
    f = fmpq(Fraction(factor).numerator, Fraction(factor).denominator)
    return {k: v * f for k, v in term.items() if v != 0}


def linearized_operator_element(
    reference: fmpq_mpoly, trial: fmpq_mpoly, test: fmpq_mpoly, rank: int, d: int
) -> Series:
    """int psi L*[phi_M trial] dc with L X = -(J[f0, X] + J[X, f0]), f0 = phi_M reference.

    The trial function sits on particle 1 (J[X, f0]) and on particle 2 (J[f0, X]).
    """
    self_part = collision_integral(trial, reference, test, rank, d, trial_on=1)
    cross_part = collision_integral(reference, trial, test, rank, d, trial_on=2)
    return series_scale(series_add(self_part, cross_part), Fraction(-(d + 2), 4))


def tracer_operator_element(
    reference: fmpq_mpoly, trial: fmpq_mpoly, test: fmpq_mpoly, rank: int, d: int
) -> Series:
    """int psi L_t*[phi_M trial] dc with L_t X = -J[X, f0] (tracer colliding with the gas)."""
    part = collision_integral(trial, reference, test, rank, d, trial_on=1)
    return series_scale(part, Fraction(-(d + 2), 4))


def collisional_moment(p1: fmpq_mpoly, p2: fmpq_mpoly, test: fmpq_mpoly, d: int) -> Series:
    """-int psi J*[phi_M p1, phi_M p2] dc for a scalar test function psi(c^2)."""
    return series_scale(collision_integral(p1, p2, test, RANK_SCALAR, d, 1), Fraction(-(d + 2), 4))
