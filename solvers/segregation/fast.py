"""Compiled (numba) integration of the segregation ODEs: the Chebyshev series of F4, G5, G6,
F7, F8 and the right-hand side, integrated by the adaptive Dormand–Prince 5(4) stepper of
``dopri.py``, so that one shooting step costs ~1 ms instead of ~60 ms through scipy's
Python-level right-hand side. The tests check it against scipy's ``solve_ivp``.
"""

from __future__ import annotations

import math

import numba
import numpy as np

from solvers.segregation.dopri import integrate

NVAR = 5


@numba.njit(cache=True)
def _cheb2(coef, dcoef, x, v, dv):
    """Clenshaw for the 5 series and their derivatives at x (in place into v, dv)."""
    n = coef.shape[0]
    for j in range(5):
        b1 = 0.0
        b2 = 0.0
        for k in range(n - 1, 0, -1):
            b0 = coef[k, j] + 2 * x * b1 - b2
            b2 = b1
            b1 = b0
        v[j] = coef[0, j] + x * b1 - b2
        nd = dcoef.shape[0]
        b1 = 0.0
        b2 = 0.0
        for k in range(nd - 1, 0, -1):
            b0 = dcoef[k, j] + 2 * x * b1 - b2
            b2 = b1
            b1 = b0
        dv[j] = dcoef[0, j] + x * b1 - b2


@numba.njit(cache=True)
def _rhs(s, y, coef, dcoef, ma, mb, out, v, dv):
    # state: eta, w = logit(1 - c) = ln((1 - c)/c), ln T, I_A, Z. w keeps c in (0, 1) by
    # construction at any depth and carries 1 - c ~ p-hat^s (tiny at the top) with relative
    # precision; with F5 = c (1 - c) G5, F6 = c (1 - c) G6 its equation is regular:
    # dw/ds = (du/ds)/(u (1 - u)) = G5 eta + G6.
    eta = y[0]
    w_ = y[1]
    if w_ >= 0:
        uu = 1.0 / (1.0 + math.exp(-w_))
        cc = math.exp(-w_) / (1.0 + math.exp(-w_))
    else:
        cc = 1.0 / (1.0 + math.exp(w_))
        uu = math.exp(w_) / (1.0 + math.exp(w_))
    _cheb2(coef, dcoef, 1 - 2 * uu, v, dv)
    # F5, F6 = c (1 - c) G5, G6 (exact zeros at both ends, see coefficients.py)
    w = cc * uu
    f4, f5, f6, f7, f8 = v[0], w * v[1], w * v[2], v[3], v[4]
    d7, d8 = dv[3], dv[4]
    f1 = 1 + d7 * f5 / f7
    f2 = -d7 * f6 / f7 - d8 * f5 / f7 - f8 / f7
    f3 = d8 * f6 / f7
    p = math.exp(s)
    mbar = ma * cc + mb * (1 - cc)
    out[0] = f1 * eta * eta - f2 * eta + f3 - f4 * p * p
    out[1] = v[1] * eta + v[2]
    out[2] = -2 * eta
    out[3] = p * cc / mbar
    out[4] = math.exp(y[2]) / mbar


@numba.njit(cache=True)
def _ode_rhs(s, y, args, out):
    """``_rhs`` in the form of ``dopri.integrate`` (args: coef, dcoef, ma, mb, work v, dv)."""
    coef, dcoef, ma, mb, v, dv = args
    _rhs(s, y, coef, dcoef, ma, mb, out, v, dv)
    return True


@numba.njit(cache=True)
def dopri(s0, s1, y0, coef, dcoef, ma, mb, rtol, atol, max_steps, save):
    """Integrate from s0 to s1 with ``dopri.integrate``: (status, nfev, ts, ys, fs); status 0
    ok, 1 too many steps, 2 step size underflow, 3 non-finite state."""
    args = (coef, dcoef, ma, mb, np.empty(5), np.empty(5))
    return integrate(_ode_rhs, s0, s1, y0, args, rtol, atol, max_steps, save)


def run(coef: np.ndarray, dcoef: np.ndarray, ma: float, mb: float, s0: float, s1: float,
        y0, rtol: float, atol, save: bool, max_steps: int = 200_000):
    """``atol``: one absolute tolerance per component (array of 5)."""
    atol = np.broadcast_to(np.asarray(atol, float), (NVAR,)).copy()
    return dopri(float(s0), float(s1), np.asarray(y0, float), np.ascontiguousarray(coef),
                 np.ascontiguousarray(dcoef), float(ma), float(mb), float(rtol), atol,
                 int(max_steps), bool(save))
