"""Periodic orbits of the stroboscopic map by shooting, and their Floquet multipliers.

:class:`PeriodMap` is the discrete map z -> P^k(z) of the kernel itself: ``k`` forcing periods
of ETDRK4 (or RK4) steps at the run's step, from the forcing phase of the Poincare samples.
With ``jacobian=True`` it also returns the map's exact derivative, the monodromy matrix of the
discrete map: the kernel advances the 2m columns of the identity with the state, in the same
pass, by the differentiated stages (:func:`cvbvs.solve.kernels.integrate_variational`), never
renormalised.  It converges to the continuous monodromy matrix at the method's order.

:func:`shoot` finds a fixed point of P^k (a period-k orbit) by Newton's method on
F(z) = P^k(z) - z, (M - I) dz = -F with M the monodromy at z, guarded: a step whose residual
does not fall (or whose trajectory is unbounded) is halved, up to :data:`MAX_HALVINGS` times.
Residual and step are measured per coordinate against :func:`cvbvs.solve.settle.tolerance`
(the one home of the settled runs' thresholds): ``tol`` times the coordinate's range over the
orbit's dense samples, plus the rounding noise floor.  The orbit has converged when both the
residual and the Newton correction at the returned state are within that tolerance, so the
returned state lies within about one tolerance of the orbit (the correction is the distance
to first order).  Failure is reported (``converged=False`` and ``message``), never raised.

The Floquet multipliers are the eigenvalues of the monodromy matrix at the orbit: the orbit
is stable when all lie inside the unit circle, and the largest Lyapunov exponent of a stable
period-k orbit is exactly log |mu_1| / k per forcing period.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..model.profile import ProfileError
from .integrate import (STATUS_OK, Record, Stepper, Tangent, advance, advance_variational,
                        kernel_arguments)
from .settle import tolerance
from .stability import steps_problem

#: dense samples per period over which each coordinate's range (the tolerance's scale) is taken
RANGE_SAMPLES_PER_PERIOD = 16
MAX_HALVINGS = 10  #: step halvings of a guarded Newton step before the search gives up


@dataclass
class MapValue:
    """The value of :class:`PeriodMap` at one state."""

    state: np.ndarray  #: (dim,) P^k(z) (where the run stopped if unbounded)
    jacobian: np.ndarray | None  #: (dim, dim) d P^k(z) / d z of the discrete map
    dense: np.ndarray | None  #: (periods * dense_per_period, dim), from z itself on
    status: str  #: "ok" or "unbounded"


class PeriodMap:
    """z -> z after ``periods`` forcing periods of the kernel's discrete map, optionally with
    its Jacobian (monodromy).

    The steps are counted from ``start_period * steps_per_period`` (default 0), at the time
    tau0 + s h of a run, so that a map evaluated from a run's period p repeats the run's own
    steps bit for bit.
    """

    def __init__(self, system, *, steps_per_period: int = 512, method: str = "etdrk4",
                 poincare_phase: float = 0.0, bound: float = 1.0,
                 stepper: Stepper | None = None):
        """``stepper``: the run's own, already checked (:func:`cvbvs.solve.simulate.run`);
        else it is built here and a linearly unstable step is refused."""
        if stepper is None:
            problem = steps_problem(system, method, steps_per_period)
            if problem:
                raise ProfileError(f"settings.steps_per_period: {problem}")
            stepper = Stepper.build(system, system.period / steps_per_period, method)
        self.system = system
        self.steps_per_period = int(steps_per_period)
        self.method = method
        self.bound = float(bound)
        self.period = float(system.period)
        self.dim = 2 * system.m
        self.tau0 = poincare_phase * self.period
        self.stepper = stepper
        self.arrays = kernel_arguments(system)
        self.periods_integrated = 0  #: cost so far: periods of state integration
        self.tangent_periods = 0  #: ... and of tangent columns (dim per Jacobian period)

    @classmethod
    def for_run(cls, system, settings, stepper: Stepper | None = None) -> "PeriodMap":
        """The map of a run with these :class:`~cvbvs.solve.simulate.RunSettings`."""
        return cls(system, steps_per_period=settings.steps_per_period, method=settings.method,
                   poincare_phase=settings.poincare_phase, bound=settings.bound,
                   stepper=stepper)

    def __call__(self, z, periods: int = 1, *, jacobian: bool = False,
                 dense_per_period: int = 0, start_period: int = 0) -> MapValue:
        spp = self.steps_per_period
        if periods < 1:
            raise ValueError(f"periods must be >= 1, got {periods}")
        if dense_per_period and spp % dense_per_period:
            raise ValueError(f"dense_per_period={dense_per_period} must divide "
                             f"steps_per_period={spp}")
        state = np.array(z, dtype=float)
        if state.shape != (self.dim,):
            raise ValueError(f"state of shape {state.shape}, expected ({self.dim},)")
        step0 = start_period * spp
        step1 = step0 + periods * spp
        dense = np.full((periods * dense_per_period, self.dim), np.nan)
        stride = spp // dense_per_period if dense_per_period else 1
        record = Record(0, spp, np.zeros((0, self.dim)), step0, stride, dense)
        info = np.zeros(2, dtype=np.int64)
        if jacobian:
            columns = np.eye(self.dim)  # row j: the tangent started from e_j
            advance_variational(state, step0, step1, self.stepper, self.tau0,
                                self.system.omega_tau, self.arrays, record, columns,
                                self.bound, info)
            self.tangent_periods += periods * self.dim
        else:
            advance(state, step0, step1, self.stepper, self.tau0, self.system.omega_tau,
                    self.arrays, record, Tangent.none(), self.bound, info)
        self.periods_integrated += periods
        ok = info[0] == STATUS_OK
        return MapValue(state=state, jacobian=columns.T.copy() if jacobian and ok else None,
                        dense=dense if dense_per_period else None,
                        status="ok" if ok else "unbounded")


def floquet_multipliers(monodromy: np.ndarray) -> np.ndarray:
    """The eigenvalues of ``monodromy`` (complex), sorted by modulus, largest first."""
    mu = np.linalg.eigvals(np.asarray(monodromy, dtype=float)).astype(complex)
    return mu[np.argsort(-np.abs(mu), kind="stable")]


@dataclass
class Orbit:
    """A period-``periods`` orbit of the stroboscopic map found by :func:`shoot`."""

    #: (dim,) a point of the orbit, at the map's forcing phase: the last evaluated state plus
    #: its Newton correction (so ``residual`` and ``monodromy``, measured before that last
    #: correction, are upper bounds of within one tolerance)
    state: np.ndarray
    periods: int  #: k: the orbit closes after k forcing periods
    multipliers: np.ndarray  #: complex Floquet multipliers, by modulus, descending
    residual: float  #: max |P^k(z) - z| / tolerance at ``state`` (<= 1: converged)
    iterations: int  #: Newton steps taken
    converged: bool
    correction: float = np.inf  #: max |Newton correction| / tolerance at ``state``
    residuals: list[float] = field(default_factory=list)  #: the residual after each step
    monodromy: np.ndarray | None = None  #: d P^k / d z at ``state``
    scale: np.ndarray | None = None  #: the per-coordinate tolerance the residual is against
    message: str = ""  #: why the search stopped

    @property
    def stable(self) -> bool:
        """All multipliers inside the unit circle."""
        return bool(self.multipliers.size) and bool(np.all(np.abs(self.multipliers) < 1))

    @property
    def lyapunov_per_period(self) -> float:
        """The largest Lyapunov exponent of the orbit per forcing period, log |mu_1| / k."""
        if not self.multipliers.size:
            return float("nan")
        return float(np.log(np.abs(self.multipliers[0])) / self.periods)


def _evaluate(period_map, z, periods, start_period):
    return period_map(z, periods, jacobian=True, dense_per_period=RANGE_SAMPLES_PER_PERIOD,
                      start_period=start_period)


def shoot(period_map: PeriodMap, z0, periods: int = 1, *, tol: float = 1e-10,
          max_iter: int = 20, start_period: int = 0) -> Orbit:
    """Newton's method on z - P^k(z), k = ``periods``, from ``z0``.

    ``tol``: relative to each coordinate's range over the orbit (see the module docstring).
    """
    k = int(periods)
    dim = period_map.dim
    z = np.array(z0, dtype=float)
    nothing = np.zeros(0, dtype=complex)

    def failed(message, iterations, residuals, r=np.inf):
        return Orbit(z, k, nothing, float(r), iterations, False, residuals=residuals,
                     message=message)

    value = _evaluate(period_map, z, k, start_period)
    if value.status != "ok":
        return failed("unbounded at the start", 0, [])
    scale = tolerance(value.dense, tol)
    F = value.state - z
    r = float(np.max(np.abs(F) / scale))
    residuals = [r]
    for iteration in range(max_iter + 1):
        try:
            dz = np.linalg.solve(value.jacobian - np.eye(dim), -F)
        except np.linalg.LinAlgError:
            return failed("singular M - I (a multiplier at 1)", iteration, residuals, r)
        correction = float(np.max(np.abs(dz) / scale))
        if not np.isfinite(correction):
            return failed("non-finite Newton correction", iteration, residuals, r)
        if r <= 1 and correction <= 1:  # the correction is free: take it
            return Orbit(z + dz, k, floquet_multipliers(value.jacobian), r, iteration, True,
                         correction=correction, residuals=residuals,
                         monodromy=value.jacobian, scale=scale, message="converged")
        if iteration == max_iter:
            break
        step = 1.0
        for _ in range(MAX_HALVINGS + 1):  # guarded step: the residual must fall
            trial = z + step * dz
            trial_value = _evaluate(period_map, trial, k, start_period)
            if trial_value.status == "ok":
                trial_F = trial_value.state - trial
                trial_r = float(np.max(np.abs(trial_F) / scale))
                if trial_r < r or trial_r <= 1:
                    break
            step *= 0.5
        else:
            return failed("no step reduces the residual", iteration, residuals, r)
        z, value, F = trial, trial_value, trial_F
        scale = tolerance(value.dense, tol)
        r = float(np.max(np.abs(F) / scale))
        residuals.append(r)
    return failed(f"not converged in {max_iter} steps", max_iter, residuals, r)
