"""Mixture HCS with species cumulants: reduces to the monodisperse HCS."""

import mpmath
import pytest

from chapman.mixture.cumulants import cumulant_hcs
from chapman.mixture.hcs import BinaryMixture
from tests.oracles import a2_van_noije_ernst


@pytest.mark.parametrize("d", [2, 3])
def test_identical_species_give_van_noije_ernst(d):
    alpha = 0.7
    hcs = cumulant_hcs(BinaryMixture(d, 1.0, 1.0, 1.0, 1.0, 0.5, alpha, alpha, alpha))
    a2 = a2_van_noije_ernst(alpha, d)
    assert hcs.gamma == pytest.approx(1.0, abs=1e-13)
    assert hcs.cumulants[0] == pytest.approx(a2, rel=1e-12)
    assert hcs.cumulants[1] == pytest.approx(a2, rel=1e-12)
    eta0 = float((d + 2) * mpmath.gamma(d / 2) / (8 * mpmath.pi ** ((d - 1) / 2)))  # n=m=T=1
    # BDKS: zeta* = (d+2)/(4d) (1 - alpha^2)(1 + 3 a2/16)
    expected = (d + 2) / (4 * d) * (1 - alpha**2) * (1 + 3 * a2 / 16)
    assert hcs.zeta * eta0 == pytest.approx(expected, rel=1e-12)


def test_cumulants_lower_the_heavy_species_temperature_ratio():
    # the MD (data/md/hcs_binary.json) finds gamma 0.8 % below the Maxwellian value here: the
    # cumulant correction must point the same way and stay a small correction (< 2 %)
    from chapman.mixture.hcs import temperature_ratio

    mix = BinaryMixture(3, 4.0, 1.0, 1.0, 1.0, 0.5, 0.8, 0.8, 0.8)
    with_cumulants = cumulant_hcs(mix).gamma
    maxwellian = temperature_ratio(mix).gamma
    assert 0.98 * maxwellian < with_cumulants < maxwellian
