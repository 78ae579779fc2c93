"""Runs that stop when the motion has settled (``RunSettings.stop == "settled"``).

The state is integrated in chunks of whole periods.  After each chunk the stroboscopic samples
are tested for a period-k cycle, k = 1 .. :data:`MAX_CYCLE`, coordinate by coordinate against
its oscillation range over the last :data:`MAX_CYCLE` periods of the dense record (a period-1
Poincare sample has no range of its own):

* the cycle differences e_c = max |P[n] - P[n - k]| / tol over the c-th last cycle are at
  most 1, with tol = settle_rtol x the coordinate's range + NOISE_FLOOR x the largest range
  of its half of the state, and so is the distance to the limit they imply: e_0 r / (1 - r)
  with the contraction r = e_0 / e_1 per cycle (at the rounding floor, e_0 <= 0.1, e_0
  itself);
* the cycle attracts: the tangent's growth is negative (the upper end of lambda's interval
  < 0; its exponential is then the contraction per period used above), or the cycle
  differences contracted by at least ATTRACTION since the first test of the same k;
* with a tangent, lambda's interval meets its tolerance (lyapunov_rtol / lyapunov_atol).
  The tangent starts at the first test that finds a cycle (before, lambda is of no use to
  the test) or at the end of the transient, where the fixed-length run starts it.

Then the run stops and the record the fixed-length run would have made -- Poincare samples of
periods transient .. transient + sampled, the dense record of its last periods, the final
state -- is filled by repeating the last integrated cycle, whole cycles in phase with the
fixed-length periods, so a spectrum of the record sees an exactly periodic signal.

Motion that does not settle keeps the full budget and gives the fixed-length run's record bit
for bit: the samples are the same kernel steps, and if the run has not stopped by the end of
the transient the tangent is restarted there, as the fixed-length run starts it.

With ``settings.shooting`` the run also jumps to the orbit (:mod:`cvbvs.solve.shooting`) where
decay is slow or lambda's interval would take long to meet its tolerance: at
settle_min_periods it tries Newton on the period-1 map (and on the period-2 map if the
period-1 orbit has a multiplier below -1, a flip), and at a test whose cycle k is found but
not yet accepted, on the period-k map (each k once per kind of attempt).  The orbit is
accepted only when

* Newton converged (residual and correction within :func:`tolerance` at settle_rtol),
* every Floquet multiplier lies inside the unit circle, and
* the integrated trajectory contracts towards it: its last sample lies within the tolerance
  of the orbit, or the distance of its samples of the orbit's phase falls in each of the
  last :data:`CONTRACTION_CYCLES` cycles by at least half the linearised rate, to at most
  (1 + |mu_1|^k) / 2 of the cycle before, measured in the orbit's Floquet coordinates (the
  eigenvectors of the monodromy matrix, where the linearised map shrinks every coordinate,
  the whole distance by |mu_1|^k or more per cycle; the plain distance of a lightly damped
  complex pair oscillates), and the trajectory is where the linearisation holds: near the
  orbit (:data:`LINEAR_REGIME`), or moving as the linearisation says -- each of those
  cycles' offset is the one before times the multipliers, to within half the linear
  contraction (:func:`follows_linearisation`).  A stable orbit that the trajectory does not
  yet approach so is tested again at every later test, without a new Newton search (the
  trajectory may still be in its non-linear transient).

Then one whole cycle is integrated from the orbit's state (the run's own steps: the record is
never made of samples that were not integrated), the record repeats it as above, the run's
reason is "shooting", and lambda is log |mu_1| / k, exact (no interval to meet).  An orbit not
accepted changes nothing: the run goes on from the state it had, bit for bit.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .integrate import STATUS_OK, Record, Tangent, advance

MAX_CYCLE = 12  #: longest cycle looked for, in forcing periods
CHUNK_PERIODS = 12  #: periods integrated between two tests
ROUNDING_FLOOR = 0.1  #: e_0 <= this (in tolerances): no contraction left to measure
ATTRACTION = 100.0  #: contraction of the cycle differences that counts as attraction
#: added to each coordinate's tolerance, as a fraction of the largest range of its half of
#: the state: the rounding noise of the samples.  Measured: on a literal-profile period-1
#: value (kbN = 1.045475e12, omega = 1.95) the samples of the fixed-length run wander by
#: 4e-11 of the largest velocity range from period to period (2e-7 of the range of the
#: smallest velocity coordinate, which no tolerance relative to its own range could meet)
NOISE_FLOOR = 1e-9
#: cycles over which the distance to a shot orbit must fall (see the module docstring)
CONTRACTION_CYCLES = 3
#: ... and where that fall counts: with the latest sample within LINEAR_REGIME / settle_rtol
#: of the orbit in units of the orbit's tolerance (about 1e-4 of each coordinate's range plus
#: 1e-3 of the largest range of its half), where the linearisation holds, or farther where
#: the trajectory is seen to follow the linearisation (:func:`follows_linearisation`).  A
#: fall alone is no evidence: far from the orbit a chaotic trajectory beside a coexisting
#: stable orbit shrinks its distance three cycles running by chance, and with the orbit
#: tested again at every test such a chance comes (measured on map-diag-f0, omega = 0.5,
#: f0 = 4.498e-4: accepted at period 298 while the fixed-length run is chaotic, lambda =
#: +0.69 per period).  Nearness alone cost the slowly decaying cells their shooting: a
#: literal-profile cell at omega = 315 (fp = 0.031) decays by ~1 % per period and is 2.3e-2
#: of its range from its orbit at the first test, so it ran its whole budget (1 400
#: periods, 1.2 s) where following the linearisation accepts the orbit at period 11
#: (0.02 s; the samples of a 4 000-period fixed-length run agree to 9e-13 of the range).
LINEAR_REGIME = 1e-4
#: Newton steps of one shooting attempt inside a settled run.  Measured: a literal-profile
#: paper value is within the tolerance of its orbit after 10 periods (0 steps: one Jacobian
#: evaluation); the diagnostic profile's default point, still in its non-linear transient
#: there, takes 8.  More would mostly be spent on motion that has no stable orbit there
SHOOT_MAX_ITER = 8


def initial_tangent(n: int) -> np.ndarray:
    """A fixed, generic initial perturbation (reproducible; any direction not orthogonal to
    the leading Lyapunov vector works)."""
    tangent = np.random.default_rng(20161025).standard_normal(n)
    return tangent / np.linalg.norm(tangent)


@dataclass
class Settled:
    """What a settled-mode run integrated (arrays of every period from the start)."""

    status: int  #: the kernel's status
    last_step: int  #: last step reached
    periods: int  #: periods integrated
    cycle: int  #: period k of the settled cycle (0: none)
    reason: str  #: "settled", "shooting", "budget" or "unbounded"
    poincare: np.ndarray  #: (periods budget, 2m) one sample per period from period 0
    dense: np.ndarray  #: (periods budget * dense_per_period, 2m)
    tangent: np.ndarray
    log_growth: np.ndarray  #: the tangent's log growths so far (a buffer, see ``n_growth``)
    n_growth: int  #: log growths written
    tangent_start: int  #: period the tangent started at
    orbit: object = None  #: the accepted :class:`~cvbvs.solve.shooting.Orbit` ("shooting")


def tolerance(dense: np.ndarray, rtol: float) -> np.ndarray:
    """Each coordinate's tolerance: ``rtol`` times its range over ``dense``, plus NOISE_FLOOR
    times the largest range of its half of the state (displacements or velocities)."""
    rng = np.ptp(dense, axis=0)
    m = rng.size // 2
    tol = rtol * rng
    for half in (slice(0, m), slice(m, None)):
        tol[half] += NOISE_FLOOR * rng[half].max(initial=0.0)
    return np.where(tol > 0, tol, np.finfo(float).tiny)


def cycle_differences(samples: np.ndarray, tol: np.ndarray, k: int, cycles: int = 3
                      ) -> np.ndarray:
    """e_c, c = 0 (latest) .. cycles - 1: the largest |P[n] - P[n - k]| / tol over the n
    of the c-th last cycle of ``samples`` (needs (cycles + 1) k samples)."""
    n = samples.shape[0]
    d = np.abs(samples[n - cycles * k:] - samples[n - (cycles + 1) * k:n - k]) / tol
    return d.reshape(cycles, k, -1).max(axis=(1, 2))[::-1]


def find_cycle(samples: np.ndarray, tol: np.ndarray, first_seen: dict[int, float],
               rate: float | None = None) -> tuple[int, bool]:
    """The smallest k whose cycle is settled within ``tol`` (0: none), and whether its
    differences contracted by ATTRACTION since ``first_seen[k]`` (updated in place: e_0 at the
    first test of each k).

    ``rate``: the contraction per period if known (exp of the upper end of lambda's interval);
    else it is measured as e_0 / e_1 per cycle, which at the rounding floor is noise (there
    e_0 <= ROUNDING_FLOOR counts as the distance)."""
    for k in range(1, MAX_CYCLE + 1):
        if samples.shape[0] < 4 * k:
            break
        e0, e1, _ = cycle_differences(samples, tol, k)
        first_seen.setdefault(k, max(e0, e1))
        if not e0 <= 1:
            continue
        if rate is not None:
            r = rate**k
        elif e0 <= ROUNDING_FLOOR:
            r = 0.0
        else:
            r = e0 / e1 if e1 > 0 else np.inf
        distance = e0 * r / (1 - r) if r < 1 else np.inf
        if max(e0, distance) <= 1:
            return k, first_seen[k] >= ATTRACTION * max(e0, 1e-300)
    return 0, False


def run_until_settled(z, system, settings, stepper, arrays, tau0) -> Settled:
    """Integrate from ``z`` (in place) until the motion settles or the budget is spent.

    The tangent (``settings.lyapunov``) runs from the end of the transient, as in the
    fixed-length run, or from the first test in the transient that finds a cycle, whichever
    comes first: before a cycle is found lambda is of no use to the test, and a run that
    never settles (chaos, a slow transient) would pay for a second trajectory all through its
    transient.  Such a run is the fixed-length run bit for bit."""
    from ..analysis.lyapunov import batch_means

    spp, dpp = settings.steps_per_period, settings.dense_per_period
    n_trans, n_samp = settings.transient_periods, settings.sampled_periods
    budget = n_trans + n_samp
    dstride = spp // dpp
    poincare = np.full((budget, z.size), np.nan)
    dense = np.full((budget * dpp, z.size), np.nan)
    start = min(settings.settle_min_periods, n_trans)  # the first test's samples begin here
    tangent_start = n_trans  # moved forward to the first test that finds a cycle
    tangent = initial_tangent(z.size) if settings.lyapunov else np.zeros(0)
    n_buffer = max(budget - start, settings.n_lyapunov_max) if settings.lyapunov else 0
    log_growth = np.full(n_buffer, np.nan)
    info = np.zeros(2, dtype=np.int64)
    first_seen: dict[int, float] = {}
    shooter = _Shooter(system, settings, stepper, tau0, poincare, dense) \
        if settings.shooting else None

    def grown(period):  # log growths written by the end of ``period``
        return max(0, period - tangent_start)

    period = 0
    while period < budget:
        stop_at = min(budget, max(period + CHUNK_PERIODS, start + CHUNK_PERIODS))
        if settings.lyapunov and start < n_trans and period < n_trans < stop_at:
            stop_at = n_trans  # start the tangent exactly where the fixed-length run starts
        if shooter is not None and period < start:
            stop_at = min(stop_at, start)  # the first shot: after the short transient
        advance(z, period * spp, stop_at * spp, stepper, tau0, system.omega_tau, arrays,
                Record(0, spp, poincare, 0, dstride, dense),
                Tangent(tangent, tangent_start * spp, spp, log_growth), settings.bound, info)
        period = stop_at
        if info[0] != STATUS_OK:
            return Settled(int(info[0]), int(info[1]), period, 0, "unbounded", poincare,
                           dense, tangent, log_growth, grown(period), tangent_start)
        if shooter is not None and period == start:
            orbit = shooter.first(z, period)
            if orbit is not None:
                return shooter.settled(orbit, z, period, tangent, log_growth, tangent_start)
        if period >= start + CHUNK_PERIODS:
            n_growth = grown(period)
            if not settings.lyapunov:
                attracts, precise, rate = False, True, None
            elif n_growth >= CHUNK_PERIODS:
                iv = batch_means(log_growth[:n_growth])
                attracts = bool(iv.high < 0)
                precise = iv.meets(settings.lyapunov_rtol, settings.lyapunov_atol)
                rate = float(np.exp(iv.high)) if attracts else None
            else:  # no tangent yet, or too short a one
                attracts, precise, rate = False, False, None
            tol = tolerance(dense[max(0, period - MAX_CYCLE) * dpp:period * dpp],
                            settings.settle_rtol)
            lo = max(start, period - 4 * MAX_CYCLE)
            cycle, contracted = find_cycle(poincare[lo:period], tol, first_seen, rate)
            if cycle and (attracts or contracted) and precise:
                return Settled(STATUS_OK, int(info[1]), period, cycle, "settled", poincare,
                               dense, tangent, log_growth, n_growth, tangent_start)
            if shooter is not None:
                orbit = shooter.at_test(z, period, cycle)
                if orbit is not None:
                    return shooter.settled(orbit, z, period, tangent, log_growth,
                                           tangent_start)
            if cycle and settings.lyapunov and period < tangent_start:
                tangent_start = period  # lambda from here on, for the cycle's acceptance
        if settings.lyapunov and period == n_trans and tangent_start < n_trans:
            # not settled by the end of the transient: from here on the run is the fixed one
            tangent[:] = initial_tangent(z.size)
            log_growth[:] = np.nan
            tangent_start = n_trans
    return Settled(STATUS_OK, int(info[1]), period, 0, "budget", poincare, dense, tangent,
                   log_growth, grown(period), tangent_start)


class _Shooter:
    """The shooting attempts of one settled run (module docstring): which were made, and the
    acceptance test of an orbit against the run's integrated samples."""

    def __init__(self, system, settings, stepper, tau0, poincare, dense):
        from .shooting import PeriodMap

        self.map = PeriodMap.for_run(system, settings, stepper)
        self.settings = settings
        self.poincare, self.dense = poincare, dense
        self.tried: set[int] = set()  #: k of the cycle-test attempts made
        #: stable orbits found but not yet approached: checked again at every test (the
        #: trajectory may still be in its non-linear transient), no new Newton needed
        self.pending: list = []

    def first(self, z, period):
        """The attempt after the short transient: k = 1, and 2 after a flip of the first."""
        orbit, found = self._attempt(z, period, 1)
        if orbit is None and found is not None and found.converged and found.multipliers.size \
                and found.multipliers[0].real < -1 and abs(found.multipliers[0].imag) == 0:
            orbit, _ = self._attempt(z, period, 2)
        return orbit

    def at_test(self, z, period, k):
        """At a test of the cycles: an orbit found before that the trajectory now approaches,
        else the attempt at the cycle k the test found (once per k; k = 0: none)."""
        for orbit in self.pending:
            if self._fits(orbit, period) and self._contracting(orbit, z, period):
                return orbit
        if not k or k in self.tried:
            return None
        self.tried.add(k)
        return self._attempt(z, period, k)[0]

    def _fits(self, orbit, period) -> bool:
        """Are there samples to test ``orbit`` against, and room for its cycle?"""
        k = orbit.periods
        return CONTRACTION_CYCLES * k <= period and period + k <= self.poincare.shape[0]

    def _attempt(self, z, period, k):
        """(the accepted orbit or None, the orbit Newton found or None)."""
        from .shooting import shoot

        if not CONTRACTION_CYCLES * k <= period <= self.poincare.shape[0] - k:
            return None, None
        orbit = shoot(self.map, z, k, tol=self.settings.settle_rtol,
                      max_iter=SHOOT_MAX_ITER, start_period=period)
        if not (orbit.converged and orbit.stable):
            return None, orbit
        orbit = self._least_period(orbit, period)
        if not self._contracting(orbit, z, period):
            self.pending.append(orbit)
            return None, orbit
        return orbit, orbit

    def _least_period(self, orbit, period):
        """The orbit at its least period: a fixed point of P^k is one of P^d for the smallest
        divisor d of k whose points repeat within the tolerance (a period-2 orbit solves the
        period-10 map the cycle test may suggest first); then shot again at d (from a state
        already on it, so one Jacobian of d periods: its own multipliers)."""
        from .shooting import shoot

        k = orbit.periods
        if k == 1:
            return orbit
        points = self.map(orbit.state, k, dense_per_period=1, start_period=period).dense
        for d in range(1, k):
            if k % d == 0 and np.max(np.abs(points[d] - points[0]) / orbit.scale) <= 1:
                again = shoot(self.map, orbit.state, d, tol=self.settings.settle_rtol,
                              max_iter=SHOOT_MAX_ITER, start_period=period)
                return again if again.converged and again.stable else orbit
        return orbit

    def _contracting(self, orbit, z, period) -> bool:
        """Does the run's trajectory approach ``orbit`` (module docstring)?"""
        k, scale = orbit.periods, orbit.scale
        offsets = [(self.poincare[period - c * k] if c else z) - orbit.state
                   for c in range(CONTRACTION_CYCLES + 1)]  # latest first
        scaled = np.array(offsets) / scale
        if np.max(np.abs(scaled[0])) <= 1:
            return True
        multipliers, vectors = np.linalg.eig(orbit.monodromy * (1 / scale)[:, None]
                                             * scale[None, :])
        try:
            floquet = np.linalg.solve(vectors, scaled.T.astype(complex))
        except np.linalg.LinAlgError:
            return False
        distance = np.linalg.norm(floquet, axis=0)
        # linearised, each cycle shrinks it by at most |mu_1|^k: ask for half that decay
        allowed = 0.5 * (1 + np.abs(orbit.multipliers[0]) ** k)
        with np.errstate(divide="ignore", invalid="ignore"):
            ratios = distance[:-1] / distance[1:]
        if not (np.all(np.isfinite(ratios)) and np.all(ratios <= allowed)):
            return False
        if np.max(np.abs(scaled[0])) * self.settings.settle_rtol <= LINEAR_REGIME:
            return True  # near the orbit, where the linearisation holds
        return bool(np.all(follows_linearisation(floquet, multipliers)))

    def settled(self, orbit, z, period, tangent, log_growth, start) -> Settled:
        """One cycle integrated from the orbit into the run's record, and the run's end."""
        k, spp = orbit.periods, self.map.steps_per_period
        dpp = self.settings.dense_per_period
        z[:] = orbit.state
        info = np.zeros(2, dtype=np.int64)
        advance(z, period * spp, (period + k) * spp, self.map.stepper, self.map.tau0,
                self.map.system.omega_tau, self.map.arrays,
                Record(0, spp, self.poincare, 0, spp // dpp, self.dense), Tangent.none(),
                self.settings.bound, info)
        return Settled(int(info[0]), int(info[1]), period + k, k, "shooting", self.poincare,
                       self.dense, tangent, log_growth, max(0, period - start), start,
                       orbit=orbit)


def follows_linearisation(floquet: np.ndarray, multipliers: np.ndarray) -> np.ndarray:
    """For each cycle of ``floquet`` (a trajectory's offsets from an orbit at the orbit's
    phase, in its Floquet coordinates: a column per cycle, latest first) but the oldest: is
    its offset the one before times the orbit's ``multipliers`` (the linearised map, diagonal
    in these coordinates), to within half the linear contraction, (1 - |mu_1|) / 2 of the
    distance?  Where it is, what the linearisation leaves out is smaller than what it
    contracts, and the offset shrinks to at most (1 + |mu_1|) / 2 of the one before; a
    trajectory that passes near the orbit on a chaotic attractor moves otherwise."""
    predicted = multipliers[:, None] * floquet[:, 1:]
    remainder = np.linalg.norm(floquet[:, :-1] - predicted, axis=0)
    margin = 0.5 * (1 - np.max(np.abs(multipliers)))
    return remainder <= margin * np.linalg.norm(floquet[:, 1:], axis=0)


def repeat_cycle(settled: Settled, settings) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The fixed-length record (Poincare samples, dense record, final state) from the last
    integrated cycle, in phase with the fixed-length periods."""
    k, end, dpp = settled.cycle, settled.periods, settings.dense_per_period
    n_trans, n_samp = settings.transient_periods, settings.sampled_periods
    first = end - k  # period of the cycle's first sample
    cyc = settled.poincare[first:end]
    poincare = cyc[(n_trans + np.arange(n_samp) - first) % k]
    dense_cyc = settled.dense[first * dpp:end * dpp]
    dense_first = n_trans + n_samp - settings.n_dense_periods
    idx = ((dense_first - first) % k) * dpp + np.arange(settings.n_dense_periods * dpp)
    dense = dense_cyc[idx % (k * dpp)]
    final = cyc[(n_trans + n_samp - first) % k].copy()
    return poincare, dense, final


def record_deviation(fixed: np.ndarray, samples: np.ndarray, fixed_dense: np.ndarray, k: int
                     ) -> dict[str, np.ndarray]:
    """How far ``samples`` lie from a fixed-length run's samples ``fixed``, per coordinate:
    "range": max |difference| / the coordinate's range over ``fixed_dense``; "own": max
    |difference| / the fixed run's own spread on a period-k cycle, the largest range of its
    samples of one phase (its rounding noise; <= 1: inside the band the fixed run wanders
    in); "half": max |difference| / the largest range of the coordinate's half of the state
    (displacements or velocities).  NaN-free inputs."""
    diff = np.abs(samples - fixed).max(axis=0)
    rng = np.ptp(fixed_dense, axis=0)
    m = rng.size // 2
    half = np.r_[np.full(m, rng[:m].max()), np.full(rng.size - m, rng[m:].max())]
    own = np.max([np.ptp(fixed[j::k], axis=0) for j in range(min(k, fixed.shape[0]))], axis=0)
    with np.errstate(divide="ignore", invalid="ignore"):
        return {"range": np.where(diff == 0, 0.0, diff / rng),
                "own": np.where(diff == 0, 0.0, diff / own),
                "half": np.where(diff == 0, 0.0, diff / half)}
