"""Lubricant rheology: piezoviscosity and pressure–density relations.

All functions take SI quantities and are vectorised over ``p``.
"""

from __future__ import annotations

import numpy as np

__all__ = [
    "ROELANDS_P0",
    "roelands_log_ratio",
    "roelands_z",
    "roelands_viscosity",
    "dowson_higginson_density",
    "bulk_modulus_density",
    "roelands_pressure_viscosity",
    "walther_kinematic_viscosity",
    "walther_fit",
    "vogel_viscosity",
    "vogel_fit",
    "thermal_density",
]

#: Roelands reference pressure p0 (Pa), Roelands (1966).
ROELANDS_P0 = 1.98e8
#: ln(eta_inf) = -9.67 with eta_inf = 6.31e-5 Pa·s, Roelands (1966).
_LN_ETA_INF = 9.67


def roelands_log_ratio(viscosity: float) -> float:
    """ln(η0/η∞) = ln η0 + 9.67, the factor of the Roelands exponent (dimensionless).

    η∞ = 6.31e-5 Pa·s (Roelands 1966; thesis eq. A.39).

    Parameters
    ----------
    viscosity : float
        η0, viscosity at zero pressure (Pa·s).
    """
    value = np.log(viscosity) + _LN_ETA_INF
    return float(value) if np.ndim(value) == 0 else value


def roelands_z(viscosity: float, pressure_viscosity: float) -> float:
    """Roelands pressure–viscosity index Z (dimensionless).

    Z = α0 / [5.1e-9 · (ln η0 + 9.67)]  (thesis eq. 2.6 and A.39; Roelands 1966),
    chosen so that the initial slope d(ln η)/dp at p = 0 equals α0.

    Parameters
    ----------
    viscosity : float
        η0, viscosity at zero pressure (Pa·s).
    pressure_viscosity : float
        α0, pressure–viscosity coefficient (1/Pa).
    """
    return pressure_viscosity / (5.1e-9 * roelands_log_ratio(viscosity))


def roelands_viscosity(p, viscosity: float, pressure_viscosity: float):
    """Roelands piezoviscosity η(p) in Pa·s.

    η = η0 · exp{(ln η0 + 9.67) · [(1 + p/p0)^Z − 1]},  p0 = 1.98e8 Pa
    (Roelands 1966; thesis eq. A.39 — eq. 2.6 is garbled, see docs/errata.md).
    Pressures below zero gauge are clipped to zero: the law is not defined for
    tension and the film never sustains it.

    Parameters
    ----------
    p : array_like
        Pressure (Pa) relative to the reference state of η0.
    viscosity : float
        η0 (Pa·s).
    pressure_viscosity : float
        α0 (1/Pa).
    """
    p = np.maximum(np.asarray(p, dtype=float), 0.0)
    z = roelands_z(viscosity, pressure_viscosity)
    return viscosity * np.exp(roelands_log_ratio(viscosity) * ((1.0 + p / ROELANDS_P0) ** z - 1.0))


def dowson_higginson_density(p, density: float):
    """Dowson–Higginson density ρ(p) in kg/m³ for mineral oils.

    ρ = ρ0 · [1 + 0.6e-9 p / (1 + 1.7e-9 p)]  (Dowson & Higginson 1966; thesis eq. 2.7),
    p in Pa; clipped at p = 0.

    Parameters
    ----------
    p : array_like
        Pressure (Pa).
    density : float
        ρ0 at p = 0 (kg/m³).
    """
    p = np.maximum(np.asarray(p, dtype=float), 0.0)
    return density * (1.0 + 0.6e-9 * p / (1.0 + 1.7e-9 * p))


def bulk_modulus_density(p, density: float, bulk_modulus: float, reference_pressure: float = 0.0):
    """Density of a liquid of constant bulk modulus β, in kg/m³.

    ρ = ρ0 · exp[(p − p_ref)/β], the equation of state behind Elrod's universal
    variable θ = ρ/ρ_c with p = p_c + β ln θ (Elrod 1981; thesis eq. 2.1, 2.4).

    Parameters
    ----------
    p : array_like
        Pressure (Pa).
    density : float
        ρ0 at ``reference_pressure`` (kg/m³).
    bulk_modulus : float
        β (Pa).
    reference_pressure : float
        p_ref (Pa), by default 0.
    """
    p = np.asarray(p, dtype=float)
    return density * np.exp((p - reference_pressure) / bulk_modulus)


