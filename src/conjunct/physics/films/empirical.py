"""Empirical surface-force laws between flat walls (thesis §7.2.2–7.2.3).

Vectorised over the gap h (m); pressures in Pa, positive = repulsive.
"""

from __future__ import annotations

import functools

import numpy as np

from conjunct import validation
from conjunct.data import solvation_set
from conjunct.errors import InputError

__all__ = ["chan_horn_pressure", "van_der_waals_pressure", "solvation_parameters", "solvation_law"]


def chan_horn_pressure(h, amplitude, period, decay_length=None):
    """Oscillatory solvation pressure p_s(h) in Pa (thesis eq. 7.12).

    p_s = −C exp(−h/λ) cos(2π h/a)   (Israelachvili 1991, *Intermolecular and
    Surface Forces*, §13.6; fitted by Chan & Horn 1985 to SFA data), with
    λ = a unless ``decay_length`` is given.

    Parameters
    ----------
    h : array_like
        Wall-surface gap (m), ≥ 0.
    amplitude : float
        C = kT ρ(h → ∞) (Pa), e.g. 172 MPa for OMCTS.
    period : float
        a, oscillation period ≈ molecular diameter (m).
    decay_length : float, optional
        λ (m); defaults to ``period`` as in eq. 7.12.

    Returns
    -------
    ndarray
        p_s (Pa), positive = repulsive, of the shape of ``h``.
    """
    h = validation.array("h", h, "m", low=0.0, low_open=False)
    c = validation.positive("amplitude", amplitude, "Pa")
    a = validation.positive("period", period, "m")
    lam = a if decay_length is None else validation.positive("decay_length", decay_length, "m")
    return -c * np.exp(-h / lam) * np.cos(2.0 * np.pi * h / a)


def van_der_waals_pressure(h, hamaker):
    """Non-retarded van der Waals pressure between flat half-spaces, in Pa (eq. 7.13).

    p_w = −A_h / (6π h³)   (Israelachvili 1991, eq. 11.13 differentiated; attractive
    for A_h > 0).  Diverges at contact: h must be > 0.

    Parameters
    ----------
    h : array_like
        Gap (m), > 0.
    hamaker : float
        Hamaker constant A_h (J), typically 1e-21–1e-19; the thesis uses 1.4e-20.

    Returns
    -------
    ndarray
        p_w (Pa), negative (attractive) for A_h > 0, of the shape of ``h``.
    """
    h = validation.array("h", h, "m", low=0.0, low_open=False)
    if np.any(h == 0):
        raise InputError("h", 0.0, "gaps > 0 in m (p_w diverges at contact)")
    a_h = validation.number("hamaker", hamaker, "J")
    return -a_h / (6.0 * np.pi * h**3)


def solvation_parameters(name: str) -> dict:
    """Shipped Chan & Horn parameter set of eq. 7.12 (``omcts``, ``hexadecane``, ``tetradecane``).

    Returns a dict with ``amplitude`` C (Pa), ``period`` a (m) and ``source``
    (`conjunct.data.solvation_set`).

    Raises
    ------
    InputError
        For an unknown name, with a "did you mean".
    """
    return solvation_set(name)


def solvation_law(name: str):
    """Fast callable p_s(h) (Pa, h in m) of a shipped eq. 7.12 set."""
    p = solvation_parameters(name)
    return functools.partial(chan_horn_pressure, amplitude=p["amplitude"], period=p["period"])
