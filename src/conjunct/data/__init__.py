"""Shipped parameter sets, traces, profiles and built-in cases (TOML/CSV), each naming its source.

The loaders of the parameter sets (`conjunct.data.sets`) follow one pattern,
``<kind>_names()`` and ``<kind>_set(name)``; they sit below physics, which
asks for a set by name and reads no file itself.
"""

from conjunct.data import sets
from conjunct.data.sets import (  # noqa: F401 (re-exported: __all__ = sets.__all__)
    TRACE_UNITS,
    asperity_names,
    asperity_set,
    eyring_names,
    eyring_set,
    fluid_names,
    fluid_set,
    lubricant_names,
    lubricant_set,
    ring_pack_names,
    ring_pack_set,
    solvation_names,
    solvation_set,
    surface_names,
    surface_set,
    trace_names,
    trace_set,
    viscosity_temperature_names,
    viscosity_temperature_set,
)

__all__ = sets.__all__
