"""Linear oscillators with closed-form answers (no integrator of ours involved).

x'' + 2 zeta w0 x' + w0^2 x = sum_k a_k cos(W_k t), state (x, x').

* The steady state is the sum of the particular solutions, x_k(t) = Re(a_k e^{i W_k t} /
  (w0^2 - W_k^2 + 2 i zeta w0 W_k)): with two incommensurate W_k it fills a two-torus.
* Every solution approaches it at the rate of the homogeneous equation, so the tangent map over
  a time T is exp(A T), A = [[0, 1], [-w0^2, -2 zeta w0]], and the largest Lyapunov exponent is
  exactly -zeta w0 per unit time (zeta < 1), whatever the forcing.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.linalg import expm


@dataclass(frozen=True)
class ForcedLinear:
    zeta: float
    w0: float
    amplitudes: tuple[float, ...]
    frequencies: tuple[float, ...]  #: the first is the sampling (Poincare) frequency

    @property
    def period(self) -> float:
        return 2 * np.pi / self.frequencies[0]

    @property
    def lyapunov(self) -> float:
        """The exact largest exponent per unit time."""
        return -self.zeta * self.w0

    def steady_state(self, t) -> np.ndarray:
        """(x, x') of the steady state at the times ``t``, shape (len(t), 2)."""
        t = np.asarray(t, dtype=float)
        x = np.zeros(t.shape, dtype=complex)
        for a, w in zip(self.amplitudes, self.frequencies):
            h = a / (self.w0**2 - w**2 + 2j * self.zeta * self.w0 * w)
            x = x + h * np.exp(1j * w * t)
        v = sum(1j * w * a / (self.w0**2 - w**2 + 2j * self.zeta * self.w0 * w)
                * np.exp(1j * w * t) for a, w in zip(self.amplitudes, self.frequencies))
        return np.c_[x.real, np.real(v)]

    def poincare(self, n: int) -> np.ndarray:
        return self.steady_state(np.arange(n) * self.period)

    def dense(self, periods: int, per_period: int) -> np.ndarray:
        return self.steady_state(np.arange(periods * per_period) * self.period / per_period)

    def tangent_map(self, duration: float) -> np.ndarray:
        A = np.array([[0.0, 1.0], [-self.w0**2, -2 * self.zeta * self.w0]])
        return expm(A * duration)

    def advance(self, state, tangent, duration):
        """The ``advance`` of :func:`cvbvs.analysis.lyapunov.benettin` (the state is only
        time: the tangent map does not depend on it)."""
        return state + duration, self.tangent_map(duration) @ tangent
