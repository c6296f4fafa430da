"""conjunct.numerics.periodic: BDF2 over a cycle and the shooting to a periodic orbit, on a linear ODE."""

import math

import numba
import numpy as np
import pytest

from conjunct.errors import ConvergenceError
from conjunct.numerics.periodic import RESIDUAL_SIGNATURE, bdf2_cycle, periodic_orbit

RATES = np.array([1.0, 50.0])  # λ0, λ1 (1/s)
OMEGA = 2.0 * math.pi  # forcing u(t) = 2 + sin(ωt), period 1 s


@numba.njit(RESIDUAL_SIGNATURE)
def _relaxation(x0, x1, u, b0, b1, beta, coef):
    # y_i' = −λ_i (y_i − u): G = x − b − βF, ∂G/∂x = I + β diag(λ)
    return (x0 - b0 + beta * coef[0] * (x0 - u), x1 - b1 + beta * coef[1] * (x1 - u),
            1.0 + beta * coef[0], 0.0, 0.0, 1.0 + beta * coef[1])


def _exact(t, lam):
    """Periodic solution of y' = −λ(y − 2 − sin ωt): 2 + (λ² sin ωt − λω cos ωt)/(λ² + ω²)."""
    return 2.0 + (lam**2 * np.sin(OMEGA * t) - lam * OMEGA * np.cos(OMEGA * t)) / (lam**2 + OMEGA**2)


def _setup(nodes=401, nsub=5):
    t = np.linspace(0.0, 1.0, nodes)
    u = 2.0 + np.sin(OMEGA * t)
    states, mono = np.empty((2, nodes)), np.empty((2, 2))
    steps = np.full(nodes - 1, nsub, dtype=np.int64)

    def cycle(y0, number):
        assert bdf2_cycle(_relaxation, t, u, steps, y0, RATES, states, mono) == 0
        return states, mono

    return t, cycle


def test_shooting_reaches_the_exact_periodic_solution_of_a_linear_ode():
    # reference: the closed-form periodic solution. The cycle map is affine, so one Newton update
    # from the first cycle is exact (2 cycles). With the forcing linear between nodes Δt apart the
    # error is below its interpolation error Δt²ω²/8 (3.1e-5 at Δt = 2.5e-3 s; measured 3.6e-6 and
    # 2.0e-5) and second order: 10× the nodes, 100× smaller (±10 %)
    error = {}
    for nodes in (401, 4001):
        t, cycle = _setup(nodes)
        states, cycles, residual = periodic_orbit(cycle, (1.0, 1.0), cycles_max=5, tolerance=1e-12, what="test")
        assert cycles == 2 and residual <= 1e-12
        error[nodes] = np.array([np.abs(states[i] - _exact(t, lam)).max() for i, lam in enumerate(RATES)])
    assert np.all(error[401] < (1.0 / 400) ** 2 * OMEGA**2 / 8)
    np.testing.assert_allclose(error[401] / error[4001], 100.0, rtol=0.1)


def test_monodromy_is_the_decay_over_a_period():
    # reference: ∂y(T)/∂y(0) = diag(exp(−λ T)) for the decoupled linear system; 1e-6
    _, cycle = _setup()
    _, mono = cycle(np.array([1.0, 1.0]), 1)
    np.testing.assert_allclose(mono, np.diag(np.exp(-RATES)), rtol=0, atol=1e-6)
    assert mono[0, 1] == 0.0 and mono[1, 0] == 0.0


def test_not_periodic_within_the_cycles_raises():
    _, cycle = _setup()
    with pytest.raises(ConvergenceError, match="test state not periodic after 1 cycles"):
        periodic_orbit(cycle, (1.0, 1.0), cycles_max=1, tolerance=1e-12, what="test state")


def test_without_descent_the_update_is_taken_though_the_residual_grows():
    # reference: the affine map y -> 1.5 y − 1 (fixed point y* = 2; plain iterates from 3 diverge). The first cycle offers no derivative; from the second the exact one (1.5) is offered
    # while the residual has grown: descent=True rejects it (and the iterates diverge), descent=False
    # takes it and lands on y* exactly.
    def cycle(y, number):
        end = 1.5 * y - 1.0
        return np.column_stack([y, end]), (None if number == 1 else np.array([1.5]))

    states, cycles, residual = periodic_orbit(cycle, [3.0], cycles_max=4, tolerance=1e-12, what="test",
                                              descent=False)
    assert cycles == 3 and states[0, -1] == pytest.approx(2.0, rel=1e-14)
    with pytest.raises(ConvergenceError):
        periodic_orbit(cycle, [3.0], cycles_max=4, tolerance=1e-12, what="test")
