"""Greenwood–Tripp statistical functions F_n(λ) and the asperity contact law.

F_n(λ) = (2π)^(-1/2) ∫_λ^∞ (s − λ)^n e^(−s²/2) ds           (thesis eq. 2.14)

is the n-th moment of the part of a unit Gaussian height distribution that lies
above the separation λ = h/σ (Greenwood & Williamson 1966; Greenwood & Tripp
1970–71). Three evaluators are provided:

* :func:`greenwood_tripp` — exact, any order n ≥ 0, vectorised over λ;
* :func:`greenwood_tripp_fit` — the fifth-order polynomial fits used in the
  thesis (eq. 2.15, Teodorescu et al. 2003), only on the range where they are
  accurate;
* :func:`greenwood_tripp_table` + :func:`greenwood_tripp_interp` — log F_n
  tabulated from the exact function and interpolated inside numba kernels.

:func:`greenwood_tripp_asperity_table` fills the cycle's
`~conjunct.physics.mixed.asperity_table.AsperityTable` from the contact law.
"""

from __future__ import annotations

import functools
import math

import numba
import numpy as np
from scipy import special

from conjunct.errors import InputError
from conjunct.physics.mixed.asperity_table import AsperityTable, log_lagrange
from conjunct.physics.mixed.friction import boundary_shear_stress
from conjunct.validation import array, choice, non_negative, number, positive

__all__ = [
    "greenwood_tripp",
    "greenwood_tripp_fit",
    "FIT_RANGE",
    "greenwood_tripp_table",
    "greenwood_tripp_interp",
    "greenwood_tripp_tabulated",
    "asperity_contact",
    "asperity_coefficients",
    "greenwood_tripp_asperity_table",
]

_INV_SQRT_2PI = 1.0 / math.sqrt(2.0 * math.pi)
# Below this λ, D_{-n-1}(λ) approaches overflow (≈ e^{λ²/4}); the Gaussian
# expectation series below is used instead (its error there is < 1e-15).
_LAM_SERIES = -25.0
# Above this λ, F_n underflows for every order of practical interest
# (F_n(40) ≈ Γ(n+1) φ(40)/40^(n+1) < 1e-300 for n ≤ 12).
_LAM_ZERO = 40.0
# Largest order accepted: scipy's pbdv is accurate to < 5e-9 up to n ≈ 12.5 over
# −25 ≤ λ ≤ 40 but loses digits beyond (1e-4 at n = 15, λ ≈ 31; measured).
_N_MAX = 12.0


def _check_order(n) -> float:
    return number("n", n, "1", low=0.0, high=_N_MAX, low_open=False)


def _check_lam(lam) -> np.ndarray:
    # ±inf are valid film ratios (F_n = 0 and ∞), so `validation.array` (finite values) does not fit
    x = np.asarray(lam, dtype=float)
    if np.any(np.isnan(x)):
        raise InputError("lam", lam, "film ratios h/sigma that are not NaN")
    return x


def _negative_series(n: float, lam: np.ndarray, terms: int = 12) -> np.ndarray:
    """F_n(λ) for λ ≪ 0 as the Gaussian expectation E[(a + s)^n], a = −λ.

    F_n(λ) = ∫_{−a}^∞ (a + s)^n φ(s) ds = a^n Σ_k C(n, 2k) (2k−1)!! a^(−2k)
    up to the Gaussian tail beyond s = −a (< φ(a)), asymptotic in 1/a².
    """
    a = -lam
    total = np.ones_like(a)
    coeff = 1.0
    for k in range(1, terms + 1):
        # C(n, 2k)(2k-1)!! from C(n, 2k-2)(2k-3)!!
        coeff *= (n - 2 * k + 2) * (n - 2 * k + 1) / ((2 * k) * (2 * k - 1)) * (2 * k - 1)
        total = total + coeff * a ** (-2.0 * k)
    return a**n * total


