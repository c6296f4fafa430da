"""Exact solutions of the Reynolds equation used to verify the line-contact solver.

All functions are in SI units: positions and films in m, viscosity in Pa·s,
speeds in m/s, pressures in Pa (gauge above the boundary/cavitation pressure
unless stated).
"""

from __future__ import annotations

import dataclasses
import warnings

import numpy as np
from scipy import integrate, optimize

__all__ = ["plane_slider_pressure", "parallel_squeeze_pressure", "swift_stieber", "SwiftStieberSolution",
           "starved_slider", "StarvedSlider", "hertz_line_deflection_difference"]


def plane_slider_pressure(x, x_inlet, x_outlet, h_inlet, h_outlet, viscosity, u_mean):
    """Full-film pressure of the plane inclined slider (Reynolds 1886).

    Film h(x) linear from ``h_inlet`` at ``x_inlet`` to ``h_outlet`` at
    ``x_outlet``, p = 0 at both ends, entrainment ``u_mean`` from inlet to
    outlet. With m = dh/dx and h_m = 2 h1 h2/(h1 + h2) (the film at the
    pressure peak), integrating dp/dx = 12 η u_m (h − h_m)/h³ gives

        p(h) = (12 η u_m / m) [ (1/h1 − 1/h) − (h_m/2)(1/h1² − 1/h²) ].

    ``u_mean`` is signed along +x, so for x_inlet < x_outlet it is positive.
    """
    x = np.asarray(x, float)
    h1, h2 = float(h_inlet), float(h_outlet)
    m = (h2 - h1) / (x_outlet - x_inlet)
    h = h1 + m * (x - x_inlet)
    hm = 2.0 * h1 * h2 / (h1 + h2)
    return 12.0 * viscosity * u_mean / m * ((1.0 / h1 - 1.0 / h) - 0.5 * hm * (1.0 / h1**2 - 1.0 / h**2))


def parallel_squeeze_pressure(x, half_width, film, squeeze_velocity, viscosity):
    """Pressure of a parallel-plate squeeze film of width 2b, p(±b) = 0.

    d/dx(h³/(12η) dp/dx) = dh/dt with uniform h gives
    p(x) = 6 η (dh/dt) (x² − b²) / h³  (positive when dh/dt < 0).
    """
    x = np.asarray(x, float)
    return 6.0 * viscosity * squeeze_velocity * (x**2 - half_width**2) / film**3


@dataclasses.dataclass(frozen=True)
class SwiftStieberSolution:
    """Exact Swift–Stieber (Reynolds) solution of a steady converging–diverging film."""

    rupture: float          # m, where p = dp/dx = 0
    peak_position: float    # m
    peak_pressure: float    # Pa, gauge
    flow: float             # m²/s, u_m h(rupture)

    def pressure(self, x, film, x_inlet, viscosity, u_mean):
        """Gauge pressure (Pa) at ``x`` (0 beyond the rupture point)."""
        h_c = film(self.rupture)
        out = np.zeros_like(np.asarray(x, float))
        for i, xi in enumerate(np.atleast_1d(x)):
            lo, hi = sorted((x_inlet, xi))
            if (xi - self.rupture) * (x_inlet - self.rupture) > 0:  # upstream of rupture
                val, _ = integrate.quad(lambda s: (film(s) - h_c) / film(s) ** 3, lo, hi,
                                        epsabs=0.0, epsrel=1e-11, limit=200)
                out[i] = 12.0 * viscosity * abs(u_mean) * val
        return out


def swift_stieber(film, x_inlet, x_outlet, viscosity, u_mean, x_min=0.0):
    """Swift–Stieber (Reynolds) rupture point and peak of a flooded pad.

    Steady Reynolds equation dp/dx = 12 η u_m (h − h_c)/h³ from a flooded
    inlet at p = 0; the film ruptures at x_c in the diverging part where
    p = dp/dx = 0 (h_c = h(x_c)); downstream p = 0. For a flooded pad whose
    outlet is at the cavitation pressure, the JFO (mass-conserving) solution
    coincides with it (the cavity extends to the outlet, no reformation).

    Parameters
    ----------
    film : callable
        h(x) in m, smooth, with its minimum at ``x_min`` inside (x_inlet, x_outlet).
    x_inlet, x_outlet : float
        Inlet and outlet positions (m); the inlet may be on either side.
    viscosity : float
        η (Pa·s), constant.
    u_mean : float
        |entrainment speed| (m/s).
    """
    sgn = 1.0 if x_outlet > x_inlet else -1.0

    def p_at(xc):
        hc = film(xc)
        lo, hi = sorted((x_inlet, xc))
        with warnings.catch_warnings():  # near the root the integral is ~0: roundoff notes only
            warnings.simplefilter("ignore", integrate.IntegrationWarning)
            val, _ = integrate.quad(lambda s: (film(s) - hc) / film(s) ** 3, lo, hi,
                                    epsabs=0.0, epsrel=1e-11, limit=200)
        return val

    # p(x_c) as defined above is zero at the rupture point; search the diverging part
    a = x_min + sgn * 1e-12 * abs(x_outlet - x_inlet)
    b = x_outlet
    xc = optimize.brentq(p_at, min(a, b), max(a, b), xtol=1e-15, rtol=1e-14)
    hc = film(xc)
    # peak where h = h_c on the converging side
    xp = optimize.brentq(lambda s: film(s) - hc, min(x_inlet, x_min), max(x_inlet, x_min), xtol=1e-15, rtol=1e-14)
    lo, hi = sorted((x_inlet, xp))
    val, _ = integrate.quad(lambda s: (film(s) - hc) / film(s) ** 3, lo, hi, epsabs=0.0, epsrel=1e-11, limit=200)
    return SwiftStieberSolution(rupture=xc, peak_position=xp, peak_pressure=12.0 * viscosity * u_mean * val,
                                flow=u_mean * hc)


