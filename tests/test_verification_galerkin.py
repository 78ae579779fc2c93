"""Modal integrals of the sine basis and the cubic projection against numerical quadrature.

phi_r(x) = sin(r pi x) (Zhou et al. 2016, Eq. 6).  Expected values come from
scipy.integrate.quad or from Gauss-Legendre quadrature (reference_model), never from the
closed forms cvbvs uses.  The model's cubic (uniform quadrature on 2n points,
cvbvs.galerkin.cubic_collocation) is checked against quad and against the closed-form tensor.
"""

import itertools
import math

import numpy as np
import pytest
from scipy.integrate import IntegrationWarning
from scipy.integrate import quad as _quad

import reference_model as rm
from cvbvs.model.dimensionless import coefficients
from cvbvs.model.galerkin import (CubicCollocation, cubic_collocation, cubic_tensor, mode_shapes,
                                  quadrature_intervals, quartic_integral)
from cvbvs.model.system import assemble
from verify_helpers import profile

N_MAX = 6


def quad(f, a, b, **kw):
    """scipy quad, quiet about the round-off warning it gives for integrals that are 0."""
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", IntegrationWarning)
        return _quad(f, a, b, **kw)


def s(r, x):
    return math.sin(r * math.pi * x)


def quad_product(*modes):
    val, err = quad(lambda x: math.prod(s(r, x) for r in modes), 0.0, 1.0, limit=400,
                    epsabs=1e-15, epsrel=1e-13)
    return val


def test_mode_shapes_are_sines():
    x = np.linspace(0, 1, 37)
    got = mode_shapes(x, N_MAX)
    assert got.shape == (37, N_MAX)
    want = np.array([[s(r, xx) for r in range(1, N_MAX + 1)] for xx in x])
    np.testing.assert_allclose(got, want, rtol=0, atol=1e-14)
    # the boundary conditions of a simply supported beam: phi(0) = phi(1) = 0
    assert np.abs(got[[0, -1]]).max() < 1e-14


def test_beam_mass_and_bending_matrices_of_the_assembled_system():
    # int phi_i phi_j dx and int phi_i'''' phi_j dx = int phi_i'' phi_j'' dx (two integrations
    # by parts, phi = phi'' = 0 at x = 0, 1), both by quad; beam block of K = bending + kbL mass
    n = N_MAX
    mass = np.array([[quad_product(i, j) for j in range(1, n + 1)] for i in range(1, n + 1)])
    bend = np.array([[quad(lambda x: (i * math.pi) ** 2 * (j * math.pi) ** 2 * s(i, x) * s(j, x),
                           0, 1, limit=400, epsabs=1e-12)[0]
                      for j in range(1, n + 1)] for i in range(1, n + 1)])
    p = profile("literal", undamped=True, unloaded=True)
    system = assemble(coefficients(p, omega=1.95, n_modes=n))
    ref = rm.from_profile(p, omega=1.95, n_modes=n)
    np.testing.assert_allclose(system.M[2:, 2:], mass, rtol=0, atol=1e-14)
    # the beam block of K also holds the tire's kt1 phi(b) phi(b)^T only in the symmetric
    # form; cvbvs's inertia form keeps the beam rows diagonal: K_beam = bending + kbL * mass
    K_beam = bend + ref.kbL * mass
    np.testing.assert_allclose(system.K[2:, 2:], K_beam, rtol=1e-12,
                               atol=1e-12 * np.abs(K_beam).max())
    # and our own Gauss-Legendre matrices agree with quad (guards the reference model)
    np.testing.assert_allclose(ref.Mb, mass, atol=1e-14)
    np.testing.assert_allclose(ref.Sb, bend, rtol=1e-12, atol=1e-9)


def test_quartic_integral_against_quad():
    worst = 0.0
    for j, i, k, l in itertools.combinations_with_replacement(range(1, N_MAX + 1), 4):
        for perm in {(j, i, k, l), (i, j, k, l), (l, k, i, j)}:
            got = quartic_integral(*perm)
            worst = max(worst, abs(got - quad_product(*perm)))
    assert worst < 1e-13  # measured ~1e-16


