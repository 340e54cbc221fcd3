r"""Sonine polynomials and Maxwellian averages in the reduced variable x = c^2.

S_k^{(a)}(x) = L_k^{(a)}(x) = sum_j (-1)^j binom(k+a, k-j) x^j / j!  (generalised
Laguerre), with a = d/2 - 1 for scalars, d/2 for vectors c S(x), d/2 + 1 for
traceless tensors (c_i c_j - delta_ij c^2/d) S(x). They are orthogonal with respect
to the reduced Maxwellian phi_M = pi^(-d/2) exp(-c^2) and the rank's tensor factor.

Polynomials in x (and in the fourth cumulant a2, kept as the symbol ``A2``) are
``flint.fmpq_mpoly`` elements of the single context ``CTX`` shared with the
collision integrals.
"""

from __future__ import annotations

from fractions import Fraction

from flint import fmpq, fmpq_mpoly, fmpq_mpoly_ctx

from chapman.gaussian import maxwell_moment

VARIABLES = ("a", "b", "ap", "U", "V", "W", "x", "A2")
CTX = fmpq_mpoly_ctx.get(VARIABLES, "lex")
A, B, AP, U, V, W, X, A2 = CTX.gens()
_X_INDEX = VARIABLES.index("x")
_A2_INDEX = VARIABLES.index("A2")

RANK_SCALAR, RANK_VECTOR, RANK_TENSOR = 0, 1, 2


def binom_fraction(top: Fraction, k: int) -> Fraction:
    out = Fraction(1)
    for i in range(k):
        out = out * (top - i) / (i + 1)
    return out


def sonine(k: int, a: Fraction) -> fmpq_mpoly:
    """S_k^{(a)}(x) as a polynomial in x."""
    out = CTX.from_dict({})
    fact = 1
    for j in range(k + 1):
        if j:
            fact *= j
        c = binom_fraction(a + k, k - j) * Fraction((-1) ** j, fact)
        out += fmpq(c.numerator, c.denominator) * X**j
    return out


def sonine_index(d: int, rank: int) -> Fraction:
    return Fraction(d, 2) - 1 + rank


def hcs_polynomial(d: int) -> fmpq_mpoly:
    """phi0/phi_M = 1 + a2 S_2(x): the HCS reference distribution to the fourth cumulant."""
    return 1 + A2 * sonine(2, sonine_index(d, RANK_SCALAR))


def derivative_x(poly: fmpq_mpoly) -> fmpq_mpoly:
    return poly.derivative(_X_INDEX)


def maxwell_average(poly: fmpq_mpoly, d: int) -> dict[int, Fraction]:
    """<poly(x, A2)>_M as {power of a2: rational}."""
    out: dict[int, Fraction] = {}
    for raw, coeff in poly.terms():
        exps = [int(e) for e in raw]
        if any(e for i, e in enumerate(exps) if i not in (_X_INDEX, _A2_INDEX)):
            raise ValueError("Maxwell average of a polynomial in collision variables")
        value = Fraction(int(coeff.p), int(coeff.q)) * maxwell_moment(exps[_X_INDEX], d)
        out[exps[_A2_INDEX]] = out.get(exps[_A2_INDEX], Fraction(0)) + value
    return out


def x_coefficients(poly: fmpq_mpoly) -> list[Fraction]:
    """Coefficients of a polynomial in x alone, by power."""
    out: dict[int, Fraction] = {}
    for raw, c in zip(poly.monoms(), poly.coeffs(), strict=True):
        out[int(raw[_X_INDEX])] = Fraction(int(c.p), int(c.q))
    return [out.get(i, Fraction(0)) for i in range(max(out, default=0) + 1)]


def substitute_x(poly: fmpq_mpoly, value: fmpq_mpoly) -> fmpq_mpoly:
    """poly(x -> value), e.g. x -> a^2 + U for particle 1 before the collision."""
    gens = list(CTX.gens())
    gens[_X_INDEX] = value
    return poly.compose(*gens)
