"""Starved lubrication of the ring from the oil on the liner, cycle after cycle to a periodic state.

The ring's inlet takes what the liner film h_l(z) carries to it, the trailing
edge leaves its outlet flux on the liner, and the supply film of the lower
rings is restored ahead of the ring on each down stroke (on a rig, each
stroke): `conjunct.physics.hydro.liner`. The march of the line contact
(`march_line_contact`) continues from cycle to cycle, the liner film is the
state of the cycle map, and `conjunct.numerics.periodic.periodic_orbit`
repeats cycles until that map is periodic. The supply rewrites the film
ahead of the ring on each down stroke, so most of the liner forgets the last
cycle at once; the slow part is the oil the ring leaves about its dead
centres. The liner cells under the ring at top dead centre are reached only
by the ring's edges, never by the supply: they and the film in the ring there
(θ at its upper nodes) form a reservoir. Filled from a thin supply (0.5 µm)
it grows at a nearly constant rate over many cycles (the successive changes'
ratio λ ≳ 1, not a geometric decay: 19 cycles with Steffensen–Aitken alone,
9 with forward steps) until the inlet at TDC floods and the excess is
scraped; from above, the excess is scraped at the first reversal and the map
contracts fast (λ ≈ 0.2).
So the first cycle starts from a flooded liner: everywhere the film at the
ring's edges in the start state (its clearance there), or the supply if
thicker. The supply overwrites it ahead of the ring on the first down stroke,
and the reservoir drains to its level instead of filling (0.5 µm: 5 cycles).
The periodic state is the same (checked against plain iterates from the
supply film, `tests/reference/test_starvation.py`).

The accelerator: the ring's film content θ and the oil bank, carried from
cycle to cycle, are moved with every extrapolated start (same factor as the
liner's step), so the whole cycle map is extrapolated consistently. λ is the
secant slope of the change along the last step,
λ = 1 + (ΔΦ−Δy)·Δy/|Δy|² (after a plain cycle, the ratio of successive
changes). 0 < λ < `SECANT_MAX` while the residual decreases:
Steffensen–Aitken, y + (Φ(y) − y)/(1 − λ); λ ≥ `SECANT_MAX` (a reservoir
filling): a forward step y + ω(Φ(y) − y), ω doubling from 2 up to
`FORWARD_MAX` while the filling lasts — an overfilled reservoir spills within
a cycle or two. The periodicity test is unchanged: the last cycle is a full
cycle whose liner film repeats within the tolerance.
"""

from __future__ import annotations

import math

import numpy as np

from conjunct.numerics.periodic import periodic_orbit
from conjunct.params.oil import LINER_CELLS
from conjunct.physics.hydro.liner import LinerFilm, RingOilCoupling

__all__ = ["ring_position", "starved_march", "oil_outputs", "LINER_RECORD_CELLS", "STROKES"]

#: positions of the recorded liner film (the liner cells averaged in blocks)
LINER_RECORD_CELLS = 200
#: the largest eigenvalue estimate of the cycle map's slow mode that is extrapolated (`starved_march`)
SECANT_MAX = 0.95
#: the largest forward step, in cycles of the filling's change (`starved_march`)
FORWARD_MAX = 8.0
#: the four strokes of a 720° record (engine names; a rig runs two of its cycles)
STROKES = ("intake", "compression", "expansion", "exhaust")


def ring_position(case, crank_angle_deg):
    """The ring centre's travel from its TDC position (m, + towards the crankcase) at crank angles (deg).

    Exact slider–crank position of the engine (`piston_position`) or the
    scotch yoke of the rig (`scotch_yoke_position`).
    """
    from conjunct.physics.kinematics import piston_position, scotch_yoke_position

    if case.engine is not None:
        return piston_position(crank_angle_deg, case.engine.crank_radius, case.engine.rod_length)
    return scotch_yoke_position(crank_angle_deg, case.rig.crank_radius)


