"""Lubricant parameters (public contract) and the shipped parameter sets."""

from __future__ import annotations

import dataclasses

import numpy as np

from conjunct.data import lubricant_names, lubricant_set, viscosity_temperature_names, viscosity_temperature_set
from conjunct.errors import InputError, did_you_mean
from conjunct.params._base import check_fields, quantity
from conjunct.physics import rheology
from conjunct.validation import number

__all__ = ["Lubricant", "lubricant", "lubricant_names", "VISCOSITY_LAWS", "viscosity_law"]

#: viscosity–temperature laws: name -> number of parameters
VISCOSITY_LAWS = {"none": 0, "walther": 2, "vogel": 3}


@dataclasses.dataclass(frozen=True)
class Lubricant:
    """A lubricant: its properties at a reference temperature, and how the viscosity changes with temperature.

    Parameters
    ----------
    name : str
        Identifier, e.g. ``"sae5w30-120c"``.
    viscosity : float
        η0, dynamic viscosity at zero gauge pressure (Pa·s).
    pressure_viscosity : float
        α0, pressure–viscosity coefficient (1/Pa); 0 disables piezoviscosity.
    density : float
        ρ0 at zero gauge pressure (kg/m³).
    bulk_modulus : float
        β, bulk modulus of the liquid (Pa), used by Elrod's θ–p relation.
    cavitation_pressure : float
        p_c, absolute pressure of the cavitated region (Pa).
    source : str
        Where the values come from.
    temperature : float or None
        T_ref (K), the temperature of the values above; None = not stated
        (the lubricant is then used isothermally only).
    viscosity_temperature : {"none", "walther", "vogel"}
        Law of η(T): Walther's ASTM D341 form log10 log10(ν + 0.7) = a − b log10 T
        (ν = η/ρ in mm²/s, T in K; parameters a, b) or Vogel's η = a·exp[b/(T − c)]
        (a Pa·s, b K, c K); "none" = no temperature dependence known.
    viscosity_parameters : tuple of float
        The law's parameters (above). The law gives the shape of η(T): the
        viscosity at T is ``viscosity`` · L(T)/L(T_ref).
    thermal_expansion : float
        α_T (1/K), ρ(T) = ρ0 [1 − α_T (T − T_ref)].

    The pressure–viscosity coefficient at another temperature follows
    Roelands' own form: the index Z of α0 and η0 at T_ref is kept, α0(T) =
    5.1e-9 Z (ln η0(T) + 9.67) (`rheology.roelands_pressure_viscosity`).
    """

    name: str
    viscosity: float = quantity("Pa*s", low=0.0)
    pressure_viscosity: float = quantity("1/Pa", low=0.0, high=1e-6, low_open=False)
    density: float = quantity("kg/m^3", low=0.0)
    bulk_modulus: float = quantity("Pa", low=0.0)
    cavitation_pressure: float = quantity("Pa", low=0.0, low_open=False)
    source: str = ""
    temperature: float | None = None
    viscosity_temperature: str = "none"
    viscosity_parameters: tuple[float, ...] = ()
    thermal_expansion: float = quantity("1/K", low=0.0, high=1e-2, low_open=False, default=0.0)

    def __post_init__(self):
        check_fields(self, "lubricant.")
        if self.viscosity >= 1e3:
            raise InputError("lubricant.viscosity", self.viscosity, "a viscosity below 1000 Pa*s")
        if self.temperature is not None:
            object.__setattr__(self, "temperature", number("lubricant.temperature", self.temperature, "K",
                                                           low=150.0, high=700.0))
        law = self.viscosity_temperature
        if not isinstance(law, str) or law.lower() not in VISCOSITY_LAWS:
            raise InputError("lubricant.viscosity_temperature", law, "one of " + ", ".join(map(repr, VISCOSITY_LAWS)),
                             did_you_mean(str(law), VISCOSITY_LAWS))
        law = law.lower()
        object.__setattr__(self, "viscosity_temperature", law)
        params = tuple(number(f"lubricant.viscosity_parameters[{i}]", v) for i, v in
                       enumerate(np.atleast_1d(np.asarray(self.viscosity_parameters, float)).tolist()))
        if len(params) != VISCOSITY_LAWS[law]:
            raise InputError("lubricant.viscosity_parameters", list(params),
                             f"{VISCOSITY_LAWS[law]} numbers for viscosity_temperature = {law!r}")
        if law != "none" and self.temperature is None:
            raise InputError("lubricant.temperature", None, "the reference temperature (K) of a lubricant with a "
                             "viscosity-temperature law", "missing")
        object.__setattr__(self, "viscosity_parameters", params)

    def _law(self, temperature):
        """L(T): Walther's dynamic viscosity ρ(T)ν(T) or Vogel's η(T) (Pa·s), the shape of η(T)."""
        if self.viscosity_temperature == "walther":
            return self.density_at(0.0, temperature) * rheology.walther_kinematic_viscosity(
                temperature, *self.viscosity_parameters)
        return rheology.vogel_viscosity(temperature, *self.viscosity_parameters)

    def check_temperature(self, temperature, parameter: str = "engine.liner_temperature") -> np.ndarray:
        """``temperature`` (K) as an array, if the lubricant can be taken there; raises `InputError` if not.

        Anywhere with a viscosity–temperature law (Vogel: above its c); only
        at T_ref without one. ``parameter`` names the input in the error.
        """
        t = np.asarray(temperature, float)
        if self.viscosity_temperature == "none":
            if self.temperature is None or np.any(t != self.temperature):
                ref = "no stated temperature" if self.temperature is None else f"T_ref = {self.temperature:g} K"
                raise InputError(parameter, f"{t.min():g}-{t.max():g} K" if t.size > 1 else float(t.ravel()[0]),
                                 f"the lubricant's own temperature: lubricant {self.name!r} has {ref} and no "
                                 "viscosity-temperature law (lubricant.viscosity_temperature)")
        elif self.viscosity_temperature == "vogel" and np.any(t <= self.viscosity_parameters[2] + 10.0):
            raise InputError(parameter, float(t.min()), f"temperatures > {self.viscosity_parameters[2] + 10.0:g} K "
                             "(10 K above the Vogel temperature c)")
        return t

    def viscosity_at_temperature(self, temperature):
        """η0(T) (Pa·s) at zero gauge pressure, T in K (vectorised); exactly ``viscosity`` at T_ref."""
        t = self.check_temperature(temperature, "temperature")
        if self.viscosity_temperature == "none":
            return np.full(t.shape, self.viscosity)
        return self.viscosity * (self._law(t) / self._law(self.temperature))

    def at_temperature(self, temperature: float) -> "Lubricant":
        """The lubricant at ``temperature`` (K): η0(T), α0(T) (Roelands, Z kept), ρ0(T); itself at T_ref."""
        if temperature == self.temperature:
            return self
        eta = float(self.viscosity_at_temperature(temperature))
        z = rheology.roelands_z(self.viscosity, self.pressure_viscosity)
        return dataclasses.replace(self, viscosity=eta, pressure_viscosity=float(rheology.roelands_pressure_viscosity(eta, z)),
                                   density=float(self.density_at(0.0, temperature)), temperature=float(temperature))

    def viscosity_at(self, p):
        """Roelands viscosity η(p) (Pa·s) at pressure ``p`` (Pa); see `rheology.roelands_viscosity`."""
        return rheology.roelands_viscosity(p, self.viscosity, self.pressure_viscosity)

    def density_at(self, p, temperature=None):
        """Dowson–Higginson density ρ(p) (kg/m³) at pressure ``p`` (Pa), at ``temperature`` (K; default T_ref).

        ρ0(T) = ρ0 [1 − α_T (T − T_ref)] (`rheology.thermal_density`).
        """
        rho0 = self.density
        if temperature is not None and self.temperature is not None:
            rho0 = rheology.thermal_density(temperature, self.density, self.temperature, self.thermal_expansion)
        return rheology.dowson_higginson_density(p, rho0) if np.ndim(rho0) == 0 else \
            rho0 * rheology.dowson_higginson_density(p, 1.0)


