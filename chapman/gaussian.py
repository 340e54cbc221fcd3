r"""Closed-form Gaussian and half-space moments behind every collision integral.

Reduction used throughout (see ``collision.py``): the collision integral of two
Maxwellian-weighted polynomials is rotationally invariant, so the impact direction
is fixed to sigma = e_1 and the integral over sigma gives only a constant factor.
The reduced velocities (units of v0 = sqrt(2T/m)) then split into

* the components along sigma, a = c_{1,1} and b = c_{2,1}, independent N(0, 1/2);
  the collision changes only these:  a' = G - alpha g/2 with G = (a+b)/2, g = a-b;
* the components normal to sigma, u = c_{1,perp}, v = c_{2,perp} in D = d-1
  dimensions, untouched by the collision and entering only through
  U = |u|^2, V = |v|^2, W = u.v.

The collision kernel contributes the factor (g . sigma) Theta(g . sigma) = g Theta(g).
All moments below are exact rationals; ``parallel_moment`` is a polynomial in alpha.
"""

from __future__ import annotations

from fractions import Fraction
from functools import cache
from math import comb, factorial

from flint import fmpq, fmpq_poly


def pochhammer(x: Fraction, n: int) -> Fraction:
    """Rising factorial (x)_n = x (x+1) ... (x+n-1)."""
    out = Fraction(1)
    for k in range(n):
        out *= x + k
    return out


def double_factorial_odd(m: int) -> int:
    """(2m-1)!! with (-1)!! = 1."""
    out = 1
    for k in range(1, 2 * m, 2):
        out *= k
    return out


@cache
def _center_of_mass_moment(s: int) -> Fraction:
    """E[G^s] for G ~ N(0, 1/4)."""
    if s % 2:
        return Fraction(0)
    m = s // 2
    return Fraction(double_factorial_odd(m), 4**m)


@cache
def _relative_half_moment(n: int) -> Fraction:
    """Integral over g > 0 of g^(n+1) exp(-g^2/2): sqrt(2 pi) E[g^(n+1) Theta(g)], g ~ N(0,1).

    Only even n occur in the integrals of rotational invariants (odd n would bring
    a factor sqrt(pi) and cancel), so odd n is refused rather than approximated.
    """
    if n % 2:
        raise ValueError("odd relative-velocity moment requested: integrand is not invariant")
    m = n // 2
    return Fraction(2**m * factorial(m))


@cache
def _two_binomial_product(p: int, q: int) -> tuple[fmpq, ...]:
    """Coefficients in y of (y + 1/2)^p (y - 1/2)^q."""
    poly = fmpq_poly([fmpq(1, 2), 1]) ** p * fmpq_poly([fmpq(-1, 2), 1]) ** q
    return tuple(poly.coeffs())


@cache
def _moment_weights(total: int) -> tuple[fmpq, ...]:
    """E[G^s] * int_0^inf g^(total-s+1) exp(-g^2/2) dg for s = 0..total (total even)."""
    out = []
    for s in range(total + 1):
        if s % 2:
            out.append(fmpq(0))
        else:
            value = _center_of_mass_moment(s) * _relative_half_moment(total - s)
            out.append(fmpq(value.numerator, value.denominator))
    return tuple(out)


@cache
def parallel_moment(p: int, q: int, r: int) -> fmpq_poly:
    """sqrt(2 pi) E[a^p b^q a'^r g Theta(g)] as a polynomial in alpha.

    With a = G + g/2, b = G - g/2, a' = G - alpha g/2 and G, g independent, the
    integrand is homogeneous of degree T = p+q+r in (G, g); the coefficient of
    G^s g^(T-s) is integrated by the two one-dimensional moments above.
    """
    total = p + q + r
    if total % 2:
        return fmpq_poly(0)
    rpq = _two_binomial_product(p, q)
    weights = _moment_weights(total)
    coeffs = [fmpq(0)] * (r + 1)  # index: power of alpha
    minus_half = fmpq(-1, 2)
    for j in range(r + 1):
        h = fmpq(0)
        for i, ri in enumerate(rpq):
            h += ri * weights[i + j]
        if h:
            coeffs[r - j] += comb(r, j) * minus_half ** (r - j) * h
    return fmpq_poly(coeffs)


@cache
def perpendicular_moment(i: int, j: int, k: int, d: int) -> Fraction:
    """E[U^i V^j W^k] for independent isotropic u, v in D = d-1 dims, variance 1/2 each.

    W = |u| t with t = v . u/|u| ~ N(0, 1/2) and V = t^2 + V'' (V'' in D-1 dims):
    E[U^s] = (D/2)_s, E[t^2s] = (1/2)_s, E[V''^s] = ((D-1)/2)_s.
    """
    if k % 2:
        return Fraction(0)
    dim = d - 1
    m = k // 2
    half = Fraction(1, 2)
    v_part = sum(
        (
            comb(j, l) * pochhammer(half, l + m) * pochhammer(Fraction(dim - 1, 2), j - l)
            for l in range(j + 1)
        ),
        Fraction(0),
    )
    return pochhammer(Fraction(dim, 2), i + m) * v_part


@cache
def maxwell_moment(m: int, d: int) -> Fraction:
    """<c^(2m)> over the reduced Maxwellian pi^(-d/2) exp(-c^2): (d/2)_m."""
    return pochhammer(Fraction(d, 2), m)
