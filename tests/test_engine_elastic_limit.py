"""alpha = 1: the Sonine sequences converge to the Chapman–Cowling values of elastic gases."""

import pytest
import sympy

from chapman.mono import derive_exact, evaluate, to_sympy
from chapman.spec import MonoSpec
from chapman.symbols import ALPHA


def test_second_approximation_exact_3d():
    # Chapman & Cowling (1970), sec. 10.21: [eta]_2/[eta]_1 = 205/202, [kappa]_2/[kappa]_1 = 45/44
    second = derive_exact(MonoSpec(3, 2))
    assert to_sympy(second["eta"]).subs(ALPHA, 1) == sympy.Rational(205, 202)
    assert to_sympy(second["kappa"]).subs(ALPHA, 1) == sympy.Rational(45, 44)


def test_sequences_converge_3d():
    result = evaluate(MonoSpec(3, 10), 1.0)
    # Chapman & Cowling: converged ratios 1.016034 (viscosity), 1.025218 (conductivity),
    # quoted to 6 decimals, hence the tolerance.
    assert result.sequences["eta"][-1] == pytest.approx(1.016034, abs=1e-6)
    assert result.sequences["kappa"][-1] == pytest.approx(1.025218, abs=1e-6)
    for key in ("eta", "kappa", "D"):
        seq = result.sequences[key]
        increments = [b - a for a, b in zip(seq, seq[1:], strict=False)]
        assert all(inc > 0 for inc in increments), key  # variational: monotone from below
        assert increments[-1] < 1e-6 * seq[-1], key
    assert result.converged


def test_sequences_converge_2d():
    result = evaluate(MonoSpec(2, 10), 1.0)
    # Hard disks, Gass, J. Chem. Phys. 54, 1898 (1971): eta/eta_1 = 1.022, kappa/kappa_1 = 1.030
    # (3 significant digits published, hence abs 1e-3).
    assert result.sequences["eta"][-1] == pytest.approx(1.022, abs=1e-3)
    assert result.sequences["kappa"][-1] == pytest.approx(1.030, abs=1e-3)
    for key in ("eta", "kappa", "D"):
        seq = result.sequences[key]
        assert abs(seq[-1] - seq[-2]) < 2e-6 * seq[-1], key
    assert result.sequences["mu"] == [0.0] * 10  # no density-gradient heat flux when elastic
