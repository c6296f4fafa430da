"""Starved lubrication from the oil on the liner (issue 13): exact pad, oil balance, limits, symmetry, trends."""

import dataclasses

import numpy as np
import pytest

from conjunct import InputError, lubricant, solve_line_contact
from conjunct.cases.engine_cycle import run_cycle
from conjunct.io.case_file import load_case
from conjunct.physics.hydro.liner import LinerFilm
from conjunct.reference.sliders import starved_slider

COARSE = ["solver.nodes=100", "solver.crank_step=1 deg"]
# isoviscous and nearly incompressible, so that the exact Reynolds solution applies (as test_line_contact)
LUB = dataclasses.replace(lubricant("sae5w30-120c"), pressure_viscosity=0.0, bulk_modulus=1e13)
W, C, H0 = 1.5e-3, 14.9e-6, 1.0e-6


def parabolic(x):
    return H0 + C * (x / (W / 2)) ** 2


@pytest.mark.parametrize("u", [5.0, -5.0])
def test_starved_pad_matches_the_exact_meniscus_solution(u):
    # Reference: the exact starved Reynolds pad (reference.sliders.starved_slider: full film from a
    # meniscus at p_c to a Reynolds rupture, h_c = q/u_m). The Elrod solution converges to it at
    # second order (measured load error 1.0 %, 0.20 %, 0.05 % at 200, 400, 800 nodes), carries exactly
    # the offered flux through every face, and its inlet node holds the Couette film θh = h_c.
    inlet, outlet = (-W / 2, W / 2) if u > 0 else (W / 2, -W / 2)
    q = abs(u) * 1.1e-6  # h_c = 1.1 µm: starved (the flooded pad would take h_c = 1.3 µm)
    ref = starved_slider(parabolic, inlet, outlet, LUB.viscosity, abs(u), q)
    errors = []
    for n in (200, 400):
        x = np.linspace(-W / 2, W / 2, n)
        sol = solve_line_contact(x, parabolic(x), u, LUB, p_left=LUB.cavitation_pressure,
                                 p_right=LUB.cavitation_pressure, inlet_supply=q)
        assert sol.converged
        gauge = sol.pressure - LUB.cavitation_pressure
        errors.append(abs(np.trapezoid(gauge, x) / ref.load - 1))
        assert np.allclose(sol.flow * np.sign(u), q, rtol=1e-12)
        fill = sol.theta[0 if u > 0 else -1]
        assert fill == pytest.approx(ref.inlet_fill(parabolic, inlet), rel=0.01)
    assert errors[1] < 0.003 and errors[1] < errors[0] / 3.5


def test_flooded_offer_gives_the_flooded_pad():
    # Reference: limiting case — an offered flux above what the flooded inlet edge takes leaves the
    # solution identical to the flooded one (bit for bit: the boundary is the flooded one).
    x = np.linspace(-W / 2, W / 2, 200)
    kw = dict(p_left=LUB.cavitation_pressure, p_right=LUB.cavitation_pressure)
    flooded = solve_line_contact(x, parabolic(x), 5.0, LUB, **kw)
    fed = solve_line_contact(x, parabolic(x), 5.0, LUB, inlet_supply=5.0 * parabolic(x[0]), **kw)
    assert np.array_equal(flooded.pressure, fed.pressure)


def test_liner_film_moves_exact_volumes():
    # Reference: conservation — take, deposit and restore move exactly the volumes they report.
    liner = LinerFilm(-1e-3, 10e-3, 137, 2e-6)
    before = liner.total()
    taken = liner.take(0.3e-3, 2.71e-3)
    assert taken == pytest.approx(2e-6 * 2.41e-3, rel=1e-12)
    liner.deposit(5.05e-3, 5.05e-3, 1e-10)  # an empty interval: into its cell
    liner.deposit(1.3e-3, 4.2e-3, 3e-9)
    added = liner.restore(3e-3, 11e-3, 1e-6)
    assert liner.total() == pytest.approx(before - taken + 1e-10 + 3e-9 + added, rel=1e-13)
    assert np.all(liner.film >= 0)


@pytest.fixture(scope="module")
def engine_cycles():
    flooded = run_cycle(load_case("thesis-ch2-2000rpm", COARSE))
    starved = run_cycle(load_case("thesis-ch2-2000rpm", COARSE + ['oil.supply="0.5 um"']))
    return flooded, starved


