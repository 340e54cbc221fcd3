"""Monodisperse gas: HCS + Navier–Stokes coefficients, exact (rational in alpha) or numeric.

This module only combines the pieces: ``hcs`` gives a2 and zeta*, ``transport`` the
Sonine systems; here the systems are assembled at a given a2 and zeta* and solved.
Reduced units are those of ``transport`` (BDKS).
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass, field
from fractions import Fraction

import mpmath
import sympy
from flint import fmpq

from chapman.collision import Series
from chapman.hcs import HCSSystem
from chapman.linalg import RationalFunction, constant, poly_value, solve_exact
from chapman.spec import MonoSpec, check_alpha, check_choice
from chapman.symbols import ALPHA
from chapman.transport import PROBLEMS, SonineSystem, series_terms

A2_TERMS = ("linear", "full")
COEFFICIENTS = {
    "zeta": "cooling_rate",
    "a2": "hcs_a2",
    "eta": "shear_viscosity",
    "kappa": "thermal_conductivity",
    "mu": "heat_flux_density_coefficient",
    "D": "self_diffusion",
}
"""Short keys (CLI/JSON) -> long names (generated code, API)."""

_PROBLEM_OF = {"eta": "shear", "kappa": "thermal", "mu": "density", "D": "diffusion"}


class ConvergenceWarning(UserWarning):
    """A Sonine sequence did not settle, or the truncated operator lost positivity."""


def _frac(q) -> Fraction:
    return Fraction(int(q.p), int(q.q))


# ----------------------------------------------------------------------------- exact path
def _series_exact(series: Series, a2: RationalFunction, a2_terms: str) -> RationalFunction:
    out = RationalFunction.make(0)
    power = RationalFunction.make(1)
    kept = series_terms(series, a2_terms)
    for e in range(max(kept, default=0) + 1):
        if e in kept:
            out = out + RationalFunction.make(kept[e]) * power
        power = power * a2
    return out


def _assemble_exact(system: SonineSystem, a2, zeta, a2_terms, extra_rhs=None):
    half = constant(fmpq(1, 2))
    shift = constant(fmpq(system.shape.drift_shift.numerator, system.shape.drift_shift.denominator))
    n = system.order
    matrix = [
        [
            _series_exact(system.collision_matrix[l][k], a2, a2_terms)
            + half * zeta * _series_exact(system.drift_matrix[l][k], a2, a2_terms)
            + shift * zeta * _series_exact(system.mass_matrix[l][k], a2, a2_terms)
            for k in range(n)
        ]
        for l in range(n)
    ]
    rhs = [_series_exact(s, a2, a2_terms) for s in system.source]
    if extra_rhs is not None:
        rhs = [r + e for r, e in zip(rhs, extra_rhs, strict=True)]
    return matrix, rhs


def _coefficient_exact(system, x, a2, a2_terms) -> RationalFunction:
    total = RationalFunction.make(0)
    for fk, xk in zip(system.functional, x, strict=True):
        total = total + _series_exact(fk, a2, a2_terms) * xk
    pre = system.prefactor
    return total * constant(fmpq(pre.numerator, pre.denominator))


def _mass_times(system, x, a2, zeta, a2_terms):
    n = system.order
    return [
        sum(
            (zeta * _series_exact(system.mass_matrix[l][k], a2, a2_terms) * x[k] for k in range(n)),
            RationalFunction.make(0),
        )
        for l in range(n)
    ]


def derive_exact(spec: MonoSpec, a2_terms: str = "linear") -> dict[str, RationalFunction]:
    """All coefficients of ``spec`` as exact rational functions of alpha (linear HCS only)."""
    check_choice(a2_terms, A2_TERMS, "a2_terms")
    if spec.hcs_truncation != "linear":
        raise ValueError(
            "hcs_truncation='quadratic' has no rational closed form; use the numeric path"
        )
    hcs = HCSSystem(spec.d, spec.hcs_cumulants)
    a_coeffs = hcs.linear_exact()
    a2 = a_coeffs[0]
    zeta = hcs.cooling_rate_exact(a_coeffs, a2_terms)
    systems = {p: SonineSystem(spec.d, spec.order, spec.weight, p) for p in PROBLEMS}
    out = {"zeta": zeta, "a2": a2}
    solutions = {}
    for key, problem in (("kappa", "thermal"), ("eta", "shear"), ("D", "diffusion"), ("mu", "density")):
        system = systems[problem]
        extra = _mass_times(system, solutions["thermal"], a2, zeta, a2_terms) if problem == "density" else None
        matrix, rhs = _assemble_exact(system, a2, zeta, a2_terms, extra)
        solutions[problem] = solve_exact(matrix, rhs)
        out[key] = _coefficient_exact(system, solutions[problem], a2, a2_terms)
    for k, ak in enumerate(a_coeffs[1:], start=3):
        out[f"a{k}"] = ak
    return out


def to_sympy(value: RationalFunction) -> sympy.Expr:
    def poly(p):
        coeffs = [sympy.Rational(int(c.p), int(c.q)) for c in p.coeffs()]
        return sum((c * ALPHA**i for i, c in enumerate(coeffs)), sympy.Integer(0))

    return sympy.factor(poly(value.num) / poly(value.den))


# --------------------------------------------------------------------------- numeric path
@dataclass
class MonoResult:
    """Numeric coefficients at one alpha, with the diagnostics of the Sonine sequence."""

    d: int
    alpha: float
    order: int
    weight: str
    values: dict[str, float]
    sequences: dict[str, list[float]] = field(default_factory=dict)
    min_eigenvalue: dict[str, float] = field(default_factory=dict)
    converged: bool = True
    reasons: list[str] = field(default_factory=list)

    def as_dict(self) -> dict[str, object]:
        return {
            **self.values,
            "order": self.order,
            "converged": self.converged,
            "d": self.d,
            "alpha": self.alpha,
            "weight": self.weight,
        }


def _series_value(series: Series, alpha, a2, a2_terms):
    kept = series_terms(series, a2_terms)
    return sum((poly_value(p, alpha) * a2**e for e, p in kept.items()), mpmath.mpf(0))


def _solve_numeric(system: SonineSystem, alpha, a2, zeta, a2_terms, extra=None):
    n = system.order
    shift = mpmath.mpf(system.shape.drift_shift.numerator) / system.shape.drift_shift.denominator
    mass = mpmath.matrix(n, n)
    op = mpmath.matrix(n, n)
    for l in range(n):
        for k in range(n):
            mass[l, k] = _series_value(system.mass_matrix[l][k], alpha, a2, a2_terms)
            op[l, k] = (
                _series_value(system.collision_matrix[l][k], alpha, a2, a2_terms)
                + zeta / 2 * _series_value(system.drift_matrix[l][k], alpha, a2, a2_terms)
                + shift * zeta * mass[l, k]
            )
    rhs = mpmath.matrix([_series_value(s, alpha, a2, a2_terms) for s in system.source])
    if extra is not None:
        rhs += zeta * (mass * extra)
    x = mpmath.lu_solve(op, rhs)
    value = sum(
        (_series_value(f, alpha, a2, a2_terms) * x[k] for k, f in enumerate(system.functional)),
        mpmath.mpf(0),
    ) * (mpmath.mpf(system.prefactor.numerator) / system.prefactor.denominator)
    eigen = mpmath.eig(mpmath.lu_solve(mass, op), left=False, right=False)
    return x, value, min(mpmath.re(e) for e in eigen)


def evaluate(
    spec: MonoSpec,
    alpha: float,
    a2_terms: str = "linear",
    rtol: float = 1e-3,
    dps: int = 40,
    warn: bool = True,
) -> MonoResult:
    """Coefficients at one alpha for orders 1..spec.order, with convergence diagnostics.

    ``converged`` is False (and a ConvergenceWarning is issued) when, for some coefficient,
    the change between orders N-1 and N exceeds ``rtol`` relative, or the truncated
    operator (collisions plus drift) has an eigenvalue with non-positive real part.
    """
    alpha = check_alpha(alpha)
    check_choice(a2_terms, A2_TERMS, "a2_terms")
    with mpmath.workdps(dps):
        al = mpmath.mpf(alpha)
        hcs = HCSSystem(spec.d, spec.hcs_cumulants)
        a_coeffs = hcs.numeric(alpha, spec.hcs_truncation)
        a2 = a_coeffs[0]
        zeta = _zeta_numeric(hcs, a_coeffs, al, a2_terms)
        sequences: dict[str, list[float]] = {k: [] for k in _PROBLEM_OF}
        min_eig: dict[str, float] = {}
        for n in range(1, spec.order + 1):
            solution_a = None
            for key in ("kappa", "mu", "eta", "D"):
                system = get_system(spec.d, n, spec.weight, _PROBLEM_OF[key])
                extra = solution_a if key == "mu" else None
                x, value, eig = _solve_numeric(system, al, a2, zeta, a2_terms, extra)
                if key == "kappa":
                    solution_a = x
                sequences[key].append(float(value))
                if n == spec.order:
                    min_eig[key] = float(eig)
        values = {"zeta": float(zeta), "a2": float(a2)}
        for k, ak in enumerate(a_coeffs[1:], start=3):
            values[f"a{k}"] = float(ak)
        values.update({k: seq[-1] for k, seq in sequences.items()})
    result = MonoResult(spec.d, alpha, spec.order, spec.weight, values, sequences, min_eig)
    _diagnose(result, rtol)
    if warn and not result.converged:
        warnings.warn(
            f"Sonine sequence not converged at alpha={alpha}, d={spec.d}, weight={spec.weight}, "
            f"order={spec.order}: " + "; ".join(result.reasons),
            ConvergenceWarning,
            stacklevel=2,
        )
    return result


def _zeta_numeric(hcs: HCSSystem, a_coeffs, alpha, a2_terms):
    coeff = {0: mpmath.mpf(1), **dict(zip(hcs.indices, a_coeffs, strict=True))}
    total = mpmath.mpf(0)
    for k, ak in coeff.items():
        for l, al in coeff.items():
            if a2_terms == "linear" and (k != 0) + (l != 0) > 1:
                continue
            total += ak * al * poly_value(hcs.mu(1, k, l), alpha)
    return total * 2 / hcs.d


def _diagnose(result: MonoResult, rtol: float) -> None:
    for key, seq in result.sequences.items():
        if result.min_eigenvalue.get(key, 1.0) <= 0:
            result.converged = False
            result.reasons.append(
                f"{key}: truncated operator has eigenvalue {result.min_eigenvalue[key]:.3g} <= 0"
            )
        if len(seq) >= 2 and seq[-1] != 0:
            change = abs(seq[-1] - seq[-2]) / abs(seq[-1])
            if change > rtol:
                result.converged = False
                result.reasons.append(f"{key}: relative change {change:.2g} between N-1 and N")


_SYSTEMS: dict[tuple, SonineSystem] = {}


def get_system(d: int, order: int, weight: str, problem: str) -> SonineSystem:
    key = (d, order, weight, problem)
    if key not in _SYSTEMS:
        _SYSTEMS[key] = SonineSystem(d, order, weight, problem)
    return _SYSTEMS[key]
