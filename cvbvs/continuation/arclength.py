"""Pseudo-arclength continuation of fixed points of a family of period-k maps.

Generic: a *family* gives, for a parameter value p, a period map with the interface of
:class:`cvbvs.solve.shooting.PeriodMap` (``pmap(z, periods, jacobian=, dense_per_period=)``
returning ``.state``, ``.jacobian``, ``.dense``, ``.status``) and an amplitude measure of a
dense record.  The CVBVS family is in :mod:`.orbits`; the tests drive the same code with
scipy-integrated oscillators.

The curve G(z, p) = P^k(z; p) - z = 0 is traced in scaled variables x = (z / s_z, lam) with
lam = (p - start) / (stop - start) (so lam runs from 0 to 1 whichever way the parameter goes)
and s_z a state scale:

* predictor: x_a + ds t_a along the unit tangent t_a, the null vector of [G_z, G_lam]
  oriented as the previous one;
* corrector: Newton's method on (G(x) = 0, t_a . (x - x_pred) = 0) with G_z = M - I, M the
  monodromy of the period-k map from the variational equations (PeriodMap(jacobian=True)),
  and G_p by a central difference, (P^k(z; p + dp) - P^k(z; p - dp)) / 2 dp (one-sided at an
  end of the parameter's domain), dp = fd_step x
  max(|p|, |stop - start|), each side a map of the family rebuilt at p +- dp (for omega the
  period changes with p).  An error in G_p changes only the rate of Newton's convergence and
  the tangent's length, never the converged orbit (G = 0 is met to newton_tol) nor a fold,
  where the tangent's parameter component vanishes because G_z is singular whatever G_p is;
* step control: a step whose corrector fails, leaves the map's bound, or turns the tangent by
  more than max_turn_deg is halved and retried (stop "ds_min" below ds_min); the next step
  grows by GROW when Newton took fewer than grow_below iterations and shrinks by SHRINK above
  shrink_above;
* bounds: a corrected point beyond lam = 0 or 1 is replaced by the orbit at the bound itself
  (Newton at fixed p from the interpolated state), the last point of the branch.

Floquet multipliers come at every point for free: the last Newton evaluation is at the
converged orbit.  Bifurcation points are detected by the sign changes of the test functions of
:mod:`.bifurcations` between consecutive points and located by the Illinois (bracketed secant)
method on the arclength from the earlier point, each trial a corrector onto the branch.

Why our own and not a library.  pycont-lite 0.6.0 (the well-kept candidate the issue names:
matrix-free pseudo-arclength continuation with fold, branch-point and Hopf detection) was
installed outside the project's environment and run on the hardening Duffing curve of
tests/test_continuation.py (delta = 0.1, beta = 0.2, gamma = 0.3, omega 0.5 -> 2.5, the same
DOP853 period map, G(u, p) = P(u; p) - u, tolerance 1e-10, ds 0.01 .. 0.05):

==========================  =====================  =================================
                            pycont-lite 0.6.0       this module
==========================  =====================  =================================
wall time                   48.2 s                  8.4 s (same map, same machine)
period integrations         20 861 (FD Jacobian-    2 197 (732 with the monodromy,
                            vector products)        1 465 for dG/dp)
folds (brute force: 1.33 .. 1.34 and 1.19 .. 1.20)
                            1.33228, 1.19534        1.332621, 1.193955
worst residual |P(u) - u|   7.7e-3 (its Newton-     <= 1e-11 x state scale at every
on the branch               Krylov stops at its     point
                            rdiff 6.6e-6 floor)
stability                   one eigenvalue per      every point, from the multipliers
                            segment, Re < 0 (a
                            flow's criterion: wrong
                            for a map at mu < -1)
period doubling,            not detected (only      located and typed; branch switching
Neimark-Sacker              folds, branch points,   onto period 2k
                            Hopf of a flow)
Jacobian                    finite differences      the kernel's exact monodromy
                            only, cannot be given
==========================  =====================  =================================

So the layer is ours, numpy only (no new dependency).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from typing import Any, Callable, Protocol

import numpy as np

from . import bifurcations as bif
from .branch import BifurcationPoint, Branch, ContinuationSettings

GROW = 1.5  #: step growth after an easy corrector
SHRINK = 0.5  #: step reduction after a hard one, or a failed step
LOCATION_MAX_TRIALS = 60  #: correctors spent locating one bifurcation point at most
#: a corrector's iterates may stray this many step lengths from the predicted point
STRAY = 2.0
#: a located +1 crossing of a period-k branch whose orbit repeats after k/2 periods to this
#: fraction of the state scale is the period doubling of the period-k/2 orbit.  Generous:
#: the corrector converges slowly there (another branch crosses), and the point is located
#: less tightly than location_tol -- on the double-well Duffing cascade's period-2 branch
#: (tests/test_continuation.py) its two points lie 1.6e-3 of the scale apart
HALF_PERIOD = 1e-2
#: ... and this many switch offsets off a bifurcation point: off the pitchfork of the
#: diagnostic kbN continuation near 1.0088e11 the converged first point lies 3.5 offsets
#: from the predicted one (its parameter moves), which STRAY refused
SWITCH_STRAY = 10.0

class PeriodMapLike(Protocol):
    dim: int
    period: float

    def __call__(self, z, periods=1, *, jacobian=False, dense_per_period=0) -> Any: ...


class MapFamily(Protocol):
    """Period maps along one parameter and the amplitude of an orbit."""

    dim: int
    amplitude_names: tuple[str, ...]

    def period_map(self, p: float) -> PeriodMapLike: ...

    def amplitude(self, dense: np.ndarray) -> np.ndarray: ...


@dataclass
class Point:
    """A converged point of the branch, with everything measured there."""

    z: np.ndarray
    p: float
    x: np.ndarray  #: scaled (z / s_z, lam)
    monodromy: np.ndarray
    g_lam: np.ndarray  #: dG/dlam, scaled
    mu: np.ndarray
    dense: np.ndarray | None
    iterations: int
    residual: float
    tangent: np.ndarray | None = None

    @property
    def lam(self) -> float:
        return float(self.x[-1])


class ContinuationError(RuntimeError):
    """No branch could be started (no orbit converged at the start, or off a bifurcation)."""


class Failure(Exception):
    """A corrector that did not converge; ``reason`` is "newton" or "unbounded"."""

    def __init__(self, reason: str):
        super().__init__(reason)
        self.reason = reason


@dataclass
class Counters:
    jacobian_maps: int = 0  #: map evaluations with the monodromy
    plain_maps: int = 0  #: without (the difference quotients of dG/dp)
    periods: int = 0  #: forcing periods integrated, all evaluations
    seconds: float = 0.0

    def as_dict(self) -> dict:
        return dict(self.__dict__)


class Tracer:
    """Traces one branch of fixed points of P^k of ``family`` from ``start`` to ``stop``."""

    def __init__(self, family: MapFamily, periods: int, start: float, stop: float,
                 settings: ContinuationSettings, state_scale: float | None = None):
        if stop == start:
            raise ValueError("continuation: start and stop must differ")
        self.family, self.k, self.settings = family, int(periods), settings
        self.start, self.range = float(start), float(stop) - float(start)
        self.dp = settings.fd_step * max(abs(start), abs(stop), abs(self.range))
        self.scale = state_scale or settings.state_scale
        self.count = Counters()
        self.dim = family.dim

    # --- scaled coordinates ---------------------------------------------------------------
    def p_of(self, lam: float) -> float:
        return self.start + lam * self.range

    def lam_of(self, p: float) -> float:
        return (p - self.start) / self.range

    def x_of(self, z: np.ndarray, p: float) -> np.ndarray:
        return np.append(z / self.scale, self.lam_of(p))

    # --- evaluations ------------------------------------------------------------------------
    def _map(self, z, p, jacobian, dense):
        try:
            pmap = self.family.period_map(p)
        except ValueError:  # a corrector strayed out of the parameter's range (omega < 0)
            raise Failure("newton") from None
        value = pmap(z, self.k, jacobian=jacobian,
                     dense_per_period=self.settings.dense_per_period if dense else 0)
        if jacobian:
            self.count.jacobian_maps += 1
        else:
            self.count.plain_maps += 1
        self.count.periods += self.k
        if value.status != "ok" or not np.all(np.isfinite(value.state)):
            raise Failure("unbounded")
        return value

    def set_scale(self, z: np.ndarray, p: float) -> None:
        """The state scale: the largest peak-to-peak range of a coordinate over the orbit
        started at z (unless settings.state_scale gives it)."""
        if self.scale:
            return
        dense = self._map(z, p, False, True).dense
        rng = float(np.max(np.ptp(dense, axis=0)))
        self.scale = rng if rng > 0 else max(float(np.max(np.abs(z))), 1.0)

    def evaluate(self, x: np.ndarray):
        """(scaled residual vector, monodromy, dense record, z, p) at x."""
        z, p = x[:-1] * self.scale, self.p_of(x[-1])
        value = self._map(z, p, True, True)
        return (value.state - z) / self.scale, value.jacobian, value.dense, z, p

    def _exists(self, p: float) -> bool:
        try:
            self.family.period_map(p)
        except ValueError:
            return False
        return True

    def g_lam(self, z: np.ndarray, p: float) -> np.ndarray:
        """dG/dlam (scaled) by the central difference of the module docstring; at an end of
        the parameter's domain (dx = -0.5 puts the vehicle on the support: beyond it there is
        no system) by the one-sided difference into the domain."""
        up, down = p + self.dp, p - self.dp
        if not self._exists(down):
            down = p
        elif not self._exists(up):
            up = p
        g = self._map(z, up, False, False).state - self._map(z, down, False, False).state
        return g / (up - down) * self.range / self.scale

    def correct(self, x_pred: np.ndarray, normal: np.ndarray, *,
                fixed_parameter: bool = False, radius: float = np.inf) -> Point:
        """Newton's method on G = 0 and normal . (x - x_pred) = 0.

        dG/dlam is evaluated afresh at every iterate (a chord that kept the previous point's
        column needed more iterations to reach newton_tol than the two maps it saved: on the
        Duffing test curve 9 758 periods for 1 889 points against 2 197 for 224); with
        ``fixed_parameter`` (normal = e_lam: lam never moves) only at the converged point.
        An iterate farther than ``radius`` from x_pred has left for another branch (or no
        branch): the corrector fails, so that the step is halved.
        """
        s = self.settings
        x = x_pred.copy()
        first = None
        eye = np.eye(self.dim)
        for it in range(s.max_newton + 1):
            g, M, dense, z, p = self.evaluate(x)
            res = float(np.max(np.abs(g)))
            if not math.isfinite(res):
                raise Failure("newton")
            if res <= s.newton_tol:
                return Point(z=z, p=p, x=x, monodromy=M, g_lam=self.g_lam(z, p),
                             mu=bif.floquet_multipliers(M), dense=dense, iterations=it,
                             residual=res * self.scale)
            first = res if first is None else first
            if it == s.max_newton or res > 1e3 * first:
                break
            A = np.zeros((self.dim + 1, self.dim + 1))
            A[:-1, :-1] = M - eye
            A[:-1, -1] = 0.0 if fixed_parameter else self.g_lam(z, p)
            A[-1] = normal
            rhs = -np.append(g, normal @ (x - x_pred))
            try:
                x = x + np.linalg.solve(A, rhs)
            except np.linalg.LinAlgError:
                break
            if np.linalg.norm(x - x_pred) > radius:
                break
        raise Failure("newton")

    def tangent(self, point: Point, previous: np.ndarray) -> np.ndarray:
        """The unit null vector of [G_z, G_lam] at ``point``, oriented along ``previous``."""
        A = np.zeros((self.dim + 1, self.dim + 1))
        A[:-1, :-1] = point.monodromy - np.eye(self.dim)
        A[:-1, -1] = point.g_lam
        A[-1] = previous
        rhs = np.zeros(self.dim + 1)
        rhs[-1] = 1.0
        t = np.linalg.solve(A, rhs)
        t /= np.linalg.norm(t)
        return t if t @ previous >= 0 else -t

    def at_parameter(self, z_guess: np.ndarray, lam: float, orientation: np.ndarray) -> Point:
        """The orbit at a fixed parameter (Newton at lam fixed), with its tangent."""
        e_lam = np.zeros(self.dim + 1)
        e_lam[-1] = 1.0
        x = np.append(z_guess / self.scale, lam)
        point = self.correct(x, e_lam, fixed_parameter=True)
        point.tangent = self.tangent(point, orientation)
        return point

    # --- the branch ---------------------------------------------------------------------------
    def first_point(self, z0: np.ndarray) -> Point:
        """The orbit at the start, its tangent pointing towards the stop."""
        self.set_scale(z0, self.start)
        e_lam = np.zeros(self.dim + 1)
        e_lam[-1] = 1.0
        return self.at_parameter(z0, 0.0, e_lam)

    def step(self, a: Point, ds: float) -> Point:
        x_pred = a.x + ds * a.tangent
        b = self.correct(x_pred, a.tangent, radius=STRAY * ds)
        b.tangent = self.tangent(b, a.tangent)
        return b

    def trace(self, first: Point, *, start_arclength: float = 0.0):
        """Points, located bifurcation points, and the stop reason."""
        s = self.settings
        t0 = time.perf_counter()
        points, located = [first], []
        arclength = [start_arclength]
        ds = s.ds
        unstable = 0  # consecutive unstable points (settings.max_unstable)
        cos_turn = math.cos(math.radians(s.max_turn_deg))
        reason = "max_points"
        while len(points) < s.max_points:
            a = points[-1]
            b, failure = None, "ds_min"
            while b is None:
                try:
                    b = self.step(a, ds)
                    turn = float(b.tangent @ a.tangent)
                    # a turn too sharp is retried shorter; at ds_min it is taken, unless
                    # the tangent reversed (the corrector fell back onto the branch
                    # behind, which would retrace it)
                    if turn < cos_turn and (ds > s.ds_min or turn <= 0.0):
                        b = None
                except Failure as err:
                    failure = "unbounded" if err.reason == "unbounded" else "ds_min"
                if b is None:
                    if ds <= s.ds_min:
                        break
                    ds = max(ds * SHRINK, s.ds_min)
            if b is None:
                reason = failure
                break
            at_bound = b.lam > 1.0 or b.lam < 0.0
            if at_bound:
                lam = 1.0 if b.lam > 1.0 else 0.0
                f = (lam - a.lam) / (b.lam - a.lam)
                try:
                    b = self.at_parameter(a.z + f * (b.z - a.z), lam, a.tangent)
                except Failure:
                    reason = "bound"
                    break
            located += [self.located_point(kind, a, b, len(points) - 1, arclength[-1])
                        for kind in self.crossings(a, b)]
            arclength.append(arclength[-1] + float(np.linalg.norm(b.x - a.x)))
            points.append(b)
            if at_bound:
                reason = "bound"
                break
            unstable = unstable + 1 if not bif.stable(b.mu) else 0
            if s.max_unstable and unstable >= s.max_unstable:
                reason = "unstable"
                break
            if b.iterations < s.grow_below:
                ds = min(ds * GROW, s.ds_max)
            elif b.iterations > s.shrink_above:
                ds = max(ds * SHRINK, s.ds_min)
        located = [p for p in located if p is not None]
        located.sort(key=lambda p: p.arclength)
        self.count.seconds += time.perf_counter() - t0
        return points, np.array(arclength), located, reason

    # --- bifurcations ---------------------------------------------------------------------
    def test_value(self, kind: str, point: Point) -> float:
        if kind == "fold":
            return float(point.tangent[-1])
        if kind == "branch-point":
            return bif.det_minus_one(point.mu)
        if kind == "period-doubling":
            return bif.det_plus_one(point.mu)
        return bif.bialternate(point.mu)

    def crossings(self, a: Point, b: Point) -> list[str]:
        """Kinds whose test function changes sign between a and b."""
        def changes(kind):
            return self.test_value(kind, a) * self.test_value(kind, b) < 0

        kinds = []
        if changes("fold"):
            kinds.append("fold")
        elif changes("branch-point"):
            kinds.append("branch-point")
        if changes("period-doubling"):
            kinds.append("period-doubling")
        if changes("neimark-sacker"):
            kinds.append("neimark-sacker")
        return kinds

    def point_at(self, a: Point, sigma: float) -> Point:
        """The branch point whose projection on a's tangent is sigma from a."""
        x_pred = a.x + sigma * a.tangent
        p = self.correct(x_pred, a.tangent, radius=STRAY * max(sigma, self.settings.ds_min))
        p.tangent = self.tangent(p, a.tangent)
        return p

    def locate(self, kind: str, a: Point, b: Point) -> tuple[Point, float]:
        """The root of ``kind``'s test function between a and b (Illinois on sigma)."""
        lo, hi = 0.0, float(a.tangent @ (b.x - a.x))
        f_lo, f_hi = self.test_value(kind, a), self.test_value(kind, b)
        p_lo, p_hi = a, b
        side = 0
        for _ in range(LOCATION_MAX_TRIALS):
            if hi - lo <= self.settings.location_tol:
                break
            sigma = hi - f_hi * (hi - lo) / (f_hi - f_lo)
            if not lo < sigma < hi:
                sigma = 0.5 * (lo + hi)
            try:
                p = self.point_at(a, sigma)
            except Failure:
                break
            f = self.test_value(kind, p)
            if f == 0.0:
                return p, sigma
            if (f > 0) == (f_hi > 0):
                hi, f_hi, p_hi = sigma, f, p
                if side == 1:
                    f_lo *= 0.5
                side = 1
            else:
                lo, f_lo, p_lo = sigma, f, p
                if side == -1:
                    f_hi *= 0.5
                side = -1
        best, sigma = (p_lo, lo) if abs(self.test_value(kind, p_lo)) <= abs(
            self.test_value(kind, p_hi)) else (p_hi, hi)
        return best, sigma

    def located_point(self, kind, a, b, index, arclength_a) -> BifurcationPoint | None:
        point, sigma = self.locate(kind, a, b)
        mu = point.mu
        if kind == "fold" and bif.is_branch_point(point.monodromy, point.g_lam):
            kind = "branch-point"  # a pitchfork passed along its asymmetric branch
        if kind == "neimark-sacker" and not bif.is_complex_crossing(mu):
            return None  # a neutral saddle: a real pair with product 1, no bifurcation
        c = bif.critical(kind, mu)
        values, vectors = np.linalg.eig(point.monodromy)
        j = int(np.argmin(np.abs(values - mu[c])))
        vector = vectors[:, j]
        if kind != "neimark-sacker":
            vector = np.real(vector * np.exp(-1j * np.angle(vector[np.argmax(np.abs(vector))])))
        test_value, periods = self.test_value(kind, point), self.k
        if kind in ("fold", "branch-point") and self._half_period(point):
            # a +1 of the period-k map where the orbit repeats after k/2 periods: the
            # period-k orbit born there at the period doubling of the period-k/2 one, met
            # along the period-k branch (as when a branch seeded at period 2k is traced back)
            kind, periods = "period-doubling", self.k // 2
        return BifurcationPoint(
            kind=kind, parameter=point.p, state=point.z.copy(), multipliers=mu,
            amplitude=self.family.amplitude(point.dense), index=index,
            test_value=test_value, critical=complex(mu[c]),
            eigenvector=vector, arclength=arclength_a + float(np.linalg.norm(point.x - a.x)),
            periods=periods)

    def _half_period(self, point: Point) -> bool:
        """Whether the period-k orbit at ``point`` (k even) is a period-k/2 orbit, to
        HALF_PERIOD of the state scale."""
        if self.k % 2:
            return False
        try:
            half = self.family.period_map(point.p)(point.z, self.k // 2).state
        except ValueError:
            return False
        return bool(np.max(np.abs(half - point.z)) <= HALF_PERIOD * self.scale)

    # --- output -------------------------------------------------------------------------------
    def branch(self, name: str, points: list[Point], arclength: np.ndarray,
               located: list[BifurcationPoint], reason: str) -> Branch:
        mu = np.array([p.mu for p in points])
        return Branch(
            parameter=name, values=np.array([p.p for p in points]),
            states=np.array([p.z for p in points]), periods=self.k, multipliers=mu,
            stable=np.all(np.abs(mu) < 1.0, axis=1),
            amplitude=np.array([self.family.amplitude(p.dense) for p in points]),
            amplitude_names=tuple(self.family.amplitude_names), arclength=arclength,
            points=located, stop_reason=reason,
            newton_iterations=np.array([p.iterations for p in points]),
            residual=np.array([p.residual for p in points]), settings=self.settings,
            stats={**self.count.as_dict(), "state_scale": self.scale, "fd_dp": self.dp,
                   "start": self.start, "stop": self.start + self.range})


def trace_branch(family: MapFamily, name: str, z0: np.ndarray, start: float, stop: float, *,
                 periods: int, settings: ContinuationSettings) -> Branch:
    """The branch of period-``periods`` fixed points through the one near z0 at start."""
    tracer = Tracer(family, periods, start, stop, settings)
    try:
        first = tracer.first_point(np.asarray(z0, dtype=float))
    except Failure as err:
        raise ContinuationError(f"continuation: no period-{periods} orbit converged at "
                                f"{name} = {start} from the start given ({err.reason})") \
            from None
    return tracer.branch(name, *tracer.trace(first))


def switch_at_doubling(family: MapFamily, name: str, point: BifurcationPoint,
                       branch: Branch, *, settings: ContinuationSettings) -> Branch:
    """The period-2k branch born at the period doubling ``point`` of the period-k ``branch``.

    In the 2k-map the period-k orbit is a fixed point with the multiplier mu^2 = +1: the new
    branch crosses it there with a tangent (v, 0), v the critical eigenvector (a pitchfork).
    The first point is the corrector onto the plane v . (x - x*) = switch_offset, started at
    x* + switch_offset v; its tangent is oriented away from the old branch.
    """
    if point.kind != "period-doubling":
        raise ValueError(f"switch_branch: a {point.kind} point is not a period doubling")
    tracer = _tracer_like(family, branch, 2 * branch.periods, settings)
    v = np.append(np.real(point.eigenvector) / tracer.scale, 0.0)
    return _switch(tracer, name, point, branch, v, "period doubling")


def switch_at_branch_point(family: MapFamily, name: str, point: BifurcationPoint,
                           branch: Branch, *, settings: ContinuationSettings) -> Branch:
    """The other period-k branch through the branch point ``point`` of ``branch``.

    There the null space of [G_z, G_lam] is two-dimensional: it holds the tangent of
    ``branch`` and that of the crossing branch.  The new branch starts along the null vector
    orthogonal to the old tangent (estimated by the chord of the two branch points around
    ``point``), as at a period doubling.
    """
    if point.kind != "branch-point":
        raise ValueError(f"switch_branch: a {point.kind} point is not a branch point")
    tracer = _tracer_like(family, branch, branch.periods, settings)
    x_star = tracer.x_of(point.state, point.parameter)
    try:
        _, M, _, z, p = tracer.evaluate(x_star)
        J = np.c_[M - np.eye(tracer.dim), tracer.g_lam(z, p)]
    except Failure as err:
        raise ContinuationError(f"switch_branch: the branch point at {name} = "
                                f"{point.parameter} could not be evaluated ({err.reason})") \
            from None
    null = np.linalg.svd(J)[2][-2:]  # the two smallest right singular vectors
    i = min(point.index + 1, len(branch) - 1)
    chord = tracer.x_of(branch.states[i], branch.values[i]) - tracer.x_of(
        branch.states[point.index], branch.values[point.index])
    t = null.T @ (null @ chord)  # the old tangent, within the null space
    v = null[0] - (null[0] @ t) / (t @ t) * t if t @ t > 0 else null[0]
    if np.linalg.norm(v) < 1e-3:  # null[0] was the old tangent itself
        v = null[1] - (null[1] @ t) / (t @ t) * t
    return _switch(tracer, name, point, branch, v, "branch point")


def _distance(tracer: Tracer, x: np.ndarray, branch: Branch) -> float:
    """Scaled distance of x from the polygon through the points of ``branch``."""
    X = np.array([tracer.x_of(z, p) for z, p in zip(branch.states, branch.values)])
    a, d = X[:-1], np.diff(X, axis=0)
    f = np.clip(np.einsum("ij,ij->i", x - a, d) / np.maximum(np.einsum("ij,ij->i", d, d),
                                                            1e-300), 0.0, 1.0)
    return float(np.min(np.linalg.norm(x - a - f[:, None] * d, axis=1)))


def _tracer_like(family, branch: Branch, periods: int, settings) -> Tracer:
    """A tracer over the parameter range and state scale of ``branch``."""
    start, stop = float(branch.stats["start"]), float(branch.stats["stop"])
    return Tracer(family, periods, start, stop, settings,
                  state_scale=branch.stats.get("state_scale"))


def _switch(tracer: Tracer, name: str, point: BifurcationPoint, branch: Branch,
            v: np.ndarray, what: str) -> Branch:
    """The branch of ``tracer``'s period started switch_offset off ``point`` of ``branch``
    along v (refused when the corrector falls back onto ``branch``)."""
    settings = tracer.settings
    v = v / np.linalg.norm(v)
    x_star = tracer.x_of(point.state, point.parameter)
    try:
        first = tracer.correct(x_star + settings.switch_offset * v, v,
                               radius=SWITCH_STRAY * settings.switch_offset)
    except Failure as err:
        raise ContinuationError(f"switch_branch: no period-{tracer.k} orbit off the {what} "
                                f"at {name} = {point.parameter} ({err.reason})") from None
    if _distance(tracer, first.x, branch) < 0.5 * settings.switch_offset:
        raise ContinuationError(f"switch_branch: the corrector off the {what} at {name} = "
                                f"{point.parameter} fell back onto the branch it left")
    first.tangent = tracer.tangent(first, v)
    out = tracer.branch(name, *tracer.trace(first))
    out.origin = point
    return out
