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
unless some signed sum of the indices is zero (in particular unless j+i+k+l is even), so we
store only i <= k <= l with the permutation count folded in: 4 entries at n = 2, 238 at
n = 8, 1863 at n = 16 (about n^3/2) instead of n^4 = 65 536.  At n = 16 the tensor is about
60 % of a step's flops (benchmarks/core.py); evaluating the cubic by exact quadrature on
2n + 1 points would be O(n^2) and is the next step if large n matters.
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
