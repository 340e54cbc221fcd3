"""The compiled adaptive Dormand–Prince 5(4) stepper of the segregation ODEs, shared by the
dilute (``fast.py``) and the Enskog (``enskog_fast.py``) solvers: the tableau of Dormand &
Prince (1980), the same pair as scipy's RK45, with the same mixed error norm (per-component
atol) and step control; the tests check it against scipy's ``solve_ivp``.

The right-hand side is a compiled function ``rhs(s, y, args, out) -> bool`` writing dy/ds
into ``out``; ``args`` is a tuple of whatever it needs (coefficients, parameters, work
arrays). It returns False where y lies outside the region it is defined on (the Enskog
interpolant beyond phi_max): the step is retried smaller, and the integration stops with
status 4 if the step size underflows that way.

Each solver calls :func:`integrate` from a compiled wrapper of its own, into which numba
inlines it (``inline="always"``) so that ``rhs`` becomes a direct call: passed on at run time,
the function would be a process-specific address and numba would cache nothing. Numba checks
only the wrapper's own file for changes: after editing this module, delete the numba cache
files (``__pycache__/*.nbi``, ``*.nbc``) of ``fast`` and ``enskog_fast``, or their cached
wrappers keep the old stepper.

Arithmetic: stage times s + c_i h and stage states y + h (sum_j a_ij k_j), as in scipy (and
as the Enskog stepper was); the dilute one had written h/5 and (h a_21) k_1, so its results
moved in the last bits when this module replaced it (c_floor, c_min, eta_floor by ~1e-15
relative; the position of the flat minimum of c, p_hat_at_c_min, by ~1e-8; rtol 1e-6).
"""

from __future__ import annotations

import math

import numba
import numpy as np

#: Status codes of :func:`integrate`.
OK, TOO_MANY_STEPS, STEP_UNDERFLOW, NON_FINITE, RHS_REFUSED = 0, 1, 2, 3, 4

# The tableau as scalars, the stages written out: numba caches none of a function that
# indexes a global tuple or array at run time once a compiled function is passed in.
#: Nodes c_2..c_6 (c_1 = 0, stage 7 at s + h).
C2, C3, C4, C5, C6 = 1 / 5, 3 / 10, 4 / 5, 8 / 9, 1.0
A21 = 1 / 5
A31, A32 = 3 / 40, 9 / 40
A41, A42, A43 = 44 / 45, -56 / 15, 32 / 9
A51, A52, A53, A54 = 19372 / 6561, -25360 / 2187, 64448 / 6561, -212 / 729
A61, A62, A63, A64, A65 = 9017 / 3168, -355 / 33, 46732 / 5247, 49 / 176, -5103 / 18656
#: Fifth-order weights (b_2 = b_7 = 0) and error weights b - b_hat (e_2 = 0).
B1, B3, B4, B5, B6 = 35 / 384, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84
E1, E3, E4, E5, E6, E7 = (71 / 57600, -71 / 16695, 71 / 1920, -17253 / 339200, 22 / 525,
                          -1 / 40)


@numba.njit(cache=True, inline="always")
def _stages(rhs, s, h, y, args, ks, yt, yn):
    """Stages 2..7 of one step from (s, y), ks[0] = f(s, y) known, into ks[1..6]; yn gets
    the fifth-order solution. False if the right-hand side refused a stage (the step is
    abandoned there)."""
    n = y.shape[0]
    for i in range(n):
        yt[i] = y[i] + h * (A21 * ks[0, i])
    if not rhs(s + C2 * h, yt, args, ks[1]):
        return False
    for i in range(n):
        yt[i] = y[i] + h * (A31 * ks[0, i] + A32 * ks[1, i])
    if not rhs(s + C3 * h, yt, args, ks[2]):
        return False
    for i in range(n):
        yt[i] = y[i] + h * (A41 * ks[0, i] + A42 * ks[1, i] + A43 * ks[2, i])
    if not rhs(s + C4 * h, yt, args, ks[3]):
        return False
    for i in range(n):
        yt[i] = y[i] + h * (A51 * ks[0, i] + A52 * ks[1, i] + A53 * ks[2, i] + A54 * ks[3, i])
    if not rhs(s + C5 * h, yt, args, ks[4]):
        return False
    for i in range(n):
        yt[i] = y[i] + h * (A61 * ks[0, i] + A62 * ks[1, i] + A63 * ks[2, i] + A64 * ks[3, i]
                            + A65 * ks[4, i])
    if not rhs(s + C6 * h, yt, args, ks[5]):
        return False
    for i in range(n):
        yn[i] = y[i] + h * (B1 * ks[0, i] + B3 * ks[2, i] + B4 * ks[3, i] + B5 * ks[4, i]
                            + B6 * ks[5, i])
    return rhs(s + h, yn, args, ks[6])


