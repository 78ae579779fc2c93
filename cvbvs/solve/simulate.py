"""One parameter point: profile + overrides + run settings -> :class:`Result`.

>>> from cvbvs import simulate
>>> res = simulate("literal", kbN=1.0e12, omega=1.95, transient_periods=50, sampled_periods=20)
>>> res.status, res.poincare.shape
('ok', (20, 8))
"""

from __future__ import annotations

import time
from dataclasses import asdict, dataclass, field, fields
from typing import Any, Callable

import numpy as np

from ..model.dimensionless import OVERRIDABLE, Coefficients, coefficients
from .integrate import METHODS, STATUS_OK, Stepper, integrate_steps, kernel_arguments
from ..model.system import System, assemble, static_equilibrium
from ..model.profile import Profile, ProfileError, load_profile
from .stability import MIN_STEPS_PER_PERIOD, steps_problem

#: Steps per forcing period of the default method.  Chosen by measurement
#: (benchmarks/integrators.py): see the module docstring of cvbvs.solve.integrate.
DEFAULT_STEPS_PER_PERIOD = 512


@dataclass(frozen=True)
class RunSettings:
    """How one point is integrated.  Every field is recorded in the output's provenance."""

    #: forcing periods discarded before sampling.  The literal profile's slowest mode decays
    #: by e^-1.5 (omega = 3.15) to e^-4.8 (omega = 1.07) per period, so after 200 a transient
    #: is below 1e-100 of where it started (the pipeline's config uses the same defaults)
    transient_periods: int = 200
    sampled_periods: int = 200  #: forcing periods sampled (Poincare: one sample each)
    steps_per_period: int = DEFAULT_STEPS_PER_PERIOD
    dense_per_period: int = 16  #: dense record samples per period (divides steps_per_period)
    dense_periods: int | None = None  #: last periods kept densely (None: all sampled)
    method: str = "etdrk4"  #: "etdrk4" or "rk4"
    initial: str = "static"  #: "static" (equilibrium at rest), "zero", or "given"
    initial_state: tuple[float, ...] | None = None  #: z0 when initial == "given"
    poincare_phase: float = 0.0  #: forcing phase of the samples, in periods, [0, 1)
    bound: float = 1.0  #: |displacement|/L beyond which the motion is called unbounded
    lyapunov: bool = False  #: also advance a tangent vector over the sampled periods

    def __post_init__(self):
        def bad(name, why):
            raise ProfileError(f"settings.{name}: {why}, got {getattr(self, name)!r}")

        for name in ("transient_periods", "sampled_periods", "steps_per_period",
                     "dense_per_period"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, int) or v < (0 if name ==
                                                                    "transient_periods" else 1):
                bad(name, "must be a positive integer")
        if self.steps_per_period < MIN_STEPS_PER_PERIOD:
            bad("steps_per_period", f"must be >= {MIN_STEPS_PER_PERIOD} (the forcing period "
                                    f"must be resolved)")
        if self.steps_per_period % self.dense_per_period:
            bad("dense_per_period", f"must divide steps_per_period={self.steps_per_period}")
        if self.dense_periods is not None and not (
                isinstance(self.dense_periods, int) and 0 <= self.dense_periods
                <= self.sampled_periods):
            bad("dense_periods", "must be an integer in [0, sampled_periods] or None")
        if self.method not in METHODS:
            bad("method", f"must be one of {METHODS}")
        if self.initial not in ("static", "zero", "given"):
            bad("initial", "must be 'static', 'zero' or 'given'")
        if (self.initial == "given") != (self.initial_state is not None):
            bad("initial_state", "is required exactly when initial == 'given'")
        if not 0.0 <= self.poincare_phase < 1.0:
            bad("poincare_phase", "must lie in [0, 1)")
        if not self.bound > 0:
            bad("bound", "must be > 0")
        if not isinstance(self.lyapunov, bool):
            bad("lyapunov", "must be true or false")

    @property
    def n_dense_periods(self) -> int:
        return self.sampled_periods if self.dense_periods is None else self.dense_periods

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


