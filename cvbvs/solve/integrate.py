"""Fixed-step integration of a :class:`~cvbvs.model.system.System`, compiled with numba.

The step is h = T / steps_per_period with T = 2 pi / omega_tau, and the time of step s is
tau0 + s * h computed from the integer s (never accumulated), so a Poincare sample is taken
exactly once per forcing period, at the same forcing phase, however long the run.

Two methods share one force routine:

``"etdrk4"`` (default)
    Cox & Matthews' exponential time-differencing Runge-Kutta scheme of order 4 (J. Comput.
    Phys. 176, 2002), applied to z' = A z + B r(z, tau): A is the constant linear part
    (beam bending, linear foundation, linear tire/suspension springs and dampers), B = [0; M^-1]
    and r holds the cubic terms and the loads.  exp(hA) and the phi-functions are computed once
    per run (one matrix exponential of an augmented matrix), so the stiff linear modes -- on the
    literal profile they sit 100-150 times above the forcing frequency -- are integrated
    exactly and the step is set by the accuracy of the slow, nonlinear part alone.
``"rk4"``
    The classical explicit Runge-Kutta method, the baseline.  On the literal profile it needs
    several hundred steps per forcing period just to be stable.

Why ETDRK4 -- measured by ``benchmarks/integrators.py`` (error of the Poincare samples against
DOP853 at rtol 1e-13, relative to each coordinate's oscillation range) and
``benchmarks/core.py``, on this 2-core machine:

* literal and light-beam profiles (stiff: the forcing sits 100-500 times below the fastest
  linear mode): RK4 is unstable below 512 (literal) and 2048 (light-beam) steps per period,
  and from the static equilibrium it needs 40-50 times ETDRK4's kernel time to reach 1e-8
  (62 700 against 632 steps per period on literal).  That start is what every fresh sweep
  value pays; on the attractor, once the fast modes have died, RK4 at a stable step reaches
  1e-8 at 0.6-1.5 times ETDRK4's cost (depending on the error measure).  RK4 at 1024 steps
  per period also gets
  the largest Lyapunov exponent of the literal profile wrong by a factor of two (it damps the
  fast modes numerically); ETDRK4 reproduces the linear decay rate (tests/test_tangent.py).
* diagnostic profile (not stiff, cubic-dominated): both are fourth order; an RK4 step costs
  about 0.7 of an ETDRK4 step, so RK4 is 1.1-1.6 times cheaper at equal accuracy there.
  ETDRK4 is still the default because one method for every profile keeps the sweeps
  comparable, and the paper's own profiles are the stiff ones.
* one ETDRK4 step at n = 2 costs about 0.3 us, within 2x of the time its 1288 flops take at
  the rate a numba loop of the same small matrix-vector products reaches.

The matrix functions are computed in the balanced variables (q, q'/w): without that,
exp(hA)^steps differed from exp(TA) by 1.5e-10 and capped the accuracy at that level.

A trajectory that leaves the bound (or turns NaN/inf) stops; the kernel reports where, and the
caller records status ``unbounded`` instead of raising.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from . import aot, blocks
from ..model.system import System

METHODS = ("etdrk4", "rk4")
STATUS_OK = 0  # must equal cvbvs.solve.kernels.STATUS_OK (kept here so numba need not be imported)
STATUS_UNBOUNDED = 1


@functools.cache
def kernel():
    """The integration kernel: the ahead-of-time build if one matches the source, else JIT.

    Returns (function, "aot" or "jit").  The ahead-of-time module is looked for in
    $CVBVS_AOT_DIR (see :mod:`cvbvs.solve.aot`).
    """
    module = aot.load()
    if module is not None:
        return module.integrate_steps, "aot"
    from .kernels import integrate_steps

    return integrate_steps, "jit"


@functools.cache
def variational_kernel():
    """The state-and-tangent-matrix kernel (:func:`cvbvs.solve.kernels.integrate_variational`),
    chosen as :func:`kernel` chooses: (function, "aot" or "jit")."""
    module = aot.load()
    if module is not None:
        return module.integrate_variational, "aot"
    from .kernels import integrate_variational

    return integrate_variational, "jit"


class SystemArrays(NamedTuple):
    """The system's non-linear and load arrays, as the kernel takes them."""

    phi_b: np.ndarray  #: beam mode shapes at the contact point, (n,)
    f_static: np.ndarray  #: static load on each coordinate, (m,)
    f_dyn: np.ndarray  #: amplitude of the load at sin(omega tau), (m,)
    vehicle_cubic: np.ndarray  #: cubic tire stiffness, tire damping, suspension stiffness, damping
    cubic_evaluate: np.ndarray  #: the foundation's cubic: modes at the collocation points, (q, n)
    cubic_project: np.ndarray  #: ... and back onto the modes, kbN folded in, (q, n)


