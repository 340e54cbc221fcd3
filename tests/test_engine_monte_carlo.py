"""Independent check of the collision integrals: direct Monte Carlo of the weak form.

The engine fixes the impact direction to e_1 and integrates Gaussian and half-space
moments in closed form. Here nothing of that is used: c1, c2 are sampled from the reduced
Maxwellian, the impact direction uniformly on the sphere, and the collision rule is applied
to full vectors. K = sqrt(2 pi) E[P1 P2 (g.s) Theta(g.s) (psi(c1') - psi(c1))].
"""

import mpmath
import numpy as np
import pytest

from chapman.collision import collision_integral
from chapman.linalg import poly_value
from chapman.sonine import RANK_SCALAR, RANK_TENSOR, RANK_VECTOR, X, sonine, sonine_index

ALPHA = 0.7
SAMPLES = 1_000_000


def _sample(d, rng):
    c1 = rng.normal(0.0, np.sqrt(0.5), (SAMPLES, d))
    c2 = rng.normal(0.0, np.sqrt(0.5), (SAMPLES, d))
    s = rng.normal(size=(SAMPLES, d))
    s /= np.linalg.norm(s, axis=1, keepdims=True)
    gs = np.einsum("ij,ij->i", c1 - c2, s)
    kernel = np.where(gs > 0, gs, 0.0)
    c1_post = c1 - (1 + ALPHA) / 2 * gs[:, None] * s
    return c1, c2, c1_post, kernel


def _dot(u, v):
    return np.einsum("ij,ij->i", u, v)


def _scalar(c1, c2, c1p, d):
    s1 = d / 2 - _dot(c1, c1)  # scalar Sonine S_1 on particle 1
    return s1 * (_dot(c1p, c1p) ** 2 - _dot(c1, c1) ** 2)


def _vector_self(c1, c2, c1p, d):
    return _dot(c1, c1) * (_dot(c1, c1p) * _dot(c1p, c1p) - _dot(c1, c1) * _dot(c1, c1))


def _tensor_cross(c1, c2, c1p, d):
    def contraction(u, v):
        return _dot(u, v) ** 2 - _dot(u, u) * _dot(v, v) / d

    x2 = _dot(c2, c2)
    return x2 * (contraction(c2, c1p) * _dot(c1p, c1p) - contraction(c2, c1) * _dot(c1, c1))


def _engine(case, d):
    one = X * 0 + 1
    if case == "scalar":
        series = collision_integral(sonine(1, sonine_index(d, 0)), one, X**2, RANK_SCALAR, d, 1)
    elif case == "vector":
        series = collision_integral(X, one, X, RANK_VECTOR, d, 1)
    else:
        series = collision_integral(one, X, X, RANK_TENSOR, d, 2)
    return float(poly_value(series[0], mpmath.mpf(ALPHA)))


CASES = {"scalar": _scalar, "vector": _vector_self, "tensor": _tensor_cross}


@pytest.mark.parametrize("case", list(CASES))
@pytest.mark.parametrize("d", [2, 3])
def test_collision_integral_matches_monte_carlo(case, d):
    rng = np.random.default_rng(20261215 + d)
    c1, c2, c1p, kernel = _sample(d, rng)
    values = np.sqrt(2 * np.pi) * kernel * CASES[case](c1, c2, c1p, d)
    mc, err = values.mean(), values.std(ddof=1) / np.sqrt(SAMPLES)
    exact = _engine(case, d)
    # 5 standard errors of the sample mean: a false alarm has probability < 1e-6.
    assert abs(mc - exact) < 5 * err, (mc, err, exact)
    assert err < 0.05 * max(abs(exact), 1e-3)  # the check is sharp enough to mean something
