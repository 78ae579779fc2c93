"""Modal integrals of the sine basis phi_r(x) = sin(r pi x) on [0, 1] (Eq. 6), in closed form.

The cubic foundation force projects onto mode j as

    P_j(y) = int_0^1 (sum_i phi_i y_i)^3 phi_j dx = sum_{i,k,l} T_jikl y_i y_k y_l,
    T_jikl = int_0^1 phi_j phi_i phi_k phi_l dx.

Writing each sine as (e^{i theta} - e^{-i theta}) / 2i, the product of four is a sum of 16
exponentials exp(i pi x sum_r eps_r n_r) with weight prod(eps)/16; over [0, 1] every term
with sum_r eps_r n_r != 0 integrates to a purely imaginary number that cancels against its
mirror image, so

    T_jikl = (1/16) * sum over eps in {+1,-1}^4 with eps . (j,i,k,l) = 0 of prod(eps),

an exact rational with denominator 16.  T is symmetric in all four indices and vanishes
unless some signed sum of the indices is zero (in particular unless j+i+k+l is even), so the
sparse form keeps only i <= k <= l with the permutation count folded in: 4 entries at n = 2,
238 at n = 8, 1863 at n = 16 (about n^3/2).  Its set-up visits n^4 index tuples in Python
(minutes at n = 64, a hang at n = 100) and a step costs ~2 n^3 flops, so the model does not use
it: :class:`CubicCollocation` evaluates the same projection *exactly* (to rounding) by a
uniform quadrature on 2n points, O(n^2) per evaluation and set-up (proof in
:func:`cubic_collocation`).  The tensor stays as the closed-form reference of the tests and
benchmarks.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np


def mode_shapes(x: np.ndarray | float, n_modes: int) -> np.ndarray:
    """phi_r(x) for r = 1..n, shape ``x.shape + (n,)``."""
    r = np.arange(1, n_modes + 1)
    return np.sin(np.pi * np.multiply.outer(np.asarray(x, dtype=float), r))


def quartic_integral(j: int, i: int, k: int, l: int) -> float:
    """T_jikl = int_0^1 sin(j pi x) sin(i pi x) sin(k pi x) sin(l pi x) dx, exactly."""
    n = (j, i, k, l)
    total = 0
    for eps in itertools.product((1, -1), repeat=4):
        if sum(e * m for e, m in zip(eps, n)) == 0:
            total += eps[0] * eps[1] * eps[2] * eps[3]
    return total / 16.0


@dataclass(frozen=True)
class CubicTensor:
    """Sparse cubic projection: P_j(y) = sum_e coef[e] * y[i[e]] y[k[e]] y[l[e]] for j = j[e].

    Indices are 0-based mode numbers.  ``coef`` already contains the number of distinct
    orderings of (i, k, l).
    """

    j: np.ndarray
    i: np.ndarray
    k: np.ndarray
    l: np.ndarray
    coef: np.ndarray
    n_modes: int

    def apply(self, y: np.ndarray) -> np.ndarray:
        """P(y) in numpy (reference path; the integrator has its own loop)."""
        out = np.zeros(self.n_modes)
        np.add.at(out, self.j, self.coef * y[self.i] * y[self.k] * y[self.l])
        return out

    def dense(self) -> np.ndarray:
        """The full symmetric T[j, i, k, l] (for tests and small n)."""
        n = self.n_modes
        T = np.zeros((n, n, n, n))
        for j, i, k, l, c in zip(self.j, self.i, self.k, self.l, self.coef):
            perms = set(itertools.permutations((i, k, l)))
            for p in perms:
                T[(j, *p)] = c / len(perms)
        return T

    @property
    def nnz(self) -> int:
        return len(self.coef)


def cubic_tensor(n_modes: int, projection: str = "galerkin") -> CubicTensor:
    """The cubic foundation tensor for ``n_modes`` modes.

    ``projection="galerkin"`` is the exact projection above; ``"eq7_printed"`` is the form
    printed in Eq. 7, (sum_i int phi_i phi_j dx y_i)^3 = (y_j / 2)^3, which keeps only the
    diagonal term j = i = k = l with coefficient 1/8.
    """
    if projection == "eq7_printed":
        r = np.arange(n_modes)
        return CubicTensor(r, r.copy(), r.copy(), r.copy(), np.full(n_modes, 0.125), n_modes)
    if projection != "galerkin":
        raise ValueError(f"cubic projection {projection!r}: expected 'galerkin' or 'eq7_printed'")
    rows = []
    for j in range(1, n_modes + 1):
        for i in range(1, n_modes + 1):
            for k in range(i, n_modes + 1):
                for l in range(k, n_modes + 1):
                    if (j + i + k + l) % 2:
                        continue
                    value = quartic_integral(j, i, k, l)
                    if value != 0.0:
                        orderings = len(set(itertools.permutations((i, k, l))))
                        rows.append((j - 1, i - 1, k - 1, l - 1, value * orderings))
    j, i, k, l, c = (np.array(col) for col in zip(*rows))
    return CubicTensor(j.astype(np.int64), i.astype(np.int64), k.astype(np.int64),
                       l.astype(np.int64), c.astype(float), n_modes)


# --- the cubic projection by exact quadrature ----------------------------------------------


@dataclass(frozen=True)
class CubicCollocation:
    """The cubic projection as "evaluate, cube, project back":

        u_p = sum_i evaluate[p, i] y_i,      P_j(y) = sum_p project[p, j] u_p^3,

    with ``evaluate`` and ``project`` both (q, n) (the kernel reads them row by row).  The
    Galerkin form has evaluate[p, i] = phi_i(x_p) and project = w evaluate (see
    :func:`cubic_collocation`); Eq. 7's printed form has q = n "points", evaluate = I / 2 and
    project = I.  ``scaled(kbN)`` folds a coefficient into ``project``.
    """

    evaluate: np.ndarray
    project: np.ndarray

    @property
    def n_points(self) -> int:
        return self.evaluate.shape[0]

    @property
    def n_modes(self) -> int:
        return self.evaluate.shape[1]

    def scaled(self, factor: float) -> "CubicCollocation":
        return CubicCollocation(self.evaluate, np.ascontiguousarray(factor * self.project))

    def apply(self, y: np.ndarray) -> np.ndarray:
        """P(y) (numpy; the integrator's loop in cvbvs.kernels does the same sums)."""
        return self.project.T @ (self.evaluate @ y) ** 3

    def jacobian(self, y: np.ndarray) -> np.ndarray:
        """dP/dy = project^T diag(3 u^2) evaluate, (n, n)."""
        u = self.evaluate @ y
        return self.project.T @ (3.0 * u[:, None] ** 2 * self.evaluate)


def quadrature_intervals(n_modes: int) -> int:
    """The number Q = 2n + 1 of intervals of the uniform rule of :func:`cubic_collocation`."""
    return 2 * n_modes + 1


def cubic_collocation(n_modes: int, projection: str = "galerkin") -> CubicCollocation:
    """The cubic foundation projection P_j(y) = int_0^1 (sum_i phi_i y_i)^3 phi_j dx.

    ``projection="galerkin"``: the trapezoid rule with Q = 2n + 1 intervals, nodes
    x_p = p / Q, p = 1 .. 2n, weights 1 / Q (the end nodes carry weight 1/(2Q) but every
    phi vanishes there, so they are dropped).  It is exact, i.e. equal to the tensor of
    :func:`cubic_tensor` up to rounding, and Q = 2n + 1 is the fewest intervals of any uniform
    rule that is:

    *Exactness.*  f(x) = (sum_i y_i sin(i pi x))^3 sin(j pi x) is a product of four sines of
    frequencies <= n pi, i.e. f(x) = sum_{k=0}^{4n} c_k cos(k pi x), and int_0^1 f = c_0.
    f is even and 2-periodic, so the trapezoid rule on [0, 1] with Q intervals is half the
    periodic trapezoid rule on [-1, 1] with 2Q equal steps, which integrates cos(k pi x)
    exactly (to 0) unless k is a non-zero multiple of 2Q.  With 2Q = 4n + 2 > 4n no k <= 4n
    is, so the rule returns c_0 exactly.

    *Minimality among uniform rules.*  With Q = 2n intervals, k = 4n = 2Q aliases: for
    y = e_n, j = n, f = sin^4(n pi x) = 3/8 - cos(2 n pi x)/2 + cos(4 n pi x)/8, whose node
    values sum to Q (3/8 - 0 + 1/8) -> the rule gives 1/2 instead of 3/8 (tested).  The
    midpoint rule (nodes (p + 1/2)/Q) has the same aliasing condition 2Q > 4n, hence needs
    2n + 1 nodes, one more than the trapezoid's 2n non-zero ones.

    *Against any rule.*  Substituting t = cos(pi x), y_b = sin(pi x) p(t) with deg p <= n - 1,
    so P_j = (1/pi) int_{-1}^{1} (1 - t^2)^{3/2} p(t)^3 U_{j-1}(t) dt, whose integrands span
    all polynomials of degree <= 4n - 4.  A rule with N nodes exact for that needs
    2N - 1 >= 4n - 4, N >= 2n - 1; Gauss-Jacobi (alpha = beta = 3/2) reaches it.  The uniform
    rule is chosen anyway (one node more): equal weights, nodes in closed form, and the
    evaluation is a discrete sine transform if O(n log n) is ever wanted.

    ``projection="eq7_printed"``: the form printed in Eq. 7, (sum_i int phi_i phi_j dx y_i)^3
    = (y_j / 2)^3, which is not a cubic of y_b(x) and so has no quadrature; it is written in
    the same evaluate/project form with q = n, evaluate = I / 2, project = I.
    """
    if projection == "eq7_printed":
        return CubicCollocation(0.5 * np.eye(n_modes), np.eye(n_modes))
    if projection != "galerkin":
        raise ValueError(f"cubic projection {projection!r}: expected 'galerkin' or 'eq7_printed'")
    Q = quadrature_intervals(n_modes)
    evaluate = np.ascontiguousarray(mode_shapes(np.arange(1, Q) / Q, n_modes))
    return CubicCollocation(evaluate, evaluate / Q)
