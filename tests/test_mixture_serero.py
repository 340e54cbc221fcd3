"""The Serero et al. (2006) representation mapped from the Garzó–Dufty coefficients."""

import pytest

from chapman.mixture.hcs import BinaryMixture
from chapman.mixture.serero import flux_ratios, restitution_from_eps


def _mix(c, eps_aa, eps_bb, eps_ab):
    e = restitution_from_eps
    return BinaryMixture(3, 1.0, 1.0, 1.0, 1.0, c, e(eps_aa), e(eps_bb), e(eps_ab))


def test_no_thermal_segregation_when_restitutions_are_equal():
    # Serero et al., Fig. 1(a): alpha_AB = 0 when all restitutions are equal (monodisperse)
    for c in (0.2, 0.5, 0.8):
        assert abs(flux_ratios(_mix(c, 0.2, 0.2, 0.2))["alpha_AB"]) < 1e-12


def test_more_inelastic_species_goes_to_the_cold_side():
    # Serero et al., sec. 5.1: for eps_AA > eps_AB > eps_BB species A concentrates in the
    # colder region, i.e. d ln c/d ln T = alpha_AB < 0 (equal masses and sizes)
    for c in (0.2, 0.5, 0.8):
        alpha = flux_ratios(_mix(c, 0.5, 0.1, 0.3))["alpha_AB"]
        swapped = flux_ratios(_mix(1 - c, 0.1, 0.5, 0.3))["alpha_AB"]
        assert alpha < 0
        # relabelling A <-> B: alpha_AB(c) = -alpha_BA(1 - c) (c_A + c_B = 1, fluxes opposite)
        assert alpha * c == pytest.approx(-swapped * (1 - c), rel=1e-9)


def test_bad_eps():
    with pytest.raises(ValueError, match="eps must be in"):
        restitution_from_eps(1.0)
