"""A liner temperature along the stroke (issue 13): viscosity–temperature fits, the isothermal limit, trends."""

import numpy as np
import pytest

from conjunct import InputError, lubricant
from conjunct.cases.engine_cycle import run_cycle
from conjunct.data import viscosity_temperature_set
from conjunct.io.case_file import load_case
from conjunct.physics import rheology

COARSE = ["solver.nodes=100", "solver.crank_step=1 deg"]


@pytest.mark.parametrize("name", ["sae5w30-120c", "sae10w40-120c", "sae10w40-20c"])
def test_shipped_fits_reproduce_the_viscosities_they_were_fitted_to(name):
    # Reference: the shipped points themselves (data/viscosity_temperature.toml, each with its
    # source): Walther through two, Vogel through three, exactly (rounding, measured < 1e-14).
    lub, entry = lubricant(name), viscosity_temperature_set(name)
    for point in entry["points"]:
        t = point["temperature"]
        rho = lub.density_at(0.0, t)
        want = point.get("viscosity", rho * point.get("kinematic_viscosity", np.nan))
        assert float(lub.viscosity_at_temperature(t)) == pytest.approx(want, rel=1e-12), (name, t)


def test_walther_and_vogel_laws():
    # Reference: the laws' own forms — Walther's log10 log10(ν + 0.7) is linear in log10 T
    # (ASTM D341), Vogel's ln η linear in 1/(T − c); Roelands' α0 = 5.1e-9 Z (ln η0 + 9.67).
    a, b = rheology.walther_fit(313.15, 60e-6, 373.15, 10e-6)
    t = np.array([313.15, 343.15, 373.15, 423.15])
    w = np.log10(np.log10(rheology.walther_kinematic_viscosity(t, a, b) * 1e6 + 0.7))
    assert np.allclose(np.diff(w) / np.diff(np.log10(t)), -b, rtol=1e-10)
    assert rheology.walther_kinematic_viscosity(373.15, a, b) == pytest.approx(10e-6, rel=1e-12)
    va, vb, vc = rheology.vogel_fit([300.0, 350.0, 400.0], [0.1, 0.02, 0.008])
    assert rheology.vogel_viscosity(350.0, va, vb, vc) == pytest.approx(0.02, rel=1e-12)
    z = rheology.roelands_z(6.89e-3, 1.4e-8)
    assert rheology.roelands_pressure_viscosity(6.89e-3, z) == pytest.approx(1.4e-8, rel=1e-12)
    with pytest.raises(ValueError):
        rheology.vogel_fit([300.0, 350.0, 400.0], [0.1, 0.2, 0.3])  # rising with T: no Vogel curve


def test_uniform_liner_at_the_preset_temperature_is_todays_result_bit_for_bit():
    # Reference: limiting case — the liner at the lubricant's own 120 °C everywhere.
    today = run_cycle(load_case("thesis-ch2-2000rpm", COARSE))
    uniform = run_cycle(load_case("thesis-ch2-2000rpm", COARSE + ['engine.liner_temperature="120 degC"']))
    for name in ("h_min", "friction", "pressure", "theta", "friction_viscous", "power_loss"):
        assert np.array_equal(uniform[name].values, today[name].values), name
    assert np.all(uniform.film_temperature.values == 393.15)


def test_hotter_liner_at_tdc_thins_the_film_there_monotonically():
    # Reference: the trend of a thinner, less viscous film (Walther η(T) decreasing): the minimum
    # film around the firing TDC falls with the TDC temperature (BDC fixed at 120 °C).
    films = []
    for t_tdc in (120, 150, 180):
        ds = run_cycle(load_case("thesis-ch2-2000rpm", COARSE + [f'engine.liner_temperature=["{t_tdc} degC", "120 degC"]']))
        assert bool(ds.converged.all())
        films.append(float(ds.h_min.sel(crank_angle=slice(340, 380)).min()))
    assert films[0] > films[1] > films[2]


def test_liner_temperature_input_errors():
    with pytest.raises(InputError, match="engine.liner_temperature"):
        # base-oil-20c has one measured viscosity and no viscosity-temperature law
        load_case("thesis-ch2-2000rpm", ["lubricant.preset=base-oil-20c", 'engine.liner_temperature="90 degC"'])
    with pytest.raises(InputError, match="engine.liner_temperature"):
        load_case("thesis-ch2-2000rpm", ['engine.liner_temperature="900 degC"'])
    with pytest.raises(InputError, match="liner_temperature_position"):
        load_case("thesis-ch2-2000rpm", ['engine.liner_temperature=["150 degC", "130 degC", "100 degC"]'])


def test_liner_temperature_csv(tmp_path):
    # Reference: the profile read is the one written (linear interpolation between its rows).
    path = tmp_path / "liner.csv"
    path.write_text("position_m,temperature_K\n0,423.15\n0.04,393.15\n0.08,373.15\n")
    case = load_case("thesis-ch2-2000rpm", [f"engine.liner_temperature={path}"])
    assert case.engine.liner_temperature_at(np.array([0.02, 0.06])) == pytest.approx([408.15, 383.15])
