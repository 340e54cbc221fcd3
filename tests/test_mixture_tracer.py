"""Tracer diffusion at Sonine order N: consistency and the classical elastic limits."""

import mpmath
import pytest

from chapman.mixture.tracer import tracer_diffusion
from chapman.mono import evaluate
from chapman.spec import MonoSpec


@pytest.mark.parametrize("d", [2, 3])
def test_identical_tracer_is_self_diffusion(d):
    # A tracer identical to the host is self-diffusion; the monodisperse engine with a
    # Maxwellian reference (hcs_cumulants=0) solves the same equations by another route.
    tracer = tracer_diffusion(d, 1.0, 1.0, 1.0, 1.0, 0.7, 0.7, order=4)
    mono = evaluate(MonoSpec(d, 4, hcs_cumulants=0), 0.7, warn=False)
    eta0 = float((d + 2) * mpmath.gamma(d / 2) / (8 * mpmath.pi ** ((d - 1) / 2)))  # n=m=T=1
    for value, reduced in zip(tracer.sequence, mono.sequences["D"], strict=True):
        # both in 30+ digit arithmetic, rounded once to float
        assert value / eta0 == pytest.approx(reduced, rel=1e-12)


def test_second_approximation_self_diffusion():
    # Chapman & Cowling: [D]_2 = (59/58) [D]_1 for elastic hard spheres
    seq = tracer_diffusion(3, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, order=2).sequence
    assert seq[1] / seq[0] == pytest.approx(59 / 58, rel=1e-14)


def test_lorentz_gas_limit():
    # light tracer (m1/m2 -> 0) among hard spheres: D / [D]_1 -> 32/(9 pi) (Chapman & Cowling,
    # Lorentzian gas). Sonine approximations of elastic diffusion increase monotonically
    # towards the exact value; convergence is slow for the Lorentz gas, so 12 terms are
    # required to be within 0.5 % of the limit.
    seq = tracer_diffusion(3, 1e-4, 1.0, 1.0, 1.0, 1.0, 1.0, order=12).sequence
    ratios = [s / seq[0] for s in seq]
    limit = 32 / (9 * mpmath.pi)
    assert all(b > a for a, b in zip(ratios, ratios[1:], strict=False))
    assert ratios[-1] < limit
    assert ratios[-1] > limit * (1 - 5e-3)


def test_heavy_tracer_first_approximation_is_exact():
    # Rayleigh gas (m1/m2 -> infinity): the first approximation is already exact
    seq = tracer_diffusion(3, 1e4, 1.0, 1.0, 1.0, 1.0, 1.0, order=4).sequence
    assert seq[-1] / seq[0] == pytest.approx(1.0, abs=1e-6)


def test_inelastic_heavy_tracer_is_hotter():
    # a heavy tracer in a cooling host keeps a higher temperature (Garzó & Dufty 1999)
    result = tracer_diffusion(3, 5.0, 1.0, 1.0, 1.0, 0.8, 0.8, order=3)
    assert result.gamma > 1.0 and result.D > 0