class Record(NamedTuple):
    """Which steps' states the kernel stores: step ``poincare_start + k * steps_per_period`` in
    ``poincare[k]`` and ``dense_start + k * dense_stride`` in ``dense[k]`` (k inside the arrays).
    """

    poincare_start: int
    steps_per_period: int
    poincare: np.ndarray  #: (samples, 2m), written in place
    dense_start: int
    dense_stride: int
    dense: np.ndarray  #: (samples, 2m), written in place

    @classmethod
    def nothing(cls, size: int) -> "Record":
        empty = np.zeros((0, size))
        return cls(0, 1, empty, 0, 1, empty)


class Tangent(NamedTuple):
    """A perturbation advanced with the state from step ``renorm_start`` on and renormalised
    every ``renorm_stride`` steps; the k-th renormalisation stores log |vector| in
    ``log_growth[k]``.  :meth:`none` turns the tangent off."""

    vector: np.ndarray  #: (2m,), advanced in place; empty: no tangent
    renorm_start: int
    renorm_stride: int
    log_growth: np.ndarray  #: written in place

    @classmethod
    def none(cls) -> "Tangent":
        return cls(np.zeros(0), 0, 1, np.zeros(0))


def advance(z: np.ndarray, step0: int, step1: int, stepper: "Stepper", tau0: float,
            omega: float, arrays: SystemArrays, record: Record, tangent: Tangent,
            bound: float, info: np.ndarray) -> None:
    """Advance ``z`` in place from global step ``step0`` to ``step1`` with the chosen kernel
    (:func:`kernel`); ``info`` receives (status, last step reached).  The one call of the
    kernel, whose flat argument order (the AOT signature) is this: see
    :func:`cvbvs.solve.kernels.integrate_steps`."""
    kernel()[0](z, int(step0), int(step1), stepper.h, tau0, omega,
                METHODS.index(stepper.method), stepper.lin, *arrays, *record, float(bound),
                info, *tangent)


def advance_variational(z: np.ndarray, step0: int, step1: int, stepper: "Stepper", tau0: float,
                        omega: float, arrays: SystemArrays, record: Record,
                        columns: np.ndarray, bound: float, info: np.ndarray) -> None:
    """:func:`advance` with a (k, 2m) C-ordered matrix of tangent rows ``columns`` advanced in
    place with the state, never renormalised (:func:`variational_kernel`)."""
    variational_kernel()[0](z, int(step0), int(step1), stepper.h, tau0, omega,
                            METHODS.index(stepper.method), stepper.lin, *arrays, *record,
                            float(bound), info, columns)


# --- set-up in numpy --------------------------------------------------------------------------


def expm(Z: np.ndarray) -> np.ndarray:
    """Matrix exponential by scaling and squaring of a degree-18 Taylor polynomial.

    Written here instead of calling scipy.linalg.expm only because importing scipy.linalg
    costs a per-value job about 0.15 s; tests check it against scipy.linalg.expm.  With
    ||Z/2^s||_1 <= 1/2 the truncation error is below 0.5^19/19! ~ 2e-23.
    """
    norm = np.abs(Z).sum(axis=0).max()
    s = max(0, int(np.ceil(np.log2(norm / 0.5)))) if norm > 0 else 0
    X = Z / 2.0**s
    result = np.eye(Z.shape[0])
    term = np.eye(Z.shape[0])
    for k in range(1, 19):
        term = term @ X / k
        result = result + term
    for _ in range(s):
        result = result @ result
    return result


def velocity_scaling(system: System) -> np.ndarray:
    """d = (1, .., 1, 1/w, .., 1/w) with w ~ the fastest linear frequency: in the scaled
    state (q, q'/w) the first-order matrix is balanced ([[0, w I], [-M^-1 K / w, -M^-1 C]]),
    which keeps the matrix exponential accurate to ~1e-14 instead of ~1e-10."""
    m = system.m
    w = np.sqrt(max(np.abs(system.Minv @ system.K).sum(axis=1).max(), 1e-300))
    return np.concatenate([np.ones(m), np.full(m, 1.0 / w)])


