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
