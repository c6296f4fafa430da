"""Periodic solutions of a driven two-component ODE: variable-step BDF2 over a cycle, and shooting.

For y' = F(y, u(t)) with a positive state y = (y0, y1) (pressures, densities …)
and a scalar forcing u(t) given at nodes t_k and linear in between,
`bdf2_cycle` integrates one period with the L-stable variable-step BDF2
(second order; Hairer, Nørsett & Wanner, *Solving ODEs I*, §III.5, variable step
size multistep methods): with the step
ratio ω = h_n/h_{n−1},

    y_{n+1} − a0 y_n + a1 y_{n−1} = β F(y_{n+1}, u(t_{n+1})),
    a0 = (1 + ω)²/(1 + 2ω),  a1 = ω²/(1 + 2ω),  β = h_n (1 + ω)/(1 + 2ω),

each implicit step solved by Newton's method (`implicit_solve`). The
monodromy matrix M = ∂y(end)/∂y(start) of the discrete map is propagated
through the same steps, and `periodic_orbit` finds the periodic state by
shooting: Newton's method on the cycle map y0 → Φ(y0) with Jacobian M.

The model supplies the residual of the implicit step as a numba function of
the signature `RESIDUAL_SIGNATURE`::

    residual(x0, x1, u, b0, b1, beta, coef) -> (G0, G1, ∂G0/∂x0, ∂G0/∂x1, ∂G1/∂x0, ∂G1/∂x1)
    G(x) = x − b − β F(x, u),  ∂G/∂x = I − β ∂F/∂x

where ``coef`` (float64 array) carries the model's constants. It is passed
as a first-class function (numba compiles it for that signature), so the
compiled driver is the same for every model and cached once; the driver has
an explicit signature and therefore loads when this module is imported.
"""

from __future__ import annotations

import math

import numba
import numpy as np
from numba import types

from conjunct.errors import ConvergenceError

__all__ = ["RESIDUAL_SIGNATURE", "HALVINGS_MAX", "implicit_solve", "bdf2_cycle", "periodic_orbit"]

#: numba signature of the implicit-step residual (see the module docstring).
RESIDUAL_SIGNATURE = types.UniTuple(types.float64, 6)(*[types.float64] * 6, types.float64[::1])
_RESIDUAL = types.FunctionType(RESIDUAL_SIGNATURE)

_NEWTON_MAX = 50
_NEWTON_RTOL = 1e-13
#: Most halvings of a step whose Newton solve fails.
HALVINGS_MAX = 30
_START_LEVEL = 4


@numba.njit(cache=True)
def implicit_solve(residual, x0, x1, u, b0, b1, beta, coef):
    """Newton's method with backtracking on max|G| for G(x) = 0 of one implicit step.

    Starts from (x0, x1) > 0 and keeps the iterates positive; converged when
    max|G| ≤ 1e-13 · max(x0, x1). ``residual``, ``u``, ``b``, ``beta``,
    ``coef``: see the module docstring (u and b in the units of the forcing
    and the state, beta in the time unit).

    Returns
    -------
    (bool, float, float, float, float, float, float)
        converged, x0, x1 and the Jacobian ∂G/∂x at the solution (j00, j01, j10, j11).
    """
    r0, r1, j00, j01, j10, j11 = residual(x0, x1, u, b0, b1, beta, coef)
    for _ in range(_NEWTON_MAX):
        norm = max(abs(r0), abs(r1))
        if norm <= _NEWTON_RTOL * max(x0, x1):
            return True, x0, x1, j00, j01, j10, j11
        det = j00 * j11 - j01 * j10
        d0 = (r0 * j11 - r1 * j01) / det
        d1 = (j00 * r1 - j10 * r0) / det
        lam = 1.0
        accepted = False
        for _ in range(40):
            y0 = x0 - lam * d0
            y1 = x1 - lam * d1
            if y0 > 0.0 and y1 > 0.0:
                s0, s1, i00, i01, i10, i11 = residual(y0, y1, u, b0, b1, beta, coef)
                if max(abs(s0), abs(s1)) < (1.0 - 1e-4 * lam) * norm:
                    accepted = True
                    break
            lam *= 0.5
        if not accepted:
            break
        x0, x1, r0, r1, j00, j01, j10, j11 = y0, y1, s0, s1, i00, i01, i10, i11
    return False, x0, x1, j00, j01, j10, j11


