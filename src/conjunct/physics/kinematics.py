"""Piston kinematics: exact slider–crank and the sinusoidal reciprocating rig.

Conventions (DESIGN.md): crank angle θ in degrees, 0–720 for a four-stroke
cycle, θ = 0 at TDC at the start of the intake stroke, θ = 360° at firing TDC.
The piston displacement ``x`` is measured from TDC, positive away from the
cylinder head (towards the crankcase), and so is the piston velocity. The
crank turns at constant angular speed ω = 2πN/60 (N in rev/min).

Exact slider–crank (e.g. Heywood, *Internal Combustion Engine Fundamentals*,
1988, eq. 2.5; Taraza, *SAE* 930 002): with crank radius r, rod length ℓ,

    x(θ) = r(1 − cos θ) + ℓ − √(ℓ² − r² sin² θ)

The thesis eq. 2.22, u = rω[sin θ + (r/2ℓ) sin 2θ], is the first-order
expansion of dx/dt in r/ℓ (see docs/errata.md); it is not used here.
"""

from __future__ import annotations

import numpy as np

from conjunct import validation
from conjunct.errors import InputError

__all__ = [
    "piston_position",
    "piston_velocity",
    "piston_acceleration",
    "piston_velocity_first_order",
    "scotch_yoke_position",
    "scotch_yoke_velocity",
]


def _angle(crank_angle_deg) -> np.ndarray:
    return np.deg2rad(validation.array("crank_angle_deg", crank_angle_deg, "deg"))


def _geometry(crank_radius, rod_length) -> tuple[float, float]:
    r = validation.positive("crank_radius", crank_radius, "m")
    ell = validation.positive("rod_length", rod_length, "m")
    if ell <= r:
        raise InputError("rod_length", rod_length, f"a length > crank_radius = {r:g} m")
    return r, ell


def _omega(speed_rpm) -> float:
    return 2.0 * np.pi * validation.positive("speed_rpm", speed_rpm, "rev/min") / 60.0


def piston_position(crank_angle_deg, crank_radius, rod_length):
    """Distance of the piston pin from its TDC position, in m (exact slider–crank).

    x(θ) = r(1 − cos θ) + ℓ − √(ℓ² − r² sin² θ)        (Heywood 1988, eq. 2.5)

    x = 0 at TDC (θ = 0°, 360°), x = 2r at BDC (θ = 180°, 540°).

    Parameters
    ----------
    crank_angle_deg : array_like
        θ, crank angle (degrees); 0° = TDC at the start of intake.
    crank_radius : float
        r, crank radius (m), half the stroke.
    rod_length : float
        ℓ, connecting-rod length between pin centres (m), ℓ > r.

    Returns
    -------
    ndarray
        x, piston displacement from TDC towards the crankcase (m).
    """
    r, ell = _geometry(crank_radius, rod_length)
    theta = _angle(crank_angle_deg)
    s = np.sin(theta)
    return r * (1.0 - np.cos(theta)) + ell - np.sqrt(ell * ell - (r * s) ** 2)


def piston_velocity(crank_angle_deg, crank_radius, rod_length, speed_rpm):
    """Piston sliding velocity, in m/s (exact slider–crank, constant crank speed).

    u = dx/dt = ω r sin θ [1 + r cos θ / √(ℓ² − r² sin² θ)],   ω = 2πN/60

    the time derivative of ``piston_position`` (same module). Positive when the piston
    moves away from the cylinder head (0° < θ < 180°, 360° < θ < 540°); zero at
    0°, 180°, 360°, 540°. The thesis eq. 2.22 is the first-order expansion in
    r/ℓ of this expression (``piston_velocity_first_order``).

    Parameters
    ----------
    crank_angle_deg : array_like
        θ, crank angle (degrees); 0° = TDC at the start of intake.
    crank_radius : float
        r, crank radius (m).
    rod_length : float
        ℓ, connecting-rod length (m), ℓ > r.
    speed_rpm : float
        N, crankshaft speed (rev/min), > 0.

    Returns
    -------
    ndarray
        u, piston velocity (m/s).
    """
    r, ell = _geometry(crank_radius, rod_length)
    omega = _omega(speed_rpm)
    theta = _angle(crank_angle_deg)
    s, c = np.sin(theta), np.cos(theta)
    root = np.sqrt(ell * ell - (r * s) ** 2)
    return omega * r * s * (1.0 + r * c / root)