SETTING_NAMES = tuple(f.name for f in fields(RunSettings))


def run_settings(mapping: dict[str, Any]) -> RunSettings:
    """RunSettings from a plain mapping (a job's JSON); an unknown key is named."""
    for key in mapping:
        if key not in SETTING_NAMES:
            raise ProfileError(f"settings.{key}: unknown run setting (allowed: "
                               f"{list(SETTING_NAMES)})")
    return RunSettings(**mapping)


@dataclass
class Result:
    """The outcome of one point.  Arrays hold the state z = (q, q'), q = (y1, y2, y_b1..y_bn).

    After an ``unbounded`` stop the samples not reached are NaN.
    """

    profile: Profile
    coeffs: Coefficients
    settings: RunSettings
    system: System
    status: str  #: "ok" or "unbounded"
    stopped_at_period: float | None  #: forcing periods integrated when an unbounded run stopped
    poincare: np.ndarray  #: (sampled_periods, 2m), one sample per forcing period
    dense: np.ndarray  #: (n_dense_periods * dense_per_period, 2m)
    poincare_time: np.ndarray  #: tau of each Poincare sample
    dense_time: np.ndarray
    final_state: np.ndarray  #: z at the end (for continuation)
    wall_time: float  #: seconds spent in the kernel
    steps: int  #: integration steps taken
    overrides: dict = field(default_factory=dict)
    #: log of the tangent vector's growth over each sampled period (settings.lyapunov)
    log_growth: np.ndarray = field(default_factory=lambda: np.zeros(0))
    #: overrides of the point whose final state this run started from (None: a fresh start)
    continued_from: dict | None = None

    @property
    def lyapunov_per_period(self) -> float:
        """Largest Lyapunov exponent per forcing period (NaN unless settings.lyapunov)."""
        g = self.log_growth
        return float(np.mean(g)) if g.size and np.isfinite(g).all() else float("nan")

    @property
    def lyapunov_per_tau(self) -> float:
        """Largest Lyapunov exponent per unit of dimensionless time tau."""
        return self.lyapunov_per_period / self.system.period

    @property
    def m(self) -> int:
        return self.system.m

    def beam_displacement(self, x, which: str = "dense") -> np.ndarray:
        """y_b(x, tau) on the dense (or Poincare) record; shape (time,) + shape(x)."""
        z = self.dense if which == "dense" else self.poincare
        return self.system.beam_displacement(z[:, 2:self.m], x)


def _initial_state(system: System, settings: RunSettings) -> np.ndarray:
    m = system.m
    if settings.initial == "given":
        z0 = np.asarray(settings.initial_state, dtype=float)
        if z0.shape != (2 * m,):
            raise ProfileError(f"settings.initial_state: expected {2 * m} numbers, got "
                               f"{z0.shape}")
        return z0.copy()
    z0 = np.zeros(2 * m)
    if settings.initial == "static":
        z0[:m] = static_equilibrium(system)
    return z0


def split_arguments(kwargs: dict[str, Any]) -> tuple[dict[str, Any], dict[str, Any]]:
    """Split ``simulate``'s keyword arguments into (dimensionless overrides, settings)."""
    overrides, settings = {}, {}
    for key, value in kwargs.items():
        if key in OVERRIDABLE:
            overrides[key] = value
        elif key in SETTING_NAMES:
            settings[key] = value
        else:
            raise ProfileError(f"{key!r}: neither a parameter override {list(OVERRIDABLE)} nor "
                               f"a run setting {list(SETTING_NAMES)}")
    return overrides, settings