@numba.njit(cache=True)
def _error_norm(h, y, yn, ks, rtol, atol):
    """RMS over the components of the error estimate scaled by atol + rtol max(|y|, |yn|)."""
    n = y.shape[0]
    err = 0.0
    for i in range(n):
        sc = atol[i] + rtol * max(abs(y[i]), abs(yn[i]))
        ei = h * (E1 * ks[0, i] + E3 * ks[2, i] + E4 * ks[3, i] + E5 * ks[4, i]
                  + E6 * ks[5, i] + E7 * ks[6, i]) / sc
        err += ei * ei
    return math.sqrt(err / n)


@numba.njit(cache=True, inline="always")
def integrate(rhs, s0, s1, y0, args, rtol, atol, max_steps, save):
    """Integrate dy/ds = rhs from s0 to s1; returns (status, nfev, ts, ys, fs) with the
    accepted steps (ts, ys and the derivatives fs only if ``save``; else the end point).
    status: OK, TOO_MANY_STEPS, STEP_UNDERFLOW, NON_FINITE, RHS_REFUSED (module constants)."""
    n = y0.shape[0]
    ks = np.empty((7, n))
    yt = np.empty(n)
    yn = np.empty(n)
    cap = max_steps + 1 if save else 1
    ts = np.empty(cap)
    ys = np.empty((cap, n))
    fs = np.empty((cap, n))
    y = y0.copy()
    s = s0
    if not rhs(s, y, args, ks[0]):
        return RHS_REFUSED, 1, ts[:1], ys[:1], fs[:1]
    nfev = 1
    h = min(0.01 * (s1 - s0), 0.05)
    count = 0
    if save:
        ts[0] = s
        ys[0] = y
        fs[0] = ks[0]
    steps = 0
    while s < s1:
        if steps >= max_steps:
            return TOO_MANY_STEPS, nfev, ts[:count + 1], ys[:count + 1], fs[:count + 1]
        if s + h > s1:
            h = s1 - s
        ok = _stages(rhs, s, h, y, args, ks, yt, yn)
        nfev += 6
        if not ok:
            # a stage stepped outside the right-hand side's domain: retry smaller; if the
            # accepted state itself is at its edge, the step size underflows
            h *= 0.2
            if h < 1e-10 * max(1.0, abs(s)):
                return RHS_REFUSED, nfev, ts[:count + 1], ys[:count + 1], fs[:count + 1]
            continue
        err = _error_norm(h, y, yn, ks, rtol, atol)
        if not math.isfinite(err):
            h *= 0.2
            if h < 1e-14 * max(1.0, abs(s)):
                return NON_FINITE, nfev, ts[:count + 1], ys[:count + 1], fs[:count + 1]
            continue
        if err <= 1.0:
            s = s + h
            for i in range(n):
                y[i] = yn[i]
                ks[0, i] = ks[6, i]
            steps += 1
            if save:
                count += 1
                ts[count] = s
                ys[count] = y
                fs[count] = ks[0]
            fac = 10.0 if err == 0 else min(10.0, 0.9 * err ** -0.2)
        else:
            fac = max(0.2, 0.9 * err ** -0.2)
        h *= fac
        if h < 1e-14 * max(1.0, abs(s)):
            return STEP_UNDERFLOW, nfev, ts[:count + 1], ys[:count + 1], fs[:count + 1]
    if not save:
        ts[0] = s
        ys[0] = y
        fs[0] = ks[0]
    return OK, nfev, ts[:count + 1], ys[:count + 1], fs[:count + 1]
