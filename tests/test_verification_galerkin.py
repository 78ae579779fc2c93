"""Modal integrals of the sine basis and the cubic tensor against numerical quadrature.

phi_r(x) = sin(r pi x) (Zhou et al. 2016, Eq. 6).  Expected values come from
scipy.integrate.quad or from Gauss-Legendre quadrature (reference_model), never from the
closed forms cvbvs uses.
"""

import itertools
import math

import numpy as np
import pytest
from scipy.integrate import IntegrationWarning
from scipy.integrate import quad as _quad

import reference_model as rm
from cvbvs.model.dimensionless import coefficients
from cvbvs.model.galerkin import cubic_tensor, mode_shapes, quartic_integral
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
