"""The shooting solver and the monodromy matrix, checked against answers it does not share.

* A linear system (every cubic coefficient zeroed): the Floquet multipliers are the
  eigenvalues of exp(T A) and the periodic orbit is the closed-form steady state, both from the
  independent reference model (tests/reference_model.py) and scipy.linalg.
* The monodromy matrix against the continuous variational equations integrated by scipy's
  DOP853 at rtol 1e-12 on the reference model's right-hand side (its Jacobian by the complex
  step, exact to rounding): the kernel's discrete map differs from the flow only by its
  discretisation error, which must fall at the method's order 4.
* Newton converges quadratically, to the orbit a long brute-force run reaches; an unstable
  orbit is found and reported unstable, and it is an orbit of the reference model's flow.
"""

import numpy as np
import pytest
import scipy.linalg
from scipy.integrate import solve_ivp

import reference_model as rm
from verify_helpers import pair, profile, static_state
from cvbvs.model.profile import load_profile
from cvbvs.solve.shooting import PeriodMap, floquet_multipliers, shoot
from cvbvs.solve.simulate import simulate

#: the diagnostic profile's default point: a stable period-1 orbit whose slowest mode decays
#: by only 0.97 per period (the case shooting is for)
SLOW = {}
#: diagnostic, kbN = 3e11, fp = 5.7e-2: chaotic (tests/test_tangent.py), so its period-1
#: orbit is unstable
CHAOTIC = dict(kbN=3e11, fp=0.057)


def reference_matrices(ref):
    """A and the load vectors' images B f of the reference model, z' = A z + B f(tau)."""
    M, K, C = ref.mass_matrix(), ref.stiffness_matrix(), ref.damping_matrix()
    m = ref.m
    Mi = np.linalg.inv(M)
    A = np.block([[np.zeros((m, m)), np.eye(m)], [-Mi @ K, -Mi @ C]])

    def load(f):
        return np.concatenate([np.zeros(m), Mi @ f])

    return A, load(ref.static_force()), load(ref.dynamic_force())


def match(found, expected):
    """max over ``expected`` of the distance to the nearest of ``found``."""
    return max(np.abs(found - e).min() for e in expected)


def test_linear_system_multipliers_and_orbit_are_the_closed_form():
    p = profile("diagnostic", linear=True)
    system, ref = pair(p, 19.0)
    A, b_static, b_dyn = reference_matrices(ref)
    T = 2 * np.pi / ref.omega
    # steady state of z' = A z + b_static + b_dyn sin(w tau): z = -A^-1 b_s + Im(X e^{i w tau})
    X = np.linalg.solve(1j * ref.omega * np.eye(A.shape[0]) - A, b_dyn)
    tau = np.linspace(0, T, 257)
    track = -np.linalg.solve(A, b_static)[None, :] + np.imag(X[None, :] * np.exp(
        1j * ref.omega * tau)[:, None])
    orbit = shoot(PeriodMap(system), static_state(ref), 1)
    assert orbit.converged and orbit.stable
    rng = np.ptp(track, axis=0)
    assert np.max(np.abs(orbit.state - track[0]) / rng) <= 1e-9
    expected = np.linalg.eigvals(scipy.linalg.expm(T * A))
    # exp(hA)^steps equals exp(TA) to rounding (cvbvs.solve.integrate, balanced variables)
    assert match(orbit.multipliers, expected) <= 1e-10
    assert match(expected, orbit.multipliers) <= 1e-10
    assert np.all(np.diff(np.abs(orbit.multipliers)) <= 0)


