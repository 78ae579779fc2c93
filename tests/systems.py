"""Reference systems with published answers, used to validate the analyses (never the CVBVS).

* Lorenz (1963): x' = sigma (y - x), y' = x (rho - z) - y, z' = x y - beta z.  At sigma = 10,
  rho = 28, beta = 8/3 the Lyapunov exponents are (0.9056, 0, -14.5723) (J. C. Sprott,
  "Chaos and Time-Series Analysis", Oxford University Press 2003, Appendix A / Table of
  exponents; also https://sprott.physics.wisc.edu/chaos/lorenzle.htm: 0.906, 0, -14.572).
* Forced Duffing oscillator x'' + delta x' + alpha x + beta x^3 = gamma cos(omega t), as the
  first-order system (x, v).  The classic double-well sequence delta = 0.3, alpha = -1,
  beta = 1, omega = 1.2: gamma = 0.20 period-1, 0.28 period-2, 0.29 period-4, 0.37 period-5,
  0.50 chaos, 0.65 period-2 (D. W. Jordan & P. Smith, "Nonlinear Ordinary Differential
  Equations", 4th ed., Oxford University Press 2007, Ch. 13, the period-doubling figures; the
  same values illustrate the Wikipedia article "Duffing equation").  Checked with this module
  (200 steps per period, start (1, 0), 300 transient periods): exactly that sequence, largest
  exponent +0.10 per unit time (+0.53 per period) at gamma = 0.5, -0.15 at 0.20 and 0.28.
  The sum of the two exponents is exactly -delta (the trace of the Jacobian), a check
  independent of any published value.
* Forced van der Pol oscillator (quasi-periodic: see :func:`vanderpol`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numba import njit

from ode import ODE

LORENZ_LAMBDA1 = 0.9056  # Sprott (2003), sigma=10, rho=28, beta=8/3, per unit time


@njit(cache=True)
def lorenz_rhs(t, x, p):
    sigma, rho, beta = p[0], p[1], p[2]
    out = np.empty(3)
    out[0] = sigma * (x[1] - x[0])
    out[1] = x[0] * (rho - x[2]) - x[1]
    out[2] = x[0] * x[1] - beta * x[2]
    return out


@njit(cache=True)
def lorenz_jac(t, x, p):
    sigma, rho, beta = p[0], p[1], p[2]
    J = np.empty((3, 3))
    J[0, 0] = -sigma
    J[0, 1] = sigma
    J[0, 2] = 0.0
    J[1, 0] = rho - x[2]
    J[1, 1] = -1.0
    J[1, 2] = -x[0]
    J[2, 0] = x[1]
    J[2, 1] = x[0]
    J[2, 2] = -beta
    return J


@njit(cache=True)
def duffing_rhs(t, x, p):
    delta, alpha, beta, gamma, omega = p[0], p[1], p[2], p[3], p[4]
    out = np.empty(2)
    out[0] = x[1]
    out[1] = -delta * x[1] - alpha * x[0] - beta * x[0] ** 3 + gamma * np.cos(omega * t)
    return out


@njit(cache=True)
def duffing_jac(t, x, p):
    delta, alpha, beta = p[0], p[1], p[2]
    J = np.empty((2, 2))
    J[0, 0] = 0.0
    J[0, 1] = 1.0
    J[1, 0] = -alpha - 3.0 * beta * x[0] ** 2
    J[1, 1] = -delta
    return J


def lorenz(sigma: float = 10.0, rho: float = 28.0, beta: float = 8.0 / 3.0,
           dt: float = 0.01) -> ODE:
    return ODE(lorenz_rhs, lorenz_jac, np.array([sigma, rho, beta]), dt, None, "lorenz")


def duffing(delta: float, alpha: float, beta: float, gamma: float, omega: float,
            steps_per_period: int = 200) -> ODE:
    """Forced Duffing oscillator; the step divides the forcing period 2 pi / omega exactly."""
    T = 2.0 * np.pi / omega
    return ODE(duffing_rhs, duffing_jac, np.array([delta, alpha, beta, gamma, omega]),
               T / steps_per_period, T, "duffing")


@njit(cache=True)
def vanderpol_rhs(t, x, p):
    mu, a, omega = p[0], p[1], p[2]
    out = np.empty(2)
    out[0] = x[1]
    out[1] = mu * (1.0 - x[0] ** 2) * x[1] - x[0] + a * np.cos(omega * t)
    return out


@njit(cache=True)
def vanderpol_jac(t, x, p):
    mu = p[0]
    J = np.empty((2, 2))
    J[0, 0] = 0.0
    J[0, 1] = 1.0
    J[1, 0] = -2.0 * mu * x[0] * x[1] - 1.0
    J[1, 1] = mu * (1.0 - x[0] ** 2)
    return J


def vanderpol(mu: float, a: float, omega: float, steps_per_period: int = 200) -> ODE:
    """Forced van der Pol oscillator x'' - mu (1 - x^2) x' + x = a cos(omega t).

    Weakly forced at a frequency ratio far from every low-order Arnold tongue, its attractor
    is a two-torus: quasi-periodic motion with a zero largest Lyapunov exponent (e.g. Guckenheimer
    & Holmes, "Nonlinear Oscillations, Dynamical Systems, and Bifurcations of Vector Fields",
    Springer 1983, Sec. 2.1).
    """
    T = 2.0 * np.pi / omega
    return ODE(vanderpol_rhs, vanderpol_jac, np.array([mu, a, omega]), T / steps_per_period, T,
               "vanderpol")


@dataclass(frozen=True)
class ForcedRun:
    """Steady-state record of a forced system, in the layout of a CVBVS point."""

    poincare: np.ndarray  #: (sampled_periods, n): one state per forcing period
    dense: np.ndarray  #: (dense_periods * dense_per_period, n), starting with poincare[0]
    dense_per_period: int
    lyapunov: object  #: LyapunovResult over ``lyapunov_periods`` from the same start (or None)


def forced_run(ode: ODE, x0, *, transient_periods: int, sampled_periods: int,
               dense_periods: int, dense_per_period: int,
               lyapunov_periods: int = 0) -> ForcedRun:
    """Integrate a forced :class:`ODE` like a CVBVS point: a transient, then Poincare samples
    once per period, a dense record over the first ``dense_periods`` sampled periods, and
    (optionally) Benettin's largest exponent over ``lyapunov_periods`` periods from the same
    start (renormalised once per period)."""
    from benettin import benettin

    T = ode.period
    state = (0.0, np.asarray(x0, dtype=float))
    if transient_periods:
        state, _ = ode.trajectory(state, transient_periods, T)
    _, after = ode.trajectory(state, sampled_periods, T)
    poincare = np.vstack([state[1], after[:-1]])  # sample i at the start of period i
    _, after = ode.trajectory(state, dense_periods * dense_per_period, T / dense_per_period)
    dense = np.vstack([state[1], after[:-1]])
    lyap = None
    if lyapunov_periods:
        lyap, _ = benettin(ode.advance, state, renorm_interval=T, n_renorm=lyapunov_periods,
                           dim=state[1].size, period=T)
    return ForcedRun(poincare, dense, dense_per_period, lyap)
