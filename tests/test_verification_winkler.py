"""The modal truncation against the static Green's function of a beam on a Winkler foundation.

Independent check of the limit n -> infinity (issue 13): with the cubic foundation off
(kbN = 0) the static deflection of the model's beam is that of a simply supported beam on a
linear (Winkler) foundation under two point loads -- the vehicle's weight W at x = b and the
exciter's mean force F0 at x0 (cvbvs.model: the beam rows see the vehicle only through its
inertia and weight).  In the dimensionless form of Eq. 7 (lengths / L, forces / (EI / L^2))

    w'''' + kbL w = sum_loads P delta(x - xi),    w = w'' = 0 at x = 0, 1.

Closed form, not our modal code: with beta = (kbL / 4)^(1/4) the homogeneous solutions are
exp(r x) for the four roots r = beta (+-1 +- i) of r^4 = -kbL.  On each side of a load the
deflection is a combination of these; the two end conditions on each side and continuity of
w, w', w'' with a unit jump of w''' at the load (integrate the equation across xi) are eight
linear conditions for the eight coefficients (Hetenyi, *Beams on Elastic Foundation*, 1946,
Ch. III, obtains the same solution in hyperbolic-trigonometric form).

The modal series of the same problem, w_n(x) = sum_{j <= n} 2 P sin(j pi xi) sin(j pi x) /
((j pi)^4 + kbL), has the tail sum_{j > n} 2 P sin^2(j pi xi) / (j pi)^4 ~ n^-3 at x = xi
(terms of one sign) and ~ n^-4 elsewhere (alternating signs): so under a load the truncation
error must fall like n^-3, and that is what we fit.
"""

import numpy as np
import pytest

from cvbvs.model.dimensionless import coefficients
from cvbvs.model.galerkin import mode_shapes
from cvbvs.model.system import assemble, static_equilibrium
from verify_helpers import profile


def winkler_green(x, xi, k):
    """Exact static deflection at ``x`` of w'''' + k w = delta(x - xi), simply supported."""
    beta = (k / 4.0) ** 0.25
    r = beta * np.array([1 + 1j, 1 - 1j, -1 + 1j, -1 - 1j])

    def rows(at, shift, orders):  # d^o/dx^o exp(r (x - shift)) at x = at
        return np.array([r**o * np.exp(r * (at - shift)) for o in orders])

    # unknowns: left coefficients (basis exp(r (x - xi))) then right ones (same basis)
    A = np.zeros((8, 8), dtype=complex)
    rhs = np.zeros(8, dtype=complex)
    A[0:2, 0:4] = rows(0.0, xi, (0, 2))  # w(0) = w''(0) = 0
    A[2:4, 4:8] = rows(1.0, xi, (0, 2))  # w(1) = w''(1) = 0
    A[4:8, 0:4] = -rows(xi, xi, (0, 1, 2, 3))  # right - left at xi: 0, 0, 0, 1
    A[4:8, 4:8] = rows(xi, xi, (0, 1, 2, 3))
    rhs[7] = 1.0
    c = np.linalg.solve(A, rhs)
    x = np.asarray(x, dtype=float)
    left = (c[:4] * np.exp(np.multiply.outer(x - xi, r))).sum(-1)
    right = (c[4:] * np.exp(np.multiply.outer(x - xi, r))).sum(-1)
    out = np.where(x <= xi, left, right)
    assert np.abs(out.imag).max() <= 1e-12 / (8 * beta**3)  # the infinite beam's peak
    return out.real


def test_green_function_solves_the_boundary_value_problem():
    # the closed form itself: symmetric (Maxwell-Betti), zero at the ends, and k -> 0 gives
    # the bare simply supported beam, x (1 - xi) (2 xi - xi^2 - x^2) / 6 for x <= xi
    k = 71984.0
    assert winkler_green(0.3, 0.7, k) == pytest.approx(winkler_green(0.7, 0.3, k), rel=1e-10)
    assert abs(winkler_green(np.array([0.0, 1.0]), 0.4, k)).max() < 1e-15
    x, xi = 0.3, 0.6
    bare = x * (1 - xi) * (2 * xi - xi**2 - x**2) / 6
    assert winkler_green(x, xi, 1e-6) == pytest.approx(bare, rel=1e-6)
    # and the infinite-beam limit far from the supports: w(xi) = 1 / (8 beta^3)
    kk = 1e8
    assert winkler_green(0.5, 0.5, kk) == pytest.approx(1 / (8 * (kk / 4) ** 0.75), rel=1e-9)


def _static_beam(n, **over):
    p = profile("literal")
    c = coefficients(p, omega=1.95, kbN=0.0, n_modes=n, **over)
    q = static_equilibrium(assemble(c))
    return c, q[2:]


def _relative_errors(ns, where, b=0.25, x0=0.5):
    """|w_n(where) - w(where)| / |w(where)| for the literal profile's beam (kbL = 71 984)."""
    out = []
    for n in ns:
        c, yb = _static_beam(int(n), b=b, x0=x0)
        weight = -(c.mu1 + c.mu2_weight) * c.g
        exact = weight * winkler_green(where, b, c.kbL) + c.f0 * winkler_green(where, x0, c.kbL)
        out.append(abs(mode_shapes(where, int(n)) @ yb - exact) / abs(exact))
    return np.array(out)


#: odd n (the exciter at midspan loads odd modes only), doubling
NS = np.array([33, 65, 129, 257, 513])


@pytest.mark.parametrize("where", [0.25, 0.5])
def test_static_modal_deflection_converges_to_the_green_function_at_rate_3(where):
    # under each of the two point loads (vehicle at b = 0.25, exciter at x0 = 0.5)
    errors = _relative_errors(NS, where)
    assert errors[-1] < 1e-6  # the limit is the Green's function (measured 3e-7 at n = 513)
    slopes = -np.diff(np.log(errors)) / np.diff(np.log(NS))
    # measured: 3.15, 3.09, 3.05, 3.03 (under the vehicle), 2.97 .. 2.997 (under the exciter)
    assert np.all(np.abs(slopes - 3.0) < 0.2), slopes
    assert abs(slopes[-1] - 3.0) < 0.05, slopes


def test_static_deflection_away_from_the_loads_converges_faster():
    # at x = 0.4 (no load) the tail alternates in sign: the error falls like n^-4 on average
    # (the local slopes oscillate; the least-squares slope is what we test)
    errors = _relative_errors(NS, 0.4)
    p = -np.polyfit(np.log(NS), np.log(errors), 1)[0]
    assert p > 3.5, p
