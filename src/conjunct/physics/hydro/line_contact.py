"""Steady (or single implicit step) line-contact solver: the public `solve_line_contact`."""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from conjunct.errors import ConvergenceError, InputError
from conjunct.physics.hydro import elrod
from conjunct.physics.mixed.asperity_table import SMOOTH

__all__ = ["solve_line_contact", "LineContactSolution"]


@dataclasses.dataclass(frozen=True, eq=False)
class LineContactSolution:
    """Result of `solve_line_contact`.

    Attributes
    ----------
    x : (n,) array
        Node positions (m).
    pressure : (n,) array
        Absolute pressure (Pa).
    theta : (n,) array
        Elrod's θ: ρ/ρ_c ≥ 1 in the full film, liquid fraction < 1 in cavitation.
    flow : (n-1,) array
        Liquid volume flux per unit width at the cavitation density, per cell
        face (m²/s), positive towards +x.
    converged : bool
    iterations : int
    residual : float
        Final scaled mass residual (dimensionless).
    """

    x: np.ndarray
    pressure: np.ndarray
    theta: np.ndarray
    flow: np.ndarray
    converged: bool
    iterations: int
    residual: float

    @property
    def cavitated(self) -> np.ndarray:
        """Boolean mask of cavitated nodes (θ < 1, or p at p_c for Swift–Stieber)."""
        return self.theta < 1.0


def _check_grid(x, h):
    x = np.asarray(x, float)
    h = np.asarray(h, float)
    if x.ndim != 1 or x.size < 5:
        raise InputError("x", f"array of shape {x.shape}", "at least 5 node positions in m")
    dx = np.diff(x)
    if np.any(dx <= 0) or np.ptp(dx) > 1e-9 * abs(dx[0]) * x.size:
        raise InputError("x", "non-uniform or non-increasing nodes", "uniformly spaced increasing positions in m")
    if h.shape != x.shape:
        raise InputError("h", f"array of shape {h.shape}", f"film thickness at the {x.size} nodes, in m")
    if not np.all(np.isfinite(h)) or np.any(h <= 0):
        raise InputError("h", f"min {np.nanmin(h):.3g}", "a film thickness > 0 m at every node")
    return x, h


def solve_line_contact(x, h, u_mean, lubricant, *, p_left, p_right, cavitation="elrod",
                       dt=None, h_old=None, theta_old=None, initial_theta=None, inlet_supply=None,
                       tolerance=1e-10, max_iterations=200, raise_on_failure=False):
    """Solve the 1-D Reynolds/Elrod equation on a rigid gap.

    Steady by default; with ``dt``, ``h_old`` and ``theta_old`` it takes one
    backward-Euler step of the transient equation (squeeze film), e.g. for a
    parallel-plate squeeze film.

    Parameters
    ----------
    x : (n,) array
        Uniform node positions (m).
    h : (n,) array
        Film thickness at the nodes (m), > 0.
    u_mean : float
        Mean entrainment speed (u1 + u2)/2 (m/s); > 0 entrains towards +x.
    lubricant : Lubricant
        Viscosity (Roelands), bulk modulus and cavitation pressure are used.
    p_left, p_right : float
        Absolute pressures at x[0] and x[-1] (Pa), flooded boundaries.
    cavitation : {"elrod", "swift-stieber", "steady-elrod", "none"}
        One of `conjunct.physics.hydro.CAVITATION_MODELS`: mass-conserving
        Elrod–Adams, Reynolds/Swift–Stieber (p ≥ p_c, no mass conservation),
        Elrod–Adams without film history (the steady equation even with
        ``dt``), or no cavitation condition at all (linear Reynolds).
    dt : float, optional
        Time step (s) of one implicit step; ``h_old`` (m) and ``theta_old``
        the state at the previous time (``theta_old`` defaults to the full film).
        Ignored by ``"steady-elrod"``.
    inlet_supply : float, optional
        Liquid flux offered to the inlet edge (m²/s per unit width, ≥ 0), e.g.
        |U|·h_l by an oil film h_l on the moving surface (U = 2u_m): the inlet
        is starved (θ < 1 at its edge node) when the flooded edge would take
        more (Elrod model only; see `elrod`). None: flooded.
    tolerance : float
        Newton tolerance on the mass residual scaled by h·(|u_m| + Δx/Δt) (dimensionless).
    raise_on_failure : bool
        Raise `ConvergenceError` instead of returning ``converged=False``.

    Returns
    -------
    LineContactSolution
    """
    x, h = _check_grid(x, h)
    model, history = elrod.film_model(lubricant, cavitation)
    if not math.isfinite(u_mean):
        raise InputError("u_mean", u_mean, "a finite speed in m/s")
    n = x.size
    dx = float(x[1] - x[0])
    for name, p in (("p_left", p_left), ("p_right", p_right)):
        if not math.isfinite(p) or p < 0:
            raise InputError(name, p, "an absolute pressure >= 0 Pa")
    if dt is not None and history:
        if not dt > 0:
            raise InputError("dt", dt, "a time step > 0 s")
        inv_dt = 1.0 / dt
        h_old = np.asarray(h if h_old is None else h_old, float)
        theta_old = np.ones(n) if theta_old is None else np.asarray(theta_old, float)
    else:
        inv_dt = 0.0
        h_old = h
        theta_old = np.ones(n)
    if inlet_supply is not None:
        if model.mode != elrod.MODE_ELROD:
            raise InputError("inlet_supply", inlet_supply, "None (flooded) unless cavitation = 'elrod' or 'steady-elrod'")
        if not math.isfinite(inlet_supply) or inlet_supply < 0:
            raise InputError("inlet_supply", inlet_supply, "a liquid flux >= 0 m^2/s")
    phi = np.zeros(n) if initial_theta is None else np.array(initial_theta, float) - 1.0
    h_ref = float(np.mean(h))
    q_ref = h_ref * (max(abs(u_mean), 1e-6) + (dx * inv_dt if inv_dt else 0.0))
    out = elrod.Output(film=np.empty(n), deflection=np.zeros(n), flow=np.empty(n - 1), info=np.zeros(6))
    elrod.newton_step(
        phi, 0.0, elrod.make_grid(x, h), model, SMOOTH,
        elrod.Step(inv_dt, float(u_mean), elrod.boundary_phi(model, p_left), elrod.boundary_phi(model, p_right),
                   0.0, q_ref, theta_old, h_old, -1.0 if inlet_supply is None else float(inlet_supply),
                   0 if u_mean >= 0 else 1),
        elrod.Newton(False, float(tolerance), 1.0, int(max_iterations), False), out)
    info = out.info
    converged = int(info[0]) == elrod.CONVERGED
    if not converged and raise_on_failure:
        raise ConvergenceError(f"line contact: Newton stopped after {int(info[1])} iterations "
                               f"with scaled residual {info[2]:.3g} > {tolerance:g}")
    return LineContactSolution(x=x, pressure=elrod.gauge_pressure(model, phi) + model.cavitation_pressure,
                               theta=1.0 + phi, flow=out.flow, converged=converged, iterations=int(info[1]),
                               residual=float(info[2]))
