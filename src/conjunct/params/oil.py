"""The ``[oil]`` section of a ring–liner cycle: the oil supply of the liner (flooded, or a starved inlet)."""

from __future__ import annotations

import dataclasses

from conjunct.errors import InputError
from conjunct.params._base import check_fields, quantity
from conjunct.validation import integer, number

__all__ = ["OilSupply", "LINER_CELLS", "check_starvable"]

#: cells of the liner film over the ring's travel (stroke + face width)
LINER_CELLS = 2000


@dataclasses.dataclass(frozen=True)
class OilSupply:
    """How much oil the liner carries to the ring's inlet (`conjunct.physics.hydro.liner`).

    ``supply = None`` ("flooded" in a case file, the default and the thesis's
    assumption): both face edges are flooded. A thickness h_s: the liner carries
    a film h_l(z) over the ring's travel; the inlet takes what it brings (a
    starved inlet when that is less than the flooded inlet would take), all the
    oil leaving the trailing edge is left on the liner behind the ring, and
    h_s is restored ahead of the ring at the start of each down stroke (the
    film the second and oil-control rings leave; on a rig, at the start of
    every stroke). Cycles are repeated until h_l is periodic.

    Parameters
    ----------
    supply : float or None
        h_s (m), in (0, 1 mm]; None = flooded.
    periodic_tolerance : float
        Periodic when the liner film at the cycle's end differs from its start
        by at most this fraction of its largest value (dimensionless), in (0, 0.1].
    cycles_max : int
        Most cycles before `ConvergenceError`, 1–100.
    """

    supply: float | None = None
    periodic_tolerance: float = quantity("1", low=0.0, high=0.1, default=1e-4)
    cycles_max: int = 60

    def __post_init__(self):
        check_fields(self, "oil.")
        if self.supply is not None:
            object.__setattr__(self, "supply", number("oil.supply", self.supply, "m", low=0.0, high=1e-3))
        object.__setattr__(self, "cycles_max", integer("oil.cycles_max", self.cycles_max, low=1, high=100))

    @property
    def flooded(self) -> bool:
        """Whether both edges are flooded (no liner film)."""
        return self.supply is None


def check_starvable(oil: OilSupply, cavitation: str) -> None:
    """A starved inlet needs the mass-conserving Elrod model (``solver.cavitation = "elrod"``)."""
    if not oil.flooded and cavitation != "elrod":
        raise InputError("oil.supply", oil.supply, "'flooded' unless solver.cavitation = 'elrod' "
                         "(a starved inlet needs the mass-conserving film)")
