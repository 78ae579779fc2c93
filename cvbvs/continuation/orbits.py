"""The CVBVS entry points: branches of periodic orbits of a profile, in any overridable
parameter (omega included, where the forcing period itself changes).

The family behind them (:class:`OrbitFamily`) rebuilds the system at each parameter value --
coefficients, assembly, the integrator's matrices -- and evaluates the kernel's own discrete
stroboscopic map (:class:`cvbvs.solve.shooting.PeriodMap`), so an orbit found here is an
orbit of the same map the brute-force runs iterate.
"""

from __future__ import annotations

from collections import OrderedDict
from typing import Any

import numpy as np

from ..model.dimensionless import OVERRIDABLE, coefficients
from ..model.profile import ProfileError, load_profile
from ..model.system import assemble, static_equilibrium
from ..solve.integrate import Stepper
from ..solve.shooting import PeriodMap, shoot
from ..solve.stability import steps_problem
from . import amplitude as amp
from .arclength import ContinuationError, switch_at_branch_point, switch_at_doubling, trace_branch
from .seeds import trace_seeds
from .branch import BifurcationPoint, Branch, ContinuationSettings

DEFAULT_SETTINGS = ContinuationSettings()
#: parameters that cannot be continued (integers)
DISCRETE = ("n_modes",)
#: period maps kept per family: the point and its two difference-quotient neighbours, and a
#: few more for the bisection of a bifurcation point
CACHED_MAPS = 8


class OrbitFamily:
    """The period maps of ``profile`` along ``parameter``, the other overrides fixed."""

    def __init__(self, profile, overrides: dict[str, Any], parameter: str,
                 settings: ContinuationSettings):
        if parameter not in OVERRIDABLE or parameter in DISCRETE:
            allowed = [p for p in OVERRIDABLE if p not in DISCRETE]
            raise ProfileError(f"continuation.parameter: {parameter!r} cannot be continued "
                               f"(allowed: {allowed})")
        if parameter in overrides:
            raise ProfileError(f"continuation.parameter: {parameter!r} is also among the "
                               f"fixed overrides")
        self.profile = load_profile(profile)
        self.overrides = dict(overrides)
        self.parameter = parameter
        self.settings = settings
        n_modes = self.system_at(None).n_modes
        self.dim = 2 * (n_modes + 2)
        self.amplitude_names = tuple(settings.amplitude_of)
        self.W = amp.measure_matrix(self.amplitude_names, n_modes)
        self._maps: OrderedDict[float, PeriodMap] = OrderedDict()
        self._steppers: OrderedDict[tuple, Stepper] = OrderedDict()

    def system_at(self, p: float | None):
        values = dict(self.overrides)
        if p is not None:
            values[self.parameter] = float(p)
        return assemble(coefficients(self.profile, **values))

    def period_map(self, p: float) -> PeriodMap:
        p = float(p)
        if p not in self._maps:
            s = self.settings
            system = self.system_at(p)
            self._maps[p] = PeriodMap(system, steps_per_period=s.steps_per_period,
                                      method=s.method, poincare_phase=s.poincare_phase,
                                      bound=s.bound, stepper=self.stepper_for(system))
            while len(self._maps) > CACHED_MAPS:
                self._maps.popitem(last=False)
        self._maps.move_to_end(p)
        return self._maps[p]

    def stepper_for(self, system) -> Stepper:
        """The integrator's matrices for ``system``, checked for a stable step.

        Stepper.build reads only the linear part (M^-1, K, C) and the step h, so a stepper is
        kept under exactly those bytes: where the parameter leaves them alone (kbN, fp, f0:
        the cubic and the loads) the difference quotients' maps at p +- dp reuse the
        stepper of p, bit for bit the one they would build, and its check (set-up was 64 %
        of a kbN continuation's time, 2/3 of it these two)."""
        s = self.settings
        h = system.period / s.steps_per_period
        key = (h, system.Minv.tobytes(), system.K.tobytes(), system.C.tobytes())
        if key not in self._steppers:
            stepper = Stepper.build(system, h, s.method)
            problem = steps_problem(system, s.method, s.steps_per_period, stepper)
            if problem:
                raise ProfileError(f"continuation.steps_per_period: {problem}")
            self._steppers[key] = stepper
            while len(self._steppers) > CACHED_MAPS:
                self._steppers.popitem(last=False)
        self._steppers.move_to_end(key)
        return self._steppers[key]

    def amplitude(self, dense: np.ndarray) -> np.ndarray:
        return amp.half_range(dense, self.W)

    def starting_state(self, p: float, periods: int, z0: np.ndarray | None) -> np.ndarray:
        """z0, or the state after settings.transient_periods from the static equilibrium,
        polished by shooting (which the corrector would do too, less guardedly)."""
        pmap = self.period_map(p)
        if z0 is None:
            system = pmap.system
            z0 = np.zeros(self.dim)
            z0[:system.m] = static_equilibrium(system)
            if self.settings.transient_periods:
                value = pmap(z0, self.settings.transient_periods)
                if value.status != "ok":
                    raise ContinuationError(f"continuation: the motion from rest at "
                                            f"{self.parameter} = {p} is unbounded")
                z0 = value.state
        z0 = np.asarray(z0, dtype=float)
        if z0.shape != (self.dim,):
            raise ProfileError(f"continuation.z0: expected {self.dim} numbers, got {z0.shape}")
        orbit = shoot(pmap, z0, periods)
        return orbit.state if orbit.converged else z0