@pytest.mark.parametrize("n", range(1, N_MAX + 1))
def test_cubic_tensor_dense_against_quadrature(n):
    T = cubic_tensor(n).dense()
    assert T.shape == (n, n, n, n)
    x, w = rm.gauss_legendre(200)
    ph = rm.sine_modes(x, n)
    want = np.einsum("q,qj,qi,qk,ql->jikl", w, ph, ph, ph, ph)
    np.testing.assert_allclose(T, want, rtol=0, atol=1e-14)
    # fully symmetric
    for perm in itertools.permutations(range(4)):
        np.testing.assert_array_equal(T, T.transpose(perm))


@pytest.mark.parametrize("n", [1, 2, 3, 4, 6])
def test_cubic_projection_applied_to_random_y(n):
    # P_j(y) = int (sum_i phi_i y_i)^3 phi_j dx, by quad for each j
    rng = np.random.default_rng(n)
    t = cubic_tensor(n)
    for _ in range(3):
        y = rng.normal(size=n)

        def u(x):
            return sum(y[r - 1] * s(r, x) for r in range(1, n + 1))

        want = np.array([quad(lambda x: u(x) ** 3 * s(j, x), 0, 1, limit=400,
                              epsabs=1e-14)[0] for j in range(1, n + 1)])
        scale = np.abs(y).max() ** 3
        np.testing.assert_allclose(t.apply(y), want, rtol=0, atol=1e-13 * scale)
        # dense form, einsum
        np.testing.assert_allclose(np.einsum("jikl,i,k,l->j", t.dense(), y, y, y), want,
                                   rtol=0, atol=1e-13 * scale)


def test_system_cubic_force_is_kbN_times_projection():
    # through the assembled System: the beam rows of rhs feel -kbN P_j(yb); compare the full
    # right-hand side with the reference model's (quadrature) one at random states
    p = profile("diagnostic")
    for n in (2, 4, 5):
        system = assemble(coefficients(p, omega=19.0, n_modes=n, b=0.31, x0=0.47))
        ref = rm.from_profile(p, omega=19.0, n_modes=n, b=0.31, x0=0.47)
        rng = np.random.default_rng(n)
        for _ in range(5):
            z = rng.normal(size=2 * ref.m) * 1e-3
            tau = rng.uniform(0, 1)
            a, b = system.rhs(tau, z), ref.rhs(tau, z)
            np.testing.assert_allclose(a, b, rtol=1e-12, atol=1e-12 * np.abs(b).max())


def test_eq7_printed_projection_is_the_printed_formula():
    # Eq. 7 prints kbN (sum_i int phi_i phi_j dx y_bi)^3; with int phi_i phi_j = delta_ij/2
    # (quadrature) that is (y_j / 2)^3
    n = 4
    x, w = rm.gauss_legendre(64)
    ph = rm.sine_modes(x, n)
    mass = ph.T @ (w[:, None] * ph)
    y = np.array([0.3, -1.2, 0.7, 2.0])
    np.testing.assert_allclose(cubic_tensor(n, "eq7_printed").apply(y), (mass @ y) ** 3,
                               rtol=1e-14)
    np.testing.assert_allclose(cubic_collocation(n, "eq7_printed").apply(y), (mass @ y) ** 3,
                               rtol=1e-14)


# --- the model's cubic: exact quadrature on 2n points ----------------------------------------


