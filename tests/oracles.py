"""Published closed forms, re-typed from the papers: test oracles only, never used by the engine.

BDKS: Brey, Dufty, Kim, Santos, Phys. Rev. E 58, 4638 (1998), first Sonine approximation,
as restated in Garzó, Santos, Montanero, Physica A 376, 94 (2007), eqs. (15)-(21), and in
Brey, Ruiz-Montero, Moreno, PRE 63, 061305 (2001), App. A (with c* = 2 a2).
GSM: the modified first Sonine approximation of Garzó, Santos, Montanero (2007), where only
the a2 coefficients of the collision frequencies nu_eta*, nu_kappa* change.
van Noije & Ernst, Granular Matter 1, 57 (1998): a2 in the linear truncation.
"""

from __future__ import annotations

import sympy


def a2_van_noije_ernst(alpha, d):
    return (
        16
        * (1 - alpha)
        * (1 - 2 * alpha**2)
        / (9 + 24 * d - alpha * (41 - 8 * d) + 30 * alpha**2 * (1 - alpha))
    )


def first_sonine(alpha, d: int, family: str = "maxwell") -> dict:
    """zeta*, eta*, kappa*, mu* of BDKS (family 'maxwell') or GSM (family 'hcs')."""
    r = sympy.Rational
    a2 = a2_van_noije_ernst(alpha, d)
    zeta = r(d + 2, 4 * d) * (1 - alpha**2) * (1 + r(3, 16) * a2)
    if family == "maxwell":
        c_eta = -r(1, 32)
        c_kappa = (4 + 5 * d - 3 * (4 - d) * alpha) / 512
    else:
        c_eta = r(7, 16)
        c_kappa = (296 + 217 * d - 3 * (160 + 11 * d) * alpha) / 256
    nu_eta = r(3, 4 * d) * (1 - alpha + r(2 * d, 3)) * (1 + alpha) * (1 + c_eta * a2)
    nu_kappa = (1 + alpha) / d * (r(d - 1, 2) + r(3 * (d + 8), 16) * (1 - alpha) + c_kappa * a2)
    eta = 1 / (nu_eta - zeta / 2)
    kappa = r(d - 1, d) * (1 + 2 * a2) / (nu_kappa - 2 * zeta)
    mu = 2 * zeta * (kappa + (d - 1) * a2 / (d * zeta)) / (2 * nu_kappa - 3 * zeta)
    return {"zeta": zeta, "a2": a2, "eta": eta, "kappa": kappa, "mu": mu}