def piston_acceleration(crank_angle_deg, crank_radius, rod_length, speed_rpm):
    """Piston acceleration, in m/s² (exact slider–crank, constant crank speed).

    a = d²x/dt² = ω² [ r cos θ + r² cos 2θ / S + r⁴ sin² θ cos² θ / S³ ],
    S = √(ℓ² − r² sin² θ)

    (differentiation of :func:`piston_velocity` with dθ/dt = ω). Same sign
    convention as the velocity: positive towards the crankcase.

    Parameters
    ----------
    crank_angle_deg : array_like
        θ, crank angle (degrees).
    crank_radius : float
        r, crank radius (m).
    rod_length : float
        ℓ, connecting-rod length (m), ℓ > r.
    speed_rpm : float
        N, crankshaft speed (rev/min), > 0.

    Returns
    -------
    ndarray
        Piston acceleration (m/s²).
    """
    r, ell = _geometry(crank_radius, rod_length)
    omega = _omega(speed_rpm)
    theta = _angle(crank_angle_deg)
    s, c = np.sin(theta), np.cos(theta)
    root = np.sqrt(ell * ell - (r * s) ** 2)
    return omega**2 * (r * c + r * r * np.cos(2.0 * theta) / root
                       + r**4 * (s * c) ** 2 / root**3)


def piston_velocity_first_order(crank_angle_deg, crank_radius, rod_length, speed_rpm):
    """First-order (in r/ℓ) piston velocity of thesis eq. 2.22, in m/s.

    u ≈ ω r [sin θ + (r / 2ℓ) sin 2θ]

    Kept only as the documented small-r/ℓ limit of :func:`piston_velocity`:
    exact − first order = ωr (r/ℓ)³ sin³θ cos θ / 2 + O((r/ℓ)⁵); the package
    uses the exact relation.

    Parameters
    ----------
    crank_angle_deg : array_like
        θ, crank angle (degrees).
    crank_radius : float
        r, crank radius (m).
    rod_length : float
        ℓ, connecting-rod length (m), ℓ > r.
    speed_rpm : float
        N, crankshaft speed (rev/min), > 0.
    """
    r, ell = _geometry(crank_radius, rod_length)
    omega = _omega(speed_rpm)
    theta = _angle(crank_angle_deg)
    return omega * r * (np.sin(theta) + r / (2.0 * ell) * np.sin(2.0 * theta))


def scotch_yoke_position(crank_angle_deg, crank_radius, frequency_hz=None):
    """Displacement of a sinusoidal (Scotch-yoke) reciprocating rig, in m.

    x(θ) = r (1 − cos θ)

    the ℓ → ∞ limit of the slider–crank. x = 0 at the dead centre θ = 0 (the
    "head" end), positive away from it.

    Parameters
    ----------
    crank_angle_deg : array_like
        θ = 360° f t, phase of the drive (degrees).
    crank_radius : float
        r, crank (eccentric) radius (m), half the stroke.
    frequency_hz : float, optional
        Reciprocating frequency (Hz); accepted for symmetry with
        :func:`scotch_yoke_velocity`, not needed for the position.

    Returns
    -------
    ndarray
        x (m).
    """
    r = validation.positive("crank_radius", crank_radius, "m")
    if frequency_hz is not None:
        validation.positive("frequency_hz", frequency_hz, "Hz")
    return r * (1.0 - np.cos(_angle(crank_angle_deg)))


def scotch_yoke_velocity(crank_angle_deg, crank_radius, frequency_hz):
    """Sliding velocity of a sinusoidal (Scotch-yoke) reciprocating rig, in m/s.

    u = dx/dt = ω r sin θ,   ω = 2π f

    Positive away from the θ = 0 dead centre, as for :func:`piston_velocity`.

    Parameters
    ----------
    crank_angle_deg : array_like
        θ = 360° f t, phase of the drive (degrees).
    crank_radius : float
        r, crank (eccentric) radius (m).
    frequency_hz : float
        f, reciprocating frequency (Hz), > 0.

    Returns
    -------
    ndarray
        u (m/s).
    """
    r = validation.positive("crank_radius", crank_radius, "m")
    omega = 2.0 * np.pi * validation.positive("frequency_hz", frequency_hz, "Hz")
    return omega * r * np.sin(_angle(crank_angle_deg))
