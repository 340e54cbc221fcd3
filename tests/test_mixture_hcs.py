"""Binary-mixture HCS at Maxwellian order (Garzó & Dufty, PRE 60, 5706 (1999))."""

import mpmath
import pytest

from chapman.mixture.hcs import BinaryMixture, temperature_ratio


@pytest.mark.parametrize("d", [2, 3])
def test_published_temperature_ratio(d):
    # Equal sizes, x1 = 1/2, alpha = 0.8, m1/m2 = 4: T1/T2 = 1.34116874 (9 digits, quoted in
    # the project's issue 4 from the Garzó–Dufty Maxwellian theory; independent of d).
    hcs = temperature_ratio(BinaryMixture(d, 4.0, 1.0, 1.0, 1.0, 0.5, 0.8, 0.8, 0.8))
    assert hcs.gamma == pytest.approx(1.34116874, abs=5e-9)
    t1, t2 = hcs.temperature_ratios
    assert 0.5 * t1 + 0.5 * t2 == pytest.approx(1.0, rel=1e-14)


@pytest.mark.parametrize("d", [2, 3])
def test_identical_species_are_the_monodisperse_gas(d):
    hcs = temperature_ratio(BinaryMixture(d, 1.0, 1.0, 1.0, 1.0, 0.3, 0.7, 0.7, 0.7))
    assert hcs.gamma == pytest.approx(1.0, abs=1e-14)
    eta0 = (d + 2) * mpmath.gamma(d / 2) / (8 * mpmath.pi ** ((d - 1) / 2))  # m=sigma=n=T=1
    # zeta* = (d+2)(1 - alpha^2)/(4d) at Maxwellian order (BDKS without a2)
    assert float(hcs.zeta * eta0) == pytest.approx((d + 2) * (1 - 0.49) / (4 * d), rel=1e-13)


def test_elastic_mixture_has_equal_temperatures():
    hcs = temperature_ratio(BinaryMixture(3, 5.0, 1.0, 2.0, 1.0, 0.4, 1.0, 1.0, 1.0))
    assert hcs.gamma == 1.0 and hcs.zeta == 0.0


def test_tracer_limit_is_regular():
    host = temperature_ratio(BinaryMixture(3, 4.0, 1.0, 1.0, 1.0, 0.0, 0.8, 0.8, 0.8))
    near = temperature_ratio(BinaryMixture(3, 4.0, 1.0, 1.0, 1.0, 1e-6, 0.8, 0.8, 0.8))
    assert host.gamma == pytest.approx(near.gamma, rel=1e-5)  # continuous as x1 -> 0
    assert host.temperature_ratios[1] == pytest.approx(1.0)


@pytest.mark.parametrize(
    ("field", "value", "message"),
    [
        ("m1", 0.0, "m1 must be a positive"),
        ("s2", -1.0, "s2 must be a positive"),
        ("x1", 1.5, "x1 must be in \\[0, 1\\]"),
        ("a12", 0.0, "a12 must be in \\(0, 1\\]"),
        ("d", 4, "d must be 2"),
    ],
)
def test_bad_parameters(field, value, message):
    params = dict(d=3, m1=1.0, m2=1.0, s1=1.0, s2=1.0, x1=0.5, a11=0.9, a22=0.9, a12=0.9)
    params[field] = value
    with pytest.raises(ValueError, match=message):
        BinaryMixture(**params)
