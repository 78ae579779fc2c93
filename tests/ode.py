"""A numba-compiled fixed-step RK4 integrator for a generic ODE x' = f(t, x; p), with its
variational (tangent) equation v' = J(t, x; p) v.

It exists to validate the analyses on systems with known answers (Lorenz, forced Duffing: see
tests/systems.py); the CVBVS has its own kernels in :mod:`cvbvs.solve.kernels`.

The right-hand side and the Jacobian are numba-jitted functions ``rhs(t, x, p) -> dx`` and
``jac(t, x, p) -> J`` (``p`` a 1-D float array of parameters).  They are passed to the compiled
integrators as first-class function arguments, so each system compiles its own specialisation
once per process (numba cannot cache functions that take other functions as arguments, so
these two are compiled afresh in every process: about 4 s for the first system, 1 s for each
further one).

Time is never accumulated: the time of step s is ``t0 + s * dt`` computed from the integer s,
so stroboscopic (Poincare) samples of a forced system stay at exactly the same forcing phase.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numba import njit


@njit(cache=True)
def _matmul(J, V):
    n, k = V.shape
    out = np.zeros((n, k))
    for i in range(n):
        for j in range(k):
            acc = 0.0
            for m in range(n):
                acc += J[i, m] * V[m, j]
            out[i, j] = acc
    return out


@njit
def rk4_tangent(rhs, jac, t0, x, V, dt, n_steps, p):
    """Advance state ``x`` (n,) and tangent vectors ``V`` (n, k) by ``n_steps`` RK4 steps.

    The state and the tangent are advanced together as one system (x, V): every stage of the
    tangent uses the Jacobian at that stage's state.  Returns (x, V) at t0 + n_steps*dt.
    """
    x = x.copy()
    V = V.copy()
    for s in range(n_steps):
        t = t0 + s * dt
        th = t + 0.5 * dt
        k1 = rhs(t, x, p)
        l1 = _matmul(jac(t, x, p), V)
        x2 = x + 0.5 * dt * k1
        k2 = rhs(th, x2, p)
        l2 = _matmul(jac(th, x2, p), V + 0.5 * dt * l1)
        x3 = x + 0.5 * dt * k2
        k3 = rhs(th, x3, p)
        l3 = _matmul(jac(th, x3, p), V + 0.5 * dt * l2)
        x4 = x + dt * k3
        k4 = rhs(t + dt, x4, p)
        l4 = _matmul(jac(t + dt, x4, p), V + dt * l3)
        x = x + (dt / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
        V = V + (dt / 6.0) * (l1 + 2.0 * l2 + 2.0 * l3 + l4)
    return x, V


@njit
def rk4_samples(rhs, t0, x, dt, steps_per_sample, n_samples, p):
    """RK4 from (t0, x); returns the state after every ``steps_per_sample`` steps.

    Row i of the result is the state at t0 + (i+1)*steps_per_sample*dt (the initial state is not
    included).  Integration stops early (rows left NaN) if the state turns non-finite.
    """
    n = x.size
    out = np.full((n_samples, n), np.nan)
    x = x.copy()
    s = 0
    for i in range(n_samples):
        for _ in range(steps_per_sample):
            t = t0 + s * dt
            th = t + 0.5 * dt
            k1 = rhs(t, x, p)
            k2 = rhs(th, x + 0.5 * dt * k1, p)
            k3 = rhs(th, x + 0.5 * dt * k2, p)
            k4 = rhs(t + dt, x + dt * k3, p)
            x = x + (dt / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
            s += 1
        if not np.all(np.isfinite(x)):
            break
        out[i] = x
    return out


@dataclass
class ODE:
    """A generic ODE with a fixed RK4 step ``dt``; the state of a run is the pair (t, x).

    ``period`` is the forcing period of a forced system (None for an autonomous one); the
    step then divides it exactly: ``dt = period / steps_per_period``.
    """

    rhs: object
    jac: object
    params: np.ndarray
    dt: float
    period: float | None = None
    name: str = ""

    def _steps(self, duration: float) -> int:
        n = int(round(duration / self.dt))
        if n < 1 or abs(n * self.dt - duration) > 1e-9 * max(1.0, abs(duration)):
            raise ValueError(f"duration {duration} is not a whole number of steps dt={self.dt}")
        return n

    def advance(self, state, tangent, duration):
        """The ``advance(state, tangent, duration) -> (state, tangent)`` callable of
        :func:`benettin.benettin`.

        ``state`` is (t, x), ``tangent`` (n,) or (n, k)."""
        t, x = state
        V = np.asarray(tangent, dtype=float)
        vec = V.ndim == 1
        V2 = V.reshape(-1, 1) if vec else V
        n = self._steps(duration)
        x1, V1 = rk4_tangent(self.rhs, self.jac, float(t), np.asarray(x, float),
                             np.ascontiguousarray(V2), self.dt, n, self.params)
        # t from the step count, not accumulated (see the module docstring)
        return (float(t) + n * self.dt, x1), (V1[:, 0] if vec else V1)

    def trajectory(self, state, n_samples: int, sample_interval: float):
        """States at every ``sample_interval`` after ``state``: returns (new_state, samples)."""
        t, x = state
        per = self._steps(sample_interval)
        out = rk4_samples(self.rhs, float(t), np.asarray(x, float), self.dt, per, n_samples,
                          self.params)
        return (float(t) + n_samples * per * self.dt, out[-1].copy()), out