def scipy_monodromy(ref, z0):
    """State and monodromy after one period, from the continuous variational equations."""
    N = z0.size
    eps = 1e-30

    def rhs(t, y):
        z, Phi = y[:N], y[N:].reshape(N, N)
        JPhi = np.stack([ref.rhs(t, z + 1j * eps * Phi[:, j]).imag / eps for j in range(N)],
                        axis=1)
        return np.concatenate([ref.rhs(t, z), JPhi.ravel()])

    sol = solve_ivp(rhs, (0.0, 2 * np.pi / ref.omega), np.concatenate([z0, np.eye(N).ravel()]),
                    method="DOP853", rtol=1e-12, atol=1e-14)
    assert sol.success
    return sol.y[:N, -1], sol.y[N:, -1].reshape(N, N)


@pytest.mark.parametrize("method, steps", [("etdrk4", (256, 512)), ("rk4", (512, 1024))])
def test_monodromy_is_the_variational_flow_to_the_method_order(method, steps):
    p = load_profile("diagnostic")
    z0 = simulate(p, transient_periods=5, sampled_periods=1).final_state
    ref = rm.from_profile(p)
    _, expected = scipy_monodromy(ref, z0)
    system = simulate(p, transient_periods=0, sampled_periods=1).system
    errors = []
    for spp in steps:
        value = PeriodMap(system, steps_per_period=spp, method=method)(z0, jacobian=True)
        errors.append(np.abs(value.jacobian - expected).max() / np.abs(expected).max())
    # measured: etdrk4 2.3e-7 at 256, 1.4e-8 at 512 steps per period, a ratio of 16 = 2^4
    # (rk4: 7e-7 at 512);
    # DOP853 at rtol 1e-12 is 1e4 times closer than that
    assert errors[1] <= 1e-7
    assert 2**3 <= errors[0] / errors[1] <= 2**5


def test_newton_converges_quadratically_to_the_brute_force_orbit():
    p = load_profile("diagnostic")
    start = simulate(p, transient_periods=5, sampled_periods=1).final_state
    brute = simulate(p, transient_periods=2000, sampled_periods=20)
    period_map = PeriodMap(brute.system)
    orbit = shoot(period_map, start, 1)
    assert orbit.converged and orbit.stable
    assert 0.9 < abs(orbit.multipliers[0]) < 1  # slow: 0.97 measured
    rng = np.ptp(brute.dense, axis=0)
    assert np.max(np.abs(orbit.state - brute.poincare[-1]) / rng) <= 1e-9
    # quadratic: log r_{i+1} - log r_i doubles from step to step while the residual is well
    # above the rounding floor (r counts tolerances of 1e-10 of range)
    r = np.log([x for x in orbit.residuals if x > 10])
    assert r.size >= 3
    orders = np.diff(r)[1:] / np.diff(r)[:-1]
    assert orders.max() >= 1.8
    assert orbit.lyapunov_per_period == pytest.approx(np.log(abs(orbit.multipliers[0])))


def test_an_unstable_orbit_is_found_reported_unstable_and_is_an_orbit_of_the_flow():
    p = load_profile("diagnostic")
    chaos = simulate(p, transient_periods=300, sampled_periods=20, **CHAOTIC)
    orbit = shoot(PeriodMap(chaos.system), chaos.poincare[10], 1)
    assert orbit.converged
    assert not orbit.stable
    assert abs(orbit.multipliers[0]) > 1.5  # 1.806 measured
    ref = rm.from_profile(p, **CHAOTIC)
    back, monodromy = scipy_monodromy(ref, orbit.state)
    rng = np.ptp(chaos.dense, axis=0)
    assert np.max(np.abs(back - orbit.state) / rng) <= 1e-6  # ETDRK4's error at 512 steps
    assert match(orbit.multipliers, floquet_multipliers(monodromy)) <= 1e-5


def test_an_unbounded_start_is_reported_not_raised():
    system = simulate("diagnostic", transient_periods=0, sampled_periods=1).system
    period_map = PeriodMap(system, bound=1e-12)
    value = period_map(np.full(period_map.dim, 1e-3))
    assert value.status == "unbounded"
    orbit = shoot(period_map, np.full(period_map.dim, 1e-3))
    assert not orbit.converged and not orbit.stable
