r"""Collision integrals between species i (particle 1) and j (particle 2), numeric.

Generalises ``chapman.collision`` to unequal masses and temperatures. Velocities are in
physical units; species i is Maxwellian with per-component variance s_i = T_i/m_i. With
the impact direction fixed to e_1 (rotational invariance, as in the monodisperse engine),

* along e_1: a = v_{1,1}, b = v_{2,1}; g = a - b ~ N(0, S), S = s_i + s_j, and
  G = (s_j a + s_i b)/S ~ N(0, s_i s_j / S) independent of g; a = G + (s_i/S) g,
  b = G - (s_j/S) g, and the collision gives a' = a - lam g with lam = mu_ji (1 + alpha_ij),
  mu_ji = m_j/(m_i + m_j);
* normal to e_1: u, v with U = |u|^2, V = |v|^2, W = u.v, unchanged by the collision;
  u = sqrt(2 s_i) u~ with u~ of variance 1/2, so E[U^i V^j W^k] scales the monodisperse
  ``perpendicular_moment`` by (2 s_i)^i (2 s_j)^j (2 sqrt(s_i s_j))^k.

``PairMoments.expectation(poly)`` returns E[poly g Theta(g)] (no sqrt(2 pi) factor), with
poly in the variables of ``chapman.sonine.CTX``; the collision integral of J_ij is then
n_i n_j sigma_ij^(d-1) S_d E[g Theta(g) (psi(v1') - psi(v1))], S_d = 2 pi^(d/2)/Gamma(d/2).
"""

from __future__ import annotations

from functools import lru_cache
from math import comb

import mpmath

from chapman.gaussian import double_factorial_odd, perpendicular_moment


class PairMoments:
    """Half-space Gaussian moments for one ordered pair of species at given parameters."""

    def __init__(self, s1, s2, lam, d: int) -> None:
        self.s1, self.s2 = mpmath.mpf(s1), mpmath.mpf(s2)
        self.lam = mpmath.mpf(lam)
        self.d = d
        total = self.s1 + self.s2
        self.total = total
        self.var_center = self.s1 * self.s2 / total
        # a = G + k_a g, b = G + k_b g, a' = G + k_ap g
        self.k = (self.s1 / total, -self.s2 / total, self.s1 / total - self.lam)
        self.parallel = lru_cache(maxsize=None)(self._parallel)

    def _parallel(self, p: int, q: int, r: int):
        """E[a^p b^q a'^r g Theta(g)]."""
        total = p + q + r
        if total % 2:
            return mpmath.mpf(0)
        coeffs = [mpmath.mpf(0)] * (total + 1)  # index: power of G
        ka, kb, kap = self.k
        poly = [mpmath.mpf(1)]
        for power, k in ((p, ka), (q, kb), (r, kap)):
            factor = [comb(power, s) * k ** (power - s) for s in range(power + 1)]
            poly = _multiply(poly, factor)
        coeffs[: len(poly)] = poly
        out = mpmath.mpf(0)
        for m, c in enumerate(coeffs):
            n = total - m
            if m % 2 or n % 2 or c == 0:
                continue
            center = double_factorial_odd(m // 2) * self.var_center ** (m // 2)
            half = (
                self.total ** (mpmath.mpf(n + 1) / 2)
                * 2 ** (n // 2)
                * mpmath.factorial(n // 2)
                / mpmath.sqrt(2 * mpmath.pi)
            )
            out += c * center * half
        return out

    def perpendicular(self, i: int, j: int, k: int):
        base = perpendicular_moment(i, j, k, self.d)
        if not base:
            return mpmath.mpf(0)
        scale = (2 * self.s1) ** i * (2 * self.s2) ** j * (2 * mpmath.sqrt(self.s1 * self.s2)) ** k
        return mpmath.mpf(base.numerator) / base.denominator * scale

    def expectation(self, integrand) -> mpmath.mpf:
        out = mpmath.mpf(0)
        for raw, coeff in zip(integrand.monoms(), integrand.coeffs(), strict=True):
            ea, eb, eap, eu, ev, ew, ex, ea2 = (int(e) for e in raw)
            if ex or ea2:
                raise ValueError("pair integrand must be in the collision variables only")
            if ew % 2 or (ea + eb + eap) % 2:
                continue
            perp = self.perpendicular(eu, ev, ew)
            if perp:
                out += mpmath.mpf(int(coeff.p)) / int(coeff.q) * perp * self.parallel(ea, eb, eap)
        return out


def _multiply(left: list, right: list) -> list:
    out = [mpmath.mpf(0)] * (len(left) + len(right) - 1)
    for i, x in enumerate(left):
        for j, y in enumerate(right):
            out[i + j] += x * y
    return out


def sphere_area(d: int) -> mpmath.mpf:
    return 2 * mpmath.pi ** (mpmath.mpf(d) / 2) / mpmath.gamma(mpmath.mpf(d) / 2)