@numba.njit(types.int64(_RESIDUAL, types.float64[::1], types.float64[::1], types.int64[::1], types.float64[::1],
                        types.float64[::1], types.float64[:, ::1], types.float64[:, ::1]), cache=True)
def bdf2_cycle(residual, t_node, u_node, nsub, y_start, coef, out, monodromy):
    """Integrate y' = F(y, u(t)) over the nodes ``t_node`` with variable-step BDF2.

    Starts from ``y_start`` with an implicit-Euler step of 1/16 of the nominal
    step, the following steps doubling to the nominal step ``(t_{k+1} − t_k)/nsub[k]``.
    The forcing is ``u_node`` at the nodes, linear in between. A step whose
    Newton solve fails is halved (up to 2⁻³⁰, `HALVINGS_MAX`) and the step then
    doubles back (step ratio ≤ 2, inside BDF2's zero-stability bound 1 + √2).
    Sensitivities ∂y_n/∂y_start follow the same BDF2 formula:
    (∂G/∂x) S_{n+1} = a0 S_n − a1 S_{n−1}.

    Parameters
    ----------
    residual : numba function
        The implicit-step residual of the model (`RESIDUAL_SIGNATURE`).
    t_node : float64[::1]
        Strictly increasing node times (the model's time unit, e.g. s).
    u_node : float64[::1]
        Forcing at the nodes (the model's unit, e.g. Pa).
    nsub : int64[::1]
        Nominal steps per interval, ≥ 1 (one fewer than the nodes).
    y_start : float64[::1]
        Positive start state (the state's unit, e.g. Pa).
    coef : float64[::1]
        Model constants passed to ``residual``.
    out : float64[2, n]
        Written: the state at every node.
    monodromy : float64[2, 2]
        Written: ∂y(t_end)/∂y_start of the discrete map (dimensionless).

    Returns
    -------
    int
        0, or the index of the interval where a step failed, plus one.
    """
    y0 = y_start[0]
    y1 = y_start[1]
    y0p, y1p, hp = y0, y1, 0.0
    s00, s01, s10, s11 = 1.0, 0.0, 0.0, 1.0  # sensitivity ∂y_n/∂y_start
    q00, q01, q10, q11 = 1.0, 0.0, 0.0, 1.0  # ∂y_{n-1}/∂y_start
    out[0, 0] = y0
    out[1, 0] = y1
    level = _START_LEVEL  # self-start: implicit Euler at h/16, then the steps double
    for k in range(t_node.shape[0] - 1):
        span = t_node[k + 1] - t_node[k]
        h_nom = span / nsub[k]
        tau = 0.0
        while span - tau > 1e-9 * h_nom:
            h = h_nom / 2.0**level
            if span - tau - h < 1e-6 * h:
                h = span - tau
            u = u_node[k] + (u_node[k + 1] - u_node[k]) * ((tau + h) / span)
            if hp > 0.0:
                w = h / hp
                a0 = (1.0 + w) * (1.0 + w) / (1.0 + 2.0 * w)
                a1 = w * w / (1.0 + 2.0 * w)
                beta = h * (1.0 + w) / (1.0 + 2.0 * w)
                x0 = y0 + (y0 - y0p) * w  # linear predictor, kept positive
                x1 = y1 + (y1 - y1p) * w
                if x0 <= 0.0:
                    x0 = 0.5 * y0
                if x1 <= 0.0:
                    x1 = 0.5 * y1
            else:
                a0, a1, beta = 1.0, 0.0, h
                x0, x1 = y0, y1
            ok, x0, x1, j00, j01, j10, j11 = implicit_solve(
                residual, x0, x1, u, a0 * y0 - a1 * y0p, a0 * y1 - a1 * y1p, beta, coef)
            if not ok:
                level += 1
                if level > HALVINGS_MAX:
                    return k + 1
                continue
            e00 = a0 * s00 - a1 * q00
            e01 = a0 * s01 - a1 * q01
            e10 = a0 * s10 - a1 * q10
            e11 = a0 * s11 - a1 * q11
            det = j00 * j11 - j01 * j10
            q00, q01, q10, q11 = s00, s01, s10, s11
            s00 = (j11 * e00 - j01 * e10) / det
            s01 = (j11 * e01 - j01 * e11) / det
            s10 = (j00 * e10 - j10 * e00) / det
            s11 = (j00 * e11 - j10 * e01) / det
            y0p, y1p, y0, y1, hp = y0, y1, x0, x1, h
            tau += h
            if level > 0:
                level -= 1
        out[0, k + 1] = y0
        out[1, k + 1] = y1
    monodromy[0, 0] = s00
    monodromy[0, 1] = s01
    monodromy[1, 0] = s10
    monodromy[1, 1] = s11
    return 0


