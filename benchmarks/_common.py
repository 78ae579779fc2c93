"""Shared helpers of the cvbvs benchmarks (imported by integrators.py and core.py).

Everything here goes through the package's public pieces: ``load_profile``, ``coefficients``,
``assemble`` / :class:`cvbvs.model.system.System`, ``static_equilibrium`` and ``cvbvs.solve.simulate.run``
with :class:`RunSettings`.  Kernel time is ``Result.wall_time`` (the time spent inside the
integration kernel, set-up such as the matrix exponentials excluded); every timing is repeated
and the minimum (and median) is reported, because the machine is shared and noisy.
"""

from __future__ import annotations

import functools
import os
import statistics
import subprocess
import sys
import time
import warnings

import numpy as np
from numba import njit
from scipy.integrate import solve_ivp

from cvbvs.model.dimensionless import coefficients
from cvbvs.solve.integrate import kernel_arguments
from cvbvs.solve.kernels import _linear_derivative, _load_and_cubic
from cvbvs.model.system import System, assemble, static_equilibrium
from cvbvs.model.profile import load_profile
from cvbvs.solve.simulate import RunSettings, run

#: The three profiles and their forcing.  literal / light-beam: omega = 1.95 in units of the
#: bending frequency scale Omega (the profiles' default omega_unit); diagnostic: its own
#: dimensionless.omega = 1.95 (unit pi^2, the bare beam's first frequency).
PROFILES = {
    "literal": {"omega": 1.95},
    "light-beam": {"omega": 1.95},
    "diagnostic": {},
}


def build_system(profile: str, **overrides) -> System:
    return assemble(coefficients(load_profile(profile), **{**PROFILES.get(profile, {}),
                                                             **overrides}))


def static_state(system: System) -> np.ndarray:
    z0 = np.zeros(2 * system.m)
    z0[:system.m] = static_equilibrium(system)
    return z0


def kernel_info() -> str:
    """Which integration kernel cvbvs uses (AOT build or numba JIT), and the source state."""
    parts = []
    try:
        from cvbvs.solve import integrate
        if hasattr(integrate, "kernel"):
            parts.append(f"kernel={integrate.kernel()[1]}")
    except Exception as exc:  # pragma: no cover - informational only
        parts.append(f"kernel=? ({exc})")
    try:
        from cvbvs.solve import aot
        parts.append(f"kernel_source_hash={aot.source_hash()}")
    except Exception:
        pass
    try:
        root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
        head = subprocess.run(["git", "-C", root, "rev-parse", "--short", "HEAD"],
                              capture_output=True, text=True, timeout=10).stdout.strip()
        dirty = subprocess.run(["git", "-C", root, "status", "--porcelain", "cvbvs"],
                               capture_output=True, text=True, timeout=10).stdout.strip()
        parts.append(f"git={head}{'+uncommitted cvbvs changes' if dirty else ''}")
    except Exception:
        pass
    try:
        parts.append(f"loadavg={os.getloadavg()[0]:.2f}")
    except OSError:
        pass
    return ", ".join(parts)


# --- runs of the cvbvs kernel --------------------------------------------------------------


def samples(system: System, spp: int, periods: int, method: str = "etdrk4",
            z0: np.ndarray | None = None):
    """Integrate ``periods`` forcing periods from ``z0`` (default: static equilibrium).

    Returns (states at the end of periods 1..periods, shape (periods, 2m), status, kernel s).
    """
    st = RunSettings(transient_periods=0, sampled_periods=periods, steps_per_period=spp,
                     dense_per_period=1, dense_periods=0, method=method)
    res = run(system, st, z0=z0)
    out = np.vstack([res.poincare[1:], res.final_state[None, :]])
    return out, res.status, res.wall_time


