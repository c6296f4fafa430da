"""Elastoplastic sphere–flat contact (Jackson & Green 2005) and ploughing friction.

Jackson & Green (2005), "A finite element study of elasto-plastic hemispherical
contact against a rigid flat", J. Tribol. 127, 343–354 (thesis eqs. 6.23–6.24
and the list below them). Notation: ω interference (m), ω* = ω/ωc, S_y yield
strength (Pa), E* composite modulus (Pa), ν Poisson ratio of the material that
yields, R composite radius (m).

    C   = 1.295 exp(0.736 ν)
    ωc  = (π C S_y / (2E*))² R,   ac = π C S_y R / (2E*),
    Pc  = (4/3) (R/E*)² (π C S_y / 2)³                       (critical values)
    ω* < ω*t = 1.9 :  P = Pc ω*^(3/2),   a² = R ω              (Hertz)
    ω* ≥ 1.9 :        P = Pc {exp(−0.25 ω*^(5/12)) ω*^(3/2)
                              + (4 H_G/(C S_y)) [1 − exp(−0.04 ω*^(5/9))] ω*}
                      a² = R ω (ω*/1.9)^B,   B = 0.14 exp(23 S_y/E*)
    H_G/S_y = 2.84 {1 − exp[−0.82 (a/R)^(−0.7)]}

(the first exponent is printed 0.17 in the 2005 paper and 0.25 in the thesis
and in Jackson & Green 2006; 0.25 makes the load continuous at ω* = 1.9 — see
docs/errata.md and the reference tests).
"""

from __future__ import annotations

import numpy as np

__all__ = [
    "TRANSITION_INTERFERENCE",
    "HARDNESS_TO_YIELD",
    "MAX_YIELD_STRAIN",
    "jackson_green_constants",
    "jackson_green_load",
    "jackson_green_contact_radius",
    "jackson_green_interference",
    "geometric_hardness",
    "ploughing_friction",
    "elastoplastic_friction",
]

#: ω*t, the dimensionless interference where the contact area law changes (Jackson & Green 2005).
TRANSITION_INTERFERENCE = 1.9
#: largest S_y/E* accepted: B = 0.14 exp(23 e_y) is already 0.44 there (the FE fits covered metals, e_y ~ 1e-3)
MAX_YIELD_STRAIN = 0.05
#: S_y = hardness / 2.8 (thesis, below eq. 6.24; Tabor's H ≈ 2.8 Y).
HARDNESS_TO_YIELD = 2.8


def jackson_green_constants(radius, modulus, poisson, yield_strength):
    """Critical values of Jackson & Green (2005) (thesis list below eq. 6.24).

    Parameters
    ----------
    radius : float
        R (m).
    modulus : float
        E* (Pa).
    poisson : float
        ν of the yielding material (dimensionless).
    yield_strength : float
        S_y (Pa).

    Returns
    -------
    dict
        C (–), B (–), critical_interference ωc (m), critical_radius ac (m),
        critical_load Pc (N).
    """
    e_y = yield_strength / modulus
    if not 0.0 < e_y <= MAX_YIELD_STRAIN:
        from conjunct.errors import InputError

        raise InputError("yield_strength", yield_strength,
                         f"a yield strength in Pa with 0 < S_y/E* <= {MAX_YIELD_STRAIN:g} (here E* = {modulus:.4g} Pa)",
                         "the Jackson-Green fit is far outside the metals it was fitted to beyond that")
    c = 1.295 * np.exp(0.736 * poisson)
    k = np.pi * c * yield_strength / (2.0 * modulus)
    return {
        "C": c,
        "B": 0.14 * np.exp(23.0 * yield_strength / modulus),
        "critical_interference": k * k * radius,
        "critical_radius": k * radius,
        "critical_load": 4.0 / 3.0 * (radius / modulus) ** 2 * (np.pi * c * yield_strength / 2.0) ** 3,
    }


def geometric_hardness(contact_radius, radius, yield_strength):
    """Geometric limit of the average pressure H_G = 2.84 S_y {1 − exp[−0.82 (a/R)^(−0.7)]} (Pa).

    Jackson & Green (2005) (thesis, below eq. 6.24): tends to 2.84 S_y
    for a/R → 0 and falls as the contact grows.

    Parameters
    ----------
    contact_radius : array_like
        a (m).
    radius : float
        R (m).
    yield_strength : float
        S_y (Pa).
    """
    ratio = np.maximum(np.asarray(contact_radius, dtype=float) / radius, 1e-300)
    return 2.84 * yield_strength * (1.0 - np.exp(-0.82 * ratio ** (-0.7)))


def jackson_green_contact_radius(interference, radius, modulus, poisson, yield_strength):
    """Contact radius a(ω) of Jackson & Green (2005), in m (0 for ω ≤ 0).

    a² = R ω for ω* < 1.9 (Hertz) and R ω (ω*/1.9)^B beyond.

    Parameters
    ----------
    interference : array_like
        ω (m).
    radius : float
        R (m).
    modulus : float
        E* (Pa).
    poisson : float
        ν (–).
    yield_strength : float
        S_y (Pa).
    """
    k = jackson_green_constants(radius, modulus, poisson, yield_strength)
    w = np.maximum(np.asarray(interference, dtype=float), 0.0)
    ws = w / k["critical_interference"]
    factor = np.where(ws < TRANSITION_INTERFERENCE, 1.0,
                      (np.maximum(ws, TRANSITION_INTERFERENCE) / TRANSITION_INTERFERENCE) ** k["B"])
    return np.sqrt(radius * w * factor)


