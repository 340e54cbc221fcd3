"""Hand-typed expression providers used to test and benchmark the code generator.

These are *not* the engine's results.  ``first_sonine_expressions`` types the classic
first-Sonine closed forms (Brey, Dufty, Kim & Santos, PRE 58, 4638 (1998), and the same
structure for the heat-flux and diffusion coefficients) so that the printer and emitter
can be tested on realistic rational functions without running the Chapman–Enskog
engine; ``synthetic_expressions`` builds larger rational functions (solutions of an
N x N linear system with polynomial entries, like a Sonine-truncated collision matrix) to
stress the accuracy and speed of the generated code at higher degree.
"""

from __future__ import annotations

import sympy

from chapman.spec import MonoSpec

__all__ = ["ALPHA", "first_sonine_expressions", "synthetic_expressions"]

ALPHA = sympy.Symbol("alpha", positive=True)


def first_sonine_expressions(spec: MonoSpec) -> dict[str, sympy.Expr]:
    """First-Sonine (BDKS 1998 type) coefficients of a d-dimensional gas; order is ignored."""
    a = ALPHA
    d = sympy.Integer(spec.d)
    r = sympy.Rational
    a2 = 16 * (1 - a) * (1 - 2 * a**2) / (9 + 24 * d - a * (41 - 8 * d) + 30 * a**2 * (1 - a))
    zeta = (d + 2) / (4 * d) * (1 - a**2) * (1 + r(3, 16) * a2)
    nu_eta = (3 - 3 * a + 2 * d) * (1 + a) / (4 * d) * (1 - a2 / 32)
    eta = 1 / (nu_eta - zeta / 2)
    nu_kappa = (1 + a) / d * (
        (d - 1) / 2 + r(3, 16) * (d + 8) * (1 - a) + (4 + 5 * d - 3 * (4 - d) * a) / 512 * a2
    )
    kappa = (d - 1) / d * (1 + 2 * a2) / (nu_kappa - 2 * zeta)
    mu = (2 * zeta * kappa + (d - 1) / d * a2) / (2 * nu_kappa - 3 * zeta)
    nu_d = (1 + a) * (d + 1) / (2 * d) * (1 - a2 / 32)
    diffusion = 1 / (nu_d - zeta / 2)
    exprs = {
        "cooling_rate": zeta,
        "hcs_a2": a2,
        "shear_viscosity": eta,
        "thermal_conductivity": kappa,
        "heat_flux_density_coefficient": mu,
        "self_diffusion": diffusion,
    }
    return {name: sympy.cancel(sympy.together(value)) for name, value in exprs.items()}


def synthetic_expressions(spec: MonoSpec) -> dict[str, sympy.Expr]:
    """First-Sonine forms plus N x N 'Sonine-matrix' solutions (degree grows with order)."""
    exprs = first_sonine_expressions(spec)
    a = ALPHA
    n = spec.order
    d = spec.d
    matrix = sympy.Matrix(
        n,
        n,
        lambda i, j: (1 + a)
        * (
            sympy.Integer(i + 2 if i == j else 0)
            + sympy.Rational(i + j + 1, i + j + d + 2) * (1 - a)
            + sympy.Rational(1, (i + 1) * (j + 2)) * (1 - a**2) * a
        ),
    )
    rhs = sympy.Matrix(n, 1, lambda i, _: sympy.Rational(d - 1, i + 1) * (1 + (1 - a) * i))
    solution = matrix.LUsolve(rhs)
    exprs["synthetic_transport"] = sympy.cancel(sympy.together(solution[0]))
    exprs["synthetic_moment"] = sympy.cancel(sympy.together((1 - a) * solution[n - 1]))
    return exprs
