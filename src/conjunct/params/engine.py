"""Engine parameters: slider–crank geometry, speed and cylinder-pressure trace."""

from __future__ import annotations

import dataclasses

import numpy as np

from conjunct.errors import InputError
from conjunct.params._base import check_fields, quantity

__all__ = ["Engine"]


@dataclasses.dataclass(frozen=True, eq=False)
class Engine:
    """A single cylinder of a four-stroke engine.

    Crank angle 0–720°, 0° = TDC at the start of the intake stroke, 360° =
    firing TDC (DESIGN.md).

    Parameters
    ----------
    bore : float
        Cylinder bore diameter (m).
    crank_radius : float
        r, crank radius (m); stroke = 2r.
    rod_length : float
        ℓ, connecting-rod length (m), > r.
    speed : float
        Crankshaft speed (rad/s).
    trace_angle : tuple of float
        Crank angles of the cylinder-pressure trace (degrees, 0–720, increasing).
    trace_pressure : tuple of float
        Absolute cylinder pressure at those angles (Pa).
    cylinder_pressure : str
        Where the trace came from (``"builtin:wiebe-2000rpm"`` or a CSV path).
    ambient_pressure : float
        Ambient (crankcase) pressure (Pa).
    """

    bore: float = quantity("m", low=0.0)
    crank_radius: float = quantity("m", low=0.0)
    rod_length: float = quantity("m", low=0.0)
    speed: float = quantity("rad/s", low=0.0)
    trace_angle: tuple[float, ...] = ()
    trace_pressure: tuple[float, ...] = ()
    cylinder_pressure: str = ""
    ambient_pressure: float = quantity("Pa", low=0.0, default=101325.0)

    def __post_init__(self):
        check_fields(self, "engine.")
        if self.rod_length <= self.crank_radius:
            raise InputError("engine.rod_length", self.rod_length,
                             f"a length > crank_radius = {self.crank_radius:g} m")
        a = np.asarray(self.trace_angle, float)
        p = np.asarray(self.trace_pressure, float)
        if a.ndim != 1 or a.size < 4 or a.shape != p.shape:
            raise InputError("engine.cylinder_pressure", self.cylinder_pressure,
                             "a trace of at least 4 (crank_angle_deg, pressure_Pa) rows")
        if not (np.all(np.isfinite(a)) and np.all(np.isfinite(p))):
            raise InputError("engine.cylinder_pressure", self.cylinder_pressure, "finite numbers")
        if np.any(np.diff(a) <= 0):
            raise InputError("engine.cylinder_pressure", self.cylinder_pressure,
                             "strictly increasing crank angles")
        if a[0] > 0.0 + 1e-9 or a[-1] < 720.0 - 1e-6 * 720 - (a[1] - a[0]) * 1.0001:
            raise InputError("engine.cylinder_pressure", self.cylinder_pressure,
                             f"crank angles covering 0-720 deg (got {a[0]:g}-{a[-1]:g})")
        if np.any(p <= 0):
            raise InputError("engine.cylinder_pressure", self.cylinder_pressure,
                             "absolute pressures > 0 Pa")
        object.__setattr__(self, "trace_angle", tuple(a.tolist()))  # Python floats: cheap to pickle
        object.__setattr__(self, "trace_pressure", tuple(p.tolist()))

    @property
    def speed_rpm(self) -> float:
        """Crankshaft speed (rev/min)."""
        return self.speed * 60.0 / (2.0 * np.pi)

    @property
    def displacement(self) -> float:
        """Swept volume of the cylinder (m³)."""
        return 0.25 * np.pi * self.bore**2 * 2.0 * self.crank_radius

    def pressure_at(self, crank_angle_deg):
        """Cylinder pressure (Pa, absolute) at crank angles (deg), periodic over 720°."""
        a = np.mod(np.asarray(crank_angle_deg, float), 720.0)
        return np.interp(a, self.trace_angle, self.trace_pressure, period=720.0)
