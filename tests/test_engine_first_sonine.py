"""N = 1 of both families against the published closed forms (BDKS 1998, GSM 2007)."""

import numpy as np
import pytest
import sympy

from chapman.mono import derive_exact, evaluate, to_sympy
from chapman.spec import MonoSpec
from chapman.symbols import ALPHA
from tests.oracles import first_sonine

TEN_ALPHAS = np.linspace(1.0, 0.1, 10)


@pytest.mark.parametrize("family", ["maxwell", "hcs"])
@pytest.mark.parametrize("d", [2, 3])
def test_symbolic_equality(d, family):
    derived = derive_exact(MonoSpec(d, 1, family))
    published = first_sonine(ALPHA, d, family)
    for key, expr in published.items():
        assert sympy.cancel(to_sympy(derived[key]) - expr) == 0, key


@pytest.mark.parametrize("family", ["maxwell", "hcs"])
@pytest.mark.parametrize("d", [2, 3])
def test_numeric_at_ten_alphas(d, family):
    # cancel: mu* has the removable 0/0 of a2/zeta* at alpha = 1
    published = {k: sympy.cancel(v) for k, v in first_sonine(ALPHA, d, family).items()}
    for alpha in TEN_ALPHAS:
        values = evaluate(MonoSpec(d, 1, family), float(alpha), warn=False).values
        for key, expr in published.items():
            expected = float(expr.subs(ALPHA, sympy.Float(alpha, 30)))
            # 1e-12: the numeric path solves in 40-digit arithmetic and rounds once.
            assert values[key] == pytest.approx(expected, rel=1e-12, abs=1e-14), (key, alpha)


def test_self_diffusion_first_sonine_elastic():
    # Chapman & Cowling: first approximation D1 = 3/(8 n sigma^2) sqrt(T/(pi m)) for spheres and
    # 1/(2 n sigma) sqrt(T/(pi m)) for disks, i.e. D* = n m D/eta0 = 6/5 and 1.
    assert to_sympy(derive_exact(MonoSpec(3, 1))["D"]).subs(ALPHA, 1) == sympy.Rational(6, 5)
    assert to_sympy(derive_exact(MonoSpec(2, 1))["D"]).subs(ALPHA, 1) == 1
