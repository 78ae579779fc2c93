"""Is a step size stable?  The linear stability of one integrator step at one parameter point.

Both methods are applied to the system linearised about its static equilibrium,
z' = A_t z with A_t = [[0, I], [-M^-1 K_t, -M^-1 C]] and K_t = K + dg/dq (the tangent
stiffness, :func:`cvbvs.model.system.tangent_stiffness`).  One step is then a matrix G(h):

* ``rk4`` treats everything explicitly: G = R(h A_t), R(x) = 1 + x + x^2/2 + x^3/6 + x^4/24
  (so |h lambda| <= ~2.8 on the imaginary axis; on the stiff literal profile the fastest
  linear mode sets the step).
* ``etdrk4`` integrates the linear part A exactly and only the linearised cubic terms
  N = -dg/dq explicitly: G is Cox & Matthews' four stages applied to z' = A z + B N q, built
  from the same matrices the kernel uses (:class:`cvbvs.solve.integrate.Stepper`).

The step is stable when the spectral radius of G is <= 1.  A point whose linearisation is
itself unstable (an eigenvalue with Re > 0) grows physically whatever the step: there is
nothing numerical to check, and its trajectory is recorded as ``unbounded``.

This is a necessary condition checked cheaply at configuration time (the amplitude of the
motion adds cubic stiffness beyond the static linearisation); :data:`MIN_STEPS_PER_PERIOD`
is a floor for accuracy (the forcing itself must be resolved).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import blocks
from .integrate import Stepper
from ..model.system import System, static_equilibrium, tangent_stiffness

#: Fewer steps than this per forcing period do not resolve the forcing (accuracy, not
#: stability): a fourth-order method at 16 steps already has errors of order (2 pi/16)^4/120.
MIN_STEPS_PER_PERIOD = 16
#: Tolerance on the spectral radius (rounding in the matrix functions).
_RADIUS_TOL = 1e-9


@dataclass(frozen=True)
class StepCheck:
    stable: bool
    spectral_radius: float  #: of the one-step matrix G
    fastest: float  #: |lambda| of the linearised system's fastest eigenvalue
    physically_unstable: bool  #: the linearisation itself grows (Re lambda > 0)


def _linear_parts(system: System) -> tuple[np.ndarray, np.ndarray]:
    """(A_t, J): the tangent first-order matrix and dg/dq at the static equilibrium."""
    q_s = static_equilibrium(system)
    K_t = tangent_stiffness(system, q_s)
    return system.first_order_matrix(K_t), K_t - system.K


def step_matrix(system: System, method: str, steps_per_period: int,
                parts: tuple[np.ndarray, np.ndarray] | None = None,
                stepper: Stepper | None = None) -> np.ndarray:
    """G: one step of ``method`` at h = T/steps_per_period on the linearised system."""
    A_t, J = _linear_parts(system) if parts is None else parts
    N = A_t.shape[0]
    m = N // 2
    h = system.period / steps_per_period
    eye = np.eye(N)
    if method == "rk4":
        X = h * A_t
        G, term = eye.copy(), eye.copy()
        for k in range(1, 5):
            term = term @ X / k
            G = G + term
        return G
    if stepper is None:  # (a run passes the one it integrates with: built once)
        stepper = Stepper.build(system, h, method)
    E, E2, Q, F1, F2, F3 = (stepper.block(k) for k in (blocks.E, blocks.E2, blocks.Q, blocks.F1,
                                                       blocks.F2, blocks.F3))
    R = np.zeros((m, N))  # r(z) = -J q, linearised (the cubic dampers vanish at rest)
    R[:, :m] = -J
    a = E2 + Q @ R
    b = E2 + Q @ R @ a
    c = E2 @ a + Q @ (2 * R @ b - R)
    return E + F1 @ R + 2 * F2 @ R @ (a + b) + F3 @ R @ c


def check_step(system: System, method: str, steps_per_period: int,
               parts: tuple[np.ndarray, np.ndarray] | None = None,
               stepper: Stepper | None = None) -> StepCheck:
    parts = _linear_parts(system) if parts is None else parts
    lam = np.linalg.eigvals(parts[0])
    radius = float(np.abs(np.linalg.eigvals(step_matrix(system, method, steps_per_period,
                                                        parts, stepper))).max())
    unstable = bool(np.any(lam.real > 0))
    return StepCheck(stable=unstable or radius <= 1.0 + _RADIUS_TOL, spectral_radius=radius,
                     fastest=float(np.abs(lam).max()), physically_unstable=unstable)


def min_stable_steps(system: System, method: str, limit: int = 1 << 22) -> int:
    """The fewest steps per period at which one step is linearly stable (bisection)."""
    parts = _linear_parts(system)

    def ok(n):
        return check_step(system, method, n, parts).stable

    hi = 1
    while not ok(hi):
        hi *= 2
        if hi > limit:
            return limit
    lo = hi // 2  # ok(lo) is False (or lo == 0)
    while hi - lo > 1:
        mid = (lo + hi) // 2
        lo, hi = (lo, mid) if ok(mid) else (mid, hi)
    return hi


def steps_problem(system: System, method: str, steps_per_period: int,
                  stepper: Stepper | None = None) -> str | None:
    """None if ``steps_per_period`` is usable for ``method`` on ``system``, else why not
    (``stepper``: the one built for this step, if there is one)."""
    if steps_per_period < MIN_STEPS_PER_PERIOD:
        return (f"must be >= {MIN_STEPS_PER_PERIOD} (the forcing period must be resolved), "
                f"got {steps_per_period}")
    parts = _linear_parts(system)
    check = check_step(system, method, steps_per_period, parts, stepper)
    if check.stable:
        return None
    need = min_stable_steps(system, method)
    return (f"{steps_per_period} steps per period is unstable for {method} (one step's "
            f"spectral radius {check.spectral_radius:.4g} > 1; the linearised system's "
            f"fastest eigenvalue |lambda| = {check.fastest:.4g}, h |lambda| = "
            f"{check.fastest * system.period / steps_per_period:.3g}): needs at least {need}")
