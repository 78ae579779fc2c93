"""Benettin's Lyapunov exponents against exact and published values."""

import numpy as np
import pytest

from benettin import benettin
from cvbvs.analysis.lyapunov import from_log_growth
from systems import LORENZ_LAMBDA1, duffing, lorenz, vanderpol


def test_linear_system_exact_exponents():
    # x' = A x with A = diag(0.5, -1) rotated: exponents exactly 0.5 and -1
    th = 0.4
    R = np.array([[np.cos(th), -np.sin(th)], [np.sin(th), np.cos(th)]])
    lam = np.array([0.5, -1.0])

    def advance(state, V, dt):
        M = R @ np.diag(np.exp(lam * dt)) @ R.T
        return M @ state, M @ V

    res, _ = benettin(advance, np.ones(2), renorm_interval=0.5, n_renorm=200, dim=2,
                      n_exponents=2)
    np.testing.assert_allclose(res.exponents, lam, atol=0.02)
    assert res.converged and res.drift < 0.02
    one, _ = benettin(advance, np.ones(2), renorm_interval=0.5, n_renorm=200,
                      tangent=np.array([1.0, 1.0]))
    assert one.exponent == pytest.approx(0.5, abs=0.01)
    assert np.isnan(one.per_period)


def test_lorenz_largest_exponent():
    # sigma=10, rho=28, beta=8/3: (0.9056, 0, -14.5723), Sprott, "Chaos and Time-Series
    # Analysis" (OUP 2003), Appendix A; https://sprott.physics.wisc.edu/chaos/lorenzle.htm
    sys = lorenz(dt=0.01)
    state, _ = sys.trajectory((0.0, np.array([1.0, 1.0, 1.0])), 1, 50.0)  # onto the attractor
    res, _ = benettin(sys.advance, state, renorm_interval=1.0, n_renorm=2000, n_transient=10,
                      dim=3, n_exponents=3)
    assert res.exponent == pytest.approx(LORENZ_LAMBDA1, rel=0.03)
    assert res.exponents[1] == pytest.approx(0.0, abs=0.02)
    assert res.exponents[2] == pytest.approx(-14.5723, rel=0.01)
    # the sum is the trace of the Jacobian, -(sigma + 1 + beta), exactly
    assert res.exponents.sum() == pytest.approx(-(10 + 1 + 8 / 3), rel=1e-4)
    assert res.converged, res.drift
    d = res.to_dict()
    assert "running" not in d and len(res.to_dict(arrays=True)["running"]) == 2000


@pytest.mark.parametrize("gamma,sign", [(0.20, -1), (0.28, -1), (0.50, +1)])
def test_duffing_exponents(gamma, sign):
    # x'' + 0.3 x' - x + x^3 = gamma cos 1.2t (Jordan & Smith 2007, Ch. 13): periodic at 0.20
    # and 0.28, chaotic at 0.50.  The sum of both exponents is -delta exactly.
    d = duffing(0.3, -1.0, 1.0, gamma, 1.2, 192)
    state, _ = d.trajectory((0.0, np.array([1.0, 0.0])), 300, d.period)
    res, _ = benettin(d.advance, state, renorm_interval=d.period, n_renorm=1000, dim=2,
                      n_exponents=2, period=d.period)
    assert res.exponents.sum() == pytest.approx(-0.3, rel=1e-5)
    if sign > 0:
        assert res.exponent > 0.05 and res.per_period > 0.3
    else:
        assert res.exponent < -0.1  # ~ -delta/2 = -0.15 on a stable focus-type orbit
    assert res.per_period == pytest.approx(res.exponent * d.period)


def test_vanderpol_torus_has_zero_exponent():
    # x'' - 0.2 (1 - x^2) x' + x = 0.05 cos(phi t), phi the golden mean: a two-torus
    v = vanderpol(0.2, 0.05, (1 + 5**0.5) / 2, 192)
    state, _ = v.trajectory((0.0, np.array([2.0, 0.0])), 500, v.period)
    res, _ = benettin(v.advance, state, renorm_interval=v.period, n_renorm=400, dim=2,
                      period=v.period)
    assert abs(res.per_period) < 0.02


def test_from_log_growth_diagnostics():
    rng = np.random.default_rng(0)
    g = 0.4 + 0.1 * rng.standard_normal(400)  # per-period log growth, mean 0.4
    res = from_log_growth(g, 1.0)
    assert res.exponent == pytest.approx(0.4, abs=0.02)
    assert res.stderr == pytest.approx(0.1 / np.sqrt(400), rel=0.6)
    assert res.converged and res.drift < 0.03
    drifting = from_log_growth(np.linspace(1.0, -1.0, 400), 1.0)
    assert not drifting.converged and drifting.drift > 0.3


def test_advance_checks_the_step():
    d = duffing(0.3, -1.0, 1.0, 0.2, 1.2, 100)
    with pytest.raises(ValueError):
        d.advance((0.0, np.zeros(2)), np.ones(2), d.dt * 1.5)


@pytest.mark.slow
def test_lorenz_largest_exponent_long_run():
    # 20 000 time units at dt = 0.005: within 1 % of Sprott's 0.9056
    sys = lorenz(dt=0.005)
    state, _ = sys.trajectory((0.0, np.array([1.0, 1.0, 1.0])), 1, 100.0)
    res, _ = benettin(sys.advance, state, renorm_interval=1.0, n_renorm=20000, n_transient=10,
                      dim=3)
    assert res.exponent == pytest.approx(LORENZ_LAMBDA1, rel=0.01)
    assert res.converged and res.stderr < 0.005


@pytest.mark.slow
@pytest.mark.parametrize("gamma", [0.29, 0.37])
def test_duffing_period_4_and_5_are_stable(gamma):
    d = duffing(0.3, -1.0, 1.0, gamma, 1.2, 400)
    state, _ = d.trajectory((0.0, np.array([1.0, 0.0])), 1000, d.period)
    res, _ = benettin(d.advance, state, renorm_interval=d.period, n_renorm=5000, dim=2,
                      period=d.period)
    assert res.per_period < -0.1
