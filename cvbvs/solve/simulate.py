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
from .integrate import (METHODS, STATUS_OK, Record, Stepper, Tangent, advance,
                        kernel_arguments)
from .settle import initial_tangent, repeat_cycle, run_until_settled
from ..model.system import System, assemble, static_equilibrium
from ..model.profile import Profile, ProfileError, load_profile
from .stability import MIN_STEPS_PER_PERIOD, steps_problem

#: Steps per forcing period of the default method.  Chosen by measurement
#: (benchmarks/integrators.py): see the module docstring of cvbvs.solve.integrate.
DEFAULT_STEPS_PER_PERIOD = 512
STOP_MODES = ("fixed", "settled")
#: why a run stopped: the fixed length, a settled cycle, a stable orbit found by shooting
#: (settings.shooting), the budget of a run that did not settle, or an unbounded motion.
#: The one home of the reasons: a dataset's stop_reason codes are indices into this tuple
#: (append new reasons at the end, so that the codes of earlier files keep their meaning)
STOP_REASONS = ("fixed", "settled", "budget", "unbounded", "shooting")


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
    #: go on advancing the tangent (after the sampled periods, which stay the record) until
    #: the 95 % interval of lambda per period has a half-width <= max(lyapunov_rtol |lambda|,
    #: lyapunov_atol), or lyapunov_max_periods periods in all (None: the sampled periods,
    #: no extension); see cvbvs.analysis.lyapunov.extend_until_precise
    lyapunov_rtol: float = 0.05
    lyapunov_atol: float = 0.01  #: per forcing period: the floor for lambda near 0
    lyapunov_max_periods: int | None = None
    #: "fixed": integrate transient + sampled periods (the reference); "settled": stop once
    #: the stroboscopic samples sit on an attracting period-k cycle (k <= 12) within
    #: settle_rtol of each coordinate's range, after at least settle_min_periods, and fill the
    #: record from that cycle (cvbvs.solve.settle); transient + sampled is then the maximum
    stop: str = "fixed"
    settle_rtol: float = 1e-10
    settle_min_periods: int = 10
    #: stop == "settled" only: after settle_min_periods (and at a cycle the test finds), jump
    #: to the orbit by Newton's method on the period-k map with the monodromy matrix
    #: (cvbvs.solve.shooting), accepted only if stable and approached by the trajectory; its
    #: Floquet multipliers are stored and give lambda exactly (cvbvs.solve.settle)
    shooting: bool = False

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
        for name in ("lyapunov_rtol", "lyapunov_atol"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not 0 <= v < np.inf:
                bad(name, "must be a number >= 0")
        if self.lyapunov_rtol == 0 and self.lyapunov_atol == 0:
            bad("lyapunov_atol", "must be > 0 when lyapunov_rtol is 0 (no tolerance to meet)")
        if self.stop not in STOP_MODES:
            bad("stop", f"must be one of {STOP_MODES}")
        v = self.settle_rtol
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not 0 < v < 1:
            bad("settle_rtol", "must be a number in (0, 1)")
        v = self.settle_min_periods
        if isinstance(v, bool) or not isinstance(v, int) or v < 0:
            bad("settle_min_periods", "must be an integer >= 0")
        if not isinstance(self.shooting, bool):
            bad("shooting", "must be true or false")
        v = self.lyapunov_max_periods
        if v is not None and (isinstance(v, bool) or not isinstance(v, int)
                              or v < self.sampled_periods):
            bad("lyapunov_max_periods", f"must be an integer >= sampled_periods="
                                        f"{self.sampled_periods} or None")

    @property
    def n_dense_periods(self) -> int:
        return self.sampled_periods if self.dense_periods is None else self.dense_periods

    @property
    def n_lyapunov_max(self) -> int:
        """The budget of tangent periods (the sampled ones at least)."""
        return self.sampled_periods if self.lyapunov_max_periods is None \
            else self.lyapunov_max_periods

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
    #: log of the tangent vector's growth over each period from the first sampled one on
    #: (settings.lyapunov): the sampled periods, then as many more as the tolerance needed
    log_growth: np.ndarray = field(default_factory=lambda: np.zeros(0))
    #: overrides of the point whose final state this run started from (None: a fresh start)
    continued_from: dict | None = None
    #: forcing periods the state was integrated over (tangent extension included)
    periods_integrated: int = 0
    stop_reason: str = "fixed"  #: one of STOP_REASONS
    cycle_period: int = 0  #: k of the settled period-k cycle the record repeats (0: none)
    #: Floquet multipliers of the orbit a "shooting" stop accepted (complex, by modulus,
    #: descending; empty otherwise): the eigenvalues of the discrete map's monodromy matrix
    floquet_multipliers: np.ndarray = field(default_factory=lambda: np.zeros(0, complex))

    @property
    def floquet_lyapunov(self) -> float:
        """lambda per forcing period of an accepted orbit, log |mu_1| / k (NaN: none)."""
        mu = self.floquet_multipliers
        if not mu.size or not self.cycle_period:
            return float("nan")
        return float(np.log(np.abs(mu[0])) / self.cycle_period)

    @property
    def lyapunov_per_period(self) -> float:
        """Largest Lyapunov exponent per forcing period (NaN unless settings.lyapunov): the
        mean log growth, or exactly log |mu_1| / k of an orbit accepted by shooting."""
        if self.settings.lyapunov and self.floquet_multipliers.size:
            return self.floquet_lyapunov
        g = self.log_growth
        return float(np.mean(g)) if g.size and np.isfinite(g).all() else float("nan")

    @property
    def lyapunov_interval(self):
        """The batch-means :class:`~cvbvs.analysis.lyapunov.Interval` of lambda per period
        (degenerate, [lambda, lambda], for an orbit accepted by shooting)."""
        from ..analysis.lyapunov import batch_means, exact_interval

        if self.settings.lyapunov and self.floquet_multipliers.size:
            return exact_interval(self.floquet_lyapunov)
        return batch_means(self.log_growth)

    @property
    def lyapunov_tolerance_met(self) -> bool:
        return self.lyapunov_interval.meets(self.settings.lyapunov_rtol,
                                            self.settings.lyapunov_atol)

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
    arrays = kernel_arguments(system)
    if settings.stop == "settled":
        t_start = time.perf_counter()
        settled = run_until_settled(z, system, settings, stepper, arrays, tau0)
        status, last_step = settled.status, settled.last_step
        periods, reason, cycle = settled.periods, settled.reason, settled.cycle
        log_growth = settled.log_growth[:settled.n_growth].copy() if settings.lyapunov \
            else np.zeros(0)
        if settings.lyapunov and status != STATUS_OK:  # as the fixed-length run leaves it
            log_growth = settled.log_growth[:n_samp].copy() \
                if settled.tangent_start == n_trans else np.full(n_samp, np.nan)
        multipliers = settled.orbit.multipliers if settled.orbit is not None \
            and status == STATUS_OK else np.zeros(0, complex)
        if cycle:
            poincare, dense, final_state = repeat_cycle(settled, settings)
        else:
            poincare = settled.poincare[n_trans:]
            dense = settled.dense[dense_start // dstride:]
            final_state = z.copy()
        if (settings.lyapunov and status == STATUS_OK and not cycle
                and settings.n_lyapunov_max > log_growth.size):
            tangent = Tangent(settled.tangent, settled.tangent_start * spp, spp,
                              settled.log_growth)
            log_growth = _extend_tangent(z, periods * spp, tau0, system, stepper, arrays,
                                         settings, tangent, log_growth.size)
            periods += log_growth.size - settled.n_growth
        if progress is not None:
            progress(1.0)
    else:
        record = Record(poincare_start, spp, poincare, dense_start, dstride, dense)
        status, last_step, log_growth, final_state, t_start = _run_fixed(
            z, system, settings, stepper, arrays, tau0, total, record, progress)
        reason, cycle = ("fixed" if status == STATUS_OK else "unbounded"), 0
        multipliers = np.zeros(0, complex)
        periods = n_trans + n_samp + max(0, log_growth.size - n_samp)
    if status != STATUS_OK:
        reason, periods = "unbounded", int(np.ceil(last_step / spp))
    wall = time.perf_counter() - t_start

    poincare_time = tau0 + (n_trans + np.arange(n_samp)) * T
    dense_time = tau0 + dense_start * h + np.arange(n_dense) * dstride * h
    return Result(
        profile=profile, coeffs=system.coeffs, settings=settings, system=system,
        status="ok" if status == STATUS_OK else "unbounded",
        stopped_at_period=None if status == STATUS_OK else last_step / spp,
        poincare=poincare, dense=dense, poincare_time=poincare_time, dense_time=dense_time,
        final_state=final_state, wall_time=wall, steps=int(last_step), overrides=dict(overrides or {}),
        log_growth=log_growth, periods_integrated=int(periods), stop_reason=reason,
        cycle_period=int(cycle), floquet_multipliers=multipliers,
    )


def _run_fixed(z, system, settings, stepper, arrays, tau0, total, record, progress):
    """The fixed-length run (the reference): returns (status, last step, log growths, final
    state, start time)."""
    n_samp = settings.sampled_periods
    if settings.lyapunov:  # renormalised once per period while sampling
        tangent = Tangent(initial_tangent(z.size), record.poincare_start,
                          settings.steps_per_period, np.full(settings.n_lyapunov_max, np.nan))
    else:
        tangent = Tangent.none()
    log_growth = tangent.log_growth

    # Chunks only so that a long run can report progress; each chunk is one kernel call.
    n_chunks = 20 if progress is not None else 1
    edges = np.linspace(0, total, n_chunks + 1).round().astype(np.int64)
    info = np.zeros(2, dtype=np.int64)  # (status, last step reached), written by the kernel
    t_start = time.perf_counter()
    for lo, hi in zip(edges[:-1], edges[1:]):
        # A chunk's last step is recorded again, identically, as the next chunk's first.
        advance(z, lo, hi, stepper, tau0, system.omega_tau, arrays, record, tangent,
                settings.bound, info)
        if info[0] != STATUS_OK:
            break
        if progress is not None:
            progress(hi / total)
    final_state = z.copy()  # the end of the sampled periods, whatever the tangent does next
    if settings.lyapunov and info[0] == STATUS_OK and settings.n_lyapunov_max > n_samp:
        log_growth = _extend_tangent(z, total, tau0, system, stepper, arrays, settings,
                                     tangent, n_samp)
    elif settings.lyapunov and info[0] != STATUS_OK:
        log_growth = log_growth[:n_samp]
    return int(info[0]), int(info[1]), log_growth, final_state, t_start


def _extend_tangent(z, step, tau0, system, stepper, arrays, settings, tangent: Tangent,
                    n_have: int) -> np.ndarray:
    """Advance state and tangent from ``step`` (``n_have`` log growths recorded) until
    lambda's interval meets the settings' tolerance or budget; returns the log growths used.
    Nothing is recorded: the record stays the sampled periods."""
    from ..analysis.lyapunov import extend_until_precise

    spp = settings.steps_per_period
    log_growth = tangent.log_growth
    nothing = Record.nothing(z.size)
    info = np.zeros(2, dtype=np.int64)
    done = {"periods": n_have, "step": step}

    def more(k: int) -> np.ndarray:
        lo, hi = done["step"], done["step"] + k * spp
        advance(z, lo, hi, stepper, tau0, system.omega_tau, arrays, nothing, tangent,
                settings.bound, info)
        first = done["periods"]
        done.update(periods=first + k, step=hi)
        # an unbounded stop leaves the periods not reached NaN, which end the run
        return log_growth[first:first + k]

    used, _, _ = extend_until_precise(log_growth[:n_have], more, rtol=settings.lyapunov_rtol,
                                      atol=settings.lyapunov_atol,
                                      max_n=settings.n_lyapunov_max)
    return used.copy()
