r"""The flux representation of Serero, Goldhirsch, Noskowicz & Tan (J. Fluid Mech. 554, 237
(2006)) mapped exactly from the Garzó–Dufty coefficients of ``transport.py``.

Serero et al. write the species flux as a combination of grad ln T, grad ln n, grad ln c
(c = x1, the concentration of species A = 1) with coefficients kappa^T_A, kappa^n_A,
kappa^c_A. Their temperature is 3 times ours in 3D (p = n T/3), which leaves grad ln T
unchanged, so the ratios of these coefficients are convention-free. From
j1 = -(m1 m2 n/rho) D grad x1 - (rho/p) D_p grad p - (rho/T) D' grad T with
grad x1 = c grad ln c and grad p = p (grad ln n + grad ln T):

    kappa^c_A : kappa^n_A : kappa^T_A = (m1 m2 n/rho) D c : rho D_p : rho (D_p + D'),

hence the thermal segregation coefficient of their eq. (5.3),

    alpha_AB = (kappa^n_A - kappa^T_A)/kappa^c_A = -rho^2 D' / (m1 m2 n D c),

and kappa^n_A/kappa^c_A = rho^2 D_p/(m1 m2 n D c) (the gravity term beta_AB). Their
inelasticities are eps_ij = 1 - e_ij^2.
"""

from __future__ import annotations

import math

from chapman.mixture.hcs import BinaryMixture
from chapman.mixture.transport import mixture_transport


def restitution_from_eps(eps: float) -> float:
    """e = sqrt(1 - eps), eps = 1 - e^2 in Serero et al."""
    if not 0 <= eps < 1:
        raise ValueError(f"eps must be in [0, 1), got {eps!r}")
    return math.sqrt(1 - eps)


def flux_ratios(mix: BinaryMixture, order: int = 2) -> dict[str, float]:
    """alpha_AB and kappa^n_A/kappa^c_A at the mixture's composition c = x1 (0 < c)."""
    if mix.x1 <= 0:
        raise ValueError("x1 must be > 0: the ratios divide by kappa^c_A, proportional to c")
    v = mixture_transport(mix, order).values
    n = 1.0  # the ratios do not depend on n or T (both scale out)
    rho = n * (mix.x1 * mix.m1 + (1 - mix.x1) * mix.m2)
    denominator = mix.m1 * mix.m2 * n * v["D"] * mix.x1
    return {
        "alpha_AB": -(rho**2) * v["Dprime"] / denominator,
        "kappa_n_over_kappa_c": rho**2 * v["Dp"] / denominator,
    }