def simulate(profile: Profile | str | dict, settings: RunSettings | None = None, *,
             progress: Callable[[float], None] | None = None, **kwargs: Any) -> Result:
    """Simulate one parameter point.

    ``profile``: a :class:`Profile`, a built-in name or a YAML path.  Keyword arguments are
    dimensionless overrides (kbN, kbL, mu, fp, f0, omega, b, x0, dx, n_modes) or fields of
    :class:`RunSettings`.  ``progress(fraction)`` is called between chunks of the run.
    """
    profile = load_profile(profile)
    overrides, setting_kwargs = split_arguments(kwargs)
    if settings is None:
        settings = RunSettings(**setting_kwargs)
    elif setting_kwargs:
        settings = RunSettings(**{**settings.to_dict(), **setting_kwargs})
    coeffs = coefficients(profile, **overrides)
    system = assemble(coeffs)
    return run(system, settings, profile=profile, overrides=overrides, progress=progress)


def run(system: System, settings: RunSettings, *, profile: Profile | None = None,
        overrides: dict | None = None, z0: np.ndarray | None = None,
        progress: Callable[[float], None] | None = None) -> Result:
    """Integrate an assembled system (``z0`` overrides the settings' initial state).

    Refuses (:class:`ProfileError`) a step that is linearly unstable for the method at this
    point: its blow-up would be recorded as the physical result ``unbounded``.  Every entry
    point (``simulate``, ``cvbvs point`` and ``batch``, the pipeline's jobs) comes through
    here; the pipeline also checks it at configuration time, before any job.
    """
    spp = settings.steps_per_period
    T = system.period
    h = T / spp
    tau0 = settings.poincare_phase * T
    stepper = Stepper.build(system, h, settings.method)
    problem = steps_problem(system, settings.method, spp, stepper)
    if problem:
        raise ProfileError(f"settings.steps_per_period: {problem}")
    z = _initial_state(system, settings) if z0 is None else np.array(z0, dtype=float)

    n_trans, n_samp = settings.transient_periods, settings.sampled_periods
    dstride = spp // settings.dense_per_period
    n_dense = settings.n_dense_periods * settings.dense_per_period
    total = (n_trans + n_samp) * spp
    poincare_start = n_trans * spp
    dense_start = (n_trans + n_samp - settings.n_dense_periods) * spp
    poincare = np.full((n_samp, z.size), np.nan)
    dense = np.full((n_dense, z.size), np.nan)
    args = kernel_arguments(system)
    method = METHODS.index(settings.method)
    if settings.lyapunov:
        # a fixed, generic initial perturbation (reproducible; any direction not orthogonal
        # to the leading Lyapunov vector works)
        tangent = np.random.default_rng(20161025).standard_normal(z.size)
        tangent /= np.linalg.norm(tangent)
        log_growth = np.full(n_samp, np.nan)
    else:
        tangent, log_growth = np.zeros(0), np.zeros(0)

    # Chunks only so that a long run can report progress; each chunk is one kernel call.
    n_chunks = 20 if progress is not None else 1
    edges = np.linspace(0, total, n_chunks + 1).round().astype(np.int64)
    info = np.zeros(2, dtype=np.int64)  # (status, last step reached), written by the kernel
    t_start = time.perf_counter()
    for lo, hi in zip(edges[:-1], edges[1:]):
        # A chunk's last step is recorded again, identically, as the next chunk's first.
        integrate_steps(z, int(lo), int(hi), h, tau0, system.omega_tau, method, stepper.lin,
                        *args, poincare_start, spp, poincare, dense_start, dstride, dense,
                        float(settings.bound), info, tangent, poincare_start, spp, log_growth)
        if info[0] != STATUS_OK:
            break
        if progress is not None:
            progress(hi / total)
    wall = time.perf_counter() - t_start

    poincare_time = tau0 + (n_trans + np.arange(n_samp)) * T
    dense_time = tau0 + dense_start * h + np.arange(n_dense) * dstride * h
    return Result(
        profile=profile, coeffs=system.coeffs, settings=settings, system=system,
        status="ok" if info[0] == STATUS_OK else "unbounded",
        stopped_at_period=None if info[0] == STATUS_OK else info[1] / spp,
        poincare=poincare, dense=dense, poincare_time=poincare_time, dense_time=dense_time,
        final_state=z, wall_time=wall, steps=int(info[1]), overrides=dict(overrides or {}),
        log_growth=log_growth,
    )