@pytest.mark.parametrize("n", [1, 2, 3, 5, 8, 13])
def test_collocation_cubic_against_quad_on_random_states(n):
    # P_j(y) by scipy quad, one j at a time; the uniform rule must agree to rounding
    rng = np.random.default_rng(100 + n)
    cubic = cubic_collocation(n)
    assert cubic.n_points == 2 * n
    for _ in range(3):
        y = rng.normal(size=n) * rng.uniform(0.1, 10.0, size=n)

        def u(x):
            return sum(y[r - 1] * s(r, x) for r in range(1, n + 1))

        want = np.array([quad(lambda x: u(x) ** 3 * s(j, x), 0, 1, limit=800,
                              epsabs=1e-15 * np.abs(y).sum() ** 3, epsrel=1e-14)[0]
                         for j in range(1, n + 1)])
        scale = np.abs(want).max()
        err = np.abs(cubic.apply(y) - want).max() / scale
        assert err < 2e-14, err


@pytest.mark.parametrize("n", [1, 2, 4, 7, 12, 20])
def test_collocation_cubic_equals_the_dense_tensor(n):
    rng = np.random.default_rng(n)
    cubic, tensor = cubic_collocation(n), cubic_tensor(n)
    for _ in range(5):
        y = rng.normal(size=n)
        want = tensor.apply(y)
        assert np.abs(cubic.apply(y) - want).max() <= 1e-14 * np.abs(want).max()
        # the tangent (variational) form: dP/dy dy = sum T (dy y y + y dy y + y y dy)
        dy = rng.normal(size=n)
        want_t = 3 * np.einsum("jikl,i,k,l->j", tensor.dense(), dy, y, y) if n <= 12 else None
        if want_t is not None:
            got_t = cubic.jacobian(y) @ dy
            assert np.abs(got_t - want_t).max() <= 1e-14 * np.abs(want_t).max()


def test_one_interval_fewer_is_not_exact():
    # the minimality argument of cubic_collocation's docstring: with Q = 2n intervals the
    # frequency 4n aliases; y = e_n, j = n gives int sin^4(n pi x) = 3/8 but the rule 1/2
    for n in (1, 3, 6):
        Q = quadrature_intervals(n) - 1
        phi = mode_shapes(np.arange(1, Q) / Q, n)
        short = CubicCollocation(phi, phi / Q)
        y = np.zeros(n)
        y[-1] = 1.0
        assert short.apply(y)[-1] == pytest.approx(0.5, abs=1e-14)
        assert cubic_collocation(n).apply(y)[-1] == pytest.approx(3 / 8, abs=1e-14)


def test_collocation_kernel_force_matches_numpy():
    # the compiled force routine and its tangent against the numpy reference (same matrices)
    from cvbvs.solve.integrate import kernel_arguments
    from cvbvs.solve.kernels import _load_and_cubic, _load_and_cubic_tangent

    p = profile("literal")
    system = assemble(coefficients(p, omega=1.95, n_modes=9))
    phi_b, f_static, f_dyn, veh, ce, cp = kernel_arguments(system)
    rng = np.random.default_rng(3)
    m = system.m
    z = rng.normal(size=2 * m) * 1e-5
    dz = rng.normal(size=2 * m)
    out = np.empty(m)
    _load_and_cubic(z, np.sin(system.omega_tau * 0.3), m, phi_b, f_static, f_dyn, veh, ce, cp,
                    out)
    want = (system.f_static + system.f_dyn * np.sin(system.omega_tau * 0.3)
            - system.internal_cubic(z[:m], z[m:]))
    np.testing.assert_allclose(out, want, rtol=1e-13, atol=1e-13 * np.abs(want).max())
    _load_and_cubic_tangent(z, dz, m, phi_b, veh, ce, cp, out)

    def central(eps):  # of a cubic g: g'(z) dz + eps^2 g'''/6, so one Richardson step is exact
        return -(system.internal_cubic(z[:m] + eps * dz[:m], z[m:] + eps * dz[m:])
                 - system.internal_cubic(z[:m] - eps * dz[:m], z[m:] - eps * dz[m:])) / (2 * eps)

    fd = (4 * central(5e-7) - central(1e-6)) / 3
    np.testing.assert_allclose(out, fd, rtol=1e-8, atol=1e-8 * np.abs(fd).max())
