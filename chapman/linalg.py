"""Linear systems of the Sonine engine: exact over Q(alpha) and numeric at given alpha.

Matrix elements are polynomials in alpha with rational coefficients (``flint.fmpq_poly``);
the exact path solves over the field of rational functions (``RationalFunction``), the
numeric path evaluates the polynomials with mpmath and solves in multiprecision.
"""

from __future__ import annotations

from dataclasses import dataclass

import mpmath
from flint import fmpq, fmpq_poly


@dataclass(frozen=True)
class RationalFunction:
    """num/den in alpha, reduced, den with leading coefficient 1."""

    num: fmpq_poly
    den: fmpq_poly

    @staticmethod
    def make(num: fmpq_poly | int, den: fmpq_poly | int = 1) -> RationalFunction:
        num, den = fmpq_poly(num), fmpq_poly(den)
        if den == 0:
            raise ZeroDivisionError("rational function with zero denominator")
        if num == 0:
            return RationalFunction(fmpq_poly(0), fmpq_poly(1))
        g = num.gcd(den)
        num, den = num // g, den // g
        lead = den.coeffs()[-1]
        return RationalFunction(num / lead, den / lead)

    def __add__(self, other: RationalFunction) -> RationalFunction:
        return RationalFunction.make(
            self.num * other.den + other.num * self.den, self.den * other.den
        )

    def __sub__(self, other: RationalFunction) -> RationalFunction:
        return RationalFunction.make(
            self.num * other.den - other.num * self.den, self.den * other.den
        )

    def __mul__(self, other: RationalFunction) -> RationalFunction:
        return RationalFunction.make(self.num * other.num, self.den * other.den)

    def __truediv__(self, other: RationalFunction) -> RationalFunction:
        if other.num == 0:
            raise ZeroDivisionError("division by the zero rational function")
        return RationalFunction.make(self.num * other.den, self.den * other.num)

    def is_zero(self) -> bool:
        return self.num == 0

    def evaluate(self, alpha: mpmath.mpf) -> mpmath.mpf:
        return poly_value(self.num, alpha) / poly_value(self.den, alpha)


ONE = RationalFunction(fmpq_poly(1), fmpq_poly(1))


def constant(value: fmpq | int) -> RationalFunction:
    return RationalFunction.make(fmpq_poly([value]))


def poly_value(poly: fmpq_poly, alpha: mpmath.mpf) -> mpmath.mpf:
    """The polynomial at alpha: evaluated exactly at the rational value of alpha (a binary
    float or mpf is a dyadic rational), then rounded once to the working precision."""
    exact = poly(exact_rational(alpha))
    return mpmath.mpf(int(exact.p)) / int(exact.q)


def to_mpf(value) -> mpmath.mpf:
    """A Fraction (or fmpq) at the working precision."""
    num, den = (
        (value.numerator, value.denominator)
        if hasattr(value, "numerator")
        else (int(value.p), int(value.q))
    )
    return mpmath.mpf(num) / den


def exact_rational(value: mpmath.mpf | float) -> fmpq:
    man, exp = mpmath.mpf(value).man_exp
    if exp >= 0:
        return fmpq(int(man) * 2**exp)
    return fmpq(int(man), 2 ** (-exp))


def solve_exact(
    matrix: list[list[RationalFunction]], rhs: list[RationalFunction]
) -> list[RationalFunction]:
    """Gaussian elimination over Q(alpha); raises if the system is singular for generic alpha."""
    n = len(rhs)
    rows = [list(matrix[i]) + [rhs[i]] for i in range(n)]
    for col in range(n):
        pivot = next((r for r in range(col, n) if not rows[r][col].is_zero()), None)
        if pivot is None:
            raise ArithmeticError("Sonine system is singular for generic alpha")
        rows[col], rows[pivot] = rows[pivot], rows[col]
        inv = ONE / rows[col][col]
        rows[col] = [entry * inv for entry in rows[col]]
        for r in range(n):
            if r != col and not rows[r][col].is_zero():
                factor = rows[r][col]
                rows[r] = [a - factor * b for a, b in zip(rows[r], rows[col], strict=True)]
    return [rows[i][n] for i in range(n)]

