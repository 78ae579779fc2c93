"""Test functions on the Floquet multipliers of a period-k map, and the type of a crossing.

At a fixed point of the period-k map P^k with monodromy M (multipliers mu_i):

* ``fold`` / ``branch-point``: a real multiplier through +1, i.e. det(M - I) changes sign.
  Along the arclength a fold also turns the parameter back -- the parameter component of the
  tangent changes sign -- which a branch point (symmetry breaking, transcritical) crossed along
  the branch that goes on does not; that component is the fold's test function.  A branch
  followed *through* a pitchfork along its asymmetric branch, onto the mirror image, turns the
  parameter back too: there another branch crosses, G_lam lies in the range of G_z = M - I,
  and the point is a branch point (:func:`is_branch_point`).  The CVBVS with no static loads
  (the diagnostic profile) has that symmetry, z -> -z half a period later.
* ``period-doubling``: a real multiplier through -1, det(M + I) changes sign.
* ``neimark-sacker``: a complex pair through |mu| = 1, i.e. mu_i mu_j = 1 for a conjugate pair:
  prod_{i<j} (mu_i mu_j - 1) (the determinant of the bialternate product M (.) M - I)
  changes sign.  A real pair with mu_i mu_j = 1 (a neutral saddle, no bifurcation) changes it
  too, so a located point is kept only if its critical pair is complex.

Each product is divided by positive factors max(1, |.|), which keeps its sign and keeps it
finite when an unstable multiplier is huge.
"""

from __future__ import annotations

import numpy as np

from ..solve.shooting import floquet_multipliers  # noqa: F401  (the one home; re-exported)

#: |Im mu| / |mu| above which a critical pair counts as complex (a Neimark-Sacker point, not
#: a neutral saddle)
COMPLEX_PAIR = 1e-6


def _signed_product(factors: np.ndarray) -> float:
    factors = np.asarray(factors, dtype=complex)
    if factors.size == 0:
        return 1.0
    return float(np.real(np.prod(factors / np.maximum(1.0, np.abs(factors)))))


def det_minus_one(mu: np.ndarray) -> float:
    """~ det(M - I): changes sign where a real multiplier crosses +1."""
    return _signed_product(mu - 1.0)


def det_plus_one(mu: np.ndarray) -> float:
    """~ det(M + I): changes sign where a real multiplier crosses -1."""
    return _signed_product(mu + 1.0)


def bialternate(mu: np.ndarray) -> float:
    """~ prod_{i<j} (mu_i mu_j - 1): changes sign where a pair's product crosses 1."""
    i, j = np.triu_indices(mu.size, k=1)
    return _signed_product(mu[i] * mu[j] - 1.0)


def critical(kind: str, mu: np.ndarray) -> int:
    """Index of the multiplier that crosses the unit circle at a point of ``kind``."""
    if kind in ("fold", "branch-point"):
        return int(np.argmin(np.abs(mu - 1.0)))
    if kind == "period-doubling":
        return int(np.argmin(np.abs(mu + 1.0)))
    complex_ = np.abs(mu.imag) > COMPLEX_PAIR * np.abs(mu)
    candidates = np.flatnonzero(complex_ & (mu.imag > 0))
    if candidates.size == 0:
        return int(np.argmin(np.abs(np.abs(mu) - 1.0)))
    return int(candidates[np.argmin(np.abs(np.abs(mu[candidates]) - 1.0))])


def is_complex_crossing(mu: np.ndarray) -> bool:
    """Whether the pair nearest the unit circle is a complex pair (a Neimark-Sacker point)."""
    k = critical("neimark-sacker", mu)
    return bool(abs(mu[k].imag) > COMPLEX_PAIR * abs(mu[k]))


#: |psi . G_lam| / |G_lam| below which a located turning point is a branch point (psi: the
#: left null vector of M - I).  Measured on the diagnostic profile's frequency response
#: (kbN = 1e11, omega 0.5 .. 3): 0.18 and 0.093 at its two folds, 6.1e-4 where it passes a
#: pitchfork onto the mirror image of its orbit (the states before and after are mirror
#: images to 1e-15) -- not 0 there because the central difference of G_lam errs by about
#: (dp / resonance width)^2 on a lightly damped resonance
BRANCH_POINT = 1e-2


def is_branch_point(monodromy: np.ndarray, g_lam: np.ndarray) -> bool:
    """Whether G_lam lies in the range of M - I at a (located) singular point."""
    u, _, _ = np.linalg.svd(monodromy - np.eye(monodromy.shape[0]))
    psi = u[:, -1]
    return bool(abs(psi @ g_lam) <= BRANCH_POINT * np.linalg.norm(g_lam))


def stable(mu: np.ndarray) -> bool:
    return bool(np.all(np.abs(mu) < 1.0))
