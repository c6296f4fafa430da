"""Rough-surface and boundary-friction parameters (Greenwood–Tripp, eq. 2.13–2.14)."""

from __future__ import annotations

import dataclasses

from conjunct.params._base import check_fields, quantity

__all__ = ["Surface"]


@dataclasses.dataclass(frozen=True)
class Surface:
    """Composite roughness of the ring–liner pair and its boundary shear.

    Parameters
    ----------
    roughness : float
        σ, composite rms roughness (m).
    asperity_density_radius_sigma : float
        ζ·β_a·σ, roughness parameter (dimensionless), table 2.5.
    sigma_over_beta : float
        σ/β_a, rms roughness over asperity tip radius (dimensionless), table 2.5.
    eyring_stress : float
        τ0, Eyring shear stress of the boundary film (Pa).
    boundary_friction_coefficient : float
        m, pressure coefficient of the boundary shear strength (dimensionless).
    modulus : float
        E*, composite elastic modulus of the pair (Pa),
        1/E* = (1−ν1²)/E1 + (1−ν2²)/E2.
    source : str
        Where the surface data come from.
    """

    roughness: float = quantity("m", low=0.0)
    asperity_density_radius_sigma: float = quantity("1", low=0.0)
    sigma_over_beta: float = quantity("1", low=0.0)
    eyring_stress: float = quantity("Pa", low=0.0, low_open=False)
    boundary_friction_coefficient: float = quantity("1", low=0.0, high=2.0, low_open=False)
    modulus: float = quantity("Pa", low=1e6)  # > 1 MPa: a bare "112" is Pa, not GPa
    source: str = ""

    def __post_init__(self):
        check_fields(self, "surface.")