def starved_march(case, march, state, angles, times, n_warm, u_mean, dx, progress=None):
    """Cycles of the line contact fed by the liner's oil, until the liner film is periodic.

    Parameters
    ----------
    case : Case
        With a finite ``oil.supply``.
    march : callable
        ``march(index, times, record_from, state, oil, progress) -> MarchResult``: the
        line-contact march (`march_line_contact`) over the steps ``index`` of
        ``angles`` at ``times`` (s), the other inputs fixed by the caller.
    state : MarchState
        The start of the first march, continued from cycle to cycle.
    angles : (nt,) array
        Crank angles (deg) of the warm-up and the recorded cycle.
    times : (nt,) array
        Their times (s).
    n_warm : int
        Warm-up steps before the record.
    u_mean : (nt,) array
        Entrainment speed of each step (m/s).
    dx : float
        Node spacing of the face (m), for the oil held in the film.
    progress : callable(done, total), optional

    Returns
    -------
    (MarchResult, dict)
        The last (periodic) cycle, and its liner record: ``position`` (m),
        ``film`` (n_rec, LINER_RECORD_CELLS) m; per-step cumulative
        ``counters`` (n_rec, 6) m² per circumference (supplied, scraped, taken,
        left, edge inflow, bank; `RingOilCoupling.counters`); ``content``
        (n_rec,) m², the oil held in the film; ``start``: the counters, content
        and liner oil (m²) before the cycle; ``cycles`` and ``residual`` of
        the periodicity (`periodic_orbit`).
    """
    oil, ring = case.oil, case.ring
    half = 0.5 * ring.face_width
    stroke = 2.0 * (case.engine.crank_radius if case.engine is not None else case.rig.crank_radius)
    # the flooded start (module docstring): the clearance at the ring's edges, or the supply if thicker
    start_film = max(oil.supply, float(state.h_old[0]), float(state.h_old[-1]))
    liner = LinerFilm(-half, stroke + half, LINER_CELLS, start_film)
    positions = ring_position(case, angles)
    coupling = RingOilCoupling(liner, half, positions, u_mean, oil.supply, 1 if case.engine is not None else 0)
    n_rec = angles.size - n_warm
    period = math.radians(720.0) / case.drive.speed
    block = LINER_CELLS // LINER_RECORD_CELLS
    record = {"film": np.empty((n_rec, LINER_RECORD_CELLS)), "counters": np.empty((n_rec, 6)),
              "content": np.empty(n_rec)}
    found = {}

    def content():
        """Oil held in the film (m² per circumference): Δx Σ θh over the interior (storage) cells."""
        return dx * float(np.sum(state.theta_old[1:-1] * state.h_old[1:-1]))

    def ring_state():
        """The carried state of the ring: θ of its film (last converged step) and the oil bank (m²)."""
        return np.concatenate([state.theta_old, [coupling.bank]])

    def cycle(y, number):
        last = found.get("last")
        if last is not None and not np.array_equal(y, last["end"]):
            # an extrapolated start y = y_prev + ω (Φ(y_prev) − y_prev): move the ring's film and
            # bank by the same factor, θ kept in [0, 1] where the film was cavitated
            change_prev = last["change"]
            omega = float((y - last["y"]) @ change_prev) / max(float(change_prev @ change_prev), 1e-300)
            moved = last["ring_start"] + omega * (last["ring_end"] - last["ring_start"])
            cavitated = last["ring_end"][:-1] <= 1.0
            theta = np.where(cavitated, np.clip(moved[:-1], 0.0, 1.0), state.theta_old)
            state.phi[:] = np.where(cavitated, theta - 1.0, state.phi)
            state.theta_old[:] = theta
            coupling.bank = max(float(moved[-1]), 0.0)
        ring_start = ring_state()
        liner.volume[:] = y * liner.dz
        first = number == 1
        index = np.arange(angles.size) if first else np.arange(n_warm, angles.size)
        start = n_warm if first else 0
        coupling.position, coupling.u_mean = positions[index], u_mean[index]

        def step_done(done, total):
            if done == start:
                found["start"] = (np.asarray(coupling.counters()), content(), liner.total())
            r = done - 1 - start
            if r >= 0:
                record["film"][r] = np.add.reduce(liner.volume.reshape(LINER_RECORD_CELLS, block), axis=1)
                record["film"][r] *= 1.0 / (block * liner.dz)
                record["counters"][r] = coupling.counters()
                record["content"][r] = content()
            if progress is not None:
                progress(done, total)

        if start == 0:
            step_done(0, index.size)
        found["result"] = march(index, times[index] + (number - 1) * period, start, state, coupling, step_done)
        end = liner.film.copy()
        change = end - y
        residual = float(np.max(np.abs(change)) / max(float(np.max(np.abs(y))), float(np.max(np.abs(end))), 1e-300))
        mono = None
        forward = 1.0
        if last is not None:
            step = y - last["y"]
            ss = float(step @ step)
            if ss > 0.0:
                # secant slope of the change along the last step (after a plain cycle, the ratio of
                # successive changes): the slow eigenvalue λ of the cycle map's Jacobian
                lam = 1.0 + float((change - last["change"]) @ step) / ss
                if 0.0 < lam < SECANT_MAX and residual < last["residual"]:
                    mono = np.full(y.size, lam)  # Steffensen–Aitken: y + (Φ(y) − y)/(1 − λ)
                elif lam >= SECANT_MAX:
                    forward = min(2.0 * last["forward"], FORWARD_MAX)  # filling: y + ω (Φ(y) − y)
                    mono = np.full(y.size, 1.0 - 1.0 / forward)
        found["last"] = {"y": y.copy(), "change": change, "end": end, "forward": forward, "residual": residual,
                         "ring_start": ring_start, "ring_end": ring_state()}
        return np.column_stack([y, end]), mono

    _, cycles, residual = periodic_orbit(cycle, np.full(LINER_CELLS, start_film), cycles_max=oil.cycles_max,
                                         tolerance=oil.periodic_tolerance, what="liner oil film", positive=False,
                                         descent=False)
    record |= {"position": liner.positions.reshape(LINER_RECORD_CELLS, block).mean(axis=1),
               "start": found["start"], "cycles": cycles, "residual": residual}
    return found["result"], record


