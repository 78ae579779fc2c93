"""Convergence of a sequence a(n) in a truncation parameter n, against its extrapolated limit.

For any sequence (here: a response amplitude against the number of Galerkin modes): the tail
is fitted by a power law a(n) = a_inf + C n^-p (least squares in a_inf and C for each p, p by
a bounded scalar minimisation), and every error is measured against a_inf, not against the
largest n computed (which is itself short of the limit).  Values of n that change nothing
(|a(n) - a(n')| below ``flat_rtol`` relative for the next smaller n' computed: a mode the
loads do not excite at these positions) are left out of the fit, since the power law describes
the changes.

For a point load the static modal series converges like n^-3 under the load and like n^-4
away from it (tests/test_verification_winkler.py); a fitted p near those values says the
computed tail is in the asymptotic range.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.optimize import minimize_scalar

#: relative change below which a step in n counts as adding nothing
FLAT_RTOL = 1e-6
#: points of the tail that the power law is fitted to
TAIL_POINTS = 4


@dataclass(frozen=True)
class Extrapolation:
    limit: float  #: a_inf
    rate: float  #: p
    coefficient: float  #: C
    n_fit: tuple  #: the n the fit used
    rms_residual: float  #: of the fit, relative to |a_inf|
    at_bound: bool = False  #: p ran into a bound of the search: the tail is no power law

    def error(self, a) -> np.ndarray:
        """|a - a_inf| / |a_inf|."""
        return np.abs(np.asarray(a, dtype=float) - self.limit) / abs(self.limit)

    def model(self, n) -> np.ndarray:
        return self.limit + self.coefficient * np.asarray(n, dtype=float) ** -self.rate


def changing(n, a, flat_rtol: float = FLAT_RTOL) -> np.ndarray:
    """Mask of the n whose a differs from the previous computed n's (the first always True)."""
    n, a = np.asarray(n), np.asarray(a, dtype=float)
    order = np.argsort(n)
    keep = np.ones(n.size, dtype=bool)
    for prev, cur in zip(order[:-1], order[1:]):
        keep[cur] = abs(a[cur] - a[prev]) > flat_rtol * abs(a[cur])
    return keep


def extrapolate(n, a, tail: int = TAIL_POINTS, p_bounds=(0.5, 8.0)) -> Extrapolation:
    """Fit a(n) = a_inf + C n^-p to the last ``tail`` changing points of the sequence."""
    n = np.asarray(n, dtype=float)
    a = np.asarray(a, dtype=float)
    ok = np.isfinite(a) & changing(n, a)
    idx = np.flatnonzero(ok)
    idx = idx[np.argsort(n[idx])][-tail:]
    if idx.size < 3:
        raise ValueError(f"extrapolate: need 3 changing points, got {idx.size}")
    nn, aa = n[idx], a[idx]

    def solve(p):
        X = np.column_stack([np.ones_like(nn), nn ** -p])
        coef, *_ = np.linalg.lstsq(X, aa, rcond=None)
        return coef, float(np.sum((X @ coef - aa) ** 2))

    best = minimize_scalar(lambda p: solve(p)[1], bounds=p_bounds, method="bounded",
                           options={"xatol": 1e-6})
    (limit, C), ss = solve(best.x)
    return Extrapolation(limit=float(limit), rate=float(best.x), coefficient=float(C),
                         n_fit=tuple(int(k) for k in nn),
                         rms_residual=float(np.sqrt(ss / nn.size) / abs(limit)),
                         at_bound=bool(min(abs(best.x - b) for b in p_bounds) < 1e-3))


def first_converged(n, error, tol: float) -> int | None:
    """The smallest computed n from which on every computed error is below ``tol``."""
    n = np.asarray(n)
    order = np.argsort(n)
    e = np.asarray(error, dtype=float)[order]
    good = e < tol
    for k in range(good.size):
        if good[k:].all():
            return int(n[order][k])
    return None
