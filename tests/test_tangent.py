"""The tangent (variational) integration inside the kernel, checked independently.

1. Over a few periods the tangent vector must equal the central finite difference of the
   state map itself, (Phi(z + e v) - Phi(z - e v)) / 2e: the tangent is the exact derivative
   of the discrete map, so only the O(e^2) truncation of the difference remains.
2. In the linear regime the largest Lyapunov exponent is the slowest decay rate of the
   linearised system, -min_k Re(lambda_k), from an eigen-solution (numpy) that shares none of
   the kernel's code.
"""

import numpy as np
import pytest

from cvbvs.analysis.lyapunov import from_log_growth
from cvbvs.model.dimensionless import coefficients
from cvbvs.solve.integrate import Record, Stepper, Tangent, kernel_arguments
from cvbvs.solve.integrate import advance as kernel_advance
from cvbvs.model.system import assemble, linearise, static_equilibrium
from cvbvs.model.profile import load_profile
from cvbvs.solve.simulate import simulate


def advance(system, z0, v0, periods, spp, method):
    """Integrate state and tangent without renormalisation (renorm_stride beyond the run)."""
    stepper = Stepper.build(system, system.period / spp, method)
    z, v = z0.copy(), v0.copy()
    info = np.zeros(2, dtype=np.int64)
    total = periods * spp
    kernel_advance(z, 0, total, stepper, 0.0, system.omega_tau, kernel_arguments(system),
                   Record.nothing(z.size), Tangent(v, 0, total + 1, np.zeros(1)), 1e9, info)
    assert info[0] == 0
    return z, v


@pytest.mark.parametrize("method, spp", [("etdrk4", 128), ("rk4", 256)])
def test_tangent_is_the_derivative_of_the_discrete_map(method, spp):
    s = assemble(coefficients(load_profile("diagnostic"), kbN=3e11, fp=0.057))
    m = s.m
    rng = np.random.default_rng(1)
    z0 = np.zeros(2 * m)
    z0[:m] = 1e-4 * rng.standard_normal(m)  # well inside the cubic-dominated range
    v = rng.standard_normal(2 * m)
    v /= np.linalg.norm(v)
    _, tangent = advance(s, z0, v, 3, spp, method)
    eps = 1e-9
    plus, _ = advance(s, z0 + eps * v, np.zeros(0), 3, spp, method)
    minus, _ = advance(s, z0 - eps * v, np.zeros(0), 3, spp, method)
    fd = (plus - minus) / (2 * eps)
    assert np.abs(tangent - fd).max() <= 1e-5 * np.abs(fd).max()


def test_exponent_of_a_linear_regime_is_the_slowest_decay_rate():
    profile = load_profile("literal")
    res = simulate(profile, omega=1.95, lyapunov=True, transient_periods=50,
                   sampled_periods=1000, steps_per_period=512)
    lin = linearise(assemble(coefficients(profile, omega=1.95)))
    slowest = -np.max(lin.eigenvalues.real)
    # The Euclidean norm of (q, q') of a lightly damped mode oscillates by up to its
    # frequency (~270) within a cycle, so the estimate carries a bias of at most
    # log(270) / (1000 periods) ~ 0.2 %.
    assert res.lyapunov_per_tau == pytest.approx(-slowest, rel=5e-3)
    assert res.lyapunov_per_period == pytest.approx(res.lyapunov_per_tau * res.system.period)


def test_exponent_is_positive_in_a_chaotic_window_and_agrees_between_methods():
    # diagnostic profile, kbN = 3e11, fp = 5.7e-2: found chaotic in an exploratory sweep
    kw = dict(kbN=3e11, fp=0.057, lyapunov=True, transient_periods=300, sampled_periods=600)
    etd = simulate("diagnostic", steps_per_period=512, **kw)
    rk4 = simulate("diagnostic", method="rk4", steps_per_period=1024, **kw)
    # different integrators (or a rounding-level change of the force) follow different
    # chaotic trajectories; the exponent is a property of the attractor and must agree to
    # within its sampling error, here the batch-means standard error (~0.08 per period over
    # 600 periods, measured: a fixed relative tolerance passed or failed with the rounding)
    a, b = (from_log_growth(r.log_growth, 1.0, period=1.0) for r in (etd, rk4))
    for est in (a, b):
        assert est.per_period > 3 * est.stderr
    assert abs(a.per_period - b.per_period) < 3 * np.hypot(a.stderr, b.stderr)


def test_renormalisation_does_not_change_the_accumulated_growth():
    s = assemble(coefficients(load_profile("diagnostic"), kbN=3e11, fp=0.057))
    z0 = np.zeros(2 * s.m)
    z0[:s.m] = static_equilibrium(s) + 1e-5
    res = simulate("diagnostic", kbN=3e11, fp=0.057, lyapunov=True, transient_periods=0,
                   sampled_periods=4, steps_per_period=256, initial="given",
                   initial_state=tuple(z0))
    v0 = np.random.default_rng(20161025).standard_normal(z0.size)
    v0 /= np.linalg.norm(v0)
    _, v = advance(s, z0, v0, 4, 256, "etdrk4")
    assert res.log_growth.sum() == pytest.approx(np.log(np.linalg.norm(v)), rel=1e-10)
