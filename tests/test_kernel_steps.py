"""The kernel's steps against plain numpy steps written here from the textbook formulas.

The reference shares no code with the kernel: the vector field is ``System.rhs`` (numpy), the
matrix functions come from ``scipy.linalg.expm`` of the augmented block matrix, and RK4 and
Cox & Matthews' ETDRK4 (J. Comput. Phys. 176, 2002, eqs. 26-29) are spelt out below.  A kernel
edit that changes the arithmetic of a step, the block order of ``Stepper.lin`` or the packing
of the argument structures fails here; bit-identity of whole runs is checked by
benchmarks/compare_results.py.
"""

import numpy as np
import pytest
import scipy.linalg

from cvbvs.model.dimensionless import coefficients
from cvbvs.model.profile import load_profile
from cvbvs.model.system import assemble
from cvbvs.solve.integrate import Record, Stepper, Tangent, advance, kernel_arguments

TAU0 = 0.3


def system_and_state():
    s = assemble(coefficients(load_profile("diagnostic"), kbN=3e11, fp=0.057))
    z = np.zeros(2 * s.m)
    z[:s.m] = 1e-4 * np.random.default_rng(7).standard_normal(s.m)  # cubic-dominated range
    return s, z


def kernel_steps(s, z0, h, method, steps):
    z = z0.copy()
    info = np.zeros(2, dtype=np.int64)
    advance(z, 0, steps, Stepper.build(s, h, method), TAU0, s.omega_tau, kernel_arguments(s),
            Record.nothing(z.size), Tangent.none(), 1e9, info)
    assert tuple(info) == (0, steps)
    return z


def rk4_step(f, t, z, h):
    k1 = f(t, z)
    k2 = f(t + h / 2, z + h / 2 * k1)
    k3 = f(t + h / 2, z + h / 2 * k2)
    k4 = f(t + h, z + h * k3)
    return z + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)


def phis(L):
    """exp(L), phi_1(L), phi_2(L), phi_3(L) from scipy's expm of [[L, I, 0, 0], [0, 0, I, 0],
    [0, 0, 0, I], [0, 0, 0, 0]]."""
    N = L.shape[0]
    big = np.zeros((4 * N, 4 * N))
    big[:N, :N] = L
    for k in range(3):
        big[k * N:(k + 1) * N, (k + 1) * N:(k + 2) * N] = np.eye(N)
    ex = scipy.linalg.expm(big)
    return [ex[:N, k * N:(k + 1) * N] for k in range(4)]


def etdrk4_step(s, t, z, h):
    A = s.first_order_matrix()

    def nonlinear(tau, u):  # z' = A z + N(z, tau)
        return s.rhs(tau, u) - A @ u

    E, p1, p2, p3 = phis(h * A)
    E2, q1, _, _ = phis(h * A / 2)
    Nz = nonlinear(t, z)
    a = E2 @ z + h / 2 * q1 @ Nz
    Na = nonlinear(t + h / 2, a)
    b = E2 @ z + h / 2 * q1 @ Na
    Nb = nonlinear(t + h / 2, b)
    c = E2 @ a + h / 2 * q1 @ (2 * Nb - Nz)
    Nc = nonlinear(t + h, c)
    return (E @ z + h * (p1 - 3 * p2 + 4 * p3) @ Nz + 2 * h * (p2 - 2 * p3) @ (Na + Nb)
            + h * (4 * p3 - p2) @ Nc)


@pytest.mark.parametrize("method, step", [("rk4", None), ("etdrk4", etdrk4_step)])
def test_kernel_steps_are_the_textbook_steps(method, step):
    s, z0 = system_and_state()
    h = s.period / 256
    ref = z0.copy()
    for k in range(3):
        t = TAU0 + k * h
        ref = rk4_step(s.rhs, t, ref, h) if step is None else step(s, t, ref, h)
    got = kernel_steps(s, z0, h, method, 3)
    scale = np.abs(z0).max()
    np.testing.assert_allclose(got, ref, rtol=0, atol=1e-12 * scale)
    assert np.abs(got - z0).max() > 1e6 * 1e-12 * scale  # the steps moved the state


def test_record_stores_the_due_steps():
    s, z0 = system_and_state()
    h = s.period / 64
    poincare = np.full((3, z0.size), np.nan)
    dense = np.full((4, z0.size), np.nan)
    z = z0.copy()
    info = np.zeros(2, dtype=np.int64)
    stepper = Stepper.build(s, h, "etdrk4")
    advance(z, 0, 200, stepper, TAU0, s.omega_tau, kernel_arguments(s),
            Record(64, 64, poincare, 100, 10, dense), Tangent.none(), 1e9, info)
    expect = [kernel_steps(s, z0, h, "etdrk4", n) for n in (64, 128, 192, 100, 110, 120, 130)]
    np.testing.assert_array_equal(poincare, expect[:3])
    np.testing.assert_array_equal(dense, expect[3:])


def _in_order(M, x, start=None):
    """M x summed element by element in index order, from ``start`` (0 by default), in plain
    Python floats: the row-by-row dot products the kernel's results must equal bit for bit."""
    out = []
    for i in range(M.shape[0]):
        acc = 0.0 if start is None else float(start[i])
        for j in range(M.shape[1]):
            acc += float(M[i, j]) * float(x[j])
        out.append(acc)
    return np.array(out)


@pytest.mark.parametrize("rows, cols", [(8, 8), (8, 4), (102, 102), (102, 51), (7, 3)])
def test_column_products_are_the_row_sums_bit_for_bit(rows, cols):
    """The kernel's column-by-column products (vectorised across elements) must sum each
    element in index order, as a dot product does: the same bits whatever the vector width.
    Reassociated sums (fastmath, pairwise) fail here at the last bit."""
    from cvbvs.solve.kernels import _etd_update, _matvec, _stage, _stage_c

    rng = np.random.default_rng(rows * 1000 + cols)
    M, Q, F1, F2, F3 = (rng.standard_normal((rows, n)) for n in (rows, cols, cols, cols, cols))
    x, base = rng.standard_normal(rows), rng.standard_normal(rows)
    r0, r1, r2, r3 = (rng.standard_normal(cols) for _ in range(4))
    T = np.ascontiguousarray
    out = np.empty(rows)
    _matvec(T(M.T), x, out)
    np.testing.assert_array_equal(out, _in_order(M, x))
    _stage(base, T(Q.T), r0, out)
    np.testing.assert_array_equal(out, _in_order(Q, r0, start=base))
    _stage_c(T(M.T), x, T(Q.T), r1, r0, out)
    np.testing.assert_array_equal(out, _in_order(Q, 2.0 * r1 - r0, start=_in_order(M, x)))
    _etd_update(T(M.T), x, T(F1.T), T(F2.T), T(F3.T), r0, r1, r2, r3, out)
    expected = _in_order(M, x)
    for i in range(rows):
        for j in range(cols):
            expected[i] += F1[i, j] * r0[j] + 2.0 * F2[i, j] * (r1[j] + r2[j]) + F3[i, j] * r3[j]
    np.testing.assert_array_equal(out, expected)
