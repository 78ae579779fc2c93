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

Then the run stops and the record the fixed-length run would have made -- Poincare samples of
periods transient .. transient + sampled, the dense record of its last periods, the final
state -- is filled by repeating the last integrated cycle, whole cycles in phase with the
fixed-length periods, so a spectrum of the record sees an exactly periodic signal.

Motion that does not settle keeps the full budget and gives the fixed-length run's record bit
for bit: the samples are the same kernel steps, and if the run has not stopped by the end of
the transient the tangent is restarted there, as the fixed-length run starts it.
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
    reason: str  #: "settled", "budget" or "unbounded"
    poincare: np.ndarray  #: (periods budget, 2m) one sample per period from period 0
    dense: np.ndarray  #: (periods budget * dense_per_period, 2m)
    tangent: np.ndarray
    log_growth: np.ndarray  #: the tangent's log growths so far (a buffer, see ``n_growth``)
    n_growth: int  #: log growths written
    tangent_start: int  #: period the tangent started at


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
    """Integrate from ``z`` (in place) until the motion settles or the budget is spent."""
    from ..analysis.lyapunov import batch_means

    spp, dpp = settings.steps_per_period, settings.dense_per_period
    n_trans, n_samp = settings.transient_periods, settings.sampled_periods
    budget = n_trans + n_samp
    dstride = spp // dpp
    poincare = np.full((budget, z.size), np.nan)
    dense = np.full((budget * dpp, z.size), np.nan)
    start = min(settings.settle_min_periods, n_trans)
    tangent = initial_tangent(z.size) if settings.lyapunov else np.zeros(0)
    n_buffer = max(budget - start, settings.n_lyapunov_max) if settings.lyapunov else 0
    log_growth = np.full(n_buffer, np.nan)
    info = np.zeros(2, dtype=np.int64)
    first_seen: dict[int, float] = {}
    period = 0
    while period < budget:
        stop_at = min(budget, max(period + CHUNK_PERIODS, start + CHUNK_PERIODS))
        if settings.lyapunov and start < n_trans and period < n_trans <= stop_at:
            stop_at = n_trans  # restart the tangent exactly where the fixed-length run starts
        advance(z, period * spp, stop_at * spp, stepper, tau0, system.omega_tau, arrays,
                Record(0, spp, poincare, 0, dstride, dense),
                Tangent(tangent, start * spp, spp, log_growth), settings.bound, info)
        period = stop_at
        if info[0] != STATUS_OK:
            return Settled(int(info[0]), int(info[1]), period, 0, "unbounded", poincare,
                           dense, tangent, log_growth, max(0, period - start), start)
        if period >= start + CHUNK_PERIODS:
            n_growth = period - start
            if settings.lyapunov:
                iv = batch_means(log_growth[:n_growth])
                attracts = bool(iv.high < 0)
                precise = iv.meets(settings.lyapunov_rtol, settings.lyapunov_atol)
                rate = float(np.exp(iv.high)) if attracts else None
            else:
                attracts, precise, rate = False, True, None
            tol = tolerance(dense[max(0, period - MAX_CYCLE) * dpp:period * dpp],
                            settings.settle_rtol)
            lo = max(start, period - 4 * MAX_CYCLE)
            cycle, contracted = find_cycle(poincare[lo:period], tol, first_seen, rate)
            if cycle and (attracts or contracted) and precise:
                return Settled(STATUS_OK, int(info[1]), period, cycle, "settled", poincare,
                               dense, tangent, log_growth, n_growth, start)
        if settings.lyapunov and period == n_trans and start < n_trans:
            # not settled by the end of the transient: from here on the run is the fixed one
            tangent[:] = initial_tangent(z.size)
            log_growth[:] = np.nan
            start = n_trans
    return Settled(STATUS_OK, int(info[1]), period, 0, "budget", poincare, dense, tangent,
                   log_growth, period - start, start)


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
