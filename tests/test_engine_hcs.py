"""Homogeneous cooling state: cumulants and cooling rate from the moment equations."""

import mpmath
import pytest
import sympy

from chapman.hcs import HCSSystem
from chapman.mono import to_sympy
from chapman.symbols import ALPHA
from tests.oracles import a2_van_noije_ernst


@pytest.mark.parametrize("d", [2, 3])
def test_linear_a2_is_van_noije_ernst(d):
    (a2,) = HCSSystem(d, 1).linear_exact()
    assert sympy.cancel(to_sympy(a2) - a2_van_noije_ernst(ALPHA, d)) == 0


@pytest.mark.parametrize("d", [2, 3])
def test_cooling_rate_linear_in_a2(d):
    # BDKS: zeta* = (d+2)/(4d) (1 - alpha^2) (1 + 3 a2/16)
    hcs = HCSSystem(d, 1)
    a2 = hcs.linear_exact()
    zeta = to_sympy(hcs.cooling_rate_exact(a2, "linear"))
    expected = (
        sympy.Rational(d + 2, 4 * d)
        * (1 - ALPHA**2)
        * (1 + sympy.Rational(3, 16) * a2_van_noije_ernst(ALPHA, d))
    )
    assert sympy.cancel(zeta - expected) == 0


@pytest.mark.parametrize("d", [2, 3])
def test_quadratic_truncation_close_to_linear_for_weak_inelasticity(d):
    hcs = HCSSystem(d, 1)
    for eps in (1e-2, 1e-3):
        lin = hcs.numeric(1 - eps, "linear")[0]
        quad = hcs.numeric(1 - eps, "quadratic")[0]
        # a2 = O(eps): the quadratic terms change it by O(eps^2), i.e. relatively by O(eps).
        assert abs(quad - lin) < 5 * eps * abs(lin)
    # and the quadratic root stays on the physical branch at strong inelasticity
    assert 0 < hcs.numeric(0.3, "quadratic")[0] < 0.3


def test_more_cumulants_solve_all_moment_equations():
    hcs = HCSSystem(3, 3)
    with mpmath.workdps(40):
        for truncation in ("linear", "quadratic"):
            coeffs = hcs.numeric(0.6, truncation)
            residual = hcs.residual(coeffs, mpmath.mpf(0.6), truncation)
            # 40-digit arithmetic; residuals of O(1) terms cancel to ~1e-38
            assert max(abs(r) for r in residual) < 1e-30
    a2, a3, a4 = (float(c) for c in hcs.numeric(0.6, "linear"))
    # each higher cumulant is smaller than the previous at moderate inelasticity
    assert abs(a4) < abs(a3) < abs(a2)