def phi_functions(Z: np.ndarray, order: int = 3, scale: np.ndarray | None = None
                  ) -> list[np.ndarray]:
    """[exp(Z), phi_1(Z), ..., phi_order(Z)], phi_k(Z) = sum_j Z^j / (j + k)!.

    From one matrix exponential of the block matrix [[Z, I, 0..], [0, 0, I ..], .., [0 .. 0]]
    whose first block row is (exp Z, phi_1, .., phi_order) (Higham, Functions of Matrices,
    Thm 10.15 / Al-Mohy & Higham 2011) -- no cancellation-prone inverse of Z.  With ``scale``
    d, the functions are computed for D Z D^-1 (D = diag(d)) and transformed back, since
    phi_k(D Z D^-1) = D phi_k(Z) D^-1.
    """
    if scale is not None:
        d = np.asarray(scale, dtype=float)
        scaled = phi_functions(d[:, None] * Z / d[None, :], order)
        return [f / d[:, None] * d[None, :] for f in scaled]
    N = Z.shape[0]
    big = np.zeros(((order + 1) * N, (order + 1) * N))
    big[:N, :N] = Z
    for k in range(order):
        big[k * N:(k + 1) * N, (k + 1) * N:(k + 2) * N] = np.eye(N)
    ex = expm(big)
    return [ex[:N, k * N:(k + 1) * N] for k in range(order + 1)]


@dataclass(frozen=True)
class Stepper:
    """Precomputed matrices of one method at one step size, packed as the kernel expects.

    ``lin`` is (9, 2m, 2m), zero-padded, in the order of :mod:`cvbvs.solve.blocks`: M^-1 K,
    M^-1 C, M^-1, then for ETDRK4 exp(hA), exp(hA/2), Q = h/2 phi_1(hA/2) B, and h f_i(hA) B
    with Cox & Matthews' f1 = phi_1 - 3 phi_2 + 4 phi_3, f2 = phi_2 - 2 phi_3, f3 = -phi_2 +
    4 phi_3, where B = [0; M^-1].  :meth:`block` reads one back at its shape.
    """

    method: str
    h: float
    lin: np.ndarray

    @classmethod
    def build(cls, system: System, h: float, method: str) -> "Stepper":
        if method not in METHODS:
            raise ValueError(f"method {method!r}: expected one of {METHODS}")
        m = system.m
        Mi = system.Minv
        packed = {blocks.MIK: Mi @ system.K, blocks.MIC: Mi @ system.C, blocks.MI: Mi}
        if method == "etdrk4":
            A = system.first_order_matrix()
            B = np.vstack([np.zeros((m, m)), Mi])
            scale = velocity_scaling(system)
            E, p1, p2, p3 = phi_functions(h * A, scale=scale)
            E2, q1, _, _ = phi_functions(0.5 * h * A, scale=scale)
            packed.update({blocks.E: E, blocks.E2: E2, blocks.Q: 0.5 * h * q1 @ B,
                           blocks.F1: h * (p1 - 3 * p2 + 4 * p3) @ B,
                           blocks.F2: h * (p2 - 2 * p3) @ B, blocks.F3: h * (-p2 + 4 * p3) @ B})
        lin = np.zeros((blocks.COUNT, 2 * m, 2 * m))
        for k, block in packed.items():
            lin[k, :block.shape[0], :block.shape[1]] = block
        return cls(method, h, lin)

    def block(self, index: int) -> np.ndarray:
        """Block ``index`` (a :mod:`cvbvs.solve.blocks` constant) at its own shape."""
        m = self.lin.shape[1] // 2
        rows = m if index in (blocks.MIK, blocks.MIC, blocks.MI) else 2 * m
        cols = 2 * m if index in (blocks.E, blocks.E2) else m
        return self.lin[index, :rows, :cols]


def kernel_arguments(system: System) -> SystemArrays:
    """The system's non-linear and load arrays, contiguous, as the kernel takes them."""
    cubic = system.cubic
    return SystemArrays(
        np.ascontiguousarray(system.phi_b), np.ascontiguousarray(system.f_static),
        np.ascontiguousarray(system.f_dyn), np.ascontiguousarray(system.vehicle_cubic),
        np.ascontiguousarray(cubic.evaluate), np.ascontiguousarray(cubic.project),
    )