def kernel_chunk(system: System, spp: int, method: str, steps: int):
    """A callable running ~``steps`` kernel steps and returning microseconds per step (NaN
    if the run was unbounded).  One warm-up call, not counted, loads the kernel."""
    periods = max(1, int(round(steps / spp)))
    st = RunSettings(transient_periods=periods, sampled_periods=1, steps_per_period=spp,
                     dense_per_period=1, dense_periods=0, method=method)
    z0 = static_state(system)
    run(system, RunSettings(transient_periods=0, sampled_periods=1, steps_per_period=spp,
                            dense_per_period=1, dense_periods=0, method=method), z0=z0)

    def chunk():
        res = run(system, st, z0=z0)
        return res.wall_time / res.steps * 1e6 if res.status == "ok" else float("nan")
    return chunk


def time_per_step(system: System, spp: int, method: str, steps: int, repeats: int):
    """Kernel microseconds per step: (min, median) over ``repeats`` runs of ~``steps`` steps."""
    return time_interleaved([(system, spp, method)], steps, repeats)[0]


def time_interleaved(configs, steps: int, repeats: int):
    """Kernel microseconds per step of several (system, spp, method) configurations.

    The configurations are run in turn, ``repeats`` rounds, so that a slow spell of the shared
    machine hits all of them alike; returns [(min, median)] in microseconds.  A warm-up call
    of each (not counted) excludes compilation / cache loading.  An unstable configuration
    gives (nan, nan).
    """
    chunks = [kernel_chunk(system, spp, method, steps) for system, spp, method in configs]
    times = [[] for _ in configs]
    for _ in range(repeats):
        for k, chunk in enumerate(chunks):
            times[k].append(chunk())
    return [(min(t), statistics.median(t)) if all(np.isfinite(t)) else
            (float("nan"), float("nan")) for t in times]


# --- error measure -------------------------------------------------------------------------


def rel_error(P: np.ndarray, Pref: np.ndarray, scale: np.ndarray, m: int,
              displacements_only: bool = True) -> float:
    """max over samples and coordinates of |P - Pref| / scale (the coordinate's range).

    With ``displacements_only`` the coordinates are q = (y1, y2, y_b1..y_bn); otherwise the
    velocities are included too.  NaN/inf (an unstable run) gives inf.
    """
    k = m if displacements_only else P.shape[1]
    d = np.abs(P[:, :k] - Pref[:, :k]) / scale[:k]
    if not np.all(np.isfinite(d)):
        return float("inf")
    return float(d.max())


def worst_coordinate(P, Pref, scale, m) -> int:
    d = np.abs(P[:, :m] - Pref[:, :m]) / scale[:m]
    return int(np.nanargmax(d.max(axis=0)))


# --- scipy side: the vector field, its Jacobian ----------------------------------------------


def analytic_jacobian(system: System):
    """d(rhs)/dz of System.rhs, derived by hand: [[0, I], [-M^-1 (K + dg/dq), -M^-1 (C + dg/dv)]].

    dg/dq does not depend on q' and dg/dq' not on q (the cubic springs see only q, the cubic
    dampers only q'), so this is exact at any state.  Vectorised numpy.
    """
    m = system.m
    N = 2 * m
    kt2, ct2, ks2, cs2 = system.vehicle_cubic
    gd = np.zeros(m)
    gd[0] = 1.0
    gd[2:] = -system.phi_b
    ge = np.zeros(m)
    ge[1], ge[0] = 1.0, -1.0
    Minv, K, C = system.Minv, system.K, system.C
    J = np.zeros((N, N))
    J[:m, m:] = np.eye(m)

    def jac(tau, z):
        q, v = z[:m], z[m:]
        d, e = gd @ q, ge @ q
        dd, de = gd @ v, ge @ v
        Kt = K.copy()
        Kt[0] += 3 * kt2 * d * d * gd - 3 * ks2 * e * e * ge
        Kt[1] += 3 * ks2 * e * e * ge
        Kt[2:, 2:] += system.cubic.jacobian(q[2:])
        Ct = C.copy()
        Ct[0] += 3 * ct2 * dd * dd * gd - 3 * cs2 * de * de * ge
        Ct[1] += 3 * cs2 * de * de * ge
        out = J.copy()
        out[m:, :m] = -Minv @ Kt
        out[m:, m:] = -Minv @ Ct
        return out

    return jac