@dataclasses.dataclass(frozen=True)
class StarvedSlider:
    """Exact steady solution of a starved converging–diverging pad (Reynolds, meniscus at p = 0)."""

    meniscus: float         # m, where the full film starts (p = 0)
    rupture: float          # m, where p = dp/dx = 0 (h = h_c)
    peak_pressure: float    # Pa, gauge
    load: float             # N/m, ∫p dx

    def inlet_fill(self, film, x_inlet):
        """Liquid fraction of the gap at the inlet edge, h_c/h(x_inlet) (the Couette film θh = h_c)."""
        return film(self.rupture) / film(x_inlet)


def starved_slider(film, x_inlet, x_outlet, viscosity, u_mean, flow, x_min=0.0):
    """The starved pad: a given flow enters, the full film runs from a meniscus to a Reynolds rupture.

    Steady incompressible Reynolds equation dp/dx = 12 η u_m (h − h_c)/h³ with
    h_c = q/u_m fixed by the offered flow q (m²/s). Upstream of the meniscus
    x_m the gap is partly filled (the Couette film θh = h_c, p = 0); the film
    ruptures where h = h_c on the diverging side (p = dp/dx = 0) and x_m solves
    ∫_{x_m}^{x_c} (h − h_c)/h³ dx = 0 (the starved inlet of Jeng 1992 Part II and
    of Wedeven, Evans & Cameron 1971 for EHL, with the meniscus at the
    cavitation pressure). Raises ValueError if the flow floods the pad.

    Parameters
    ----------
    film : callable
        h(x) in m with its minimum at ``x_min``.
    x_inlet, x_outlet : float
        Edges (m), the inlet on either side.
    viscosity : float
        η (Pa·s).
    u_mean : float
        |entrainment speed| (m/s).
    flow : float
        Offered liquid flux q (m²/s), u_m h_min < q < u_m h(x_inlet).
    """
    hc = flow / u_mean

    def integral(a, b):
        lo, hi = sorted((a, b))
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", integrate.IntegrationWarning)
            val, _ = integrate.quad(lambda s: (film(s) - hc) / film(s) ** 3, lo, hi, epsabs=0.0, epsrel=1e-12,
                                    limit=200)
        return val

    xc = optimize.brentq(lambda s: film(s) - hc, *sorted((x_min, x_outlet)), xtol=1e-15, rtol=1e-14)
    xp = optimize.brentq(lambda s: film(s) - hc, *sorted((x_inlet, x_min)), xtol=1e-15, rtol=1e-14)
    # ∫_{x_m}^{x_c}: positive from the converging part upstream of x_p, negative between x_p and x_c
    deficit = integral(xp, xc)
    if integral(x_inlet, xp) < -deficit:
        raise ValueError("the offered flow floods the pad")
    xm = optimize.brentq(lambda s: integral(s, xp) + deficit, *sorted((x_inlet, xp)), xtol=1e-15, rtol=1e-14)
    scale = 12.0 * viscosity * u_mean
    pressure = lambda s: scale * integral(xm, s) if (s - xm) * (xc - s) > 0 else 0.0  # noqa: E731
    load, _ = integrate.quad(pressure, *sorted((xm, xc)), epsabs=0.0, epsrel=1e-9, limit=200, points=[xp])
    return StarvedSlider(meniscus=xm, rupture=xc, peak_pressure=scale * integral(xm, xp), load=load)


def hertz_line_deflection_difference(x, half_width, peak_pressure, modulus):
    """δ(0) − δ(x) (m) under a 2-D Hertz pressure p0 √(1 − x²/a²), |x| ≤ a.

    Inside the contact the surfaces conform to a parabola: the pressure
    p0 √(1 − x²/a²) displaces the surfaces by δ(0) − δ(x) = p0 x² / (a E*)
    (Johnson, Contact Mechanics, 1985, §5.2: p0 = a E*/(2R), δ(0) − δ(x) = x²/(2R)).
    """
    x = np.asarray(x, float)
    return peak_pressure * x**2 / (half_width * modulus)
