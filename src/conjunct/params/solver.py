"""Numerical settings of the ring–liner cycle solver."""

from __future__ import annotations

import dataclasses
import math

from conjunct.errors import InputError
from conjunct.params._base import check_fields, quantity
from conjunct.physics.hydro import CAVITATION_MODELS
from conjunct.validation import choice

__all__ = ["SolverSettings", "CAVITATION_MODELS"]


@dataclasses.dataclass(frozen=True)
class SolverSettings:
    """Grid, time step and tolerances.

    Parameters
    ----------
    nodes : int
        Grid points across the ring face (≥ 20).
    crank_step : float
        Crank-angle step (rad).
    cavitation : str
        One of `CAVITATION_MODELS` (`conjunct.physics.hydro`): ``"elrod"``,
        ``"swift-stieber"``, ``"steady-elrod"`` or ``"none"``.
    deflection : bool
        Include elastic deflection of the line contact (eq. 2.9–2.10).
    warmup : float
        Crank angle (rad) solved before 0° so the film history is periodic.
    tolerance : float
        Newton tolerance on the scaled mass residual (dimensionless).
    load_tolerance : float
        Load-balance tolerance abs(∫p dx + W_a − W)/W (dimensionless).
    max_iterations : int
        Newton iterations allowed per crank step.
    """

    nodes: int = 200
    crank_step: float = quantity("rad", low=0.0, high=math.radians(10.0), default=math.radians(0.25))
    cavitation: str = "elrod"
    deflection: bool = True
    warmup: float = quantity("rad", low=0.0, high=4 * math.pi, low_open=False, default=math.pi)
    tolerance: float = quantity("1", low=0.0, high=1e-2, default=1e-9)
    load_tolerance: float = quantity("1", low=0.0, high=0.1, default=1e-3)
    max_iterations: int = 60

    def __post_init__(self):
        check_fields(self, "solver.")
        for key in ("nodes", "max_iterations"):
            v = getattr(self, key)
            if isinstance(v, bool) or not isinstance(v, int) and not (isinstance(v, float) and v.is_integer()):
                raise InputError(f"solver.{key}", v, "an integer")
            object.__setattr__(self, key, int(v))
        if not 20 <= self.nodes <= 5000:
            raise InputError("solver.nodes", self.nodes, "an integer in [20, 5000]")
        if not 3 <= self.max_iterations <= 10000:
            raise InputError("solver.max_iterations", self.max_iterations, "an integer in [3, 10000]")
        object.__setattr__(self, "cavitation", choice("solver.cavitation", self.cavitation, CAVITATION_MODELS))
        if not isinstance(self.deflection, bool):
            raise InputError("solver.deflection", self.deflection, "true or false")