def roelands_pressure_viscosity(viscosity, z: float):
    """α0 = 5.1e-9 · Z · (ln η0 + 9.67) (1/Pa): the pressure–viscosity coefficient at another temperature.

    Roelands (1966) keeps the index Z of an oil independent of temperature, so
    the initial slope α0 = d(ln η)/dp at p = 0 follows the ambient viscosity
    η0(T) (the inverse of `roelands_z`; thesis eq. A.39). Vectorised over
    ``viscosity`` (Pa·s); ``z`` dimensionless.
    """
    return 5.1e-9 * z * roelands_log_ratio(viscosity)


def walther_kinematic_viscosity(temperature, a: float, b: float):
    """Kinematic viscosity ν (m²/s) by Walther's equation (ASTM D341).

    log10 log10(ν + 0.7) = a − b log10 T, ν in mm²/s (cSt) and T in K
    (ASTM D341-09, *Standard practice for viscosity–temperature charts for
    liquid petroleum products*, eq. 1–2, with Z = ν + 0.7; the small
    corrections below 2 cSt are omitted).

    Parameters
    ----------
    temperature : array_like
        T (K), > 0.
    a, b : float
        Walther constants (dimensionless), e.g. from `walther_fit`.
    """
    t = np.asarray(temperature, dtype=float)
    return (10.0 ** (10.0 ** (a - b * np.log10(t))) - 0.7) * 1e-6


def walther_fit(t1: float, nu1: float, t2: float, nu2: float) -> tuple[float, float]:
    """Walther constants (a, b) through two kinematic viscosities ν1, ν2 (m²/s) at T1 ≠ T2 (K) (ASTM D341)."""
    w1, w2 = (np.log10(np.log10(nu * 1e6 + 0.7)) for nu in (nu1, nu2))
    b = float((w1 - w2) / (np.log10(t2) - np.log10(t1)))
    return float(w1 + b * np.log10(t1)), b


def vogel_viscosity(temperature, a: float, b: float, c: float):
    """Vogel's equation η = a·exp[b/(T − c)] (Pa·s), T > c.

    Vogel (1921), *Phys. Z.* 22, 645; the Vogel–Fulcher–Tammann form used for
    lubricants (e.g. Stachowiak & Batchelor, *Engineering Tribology*, §2.6).

    Parameters
    ----------
    temperature : array_like
        T (K).
    a : float
        Pa·s.
    b, c : float
        K.
    """
    t = np.asarray(temperature, dtype=float)
    return a * np.exp(b / (t - c))


def vogel_fit(temperatures, viscosities) -> tuple[float, float, float]:
    """Vogel constants (a Pa·s, b K, c K) through three viscosities (Pa·s) at three temperatures (K), exactly.

    With l_i = ln η_i and R = (l1 − l2)/(l2 − l3), eliminating a and b gives
    c = [(T2 − T1)T3 − R(T3 − T2)T1]/[(T2 − T1) − R(T3 − T2)], then
    b = (l1 − l2)/[1/(T1 − c) − 1/(T2 − c)] and ln a = l1 − b/(T1 − c).

    Raises
    ------
    ValueError
        If the points admit no Vogel curve with b > 0 and c below the lowest temperature.
    """
    t1, t2, t3 = (float(v) for v in temperatures)
    l1, l2, l3 = (float(np.log(v)) for v in viscosities)
    r = (l1 - l2) / (l2 - l3)
    c = ((t2 - t1) * t3 - r * (t3 - t2) * t1) / ((t2 - t1) - r * (t3 - t2))
    b = (l1 - l2) / (1.0 / (t1 - c) - 1.0 / (t2 - c))
    if not (b > 0.0 and c < min(t1, t2, t3)):
        raise ValueError(f"no Vogel curve through these points (b = {b:g} K, c = {c:g} K)")
    return float(np.exp(l1 - b / (t1 - c))), float(b), float(c)


def thermal_density(temperature, density: float, reference_temperature: float, expansion: float):
    """Density with a linear thermal expansion, ρ = ρ_ref [1 − α_T (T − T_ref)] (kg/m³).

    Parameters
    ----------
    temperature : array_like
        T (K).
    density : float
        ρ_ref at ``reference_temperature`` (kg/m³).
    reference_temperature : float
        T_ref (K).
    expansion : float
        α_T, volumetric expansion coefficient (1/K), ≈ 6.5e-4 for mineral oils.
    """
    t = np.asarray(temperature, dtype=float)
    return density * (1.0 - expansion * (t - reference_temperature))
