"""Elastic deflection of a half-space under a gridded pressure, by FFT (thesis eq. 7.14–7.15).

The normal surface displacement of two elastic bodies pressed by a pressure
p(x', y') (Boussinesq; Johnson, *Contact Mechanics*, 1985, eq. 3.20) is

    δ(x, y) = 1/(π E*) ∬ p(x', y') / √((x − x')² + (y − y')²) dx' dy',

1/E* = (1 − ν1²)/E1 + (1 − ν2²)/E2 (eq. 7.16). With p uniform over each grid
cell (Δx × Δy centred on its node) the discrete form is δ_ij = Σ D_{i−k, j−l} p_kl
(eq. 7.15), with Love's (1929) exact coefficients for a uniformly loaded
rectangle,

    D(X, Y) = 1/(π E*) [g(X+a, Y+b) − g(X+a, Y−b) − g(X−a, Y+b) + g(X−a, Y−b)],
    g(u, v) = u asinh(v/|u|) + v asinh(u/|v|),   a = Δx/2, b = Δy/2,

(the antiderivative ∬ du dv / √(u² + v²) = u ln(v + r) + v ln(u + r); the
terms u ln|u|, v ln|v| cancel in the four-corner sum). D depends only on the
node offsets, so δ is a linear convolution; it is computed as a circular
convolution on a grid zero-padded to (2nx, 2ny), which is exact for the
linear one (no periodic images): O(N log N), no dense matrix.
"""

from __future__ import annotations

import functools

import numpy as np
import scipy.fft as sfft

from conjunct import validation
from conjunct.errors import InputError

__all__ = ["half_space_deflection", "love_coefficients", "DeflectionOperator"]


def _g(u, v):
    """u asinh(v/|u|) + v asinh(u/|v|), 0 where its factor vanishes."""
    u = np.asarray(u, float)
    v = np.asarray(v, float)
    au, av = np.abs(u), np.abs(v)
    with np.errstate(divide="ignore", invalid="ignore"):
        t1 = np.where(au > 0, u * np.arcsinh(v / np.where(au > 0, au, 1.0)), 0.0)
        t2 = np.where(av > 0, v * np.arcsinh(u / np.where(av > 0, av, 1.0)), 0.0)
    return t1 + t2


def love_coefficients(x, y, dx, dy):
    """Displacement (m per Pa, times E*) at (x, y) of unit pressure on the cell [−Δx/2, Δx/2] × [−Δy/2, Δy/2].

    Returns π⁻¹ [g(x+a, y+b) − g(x+a, y−b) − g(x−a, y+b) + g(x−a, y−b)]
    (Love 1929; Johnson 1985 §3.2), to be divided by E* (Pa).

    Parameters
    ----------
    x, y : array_like
        Position relative to the cell centre (m).
    dx, dy : float
        Cell sides (m).
    """
    a, b = 0.5 * dx, 0.5 * dy
    x = np.asarray(x, float)
    y = np.asarray(y, float)
    return (_g(x + a, y + b) - _g(x + a, y - b) - _g(x - a, y + b) + _g(x - a, y - b)) / np.pi


@functools.lru_cache(maxsize=16)
def _kernel_fft(nx: int, ny: int, dx: float, dy: float, workers: int = 1):
    """FFT of the wrapped influence kernel on the padded (2nx, 2ny) grid (for E* = 1)."""
    mx, my = 2 * nx, 2 * ny
    ix = np.arange(mx)
    iy = np.arange(my)
    ox = np.where(ix < nx, ix, ix - mx).astype(float)  # offsets 0..nx-1, then -nx..-1
    oy = np.where(iy < ny, iy, iy - my).astype(float)
    k = love_coefficients(ox[:, None] * dx, oy[None, :] * dy, dx, dy)
    return sfft.rfft2(k, workers=workers)


class DeflectionOperator:
    """δ = D * p on a fixed grid: the kernel's FFT is computed once (and cached by grid).

    Parameters
    ----------
    shape : (int, int)
        Grid nodes (nx, ny).
    dx, dy : float
        Node spacings (m).
    modulus : float
        E* (Pa).
    """

    def __init__(self, shape, dx, dy, modulus):
        self.nx, self.ny = (int(s) for s in shape)
        self.dx, self.dy = float(dx), float(dy)
        self.modulus = float(modulus)
        self._khat = _kernel_fft(self.nx, self.ny, self.dx, self.dy)

    def __call__(self, pressure):
        """Deflection (m) of the (nx, ny) gauge pressure field (Pa).

        The 2-D transforms of the padded grid are pruned: the rows beyond nx are zero on the
        way in and not wanted on the way out, so the transforms along y run over nx rows only.
        """
        nx, ny = self.nx, self.ny
        spectrum = sfft.fft(sfft.rfft(pressure, n=2 * ny, axis=1), n=2 * nx, axis=0)
        spectrum *= self._khat
        out = sfft.irfft(sfft.ifft(spectrum, axis=0)[:nx], n=2 * ny, axis=1)
        return out[:, :ny] / self.modulus

    def self_coefficient(self):
        """D_00 (m/Pa): displacement of a node under unit pressure on its own cell."""
        return float(love_coefficients(0.0, 0.0, self.dx, self.dy)) / self.modulus


def half_space_deflection(pressure, dx, dy, modulus):
    """Normal deflection of the elastic half-space under a gridded pressure, in m (eq. 7.14–7.15).

    δ_ij = Σ_kl D_{i−k, j−l} p_kl with Love's coefficients for uniform pressure
    on each Δx × Δy cell centred on its node, evaluated by FFT on a grid
    zero-padded to twice the size (exact linear convolution, not periodic).

    Parameters
    ----------
    pressure : (nx, ny) array_like
        Pressure on the grid nodes (Pa), positive compressive; the gauge
        pressure above the ambient (a uniform ambient pressure on the finite
        patch would dig a spurious bowl).
    dx, dy : float
        Node spacings along the first and second axis (m).
    modulus : float
        Composite modulus E* (Pa), 1/E* = (1 − ν1²)/E1 + (1 − ν2²)/E2 (eq. 7.16);
        a rigid body on an elastic flat: E/(1 − ν²) of the flat.

    Returns
    -------
    (nx, ny) ndarray
        δ (m), positive away from the pressed surface (opening the gap).
    """
    p = validation.array("pressure", pressure, "Pa", ndim=2)
    if min(p.shape) < 1:
        raise InputError("pressure", f"an array of shape {p.shape}", "a 2-D pressure grid in Pa")
    dx = validation.positive("dx", dx, "m")
    dy = validation.positive("dy", dy, "m")
    e = validation.positive("modulus", modulus, "Pa")
    return DeflectionOperator(p.shape, dx, dy, e)(p)
