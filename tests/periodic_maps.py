"""Stroboscopic maps of small forced oscillators, integrated by DOP853 (Hairer's Fortran code
through scipy.integrate.ode: 6-8 times faster here than solve_ivp's Python DOP853 at the same
tolerance; independent of cvbvs's kernel), with the interface of :class:`cvbvs.solve.shooting.PeriodMap`: the map over
``periods`` forcing periods, its Jacobian (the monodromy, from the variational equations
integrated alongside) and a dense record of the orbit.

* :class:`Duffing`: x'' + delta x' + alpha x + beta x^3 = gamma cos(omega t), state (x, x').
  beta = 0 is the linear oscillator, whose monodromy is exactly exp(T A).
* :class:`VanDerPol`: x'' - eps (1 - x^2) x' + x = gamma cos(omega t): its forced orbit turns
  stable through a Neimark-Sacker bifurcation (the free limit cycle's torus dies).
"""

from __future__ import annotations

from dataclasses import dataclass
from types import SimpleNamespace

import numpy as np
import math

from scipy.integrate import ode

RTOL = 1e-11
ATOL = 1e-12


class ForcedOscillator:
    """x'' = a(x, x', t) with a harmonic force: the DOP853 map and its variational equations.

    Subclasses (frozen dataclasses with ``gamma``, ``omega``, ``rtol``, ``atol``, ``bound``)
    give :meth:`acceleration` and its partial derivatives :meth:`partials`.
    """

    dim = 2

    @property
    def period(self) -> float:
        return 2 * np.pi / self.omega

    def with_(self, **changes):
        return type(self)(**{**self.__dict__, **changes})

    def _rhs(self, t, y):
        x, v = y[0], y[1]
        a = self.acceleration(x, v) + self.gamma * math.cos(self.omega * t)
        if len(y) == 2:
            return [v, a]
        # the variational equations: d/dt J = [[0, 1], [a_x, a_v]] J, J row-major
        ax, av = self.partials(x, v)
        return [v, a, y[4], y[5], ax * y[2] + av * y[4], ax * y[3] + av * y[5]]

    def integrator(self, y0, t0: float = 0.0):
        """A DOP853 integrator of the flow (and, for 6 numbers, its Jacobian) from y0."""
        r = ode(self._rhs).set_integrator("dop853", rtol=self.rtol, atol=self.atol,
                                          nsteps=10**7)
        return r.set_initial_value(np.asarray(y0, dtype=float), t0)

    def __call__(self, z, periods=1, *, jacobian=False, dense_per_period=0):
        z = np.asarray(z, dtype=float)
        r = self.integrator(np.concatenate([z, np.eye(2).ravel()]) if jacobian else z)
        dense = []
        n = max(dense_per_period, 1) * periods
        for i in range(n):
            if dense_per_period:
                dense.append(r.y[:2].copy())
            r.integrate((i + 1) * self.period * periods / n)
            if not r.successful() or not np.all(np.isfinite(r.y)) or abs(r.y[0]) > self.bound:
                return SimpleNamespace(state=np.full(2, np.nan), jacobian=None, dense=None,
                                       status="unbounded")
        end = r.y
        return SimpleNamespace(state=end[:2].copy(),
                               jacobian=end[2:].reshape(2, 2).copy() if jacobian else None,
                               dense=np.array(dense) if dense_per_period else None,
                               status="ok")


@dataclass(frozen=True)
class Duffing(ForcedOscillator):
    delta: float
    alpha: float
    beta: float
    gamma: float
    omega: float
    rtol: float = RTOL
    atol: float = ATOL
    bound: float = 1e3

    def acceleration(self, x, v):
        return -self.delta * v - self.alpha * x - self.beta * x * x * x

    def partials(self, x, v):
        return -self.alpha - 3 * self.beta * x * x, -self.delta


@dataclass(frozen=True)
class VanDerPol(ForcedOscillator):
    eps: float
    gamma: float
    omega: float
    rtol: float = RTOL
    atol: float = ATOL
    bound: float = 1e3

    def acceleration(self, x, v):
        return self.eps * (1 - x * x) * v - x

    def partials(self, x, v):
        return -2 * self.eps * x * v - 1, self.eps * (1 - x * x)


@dataclass(frozen=True)
class Family:
    """A family of oscillator maps along one of their parameters (the MapFamily of
    cvbvs.continuation.arclength)."""

    base: ForcedOscillator
    parameter: str

    dim = 2
    amplitude_names = ("x",)

    def period_map(self, p: float) -> ForcedOscillator:
        return self.base.with_(**{self.parameter: float(p)})

    def amplitude(self, dense):
        """Half the peak-to-peak range of x over the orbit: the measure under test."""
        from cvbvs.continuation.amplitude import half_range

        return half_range(dense, np.array([[1.0, 0.0]]))
