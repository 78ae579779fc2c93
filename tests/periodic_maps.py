"""Stroboscopic maps of small forced oscillators, integrated by scipy's DOP853 (independent of
cvbvs's kernel), with the interface of :class:`cvbvs.solve.shooting.PeriodMap`: the map over
``periods`` forcing periods, its Jacobian (the monodromy, from the variational equations
integrated alongside) and a dense record of the orbit.

* :class:`Duffing`: x'' + delta x' + alpha x + beta x^3 = gamma cos(omega t), state (x, x').
  beta = 0 is the linear oscillator, whose monodromy is exactly exp(T A).
"""

from __future__ import annotations

from dataclasses import dataclass
from types import SimpleNamespace

import numpy as np
from scipy.integrate import solve_ivp

RTOL = 1e-11
ATOL = 1e-12


@dataclass(frozen=True)
class Duffing:
    delta: float
    alpha: float
    beta: float
    gamma: float
    omega: float
    rtol: float = RTOL
    atol: float = ATOL
    bound: float = 1e3

    dim = 2
    amplitude_names = ("x",)

    @property
    def period(self) -> float:
        return 2 * np.pi / self.omega

    def with_(self, **changes) -> "Duffing":
        return Duffing(**{**self.__dict__, **changes})

    def _rhs(self, t, y):
        x, v = y[0], y[1]
        out = np.empty_like(y)
        out[0] = v
        out[1] = (-self.delta * v - self.alpha * x - self.beta * x**3
                  + self.gamma * np.cos(self.omega * t))
        if y.size > 2:  # the variational equations, columns of the 2x2 Jacobian (row-major)
            J = y[2:].reshape(2, 2)
            k = -self.alpha - 3 * self.beta * x**2
            out[2:4] = J[1]
            out[4:6] = k * J[0] - self.delta * J[1]
        return out

    def __call__(self, z, periods=1, *, jacobian=False, dense_per_period=0):
        z = np.asarray(z, dtype=float)
        y0 = np.concatenate([z, np.eye(2).ravel()]) if jacobian else z.copy()
        T = self.period * periods
        t_eval = None
        if dense_per_period:
            t_eval = np.arange(periods * dense_per_period + 1) * (self.period / dense_per_period)
            t_eval[-1] = T
        sol = solve_ivp(self._rhs, (0.0, T), y0, method="DOP853", rtol=self.rtol,
                        atol=self.atol, t_eval=t_eval)
        end = sol.y[:, -1] if t_eval is None else sol.y[:, -1]
        if not sol.success or not np.all(np.isfinite(end)) or abs(end[0]) > self.bound:
            return SimpleNamespace(state=np.full(2, np.nan), jacobian=None, dense=None,
                                   status="unbounded")
        return SimpleNamespace(state=end[:2].copy(),
                               jacobian=end[2:].reshape(2, 2).copy() if jacobian else None,
                               dense=sol.y[:2, :-1].T.copy() if dense_per_period else None,
                               status="ok")

    def amplitude(self, dense):
        """Half the peak-to-peak range of x over the dense record."""
        return np.array([0.5 * np.ptp(dense[:, 0])])


@dataclass(frozen=True)
class Family:
    """A family of :class:`Duffing` maps along one of its parameters (the MapFamily of
    cvbvs.continuation.arclength)."""

    base: Duffing
    parameter: str

    dim = 2
    amplitude_names = ("x",)

    def period_map(self, p: float) -> Duffing:
        return self.base.with_(**{self.parameter: float(p)})

    def amplitude(self, dense):
        return self.base.amplitude(dense)