def test_oil_is_conserved_over_the_periodic_cycle(engine_cycles):
    # Reference: conservation law over the recorded cycle — supplied + drawn from edges − scraped
    # = Δ(liner oil) + Δ(oil bank) + Δ(oil in the film), relative to the oil through the inlet;
    # the Newton tolerance (1e-9 on the scaled residual) bounds it (measured 1e-10).
    _, ds = engine_cycles
    assert bool(ds.converged.all())
    assert ds.attrs["oil_balance_error"] < 1e-7
    assert ds.attrs["oil_edge_inflow_m3"] < 1e-20  # edges at p_c draw nothing in
    assert 1 < ds.attrs["oil_cycles_to_periodicity"] <= 30
    assert ds.attrs["oil_periodicity_residual"] <= 1e-4  # the default tolerance
    # the inlet takes what the liner offers: the trailing edge leaves all it lets out (per stroke)
    assert float(ds.oil_taken.sum()) == pytest.approx(float(ds.oil_left.sum()), rel=0.05)


def _plain_from_the_supply(monkeypatch, supply_um, cycles_max):
    """The periodic state by plain cycle-to-cycle iterates (no extrapolation of the liner, the ring's film
    or the bank) from the other side: started from the supply film instead of the flooded liner, so the
    TDC reservoir fills instead of draining; to a tolerance of 1e-5 (coarse)."""
    import conjunct.cases.liner_oil as liner_oil

    real = liner_oil.periodic_orbit
    monkeypatch.setattr(liner_oil, "periodic_orbit",
                        lambda cycle, y0, **kw: real(lambda y, n: (cycle(y, n)[0], None),
                                                     np.full_like(y0, supply_um * 1e-6), **kw))
    return run_cycle(load_case("thesis-ch2-2000rpm", COARSE + [f'oil.supply="{supply_um} um"',
                                                               "oil.periodic_tolerance=1e-5",
                                                               f"oil.cycles_max={cycles_max}"]))


def _assert_same_cycle(accelerated, plain, tolerance):
    for name in ("h_min", "friction"):
        a, b = accelerated[name].values, plain[name].values
        assert np.max(np.abs(a - b)) <= tolerance * np.max(np.abs(b)), name


def test_summary_reports_the_periodic_state(engine_cycles):
    # Reference: the Dataset's own values (the summary is a view of them); a flooded cycle has no oil rows
    from conjunct.cases.summary import cycle_summary

    flooded, ds = engine_cycles
    rows = {key: value for key, _, value, _, _ in cycle_summary(ds)}
    assert rows["oil_cycles"] == ds.attrs["oil_cycles_to_periodicity"]
    assert rows["min_inlet_fill_ratio"] == float(ds.inlet_fill_ratio.min())
    assert rows["oil_scraped"] == pytest.approx(float(ds.oil_scraped.sum()), rel=1e-15) and rows["oil_scraped"] > 0
    assert not {"oil_cycles", "min_inlet_fill_ratio", "oil_scraped"} & {r[0] for r in cycle_summary(flooded)}


def test_accelerated_cycles_reach_the_plain_iterates_periodic_state(engine_cycles, monkeypatch):
    # Reference: the definition of the periodic state — plain iterates from the supply film to 1e-5
    # (measured 34 cycles at 0.5 µm, coarse). The accelerated default (tolerance 1e-4, flooded start)
    # agrees in h_min and friction to its tolerance (measured 8e-7, 1.4e-6) in far fewer cycles (measured 12).
    plain = _plain_from_the_supply(monkeypatch, 0.5, 60)
    _, accelerated = engine_cycles
    assert plain.attrs["oil_cycles_to_periodicity"] > 2 * accelerated.attrs["oil_cycles_to_periodicity"]
    _assert_same_cycle(accelerated, plain, 1e-4)


def test_a_thin_supply_reaches_the_periodic_state_within_the_tolerance(monkeypatch):
    # Reference: as above, at 0.2 µm, the slowest relaxation measured (plain iterates contract by
    # ≈ 0.86 per cycle: 59 cycles to 1e-5 from either side, which agree to 2e-5). The default
    # tolerance keeps h_min and friction within 1e-4 of it (measured 5e-5 in 25 cycles); 1e-3 did not (3e-3).
    accelerated = run_cycle(load_case("thesis-ch2-2000rpm", COARSE + ['oil.supply="0.2 um"']))
    plain = _plain_from_the_supply(monkeypatch, 0.2, 100)
    _assert_same_cycle(accelerated, plain, 1e-4)