def oil_outputs(record, theta, u_mean, crank_angle, contact_length):
    """Result variables, coordinates and attributes of a starved cycle (`starved_march` record).

    Parameters
    ----------
    record : dict
        From `starved_march`.
    theta : (n_rec, n) array
        θ of the recorded steps (its inlet edge node is the fill ratio).
    u_mean : (n_rec,) array
        Entrainment speed (m/s); u_m ≥ 0: the inlet is the upper edge x[0].
    crank_angle : (n_rec,) array
        deg.
    contact_length : float
        Ring length in contact (m): volumes per circumference × this = volumes (m³).

    Returns
    -------
    (data_vars, coords, attrs) : dict, dict, dict
        Variables as (dims, data, attrs) tuples. The oil balance over the cycle,
        supplied + drawn from edges − scraped = Δ(liner) + Δ(bank) + Δ(film),
        is reported as ``oil_balance_error`` relative to the oil taken by the inlet.
    """
    counters, content = record["counters"], record["content"]
    start_counters, start_content, start_liner = record["start"]
    fill = np.where(np.asarray(u_mean) >= 0.0, theta[:, 0], theta[:, -1])
    step = float(crank_angle[1] - crank_angle[0])
    inc = np.diff(np.vstack([start_counters, counters]), axis=0) * contact_length  # m³ per step
    # scraping is booked at the first step after a reversal; it belongs to the stroke that ended
    stroke_of = lambda a: np.floor(np.mod(a, 720.0) / 180.0).astype(int)  # noqa: E731
    ended = stroke_of(crank_angle - 1.5 * step)
    own = stroke_of(crank_angle - 0.5 * step)
    per_stroke = {name: np.bincount(ended if name == "scraped" else own, weights=inc[:, i], minlength=4)
                  for i, name in enumerate(("supplied", "scraped", "taken", "left"))}
    supplied, scraped, _, _, edge, bank = counters[-1] - start_counters
    liner_change = float(record["film"][-1].sum() * (record["position"][1] - record["position"][0])) - start_liner
    film_change = content[-1] - start_content
    balance = supplied + edge - scraped - (liner_change + bank + film_change)
    through = counters[-1, 2] - start_counters[2]
    ca, st = ("crank_angle",), ("stroke",)

    def var(dims, data, units, long_name):
        return (dims, np.asarray(data), {"units": units, "long_name": long_name})

    data = {
        "liner_film": var(("crank_angle", "liner_position"), record["film"], "m",
                          "oil film on the liner over the ring's travel"),
        "inlet_fill_ratio": var(ca, fill, "1", "fractional film content of the inlet edge (1 = flooded)"),
        "oil_bank": var(ca, counters[:, 5] * contact_length, "m^3",
                        "oil pushed ahead of the ring's inlet (offered, not taken), whole ring"),
        "oil_supplied": var(st, per_stroke["supplied"], "m^3", "net oil the supply film adds to the liner "
                            "(restored ahead of the ring), whole ring"),
        "oil_scraped": var(st, per_stroke["scraped"], "m^3", "oil the ring scrapes beyond its travel at the end "
                           "of the stroke, whole ring"),
        "oil_taken": var(st, per_stroke["taken"], "m^3", "oil the inlet takes from the liner, whole ring"),
        "oil_left": var(st, per_stroke["left"], "m^3", "oil the trailing edge leaves on the liner, whole ring"),
    }
    coords = {"liner_position": ("liner_position", record["position"],
                                 {"units": "m", "long_name": "liner position: ring travel from its TDC position "
                                  "(+ towards the crankcase)"}),
              "stroke": ("stroke", list(STROKES), {"long_name": "stroke of the recorded 720 deg"})}
    attrs = {"oil_cycles_to_periodicity": int(record["cycles"]),
             "oil_periodicity_residual": float(record["residual"]),
             "oil_balance_error": float(abs(balance) / max(abs(through), 1e-300)),
             "oil_edge_inflow_m3": float(edge * contact_length)}
    return data, coords, attrs