def periodic_orbit(cycle, y_start, *, cycles_max, tolerance, what, positive=True, descent=True):
    """Periodic state of a cycle map by shooting: Newton's method on y0 → Φ(y0).

    Each call ``cycle(y0, number)`` integrates one period from ``y0`` and
    returns the states at its nodes (an array (m, n), the last column Φ(y0))
    and the monodromy matrix M = ∂Φ/∂y0 (m, m) (e.g. from `bdf2_cycle`), its
    diagonal (m,) when the components are (taken as) uncoupled, or None when
    the map has none (then every start is the plain iterate). The next
    start is the Newton update y0 + (I − M)⁻¹(Φ(y0) − y0) while the
    periodicity residual decreases and the update stays positive, else the
    plain cycle-to-cycle iterate Φ(y0). A state of m components (the two
    pressures of the gas flow, the cells of a liner oil film) is any size.

    Parameters
    ----------
    cycle : callable
        ``(y0, number) -> (states, monodromy or None)``; raises `ConvergenceError`
        itself if its integration fails.
    y_start : array_like
        Start state of the first cycle (the state's unit).
    cycles_max : int
        Most cycles integrated.
    tolerance : float
        Converged when max|Φ(y0) − y0| ≤ tolerance × max|y| over the cycle
        (relative, dimensionless).
    what : str
        What the state is, for the error message.
    positive : bool
        The state is positive (pressures): a Newton update must be > 0; else
        non-negative (a film thickness): ≥ 0.
    descent : bool
        True: the update is taken only while the periodicity residual
        decreases. False: whenever the cycle returns one (the cycle's own
        estimate decides, e.g. a forward step while a reservoir fills and the
        residual grows, `conjunct.cases.liner_oil.starved_march`).

    Returns
    -------
    (ndarray, int, float)
        The states over the periodic cycle (2, n), the cycles integrated (the
        last one being the result) and the periodicity residual.

    Raises
    ------
    ConvergenceError
        If the state is not periodic within ``tolerance`` after ``cycles_max`` cycles.
    """
    y = np.array(y_start, dtype=float)
    previous = math.inf
    for cycles in range(1, cycles_max + 1):
        states, mono = cycle(y, cycles)
        end = states[:, -1].copy()
        residual = float(np.max(np.abs(end - y)) / np.max(np.abs(states)))
        if residual <= tolerance:
            return states, cycles, residual
        following = end
        if mono is not None and (residual < previous or not descent):
            with np.errstate(all="ignore"):
                if np.ndim(mono) == 1:
                    newton = y + (end - y) / (1.0 - mono)
                else:
                    newton = y + np.linalg.solve(np.eye(y.size) - mono, end - y)
            if np.all(np.isfinite(newton)) and np.all(newton > 0.0 if positive else newton >= 0.0):
                following = newton
        previous = residual
        y = following
    raise ConvergenceError(
        f"{what} not periodic after {cycles_max} cycles: relative change over a "
        f"cycle {residual:.3g} > tolerance {tolerance:g}")