def lubricant(name: str) -> Lubricant:
    """A shipped lubricant set by name (e.g. ``"sae5w30-120c"``; see `lubricant_names`); values in SI.

    Raises
    ------
    InputError
        For an unknown name, with a "did you mean".
    """
    return Lubricant(name=name, **lubricant_set(name), **viscosity_law(name))


def viscosity_law(name: str) -> dict:
    """The reference temperature, fitted viscosity–temperature law and expansion of a shipped lubricant.

    From `conjunct.data.viscosity_temperature_set`: Walther (`rheology.walther_fit`,
    two points) or Vogel (`rheology.vogel_fit`, three points) through the
    shipped points, kinematic ones converted with the density at their
    temperature. {} for a lubricant without one.

    Returns
    -------
    dict
        ``temperature`` (K), ``viscosity_temperature``, ``viscosity_parameters``, ``thermal_expansion`` (1/K).
    """
    if name not in viscosity_temperature_names():
        return {}
    entry = viscosity_temperature_set(name)
    density = lubricant_set(name)["density"]
    t_ref, expansion = entry["temperature"], entry["thermal_expansion"]
    temps, etas = [], []
    for point in entry["points"]:
        t = point["temperature"]
        rho = float(rheology.thermal_density(t, density, t_ref, expansion))
        temps.append(t)
        etas.append(point["viscosity"] if "viscosity" in point else rho * point["kinematic_viscosity"])
    if entry["law"] == "walther":
        params = rheology.walther_fit(temps[0], etas[0] / float(rheology.thermal_density(temps[0], density, t_ref,
                                                                                          expansion)),
                                      temps[1], etas[1] / float(rheology.thermal_density(temps[1], density, t_ref,
                                                                                         expansion)))
    else:
        params = rheology.vogel_fit(temps, etas)
    return {"temperature": t_ref, "viscosity_temperature": entry["law"], "viscosity_parameters": params,
            "thermal_expansion": expansion}