def test_large_supply_on_the_engine_gives_the_flooded_down_strokes(engine_cycles):
    # Reference: limiting case — a supply far above what the inlet takes (50 µm) floods the inlet of
    # every down stroke, where the lower rings restore it, so those strokes are the flooded cycle's
    # (measured: h_min and friction to 1e-14). The up strokes meet the ring's own film and stay
    # starved (fill ratio ~0.003), which the flooded cycle does not represent (docs/validation.md).
    flooded, _ = engine_cycles
    fed = run_cycle(load_case("thesis-ch2-2000rpm", COARSE + ['oil.supply="50 um"']))
    for lo, hi in ((0.0, 180.0), (360.0, 540.0)):
        down = dict(crank_angle=slice(lo, hi))
        assert float(fed.inlet_fill_ratio.sel(**down).min()) == 1.0
        for name in ("h_min", "friction"):
            a, b = fed[name].sel(**down).values, flooded[name].sel(**down).values
            assert np.max(np.abs(a - b)) <= 1e-9 * np.max(np.abs(b)), (name, lo)
    up = dict(crank_angle=slice(180.0, 360.0))
    assert float(fed.inlet_fill_ratio.sel(**up).min()) < 0.5


def test_starved_film_is_thinner_and_friction_higher_at_the_reversals(engine_cycles):
    # Reference: the trends of Jeng (1992, Part II) — starvation thins the film and raises the
    # (boundary) friction where the ring reverses; compared at the firing TDC, the reversal of the
    # thinnest film (docs/cases.md).
    flooded, starved = engine_cycles
    around = dict(crank_angle=slice(350, 380))
    assert float(starved.h_min.sel(**around).min()) < float(flooded.h_min.sel(**around).min())
    assert float(abs(starved.friction).sel(**around).max()) > float(abs(flooded.friction).sel(**around).max())
    assert float(starved.inlet_fill_ratio.min()) < 0.1 and "inlet_fill_ratio" not in flooded


def _rig(*extra):
    return load_case("te77-10w40", COARSE + ["ring.profile=parabolic", "ring.crown_height=10um", *extra])


def test_large_supply_on_a_rig_is_the_flooded_result():
    # Reference: limiting case — a supply film far above what the inlet takes (50 µm, restored each
    # stroke on a rig) never starves the inlet: the cycle is the flooded one, to the rounding of the
    # continued march's times (the recorded cycle is the second, its times one period on; measured 3e-13).
    flooded = run_cycle(_rig())
    fed = run_cycle(_rig('oil.supply="50 um"'))
    for name in ("h_min", "friction"):
        assert np.allclose(fed[name].values, flooded[name].values, rtol=1e-9, atol=0), name
    assert float(fed.inlet_fill_ratio.min()) >= 1.0


def test_symmetric_rig_stays_symmetric():
    # Reference: symmetry — a symmetric ring on a sinusoidal rig with the supply restored on both
    # strokes: the state half a period later is the mirror image (x -> -x, liner z -> stroke - z).
    ds = run_cycle(_rig('oil.supply="1 um"'))
    a = ds.crank_angle.values
    first = (a >= 0) & (a < 180)
    second = (a >= 180) & (a < 360)
    assert np.allclose(ds.h_min.values[first], ds.h_min.values[second], rtol=1e-6)
    moving = np.abs(ds.sliding_velocity.values[first]) > 1e-9  # at the reversal u is 0 or ±1e-16
    assert np.allclose(ds.friction.values[first][moving], -ds.friction.values[second][moving], rtol=1e-6)
    film = ds.liner_film.values
    scale = film.max()
    assert np.max(np.abs(film[first] - film[second][:, ::-1])) < 1e-6 * scale


def test_starvation_needs_the_elrod_model():
    with pytest.raises(InputError, match="oil.supply"):
        load_case("thesis-ch2-2000rpm", ['oil.supply="1 um"', "solver.cavitation=swift-stieber"])
    with pytest.raises(InputError, match="did you mean"):
        load_case("thesis-ch2-2000rpm", ['oil.supply="flodded"'])
    with pytest.raises(InputError, match="oil.supply"):
        load_case("thesis-ch2-2000rpm", ['oil.supply="-1 um"'])
    with pytest.raises(InputError, match="oil.suply"):
        load_case("thesis-ch2-2000rpm", ['oil.suply="1 um"'])
