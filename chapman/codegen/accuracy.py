"""Measure the accuracy of generated functions against the exact expressions (mpmath).

Shared by the tests and the benchmark so that both report the same number: the worst
relative error of the compiled functions against the provider's expression evaluated with
30 significant digits at the *same* double alpha.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from types import ModuleType

import mpmath
import numpy as np
import sympy

__all__ = ["accuracy_alphas", "worst_relative_errors"]

#: Working precision of the reference: 30 digits leave > 10 digits of margin over the
#: 1e-13 requirement even after the cancellations of a degree-60 rational function.
REFERENCE_DIGITS = 30


def accuracy_alphas(count: int = 200, seed: int = 20261215) -> np.ndarray:
    """Seeded random alphas in [0.05, 1] plus alpha = 1 - 1e-8 and alpha = 1 exactly."""
    rng = np.random.default_rng(seed)
    return np.concatenate([rng.uniform(0.05, 1.0, count), [1.0 - 1.0e-8, 1.0]])


def worst_relative_errors(
    module: ModuleType, exprs: Mapping[str, sympy.Expr], alphas: Sequence[float]
) -> dict[str, tuple[float, float]]:
    """{name: (worst relative error, alpha where it occurs)} for each coefficient.

    Both the array call and the float call of each function are checked (they must agree
    bit for bit: the same scalar kernel runs in both).  An exact zero must be computed as
    exactly zero; it then counts as error 0.
    """
    result: dict[str, tuple[float, float]] = {}
    alphas = np.asarray(alphas, dtype=np.float64)
    with mpmath.workdps(REFERENCE_DIGITS):
        for name in sorted(exprs):
            expr = exprs[name]
            symbols = sorted(expr.free_symbols, key=str)
            exact_function = sympy.lambdify(symbols, expr, "mpmath") if symbols else None
            function = getattr(module, name)
            array_values = function(alphas)
            worst, where = 0.0, float("nan")
            for alpha, array_value in zip(alphas, array_values, strict=True):
                scalar_value = function(float(alpha))
                if scalar_value != array_value:
                    raise AssertionError(f"{name}: float and array calls differ at {alpha!r}")
                exact = (
                    exact_function(mpmath.mpf(float(alpha)))
                    if exact_function
                    else mpmath.mpf(sympy.Rational(expr).p) / sympy.Rational(expr).q
                )
                if exact == 0:
                    error = 0.0 if scalar_value == 0 else float("inf")
                else:
                    error = float(abs((mpmath.mpf(scalar_value) - exact) / exact))
                if error > worst or where != where:
                    worst, where = max(worst, error), float(alpha)
            result[name] = (worst, where)
    return result
