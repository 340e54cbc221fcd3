"""Compiled right-hand side of the Enskog segregation ODEs (``enskog.py``), integrated by the
Dormand–Prince 5(4) stepper of ``dopri.py`` (the one of the dilute ``fast.py``), with a
tensor Chebyshev series in (c, phi) for the six fitted functions G5, G6, A, B, Fz, ln Z.

State y = (eta, w, t, I_A, Zh, ln phi) against s = ln p-hat, with w = logit(1 - c),
t = ln(T/(m0 g sigma_AB)), I_A the A content above, Zh the height quadrature
(z/sigma_AB = Zh_floor - Zh) and phi the solid volume (area) fraction.
"""

from __future__ import annotations

import math

import numba
import numpy as np

from solvers.segregation.dopri import integrate

NVAR = 6
NKEY = 6  # G5, G6, A, B, Fz, lnZ
# par layout (floats): m_A/m0, m_B/m0, phi_max, s_A^d/sigma_AB^d, s_B^d/sigma_AB^d, v_d
NPAR = 6


@numba.njit(cache=True)
def _basis(x, n, t, dt):
    """T_k(x) and T_k'(x), k < n, by the three-term recurrence (|x| <= 1: stable)."""
    t[0] = 1.0
    dt[0] = 0.0
    if n > 1:
        t[1] = x
        dt[1] = 1.0
    for k in range(2, n):
        t[k] = 2 * x * t[k - 1] - t[k - 2]
        dt[k] = 2 * t[k - 1] + 2 * x * dt[k - 1] - dt[k - 2]


@numba.njit(cache=True)
def _series(coef, x, y, tc, dtc, tp, dtp, v, vc, vp):
    """v_j = sum coef[k, l, j] T_k(x) T_l(y) and its x- and y-derivatives (in place)."""
    nc, nphi, nkey = coef.shape
    _basis(x, nc, tc, dtc)
    _basis(y, nphi, tp, dtp)
    for j in range(nkey):
        a = 0.0
        ax = 0.0
        ay = 0.0
        for k in range(nc):
            rs = 0.0
            rd = 0.0
            for m in range(nphi):
                cf = coef[k, m, j]
                rs += cf * tp[m]
                rd += cf * dtp[m]
            a += tc[k] * rs
            ax += dtc[k] * rs
            ay += tc[k] * rd
        v[j] = a
        vc[j] = ax
        vp[j] = ay


@numba.njit(cache=True)
def _rhs(s, y, args, out):
    """dy/ds into ``out`` (args: coef, par, work); False where phi leaves [0, phi_max]
    (outside the interpolant)."""
    coef, par, work = args
    ma, mb, phi_max, va, vb = par[0], par[1], par[2], par[3], par[4]
    nc, nphi = coef.shape[0], coef.shape[1]
    tc = work[0, :nc]
    dtc = work[1, :nc]
    tp = work[2, :nphi]
    dtp = work[3, :nphi]
    v = work[4, :NKEY]
    vc = work[5, :NKEY]
    vp = work[6, :NKEY]
    eta = y[0]
    w_ = y[1]
    if w_ >= 0:
        e = math.exp(-w_)
        uu = 1.0 / (1.0 + e)
        cc = e / (1.0 + e)
    else:
        e = math.exp(w_)
        cc = 1.0 / (1.0 + e)
        uu = e / (1.0 + e)
    phi = math.exp(y[5])
    if not phi <= phi_max:
        return False
    _series(coef, 1 - 2 * uu, 2 * phi / phi_max - 1, tc, dtc, tp, dtp, v, vc, vp)
    g5, g6, a, b, fz = v[0], v[1], v[2], v[3], v[4]
    # d/dc = 2 d/dx, d/dphi = (2/phi_max) d/dy
    a_c, b_c, lz_c = 2 * vc[2], 2 * vc[3], 2 * vc[5]
    kp = 2 * phi / phi_max  # phi d/dphi
    a_l, b_l, lz_l = kp * vp[2], kp * vp[3], kp * vp[5]
    lnz = v[5]
    wgt = cc * uu
    dc = -wgt * (g5 * eta + g6)  # dc/ds = -(F5 eta + F6)
    md = cc * va + uu * vb  # diameter moment M_d / sigma_AB^d
    dlphi = (1 + 2 * eta + ((va - vb) / md - lz_c) * dc) / (1 + lz_l)
    da = a_c * dc + a_l * dlphi
    db = b_c * dc + b_l * dlphi
    p = math.exp(s)
    mbar = ma * cc + mb * uu
    # B d eta/ds = dA/ds - eta dB/ds - eta (A - eta B) - Fz p^2 (docs/segregation.md sec. 11)
    out[0] = (da - eta * db - eta * (a - eta * b) - fz * p * p) / b
    out[1] = g5 * eta + g6
    out[2] = -2 * eta
    out[3] = p * cc / mbar
    out[4] = math.exp(y[2] + lnz) / mbar
    out[5] = dlphi
    return True


@numba.njit(cache=True)
def dopri(s0, s1, y0, coef, par, rtol, atol, max_steps, save):
    """Integrate from s0 to s1 with ``dopri.integrate``: (status, nfev, ts, ys, fs); status 0
    ok, 1 too many steps, 2 step underflow, 3 non-finite, 4 the volume fraction left the
    interpolant (phi > phi_max)."""
    work = np.empty((7, max(coef.shape[0], coef.shape[1], NKEY)))
    return integrate(_rhs, s0, s1, y0, (coef, par, work), rtol, atol, max_steps, save)


def run(coef: np.ndarray, par: np.ndarray, s0: float, s1: float, y0, rtol: float, atol,
        save: bool, max_steps: int = 200_000):
    """Integrate from s0 to s1 (``atol``: one absolute tolerance per component)."""
    atol = np.broadcast_to(np.asarray(atol, float), (NVAR,)).copy()
    return dopri(float(s0), float(s1), np.asarray(y0, float), np.ascontiguousarray(coef),
                 np.asarray(par, float), float(rtol), atol, int(max_steps), bool(save))
