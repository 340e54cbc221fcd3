"""Where the Sonine sequences converge and where the API says they do not."""

import warnings

import pytest

from chapman.mono import ConvergenceWarning, evaluate
from chapman.spec import MonoSpec


@pytest.mark.parametrize("d", [2, 3])
def test_converges_at_weak_inelasticity(d):
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        result = evaluate(MonoSpec(d, 8), 0.9, rtol=1e-3)
    assert result.converged and not result.reasons
    assert all(eig > 0 for eig in result.min_eigenvalue.values())


@pytest.mark.parametrize("d", [2, 3])
def test_breakdown_at_strong_inelasticity_is_reported(d):
    with pytest.warns(ConvergenceWarning, match="not converged"):
        result = evaluate(MonoSpec(d, 12), 0.3)
    assert not result.converged
    # the failure signal of the standard family: the truncated operator loses positivity
    assert min(result.min_eigenvalue.values()) < 0
    assert any("kappa" in reason for reason in result.reasons)


@pytest.mark.parametrize("weight", ["maxwell", "hcs"])
def test_numeric_sequence_equals_exact_orders(weight):
    # each entry N of the numeric sequence is the order-N system, not a block of a higher one
    import mpmath

    from chapman.mono import derive_exact

    result = evaluate(MonoSpec(2, 4, weight), 0.6, warn=False)
    for n in (1, 2, 3, 4):
        exact = derive_exact(MonoSpec(2, n, weight))
        for key in ("eta", "kappa", "mu", "D"):
            value = float(exact[key].evaluate(mpmath.mpf(0.6)))
            assert result.sequences[key][n - 1] == pytest.approx(value, rel=1e-12), (n, key)


def test_hcs_family_flags_its_non_positive_weight():
    # a2 < 0 above alpha = 1/sqrt(2): phi_M (1 + a2 S_2) < 0 at large c, seen by high orders
    with pytest.warns(ConvergenceWarning):
        result = evaluate(MonoSpec(2, 12, "hcs"), 0.9)
    assert any("HCS weight" in reason for reason in result.reasons)
