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
    liner_temperature : tuple of float
        Liner temperature (K) along the ring's travel: () = the lubricant's own
        temperature everywhere (isothermal, the thesis); one value = uniform; two =
        at the ring's TDC and BDC positions, linear in between; more = at
        ``liner_temperature_position``, linear in between.
    liner_temperature_position : tuple of float
        Ring travel from its TDC position (m, + towards the crankcase) of each
        value of a profile of more than two (increasing, within [0, 2r]).
    liner_temperature_source : str
        Where the profile came from (a CSV path, or "case file").
    """

    bore: float = quantity("m", low=0.0)
    crank_radius: float = quantity("m", low=0.0)
    rod_length: float = quantity("m", low=0.0)
    speed: float = quantity("rad/s", low=0.0)
    trace_angle: tuple[float, ...] = ()
    trace_pressure: tuple[float, ...] = ()
    cylinder_pressure: str = ""
    ambient_pressure: float = quantity("Pa", low=0.0, default=101325.0)
    liner_temperature: tuple[float, ...] = ()
    liner_temperature_position: tuple[float, ...] = ()
    liner_temperature_source: str = ""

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
        self._check_liner_temperature()

    def _check_liner_temperature(self):
        from conjunct.validation import array

        t = array("engine.liner_temperature", self.liner_temperature, "K", low=200.0, high=700.0, ndim=1)
        z = array("engine.liner_temperature_position", self.liner_temperature_position, "m", low=0.0,
                  high=2.0 * self.crank_radius * (1 + 1e-9), low_open=False, ndim=1)
        if t.size > 2 or z.size:
            if z.size != t.size:
                raise InputError("engine.liner_temperature_position", list(z.tolist()),
                                 f"{t.size} positions (m), one per liner temperature")
            if np.any(np.diff(z) <= 0):
                raise InputError("engine.liner_temperature_position", list(z.tolist()), "increasing positions (m)")
        object.__setattr__(self, "liner_temperature", tuple(t.tolist()))
        object.__setattr__(self, "liner_temperature_position", tuple(z.tolist()))

    @property
    def isothermal(self) -> bool:
        """No liner temperature given: the lubricant's own temperature throughout."""
        return not self.liner_temperature

    def liner_temperature_at(self, position):
        """Liner temperature (K) at ring positions (m from the ring's TDC position), linear between the given points.

        Raises ValueError for an isothermal engine (no liner temperature).
        """
        t = self.liner_temperature
        if not t:
            raise ValueError("no liner temperature: the engine is isothermal")
        z = np.asarray(position, float)
        if len(t) == 1:
            return np.full(z.shape, t[0])
        where = self.liner_temperature_position or (0.0, 2.0 * self.crank_radius)
        return np.interp(z, where, t)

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
