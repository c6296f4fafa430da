"""The oil film on the liner over a ring's travel, and how the ring takes from and leaves oil on it.

The liner film h_l(z) (m) is held as the oil volume per unit circumference
of cells of equal length along the liner (z in m, the ring centre's travel
from its TDC position, + towards the crankcase). Each operation moves an
exact volume, so the oil is conserved to rounding:

* `LinerFilm.take` removes the oil of an interval the ring's inlet edge
  sweeps (the liner film entering the conjunction, Jeng 1992 Part II);
* `LinerFilm.deposit` spreads a volume over the interval the trailing edge
  sweeps (the film the ring leaves behind);
* `LinerFilm.restore` sets the film ahead of the ring to a supply thickness
  (the film the lower rings leave, `RingOilCoupling`).

A cell partly swept loses (or gains) in proportion to the swept length and
its remaining oil is spread over the cell (first-order upwind transport of
the liner film; the volume stays exact).

The split of the outlet film: in the ring's frame the ring face is at rest
and the liner moves at U = 2u_m. The oil leaving the trailing edge with the
volume flux q_out (m²/s; the Couette flux u_m θh of the cavitated film, or
the full-film flux) either stays on the ring face — at rest, so carrying no
flux — or leaves with the liner at U. Mass conservation therefore puts all of
q_out on the liner, as a film h_l = q_out/abs(U) behind the ring: for the
cavitated Couette film of liquid thickness θh this is the film split
θh/2 : θh/2 between liner and ring (the linear Couette profile carries θh at
the mean speed U/2, i.e. θh/2 at U), the split Jeng (1992, Part II) and Tian
(2002) use for the film left behind a ring.
"""

from __future__ import annotations

import math

import numba
import numpy as np

__all__ = ["LinerFilm", "RingOilCoupling"]


class LinerFilm:
    """Oil on the liner: cells of length ``dz`` (m) from ``z0`` (m) holding volume per circumference (m²).

    Parameters
    ----------
    z0, z1 : float
        Ends of the liner covered (m), z1 > z0.
    cells : int
        Number of cells.
    film : float
        Initial uniform film thickness (m).
    """

    def __init__(self, z0: float, z1: float, cells: int, film: float):
        self.z0 = float(z0)
        self.dz = (float(z1) - self.z0) / int(cells)
        self.volume = np.full(int(cells), float(film) * self.dz)

    @property
    def positions(self) -> np.ndarray:
        """Cell centres (m)."""
        return self.z0 + self.dz * (np.arange(self.volume.size) + 0.5)

    @property
    def film(self) -> np.ndarray:
        """Film thickness of each cell (m)."""
        return self.volume / self.dz

    def total(self) -> float:
        """Oil on the liner per unit circumference (m²)."""
        return float(self.volume.sum())

    def _overlap(self, a: float, b: float):
        """Cell indices and their overlap lengths (m) with [a, b] (clipped to the liner)."""
        i0, i1, a, b = _cells(self.volume.size, self.z0, self.dz, float(a), float(b))
        idx = np.arange(i0, i1)
        left = self.z0 + self.dz * idx
        overlap = np.minimum(left + self.dz, b) - np.maximum(left, a)
        return idx, np.maximum(overlap, 0.0)

    def take(self, a: float, b: float) -> float:
        """Remove the oil on [a, b] (m); return its volume per unit circumference (m²)."""
        return _take(self.volume, self.z0, self.dz, float(a), float(b))

    def deposit(self, a: float, b: float, volume: float) -> None:
        """Spread ``volume`` (m²) uniformly over [a, b] (m); into the cell at ``a`` if [a, b] is empty."""
        _deposit(self.volume, self.z0, self.dz, float(a), float(b), float(volume))

    def cell_edge(self, z: float, upwards: bool) -> float:
        """The cell boundary at or above (``upwards``) or at or below ``z`` (m)."""
        k = (z - self.z0) / self.dz
        return self.z0 + self.dz * (math.ceil(k) if upwards else math.floor(k))

    def restore(self, a: float, b: float, film: float) -> float:
        """Set the film on [a, b] (m) to ``film`` (m); return the volume added (m², < 0 if removed)."""
        idx, overlap = self._overlap(a, b)
        before = float(self.volume[idx].sum())
        frac = overlap / self.dz
        self.volume[idx] = self.volume[idx] * (1.0 - frac) + film * overlap
        return float(self.volume[idx].sum()) - before


