"""Accurate floating-point representation of exact rational functions of alpha.

Every transport coefficient is a rational function f(alpha) with rational coefficients.
Evaluating its expanded numerator and denominator in powers of alpha loses digits near
the elastic limit alpha -> 1, where the physically interesting quantities are small
differences (the cooling rate vanishes like 1 - alpha^2, for instance).  We therefore

1. substitute alpha = 1 - eps; eps = 1 - alpha is computed exactly for alpha >= 1/2
   (Sterbenz), and its rounding error for alpha < 1/2 is tracked below;
2. factor numerator and denominator over the integers, so that
   f = C * eps**k * prod_j F_j(eps)**m_j  with irreducible F_j, F_j(0) = 1, m_j in Z;
   the zero (or pole) at alpha = 1 becomes the exact power eps**k, and factors shared by
   several coefficients are evaluated once (CSE across coefficients);
3. bound the Horner rounding error of each factor on alpha in [ALPHA_MIN, 1].  Factors
   that are well conditioned there are evaluated by plain Horner in double precision;
   factors with a real root in the range, or a large condition number, are evaluated in
   double-double arithmetic (error ~ cond * 2^-104), with double-double coefficients and
   a double-double eps, so the result is still accurate to a few ulps.

The relative error of the final value is then at most (sum_j |m_j| * err_j) + (number of
multiplications) * u, which the generator also checks numerically on every coefficient
(see ``chapman.codegen.generate``).
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

import numpy as np
import sympy

__all__ = [
    "ALPHA_MIN",
    "Decomposition",
    "Factor",
    "alpha_symbol",
    "decompose",
    "factor_mode",
]

#: Lower end of the alpha range on which the accuracy of the generated code is guaranteed.
ALPHA_MIN = 0.01
#: Unit roundoff of IEEE double precision.
UNIT_ROUNDOFF = 2.0**-53
#: Largest allowed (worst-case) bound on the relative error of one plain-Horner factor.  A
#: coefficient multiplies at most about ten factors (with multiplicity), so 5e-15 keeps the
#: worst-case total under the 1e-13 accuracy requirement; the typical error is far smaller.
PLAIN_HORNER_BUDGET = 5.0e-15
#: Grid used to estimate the condition number of a factor without a root in range.  A factor
#: without a real root in [0, 1 - ALPHA_MIN] is bounded away from zero there, so a fine grid
#: catches its largest condition number up to a small factor (covered by the 10x margin).
_GRID = np.linspace(0.0, 1.0 - ALPHA_MIN, 4001)

EPS = sympy.Symbol("eps")


@dataclass(frozen=True)
class Factor:
    """Polynomial F(eps) = sum c[i] eps^i with c[0] = 1, irreducible over the rationals."""

    coefficients: tuple[Fraction, ...]

    @property
    def degree(self) -> int:
        return len(self.coefficients) - 1

    def sort_key(self) -> tuple[int, tuple[Fraction, ...]]:
        return (self.degree, self.coefficients)

    def value(self, eps: Fraction) -> Fraction:
        """Exact value at a rational eps (Horner in exact arithmetic)."""
        total = Fraction(0)
        for c in reversed(self.coefficients):
            total = total * eps + c
        return total


@dataclass(frozen=True)
class Decomposition:
    """f(alpha) = constant * eps**eps_power * prod(F**m for F, m in factors), eps = 1 - alpha."""

    constant: Fraction
    eps_power: int
    factors: tuple[tuple[Factor, int], ...]

    def value(self, alpha: Fraction) -> Fraction:
        """Exact value at a rational alpha (used to verify the generated code)."""
        eps = 1 - alpha
        if self.constant == 0:
            return Fraction(0)
        total = self.constant * eps**self.eps_power
        for factor, power in self.factors:
            total *= factor.value(eps) ** power
        return total


def alpha_symbol(exprs: dict[str, sympy.Expr]) -> sympy.Symbol | None:
    """The single free symbol named ``alpha`` of all expressions (None if all are constant).

    Matching by name, not by assumptions, keeps the generator independent of how the engine
    declares the symbol; any other free symbol is an error.
    """
    found: sympy.Symbol | None = None
    for name in sorted(exprs):
        for symbol in sorted(exprs[name].free_symbols, key=str):
            if str(symbol) != "alpha":
                raise ValueError(
                    f"coefficient {name!r} depends on {symbol}; only alpha is allowed"
                )
            if found is not None and symbol != found:
                raise ValueError("the expressions use two different symbols named alpha")
            found = symbol  # type: ignore[assignment]
    return found


def decompose(
    expr: sympy.Expr, alpha: sympy.Symbol | None, name: str = "expression"
) -> Decomposition:
    """Factor an exact rational function of alpha into the form described in the module doc.

    Raises ValueError if ``expr`` is not a rational function with rational coefficients.
    """
    expr = sympy.sympify(expr)
    if expr.has(sympy.Float):
        raise ValueError(f"coefficient {name!r} contains floating-point numbers; exact input only")
    if alpha is None:
        alpha = sympy.Symbol("alpha")
    if not expr.is_rational_function(alpha):
        raise ValueError(f"coefficient {name!r} is not a rational function of alpha")
    numerator, denominator = sympy.fraction(sympy.together(expr))
    try:
        polys = [sympy.Poly(part, alpha, domain=sympy.QQ) for part in (numerator, denominator)]
    except (sympy.polys.polyerrors.PolynomialError, sympy.polys.polyerrors.CoercionFailed):
        raise ValueError(
            f"coefficient {name!r} is not a rational function of alpha with rational coefficients"
        ) from None
    if polys[1].is_zero:
        raise ValueError(f"coefficient {name!r} has a zero denominator")
    if polys[0].is_zero:
        return Decomposition(Fraction(0), 0, ())
    constant = Fraction(1)
    eps_power = 0
    powers: dict[Factor, int] = {}
    # Factor in alpha (numerator and denominator separately; common factors cancel in
    # ``powers``), then substitute alpha = 1 - eps factor by factor: F(1 - eps) is the Taylor
    # shift F(x + 1) at x = -eps, exact, and irreducibility is preserved.
    for poly, sign in zip(polys, (1, -1), strict=True):
        content, factors = poly.factor_list()
        constant *= _fraction(content) ** sign
        for factor_poly, multiplicity in factors:
            shifted = factor_poly.shift(1).all_coeffs()[::-1]  # ascending in x = alpha - 1
            coeffs = [_fraction(c) * (-1) ** i for i, c in enumerate(shifted)]  # in eps
            if coeffs[0] == 0:
                # Irreducible with a root at eps = 0: a multiple of eps itself.
                if len(coeffs) != 2:
                    raise AssertionError("irreducible factor vanishing at 0 must be linear")
                constant *= coeffs[1] ** (sign * multiplicity)
                eps_power += sign * multiplicity
                continue
            lead = coeffs[0]
            constant *= lead ** (sign * multiplicity)
            factor = Factor(tuple(c / lead for c in coeffs))
            powers[factor] = powers.get(factor, 0) + sign * multiplicity
    ordered = tuple(
        (factor, power)
        for factor, power in sorted(powers.items(), key=lambda item: item[0].sort_key())
        if power != 0
    )
    return Decomposition(constant, eps_power, ordered)


def _fraction(value: object) -> Fraction:
    rational = sympy.Rational(value)  # type: ignore[arg-type]
    return Fraction(int(rational.p), int(rational.q))


def factor_mode(factor: Factor) -> tuple[str, float]:
    """Choose 'plain' (double Horner) or 'dd' (double-double Horner) for a factor.

    Returns the mode and the estimated worst relative error bound of plain Horner on the
    range (inf if the factor has a root there).  Bound: Horner in floating point with
    rounded coefficients has error <= (2n + 1) u sum|c_i| eps^i, and the rounding of
    eps = fl(1 - alpha) (relative u/2, only for alpha < 1/2) adds u/2 |eps F'(eps)|.
    """
    if factor.degree == 0:
        return "plain", 0.0
    poly = sympy.Poly(
        [sympy.Rational(c.numerator, c.denominator) for c in reversed(factor.coefficients)],
        EPS,
    )
    # Exact real-root isolation (continued fractions, fast even at degree ~50).
    if poly.intervals(inf=0, sup=sympy.Rational(1) - sympy.Rational(ALPHA_MIN)):
        return "dd", float("inf")
    # long double (64-bit mantissa on x86) is accurate enough to estimate a condition number
    # near the 1e1..1e2 decision threshold; exactness is not needed for a threshold test.
    grid = _GRID.astype(np.longdouble)
    coeffs = [np.longdouble(float(c)) for c in factor.coefficients]
    value = np.zeros_like(grid)
    absolute = np.zeros_like(grid)
    derivative = np.zeros_like(grid)
    for c in reversed(coeffs):
        derivative = derivative * grid + value
        value = value * grid + c
        absolute = absolute * grid + abs(c)
    rounding_input = np.where(grid > 0.5, 0.5 * grid * np.abs(derivative), 0.0)
    bound = (
        ((2 * factor.degree + 1) * absolute + rounding_input) / np.abs(value) * UNIT_ROUNDOFF
    )
    worst = float(np.max(bound))
    return ("plain" if worst <= PLAIN_HORNER_BUDGET else "dd"), worst