def continue_orbits(profile, overrides: dict[str, Any], parameter: str, start: float,
                    stop: float, *, periods: int = 1, z0: np.ndarray | None = None,
                    settings: ContinuationSettings = DEFAULT_SETTINGS) -> Branch:
    """The branch of period-``periods`` orbits through the orbit at ``parameter = start``
    (found from ``z0``, or from the static equilibrium after settings.transient_periods),
    traced by pseudo-arclength towards ``stop`` until a parameter bound, max_points, or a
    failure (``Branch.stop_reason``).  ``overrides`` fixes the other parameters."""
    family = OrbitFamily(profile, overrides, parameter, settings)
    for value in (start, stop):  # a bad value or clash is named here, not met as a failure
        family.system_at(value)
    z = family.starting_state(start, periods, z0)
    branch = trace_branch(family, parameter, z, start, stop, periods=periods,
                          settings=settings)
    branch.overrides = dict(overrides)
    return branch


def switch_branch(profile, overrides: dict[str, Any], parameter: str,
                  point: BifurcationPoint, branch: Branch, *,
                  settings: ContinuationSettings = DEFAULT_SETTINGS) -> Branch:
    """The period-2k branch born at the period doubling ``point`` of ``branch`` (a period-k
    branch), started off the point along the critical eigenvector; or, at a branch point, the
    other period-k branch through it.  Traced within the parameter bounds of ``branch``."""
    family = OrbitFamily(profile, overrides, parameter, settings)
    switch = switch_at_branch_point if point.kind == "branch-point" else switch_at_doubling
    out = switch(family, parameter, point, branch, settings=settings)
    out.overrides = dict(overrides)
    return out


def frequency_response(profile, overrides: dict[str, Any], omega_start: float,
                       omega_stop: float, *,
                       settings: ContinuationSettings = DEFAULT_SETTINGS) -> list[Branch]:
    """The period-1 branch in omega from ``omega_start`` to ``omega_stop``, then the
    period-2k branches switched onto at its period doublings (settings.switch_depth deep):
    the main branch first."""
    main = continue_orbits(profile, overrides, "omega", omega_start, omega_stop,
                           settings=settings)
    branches, todo = [main], [(main, 0)]
    while todo:
        branch, depth = todo.pop(0)
        if depth >= settings.switch_depth:
            continue
        for point in branch.points:
            if point.kind == "period-doubling" and point.periods == branch.periods:
                child = switch_branch(profile, overrides, "omega", point, branch,
                                      settings=settings)
                branches.append(child)
                todo.append((child, depth + 1))
    return branches


def seeded_orbits(profile, overrides: dict[str, Any], parameter: str, seeds: list, start: float,
                  stop: float, *, settings: ContinuationSettings = DEFAULT_SETTINGS,
                  progress=None):
    """The branches through brute-force seeds (:func:`cvbvs.continuation.seeds.trace_seeds`):
    ([(branch, origin)], failures)."""
    family = OrbitFamily(profile, overrides, parameter, settings)
    for value in (start, stop):
        family.system_at(value)
    pairs, failures = trace_seeds(family, parameter, seeds, start, stop, settings=settings,
                                  progress=progress)
    for b, _ in pairs:
        b.overrides = dict(overrides)
    return pairs, failures