class RingOilCoupling:
    """The oil exchange of a ring's inlet and trailing edges with a `LinerFilm`, step by step.

    Supply model (the lower rings of the pack): each time the ring starts a
    stroke in a ``supply_direction`` (+1 down, towards the crankcase; −1 up;
    0 both), the liner ahead of it over the rest of its travel (from the cell
    at its leading edge) is restored to ``supply_film`` — on a down stroke the second and oil-control rings, which
    lead the top ring down the liner, have just metered the film there.

    At each step the inlet edge is offered the oil of the liner it sweeps
    plus the oil bank it pushes (the oil the inlet did not take: the rejected
    excess accumulates ahead of the ring, Tian 2002); the flux the solver
    takes enters the film, the rest stays in the bank. The trailing edge
    leaves all the outlet flux on the liner (module docstring). At a reversal
    the bank is left beyond the ring's travel — above the top-dead-centre
    position it is the oil the ring scrapes up towards the combustion chamber,
    below the bottom one the oil scraped down to the crankcase — and counted
    as scraped oil of the stroke.

    Parameters
    ----------
    liner : LinerFilm
    half_width : float
        w/2, half the face width (m).
    position : (nt,) array
        Ring centre position on the liner at each step (m).
    u_mean : (nt,) array
        Entrainment speed in the ring frame at each step (m/s), −u/2.
    supply_film : float
        Supply film thickness (m).
    supply_direction : int
        +1, −1 or 0 (see above).
    """

    def __init__(self, liner, half_width, position, u_mean, supply_film, supply_direction):
        self.liner = liner
        self.half = float(half_width)
        self.position = np.asarray(position, float)
        self.u_mean = np.asarray(u_mean, float)
        self.supply_film = float(supply_film)
        self.supply_direction = int(supply_direction)
        self.bank = 0.0
        self.direction = 0
        self.previous = None  # position of the last settled step (m)
        self.reset_counters()

    def reset_counters(self):
        """Zero the running totals (m², per unit circumference): supplied, scraped, taken by the inlet,
        left by the trailing edge, and drawn from a flooded edge (``edge_inflow``)."""
        self.supplied = 0.0
        self.scraped = 0.0
        self.taken = 0.0
        self.left = 0.0
        self.edge_inflow = 0.0

    def counters(self) -> tuple[float, float, float, float, float, float]:
        """(supplied, scraped, taken, left, edge_inflow, bank), m² per unit circumference."""
        return self.supplied, self.scraped, self.taken, self.left, self.edge_inflow, self.bank

    def side(self, k: int) -> int:
        """Inlet edge of step k: 0 = upper (x = −w/2, ring moving up, u_m ≥ 0), 1 = lower."""
        return 0 if self.u_mean[k] >= 0.0 else 1

    def offer(self, k: int, dt: float) -> float:
        """Oil flux (m²/s) offered to the inlet edge over step k of length ``dt`` (s); 0 < dt.

        Takes the liner oil the inlet edge sweeps since the last step into the
        bank, after the supply rule at the start of a stroke.
        """
        z = self.position[k]
        z_prev = z if self.previous is None else self.previous
        move = z - z_prev
        direction = 0 if move == 0.0 else (1 if move > 0.0 else -1)
        if direction != 0 and direction != self.direction:
            if self.direction != 0:  # a reversal: the bank stays beyond the dead centre
                self.scraped += self.bank
                self.bank = 0.0
            self.direction = direction
            if self.supply_direction in (0, direction):
                # from the cell at the leading edge on: a partly restored cell would mix the supply
                # with the empty liner under the ring, and the inlet would see a thinner film
                ahead = self.liner.cell_edge(z_prev + direction * self.half, upwards=direction < 0)
                end = self.liner.z0 + self.liner.dz * self.liner.volume.size
                a, b = (ahead, end) if direction > 0 else (self.liner.z0, ahead)
                self.supplied += self.liner.restore(a, b, self.supply_film)
        edge = -self.half if self.side(k) == 0 else self.half
        a, b = sorted((z_prev + edge, z + edge))
        leading = (self.side(k) == 0 and move < 0.0) or (self.side(k) == 1 and move > 0.0)
        if leading:
            self.bank += self.liner.take(a, b)
        return self.bank / dt

    def settle(self, k: int, dt: float, inflow: float, outflow: float) -> None:
        """Book step k: ``inflow`` (m²/s) entered at the inlet edge, ``outflow`` (m²/s) left at the trailing one.

        Fluxes are positive into (inflow) and out of (outflow) the conjunction.
        An inflow beyond the bank, or a negative outflow, is oil drawn from the
        flooded edge reservoir (`edge_inflow`), zero with edges at the
        cavitation pressure.
        """
        z = self.position[k]
        z_prev = z if self.previous is None else self.previous
        self.bank -= inflow * dt
        self.taken += inflow * dt
        if self.bank < 0.0:
            self.edge_inflow -= self.bank
            self.bank = 0.0
        left = outflow * dt
        if left < 0.0:
            self.edge_inflow -= left
            left = 0.0
        self.left += left
        edge = self.half if self.side(k) == 0 else -self.half
        self.liner.deposit(z_prev + edge, z + edge, left)
        self.previous = z


# the per-step exchanges in place (a step sweeps a cell or two: numpy's small-array overhead would
# cost more than the arithmetic); `LinerFilm._overlap` takes its cells from `_cells` as well

@numba.njit(cache=True)
def _cells(n, z0, dz, a, b):
    """First and last+1 cell of the overlap of [a, b] with the liner (empty: i1 <= i0), and the clipped ends."""
    a, b = max(a, z0), min(b, z0 + dz * n)
    if b <= a:
        return 0, 0, a, b
    i0 = min(int((a - z0) / dz), n - 1)
    i1 = min(int(math.ceil((b - z0) / dz)), n)
    return i0, max(i1, i0 + 1), a, b


@numba.njit(cache=True)
def _overlap_length(z0, dz, i, a, b):
    """Length (m) of cell i within [a, b]."""
    left = z0 + dz * i
    return max(min(left + dz, b) - max(left, a), 0.0)


@numba.njit(cache=True)
def _take(volume, z0, dz, a, b):
    i0, i1, a, b = _cells(volume.size, z0, dz, a, b)
    taken = 0.0
    for i in range(i0, i1):
        remaining = volume[i] * max(1.0 - _overlap_length(z0, dz, i, a, b) / dz, 0.0)
        taken += volume[i] - remaining
        volume[i] = remaining
    return taken


@numba.njit(cache=True)
def _deposit(volume, z0, dz, a, b, amount):
    lo, hi = min(a, b), max(a, b)
    i0, i1, lo, hi = _cells(volume.size, z0, dz, lo, hi)
    total = 0.0
    for i in range(i0, i1):
        total += _overlap_length(z0, dz, i, lo, hi)
    if total > 0.0:
        for i in range(i0, i1):
            volume[i] += amount * (_overlap_length(z0, dz, i, lo, hi) / total)
    else:
        i = int(min(max((a - z0) // dz, 0.0), volume.size - 1))
        volume[i] += amount