def check_jacobian(system: System, jac, z: np.ndarray) -> float:
    """Relative max difference between ``jac`` and central differences of System.rhs."""
    N = z.size
    Jfd = np.empty((N, N))
    for i in range(N):
        hstep = 1e-6 * max(abs(z[i]), 1e-9)
        e = np.zeros(N)
        e[i] = hstep
        Jfd[:, i] = (system.rhs(0.3, z + e) - system.rhs(0.3, z - e)) / (2 * hstep)
    J = jac(0.3, z)
    return float(np.abs(J - Jfd).max() / np.abs(J).max())


@njit(cache=False)
def _rhs_nb(tau, z, m, omega, MiK, MiC, Mi, phi_b, f_static, f_dyn, veh, ce, cp):
    """System.rhs compiled: the kernel's own force routine and linear part (no copy of them)."""
    r = np.empty(m)
    _load_and_cubic(z, np.sin(omega * tau), m, phi_b, f_static, f_dyn, veh, ce, cp, r)
    out = np.empty(2 * m)
    _linear_derivative(z, r, m, MiK, MiC, Mi, out)
    return out


def numba_rhs(system: System):
    """A compiled copy of System.rhs (same arithmetic), for the strongest scipy baseline."""
    args = (system.m, system.omega_tau, np.ascontiguousarray(system.Minv @ system.K),
            np.ascontiguousarray(system.Minv @ system.C), np.ascontiguousarray(system.Minv),
            *kernel_arguments(system))

    def rhs(tau, z):
        return _rhs_nb(tau, z, *args)

    return rhs


class Timeout(Exception):
    pass


def scipy_samples(fun, system: System, z0: np.ndarray, t0_period: int, periods: int,
                  method: str, rtol: float, atol, jac=None, deadline: float | None = None,
                  per_period: int = 1):
    """solve_ivp from tau = t0_period*T over ``periods`` periods.

    Returns (states at the ends of periods 1..periods, shape (periods, 2m); the dense grid of
    ``per_period`` points per period (z0 included) or None; seconds; nfev).  With
    ``deadline`` (seconds) the run is abandoned (:class:`Timeout`) once it takes longer.
    """
    T = system.period
    t_start = time.perf_counter()
    if deadline is not None:
        limit = t_start + deadline

        def f(tau, z):
            if time.perf_counter() > limit:
                raise Timeout
            return fun(tau, z)
    else:
        f = fun
    t_eval = (t0_period + np.arange(1, periods * per_period + 1) / per_period) * T
    kw = {} if jac is None else {"jac": jac}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        sol = solve_ivp(f, (t0_period * T, (t0_period + periods) * T), z0, method=method,
                        rtol=rtol, atol=atol, t_eval=t_eval, first_step=T * 1e-5, **kw)
    seconds = time.perf_counter() - t_start
    if sol.status != 0 or sol.y.shape[1] != t_eval.size:
        raise RuntimeError(f"solve_ivp {method} failed: {sol.message}")
    Y = sol.y.T
    dense = np.vstack([z0[None, :], Y]) if per_period > 1 else None
    return Y[per_period - 1::per_period], dense, seconds, sol.nfev


def fmt_sci(x: float, digits: int = 1) -> str:
    if x is None or not np.isfinite(x):
        return "  --   " if x is None or np.isnan(x) else "  inf  "
    return f"{x:.{digits}e}"


# --- the cubic tensor path of the code before the quadrature (for comparisons) -------------

#: The last commit whose kernel evaluated the foundation's cubic with the sparse modal tensor
#: (cvbvs.galerkin.cubic_tensor) instead of the exact quadrature.
TENSOR_REVISION = "0fc245d"