def jackson_green_interference(contact_radius, radius, modulus, poisson, yield_strength):
    """Interference ω(a), the inverse of :func:`jackson_green_contact_radius` (thesis eq. 6.24), m.

    ω = a²/R below the transition, ω = ωc [(a/ac)² 1.9^B]^(1/(B+1)) beyond it
    ((a/ac)² ≥ 1.9, since ac² = R ωc).

    Parameters
    ----------
    contact_radius : array_like
        a (m).
    radius : float
        R (m).
    modulus : float
        E* (Pa).
    poisson : float
        ν (–).
    yield_strength : float
        S_y (Pa).
    """
    k = jackson_green_constants(radius, modulus, poisson, yield_strength)
    a = np.asarray(contact_radius, dtype=float)
    q = (a / k["critical_radius"]) ** 2
    b = k["B"]
    log_q = np.log(np.maximum(q, TRANSITION_INTERFERENCE))  # logs: B can be large for hard materials
    plastic = k["critical_interference"] * np.exp((log_q + b * np.log(TRANSITION_INTERFERENCE)) / (b + 1.0))
    return np.where(q < TRANSITION_INTERFERENCE, a * a / radius, plastic)


def jackson_green_load(interference, radius, modulus, poisson, yield_strength):
    """Normal load of an elastoplastic sphere on a rigid flat, Jackson & Green (2005) (N).

    P = Pc ω*^(3/2) for ω* < 1.9, and beyond it (thesis eq. 6.23)

        P = Pc {exp(−0.25 ω*^(5/12)) ω*^(3/2) + (4 H_G/(C S_y)) [1 − exp(−0.04 ω*^(5/9))] ω*},

    with H_G from ``geometric_hardness`` at a(ω) of
    ``jackson_green_contact_radius`` (same module). Zero for ω ≤ 0.

    Parameters
    ----------
    interference : array_like
        ω (m), positive into contact.
    radius : float
        R, composite radius (m), > 0.
    modulus : float
        E*, composite modulus (Pa), > 0.
    poisson : float
        ν of the material that yields (–), in (−1, 0.5].
    yield_strength : float
        S_y (Pa), > 0.

    Returns
    -------
    ndarray
        P (N).
    """
    from conjunct.validation import number, positive

    positive("radius", radius, "m")
    positive("modulus", modulus, "Pa")
    positive("yield_strength", yield_strength, "Pa")
    number("poisson", poisson, "1", low=-1.0, high=0.5)
    k = jackson_green_constants(radius, modulus, poisson, yield_strength)
    w = np.maximum(np.asarray(interference, dtype=float), 0.0)
    ws = w / k["critical_interference"]
    a = jackson_green_contact_radius(w, radius, modulus, poisson, yield_strength)
    hg = geometric_hardness(a, radius, yield_strength)
    plastic = (np.exp(-0.25 * ws ** (5.0 / 12.0)) * ws**1.5
               + 4.0 * hg / (k["C"] * yield_strength) * (1.0 - np.exp(-0.04 * ws ** (5.0 / 9.0))) * ws)
    return k["critical_load"] * np.where(ws < TRANSITION_INTERFERENCE, ws**1.5, plastic)


def ploughing_friction(penetration, radius, hardness):
    """Ploughing friction F_p = H · A2, A2 = 2 h_p d_p / 3, d_p = √(8 h_p R) (thesis eq. 6.31), N.

    A2 is the (parabolic) cross-section of the groove of depth h_p and width d_p
    ploughed by a sphere of radius R (Gohar & Rahnejat 2008); the resistance is
    the hardness H acting on it. Zero for h_p ≤ 0.

    Parameters
    ----------
    penetration : array_like
        h_p (m).
    radius : float
        R (m).
    hardness : float
        H (Pa).
    """
    h = np.maximum(np.asarray(penetration, dtype=float), 0.0)
    return hardness * 2.0 * h * np.sqrt(8.0 * h * radius) / 3.0


def elastoplastic_friction(interference, contact_radius, critical_interference, radius, hardness,
                           shear_strength):
    """Total friction of an elastoplastic asperity: adhesive shear plus ploughing (thesis eq. 6.32, corrected), N.

        F = τ_a π a² + H (2 h_p d_p / 3),   h_p = max(ω − ωc, 0),  d_p = √(8 h_p R),

    the adhesive friction τ_a·A of eq. 6.15 over the contact circle plus the
    ploughing term of eq. 6.31 — the superposition of Bowden & Tabor (1950).
    The thesis prints τ_a[πc² − πd_p²] for the adhesive part; with c the
    Dugdale-zone radius and d_p the groove width that term turns negative as
    soon as d_p > c (for table 6.1 from ω ≈ 0.3 nm on), contrary to the thesis's
    own fig. 6.20, where friction rises beyond ωc; see docs/errata.md.

    Parameters
    ----------
    interference : array_like
        ω, interference of the elastoplastic part of the contact (m).
    contact_radius : array_like
        a (m).
    critical_interference : float
        ωc (m).
    radius : float
        R (m).
    hardness : float
        H (Pa).
    shear_strength : float
        τ_a (Pa).
    """
    h = np.maximum(np.asarray(interference, dtype=float) - critical_interference, 0.0)
    a = np.asarray(contact_radius, dtype=float)
    return ploughing_friction(h, radius, hardness) + shear_strength * np.pi * a * a