def greenwood_tripp(n, lam):
    """Exact Greenwood–Tripp function F_n(λ) (dimensionless).

    F_n(λ) = (2π)^(-1/2) ∫_λ^∞ (s − λ)^n e^(−s²/2) ds
           = Γ(n+1) (2π)^(-1/2) e^(−λ²/4) D_(−n−1)(λ)

    with D_ν the parabolic-cylinder function (DLMF 12.5.1: U(a, z) = D_(−a−1/2)(z)
    has the integral representation e^(−z²/4)/Γ(a+1/2) ∫_0^∞ t^(a−1/2) e^(−t²/2 − zt) dt;
    substitute s = λ + t). Evaluated with ``scipy.special.pbdv`` for
    λ ≥ −25; below, where D_(−n−1) would overflow, by the expectation series
    F_n(λ) = a^n Σ_k C(n, 2k)(2k−1)!! a^(−2k), a = −λ (exact to rounding there);
    F_n is set to 0 for λ > 40, where it is below 1e-300. Measured relative
    accuracy against adaptive quadrature: ≤ 4e-9 (near λ ≈ 6, where ``pbdv``
    changes method), ≤ 5e-13 elsewhere for n ≤ 4 and ≤ 4e-11 up to n = 12
    (docs/validation.md). Cost ≈ 4 µs per value (``pbdv`` is scalar
    Fortran); in loops over a cycle use ``greenwood_tripp_tabulated`` (same module)
    or the numba table (≈ 20 ns).

    Greenwood & Williamson, Proc. R. Soc. A 295 (1966) 300; Greenwood & Tripp,
    Proc. Inst. Mech. Eng. 185 (1970–71) 625; thesis eq. 2.14.

    Parameters
    ----------
    n : float
        Order, 0 ≤ n ≤ 12 (2 for the contact area, 5/2 for the load; the
        accuracy of ``pbdv`` limits the order).
    lam : array_like
        λ = h/σ, film thickness over composite rms roughness (dimensionless);
        any real value, ±inf allowed.

    Returns
    -------
    ndarray
        F_n(λ), same shape as ``lam``.

    Raises
    ------
    InputError
        If n is not a number in [0, 12] or λ contains NaN.
    """
    n = _check_order(n)
    x = _check_lam(lam)
    out = np.zeros_like(x)
    mid = (x >= _LAM_SERIES) & (x <= _LAM_ZERO)
    if np.any(mid):
        xm = x[mid]
        d, _ = special.pbdv(-n - 1.0, xm)
        out[mid] = math.gamma(n + 1.0) * _INV_SQRT_2PI * np.exp(-0.25 * xm * xm) * d
    low = x < _LAM_SERIES
    if np.any(low):
        with np.errstate(over="ignore", invalid="ignore"):
            vals = _negative_series(n, x[low], terms=int(n // 2) + 12)
        vals[np.isneginf(x[low])] = np.inf if n > 0 else 1.0
        out[low] = vals
    return out if out.ndim else float(out)


# ---------------------------------------------------------------------------
# Published polynomial fits (thesis eq. 2.15, corrected — docs/errata.md)
# ---------------------------------------------------------------------------

#: Coefficients (highest power first) of the fifth-order fits
#: F_2 ≈ −1e-4 (18λ⁵ − 281λ⁴ + 1728λ³ − 5258λ² + 8043λ − 5003)
#: F_5/2 ≈ −1e-4 (46λ⁵ − 574λ⁴ + 2958λ³ − 7844λ² + 10776λ − 6167)
#: (Teodorescu et al. 2003 / Arcoumanis et al. 1997; the thesis prints 776λ
#: for 10776λ in F_5/2, which violates F_5/2(0.1) by 19 % — docs/errata.md).
_FIT_COEFFS = {
    2.0: -1e-4 * np.array([18.0, -281.0, 1728.0, -5258.0, 8043.0, -5003.0]),
    2.5: -1e-4 * np.array([46.0, -574.0, 2958.0, -7844.0, 10776.0, -6167.0]),
}

#: λ-range on which each fit is within 5 % of the exact F_n (and 1e-3 absolute),
#: found by comparison with :func:`greenwood_tripp` on a 0.001 grid
#: (tests/reference/test_greenwood_tripp.py). Beyond it the fits fall off much
#: faster than F_n and turn negative at λ ≈ 2.30 (F_2) and λ ≈ 2.22 (F_5/2).
FIT_RANGE = {2.0: (0.0, 1.65), 2.5: (0.0, 1.70)}


def greenwood_tripp_fit(n, lam, *, outside: str = "raise"):
    """Fifth-order polynomial fits of F_2 and F_5/2 (thesis eq. 2.15, corrected).

    F_2(λ)   ≈ −0.0018λ⁵ + 0.0281λ⁴ − 0.1728λ³ + 0.5258λ² − 0.8043λ + 0.5003
    F_5/2(λ) ≈ −0.0046λ⁵ + 0.0574λ⁴ − 0.2958λ³ + 0.7844λ² − 1.0776λ + 0.6167

    (Teodorescu, Taraza, Henein & Bryzik, SAE 2003-01-0985; also Arcoumanis et
    al. 1997). Accurate only on :data:`FIT_RANGE` (relative error ≤ 5 % for
    0 ≤ λ ≤ 1.65 resp. 1.70; max errors measured are listed in
    docs/validation.md). They are not the "λ < 4" fits often quoted: beyond
    λ ≈ 2.2 they are negative.

    Parameters
    ----------
    n : float
        2 or 2.5.
    lam : array_like
        λ = h/σ (dimensionless).
    outside : {"raise", "exact"}
        What to do for λ outside :data:`FIT_RANGE`: raise ``InputError``
        (default) or return the exact :func:`greenwood_tripp` value there.

    Returns
    -------
    ndarray
        Fitted F_n(λ).
    """
    n = _check_order(n)
    if n not in _FIT_COEFFS:
        raise InputError("n", n, "2 or 2.5 (the orders with published polynomial fits)")
    outside = choice("outside", outside, ("raise", "exact"))
    x = _check_lam(lam)
    lo, hi = FIT_RANGE[n]
    bad = (x < lo) | (x > hi)
    if np.any(bad) and outside == "raise":
        raise InputError("lam", lam, f"film ratios in [{lo:g}, {hi:g}] where the F_{n:g} fit is accurate",
                         "use greenwood_tripp() or outside='exact'")
    out = np.polyval(_FIT_COEFFS[n], x)
    if np.any(bad):
        out = np.where(bad, greenwood_tripp(n, np.where(bad, x, 0.0)), out)
    return out if np.ndim(out) else float(out)


# ---------------------------------------------------------------------------
# Tabulated evaluator for numba kernels
# ---------------------------------------------------------------------------


def greenwood_tripp_table(n, lam_max: float = 10.0, step: float = 0.005, lam_min: float = -10.0):
    """Tabulate log F_n on a uniform λ grid for :func:`greenwood_tripp_interp`.

    Parameters
    ----------
    n : float
        Order n ≥ 0.
    lam_max : float
        Upper end of the table (dimensionless); beyond it the interpolant
        returns 0. The default 10 has F_n(10) < 2e-23 for n ≥ 0, i.e.
        negligible next to any hydrodynamic load.
    step : float
        Grid spacing Δλ (dimensionless); 0.005 gives a relative interpolation
        error below 1e-9 (cubic Lagrange, error ∝ Δλ⁴).
    lam_min : float
        Lower end (dimensionless), < lam_max; below it log F is extrapolated
        linearly with the end slope (a C¹ continuation for solver iterates —
        λ < −10 is an interference of ten roughness heights, not a film).

    Returns
    -------
    lam0 : float
        λ of the first node.
    dlam : float
        Node spacing.
    log_values : ndarray
        ln F_n at lam0 + k·dlam, k = 0 … K.
    """
    n = _check_order(n)
    step = number("step", step, "1", low=0.0, high=0.1)
    lam_min = number("lam_min", lam_min, "1")
    lam_max = number("lam_max", lam_max, "1", low=lam_min, high=_LAM_ZERO - 2.0)
    count = int(math.ceil((lam_max - lam_min) / step)) + 1
    lam = lam_min + step * np.arange(count)
    return float(lam_min), float(step), np.log(greenwood_tripp(n, lam))


@numba.njit(cache=True, nogil=True)
def greenwood_tripp_interp(lam, lam0, dlam, log_values):
    """F_n(λ) from a table of :func:`greenwood_tripp_table` (numba, scalar).

    Four-point (cubic) Lagrange interpolation of ln F_n on the uniform grid,
    then exp. Returns 0 beyond the last node (F_n negligible there); below the
    first node ln F_n is continued linearly with the end slope. Relative error
    ≤ 1e-6 wherever F_n > 1e-12 (tested; ≈ 1e-10 at the default step).

    Parameters
    ----------
    lam : float
        λ = h/σ (dimensionless).
    lam0, dlam : float
        First node and spacing of the table.
    log_values : 1-D float array
        ln F_n at the nodes.

    Returns
    -------
    float
        F_n(λ).
    """
    t = (lam - lam0) / dlam
    if t > log_values.shape[0] - 1:
        return 0.0
    return math.exp(log_lagrange(t, log_values))


@numba.njit(cache=True, nogil=True)
def _interp_many(lam, lam0, dlam, log_values, out):
    for k in range(lam.size):
        out[k] = greenwood_tripp_interp(lam[k], lam0, dlam, log_values)


@functools.cache
def _default_table(n: float):
    lam0, dlam, logs = greenwood_tripp_table(n)
    logs.setflags(write=False)
    return lam0, dlam, logs


def greenwood_tripp_tabulated(n, lam):
    """F_n(λ) from the default cached table (vectorised numpy front end, fast).

    Same values as :func:`greenwood_tripp` to a relative 1e-6 wherever
    F_n > 1e-12 (measured ≤ 3e-9 for −10 ≤ λ ≤ 10); 0 for λ > 10, where
    F_n < 2e-23; log-linear continuation below λ = −10 (:func:`greenwood_tripp_interp`).

    Parameters
    ----------
    n : float
        Order n ≥ 0.
    lam : array_like
        λ = h/σ (dimensionless).
    """
    n = _check_order(n)
    x = _check_lam(lam)
    flat = np.ascontiguousarray(x, dtype=float).ravel()
    out = np.empty_like(flat)
    _interp_many(flat, *_default_table(n), out)
    out = out.reshape(x.shape)
    return out if out.ndim else float(out)


# ---------------------------------------------------------------------------
# Asperity contact law
# ---------------------------------------------------------------------------


def asperity_coefficients(asperity_density_radius_sigma, sigma_over_beta, modulus):
    """Prefactors of the Greenwood–Tripp area and load (eq. 2.14, corrected).

    A_a/A = c_A F_2(λ),        c_A = π² (ζβσ)²
    W_a/A = c_W F_5/2(λ),      c_W = (16√2/15) π (ζβσ)² √(σ/β) E*

    with E* the Hertz composite modulus 1/E* = (1−ν1²)/E1 + (1−ν2²)/E2. The
    thesis (and Greenwood & Tripp) write (8√2/15) E', E' = 2E* being the
    Dowson–Higginson reduced modulus; see docs/errata.md (eq. 2.14) for the
    derivation, which tests/reference/test_greenwood_tripp.py checks by direct
    integration over pairs of Hertzian asperities.

    Parameters
    ----------
    asperity_density_radius_sigma : float
        ζβσ, asperity density × summit radius × rms roughness (dimensionless), ≥ 0.
    sigma_over_beta : float
        σ/β, rms roughness over summit radius (dimensionless), > 0.
    modulus : float
        E*, Hertz composite elastic modulus (Pa), > 0.

    Returns
    -------
    (float, float)
        c_A (dimensionless), c_W (Pa).
    """
    zbs = non_negative("asperity_density_radius_sigma", asperity_density_radius_sigma, "1")
    sob = positive("sigma_over_beta", sigma_over_beta, "1")
    e = positive("modulus", modulus, "Pa")
    c_area = math.pi**2 * zbs**2
    c_load = 16.0 * math.sqrt(2.0) / 15.0 * math.pi * zbs**2 * math.sqrt(sob) * e
    return c_area, c_load


def asperity_contact(film, roughness, asperity_density_radius_sigma, sigma_over_beta, modulus, *, exact=True):
    """Greenwood–Tripp asperity contact area ratio and asperity pressure.

    λ = h/σ
    A_a/A = π² (ζβσ)² F_2(λ)
    W_a/A = (16√2/15) π (ζβσ)² √(σ/β) E* F_5/2(λ)

    (Greenwood & Tripp 1970–71; thesis eq. 2.14 with E' = 2E*, see
    :func:`asperity_coefficients` and docs/errata.md). F_n are evaluated exactly
    (:func:`greenwood_tripp`), or from the cached table
    (:func:`greenwood_tripp_tabulated`, relative 1e-6) when ``exact=False``.

    Parameters
    ----------
    film : array_like
        h, local film thickness (separation of the mean planes) (m).
    roughness : float
        σ, composite rms roughness (m), > 0.
    asperity_density_radius_sigma : float
        ζβσ (dimensionless), table 2.5: 0.055.
    sigma_over_beta : float
        σ/β (dimensionless), table 2.5: 0.001.
    modulus : float
        E*, Hertz composite modulus (Pa).
    exact : bool
        Exact F_n (default) or the ≈200× faster table.

    Returns
    -------
    area_ratio : ndarray
        A_a/A, real over apparent contact area (dimensionless).
    asperity_pressure : ndarray
        W_a/A, load carried by asperities per apparent area (Pa).
    """
    sigma = positive("roughness", roughness, "m")
    c_area, c_load = asperity_coefficients(asperity_density_radius_sigma, sigma_over_beta, modulus)
    lam = array("film", film, "m") / sigma
    f = greenwood_tripp if exact else greenwood_tripp_tabulated
    return c_area * f(2.0, lam), c_load * f(2.5, lam)


def greenwood_tripp_asperity_table(roughness, asperity_density_radius_sigma, sigma_over_beta, modulus,
                                   eyring_stress, boundary_friction_coefficient):
    """The asperity table of the Greenwood–Tripp contact law (thesis eq. 2.13–2.14).

    On the separations h_k = σλ_k, λ_k = −10, −9.995, …, 10 (the nodes of
    :func:`greenwood_tripp_table`, from the exact :func:`greenwood_tripp`):

        W_a/A  = c_W F_5/2(λ)
        dW_a/dh = −(5/2) c_W F_3/2(λ)/σ          (dF_n/dλ = −n F_(n−1))
        A_a/A  = min(c_A F_2(λ), 1)
        τ_b    = τ0 · A_a/A + m · W_a/A          (eq. 2.13, part ``"boundary"``)

    with c_A, c_W of :func:`asperity_coefficients`. Greenwood–Tripp's
    separation is that of the mean planes of the surface heights, the
    table's own separation, so no shift applies. c_A F_2 exceeds 1 only for
    λ < −5.7 at the thesis's ζβσ = 0.055 (an interference of the mean planes
    by 5.7σ, outside the model's range): the real area is capped at the
    nominal area there. Above λ = 10, F_n < 2e-23 and the table ends (0);
    below λ = −10 ln W continues linearly (`asperity_table.asperity_pressure`).

    Parameters
    ----------
    roughness : float
        σ, composite rms roughness (m), > 0.
    asperity_density_radius_sigma : float
        ζβσ (dimensionless), ≥ 0 (0: smooth surfaces, a table of zeros).
    sigma_over_beta : float
        σ/β (dimensionless), > 0.
    modulus : float
        E*, Hertz composite elastic modulus (Pa), > 0.
    eyring_stress : float
        τ0, Eyring shear stress of the boundary film (Pa), ≥ 0.
    boundary_friction_coefficient : float
        m, pressure coefficient of the boundary shear strength (dimensionless), ≥ 0.

    Returns
    -------
    AsperityTable
    """
    sigma = positive("roughness", roughness, "m")
    c_area, c_load = asperity_coefficients(asperity_density_radius_sigma, sigma_over_beta, modulus)
    lam0, dlam, log_f52 = _default_table(2.5)
    log_f32 = _default_table(1.5)[2]
    log_f2 = _default_table(2.0)[2]
    h = sigma * (lam0 + dlam * np.arange(log_f52.size))
    pressure = c_load * np.exp(log_f52)
    area = np.minimum(c_area * np.exp(log_f2), 1.0)
    return AsperityTable(
        separation=h, pressure=pressure, pressure_derivative=-2.5 * c_load / sigma * np.exp(log_f32),
        area_ratio=area,
        shear_parts={"boundary": boundary_shear_stress(area, pressure, eyring_stress, boundary_friction_coefficient)},
        model="greenwood-tripp")