def kernel_from_git(revision: str, path: str = "cvbvs/solve/kernels.py"):
    """integrate_steps of ``revision``'s kernel module ``path`` (read with ``git show``),
    JIT-compiled.  The module must import nothing of the package (true up to the split of
    the block order into cvbvs/solve/blocks.py).

    The source is written to a per-revision temporary directory so that numba's cache works
    across runs.  Raises RuntimeError when the git history is not available.
    """
    import importlib.util
    import tempfile
    from pathlib import Path

    root = Path(__file__).resolve().parent.parent
    done = subprocess.run(["git", "-C", str(root), "show", f"{revision}:{path}"],
                          capture_output=True, text=True, timeout=30)
    if done.returncode != 0:
        raise RuntimeError(f"git show {revision}:{path} failed: {done.stderr.strip()}")
    where = Path(tempfile.gettempdir()) / f"cvbvs-kernel-{revision}"
    where.mkdir(exist_ok=True)
    file = where / "old_kernels.py"
    if not file.is_file() or file.read_text() != done.stdout:
        file.write_text(done.stdout)
    name = f"old_kernels_{revision}"
    if name not in sys.modules:  # numba's cache needs the module importable by name
        spec = importlib.util.spec_from_file_location(name, file)
        module = importlib.util.module_from_spec(spec)
        sys.modules[name] = module
        spec.loader.exec_module(module)
    return sys.modules[name].integrate_steps


def tensor_kernel(revision: str = TENSOR_REVISION):
    """The old tensor kernel (its module was cvbvs/kernels.py then)."""
    return kernel_from_git(revision, "cvbvs/kernels.py")


class kernel_swapped:
    """Context manager: :func:`cvbvs.solve.integrate.advance` calls ``function`` (a kernel of
    the same flat signature, e.g. :func:`kernel_from_git`) inside it, and
    :func:`~cvbvs.solve.integrate.advance_variational` calls ``variational`` if given."""

    def __init__(self, function, label: str = "swapped", variational=None):
        self.choices = {"kernel": (function, label)}
        if variational is not None:
            self.choices["variational_kernel"] = (variational, label)

    def __enter__(self):
        from cvbvs.solve import integrate

        self._names = integrate.__dict__
        self._saved = {name: self._names[name] for name in self.choices}
        for name, choice in self.choices.items():
            self._names[name] = lambda choice=choice: choice
        return self

    def __exit__(self, *exc):
        self._names.update(self._saved)
        return False


@functools.lru_cache(maxsize=None)
def _cached_tensor(n_modes: int, projection: str):
    from cvbvs.model.galerkin import cubic_tensor

    return cubic_tensor(n_modes, projection)


def tensor_arguments(system: System) -> tuple:
    """The old kernel's non-linear arguments: the sparse tensor with kbN folded in."""
    c = system.coeffs
    t = _cached_tensor(c.n_modes, c.cubic_projection)
    return (np.ascontiguousarray(system.phi_b), np.ascontiguousarray(system.f_static),
            np.ascontiguousarray(system.f_dyn), np.ascontiguousarray(system.vehicle_cubic),
            t.j, t.i, t.k, t.l, np.ascontiguousarray(c.kbN * t.coef))


class tensor_path(kernel_swapped):
    """Context manager: cvbvs.simulate.run integrates with the old tensor kernel inside it.

    Everything else of a run (set-up, matrices, initial state, records) is the current code;
    only the kernel and its cubic arguments (in ``run``'s own namespace) are swapped.  The old
    kernel's flat arguments are the current ones with the tensor's five arrays in place of
    the two cubic matrices.
    """

    def __init__(self):
        super().__init__(tensor_kernel(), "tensor")

    def __enter__(self):
        self._run_names = run.__globals__
        self._saved_arguments = self._run_names["kernel_arguments"]
        self._run_names["kernel_arguments"] = tensor_arguments
        return super().__enter__()

    def __exit__(self, *exc):
        self._run_names["kernel_arguments"] = self._saved_arguments
        return super().__exit__(*exc)
