"""Largest Lyapunov exponent(s) by the Benettin algorithm: the estimate and its convergence
diagnostic from the log growth factors the CVBVS kernel records (:func:`from_log_growth`).
The algorithm for any system, :func:`benettin`, lives with the tests that check this one
against published exponents (tests/benettin.py).

Benettin, Galgani, Giorgilli & Strelcyn, Meccanica 15 (1980) 9-30: advance the state together
with tangent vectors (the linearised flow), and every ``renorm_interval`` replace the tangent
vectors by an orthonormal basis of their span (Gram-Schmidt, here a QR factorisation; for one
vector, division by its norm).  The exponent is the mean of the logarithmic growth factors per
unit time.

The system enters only through a callable

    advance(state, tangent, duration) -> (state, tangent)

which integrates the state and the tangent vector(s) (shape (n,) or (n, k)) over ``duration``
(a multiple of the renormalisation interval).  ``state`` is opaque here: a vector, a (t, x) pair
or whatever the CVBVS kernel needs.

Precision: the estimate is the mean of the log growths g_1 .. g_N of the renormalisation
intervals, and its standard error comes from **non-overlapping batch means**
(:func:`batch_means`): b = floor(sqrt(N)) consecutive g_i per batch, a = floor(N / b)
batches (the N - a b earliest g_i, the least settled tangent, are left out of the batches but
not of the mean), sigma^2 = b * var(batch means) estimates the asymptotic variance of the
sum, and se = sigma / sqrt(N).  The sqrt(N) rule is Flegal & Jones (Ann. Statist. 38, 2010,
1034-1070): batches must grow so that their means decorrelate (the g_i of a chaotic flow are
correlated over a few intervals), and their number must grow so that sigma^2 settles; b ~
N^(1/2) makes the estimator consistent with both errors of the same order.  The confidence
interval is mean +- t_{a-1} se (Student t with a - 1 degrees of freedom; at least
:data:`MIN_BATCHES` batches, else NaN).

Adaptive length (:func:`extend_until_precise`): go on renormalising until the half-width of
the interval is at most max(rtol |lambda|, atol) -- the absolute floor because a relative
tolerance cannot be met at lambda = 0 -- or a budget runs out (fixed-width stopping, Jones,
Haran, Caffo & Neath, JASA 101, 2006, 1537-1547; checked after each 25 % growth of the run,
so few looks bias the interval little).

Convergence diagnostic, kept besides: the running estimate after every renormalisation; its
drift is max - min of the running estimate over the last half of the run.  ``converged`` is
True when the drift is below ``drift_atol + drift_rtol |lambda|`` (defaults: 0.01 per forcing
period when a period is given, else 0.01 per unit time; drift_rtol 0.05).  A periodic orbit
with a neutral direction (an autonomous flow, a quasi-periodic torus) converges slowly, like
log(t)/t: judge "approximately zero" with that in mind.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from statistics import NormalDist
from typing import Any, Callable

import numpy as np

CONFIDENCE = 0.95  #: level of every Lyapunov confidence interval
#: fewest batches of an interval: the t quantile of t_quantile is exact to 4e-4 from 4 degrees
#: of freedom on, and fewer batches give no usable variance
MIN_BATCHES = 5
#: the adaptive run grows by this fraction of its length between two checks (at least
#: MIN_EXTENSION intervals)
GROWTH = 0.25
MIN_EXTENSION = 20


def t_quantile(p: float, dof: int) -> float:
    """Quantile p of Student's t with ``dof`` degrees of freedom: the Cornish-Fisher expansion
    in 1/dof of Abramowitz & Stegun 26.7.5 (relative error < 4e-4 for p <= 0.975 and dof >=
    4, < 1e-6 from dof = 10; numpy and the standard library only, so a per-value job need not
    import scipy)."""
    z = NormalDist().inv_cdf(p)
    g1 = (z**3 + z) / 4
    g2 = (5 * z**5 + 16 * z**3 + 3 * z) / 96
    g3 = (3 * z**7 + 19 * z**5 + 17 * z**3 - 15 * z) / 384
    g4 = (79 * z**9 + 776 * z**7 + 1482 * z**5 - 1920 * z**3 - 945 * z) / 92160
    return z + g1 / dof + g2 / dof**2 + g3 / dof**3 + g4 / dof**4


@dataclass(frozen=True)
class Interval:
    """A mean with its batch-means standard error and confidence interval."""

    estimate: float
    stderr: float
    low: float
    high: float
    n: int  #: values averaged
    batches: int  #: a
    batch_size: int  #: b
    confidence: float = CONFIDENCE

    @property
    def half_width(self) -> float:
        return 0.5 * (self.high - self.low)

    def meets(self, rtol: float, atol: float) -> bool:
        """Half-width <= max(rtol |estimate|, atol)."""
        return bool(np.isfinite(self.half_width)
                    and self.half_width <= max(rtol * abs(self.estimate), atol))

    def excludes_zero(self) -> bool:
        return bool(self.low > 0 or self.high < 0)


def batch_means(values, confidence: float = CONFIDENCE) -> Interval:
    """Mean of ``values`` with its non-overlapping batch-means interval (module docstring).

    Non-finite values give a NaN estimate; fewer than :data:`MIN_BATCHES` batches a NaN
    interval around the mean."""
    x = np.asarray(values, dtype=float).reshape(-1)
    n = x.size
    if n == 0 or not np.all(np.isfinite(x)):
        return Interval(np.nan, np.nan, np.nan, np.nan, n, 0, 0, confidence)
    mean = float(x.mean())
    b = max(1, int(np.sqrt(n)))
    a = n // b
    if a < MIN_BATCHES:
        return Interval(mean, np.nan, np.nan, np.nan, n, a, b, confidence)
    means = x[n - a * b:].reshape(a, b).mean(axis=1)
    se = float(np.sqrt(b * np.var(means, ddof=1) / n))
    half = t_quantile(0.5 + 0.5 * confidence, a - 1) * se
    return Interval(mean, se, mean - half, mean + half, n, a, b, confidence)


def exact_interval(value: float) -> Interval:
    """A known exponent as a degenerate interval [value, value] (stderr 0, no periods
    averaged): lambda = log |mu_1| / k of a stable period-k orbit, from its Floquet
    multipliers (cvbvs.solve.shooting), needs no sampling and meets any tolerance."""
    return Interval(float(value), 0.0, float(value), float(value), 0, 0, 0)


def summary(log_growth, rtol: float, atol: float, exact: float | None = None
            ) -> dict[str, Any]:
    """What a point file and a study dataset record of one value's per-period log growths:
    the periods used, the estimate (their mean) with its stderr and interval, and whether the
    tolerance was met (None: no estimate).  ``exact``: a known exponent (finite), recorded
    as :func:`exact_interval` instead (0 periods used: nothing was averaged)."""
    if exact is not None and np.isfinite(exact):
        iv = exact_interval(exact)
        return {"periods": 0, "estimate": iv.estimate, "stderr": iv.stderr, "ci_low": iv.low,
                "ci_high": iv.high, "confidence": iv.confidence, "tolerance_met": True}
    g = np.asarray(log_growth, dtype=float).reshape(-1)
    iv = batch_means(g)
    known = bool(np.isfinite(iv.estimate))
    return {"periods": int(g.size), "estimate": iv.estimate, "stderr": iv.stderr,
            "ci_low": iv.low, "ci_high": iv.high, "confidence": iv.confidence,
            "tolerance_met": iv.meets(rtol, atol) if known else None}


def extend_until_precise(log_growth, more: Callable[[int], np.ndarray], *, rtol: float,
                         atol: float, max_n: int, confidence: float = CONFIDENCE
                         ) -> tuple[np.ndarray, Interval, bool]:
    """Append ``more(k)`` (the next k log growths) to ``log_growth`` until the interval of
    their mean meets ``rtol``/``atol`` or ``max_n`` values are reached.

    ``more`` may return fewer than k values (the run stopped); non-finite ones end the run
    and are dropped.  Returns (all log growths, their interval, tolerance met).
    """
    g = np.asarray(log_growth, dtype=float).reshape(-1)
    while True:
        iv = batch_means(g, confidence)
        met = iv.meets(rtol, atol)
        if met or g.size >= max_n or not np.isfinite(iv.estimate):
            return g, iv, met
        k = min(max_n - g.size, max(MIN_EXTENSION, int(np.ceil(GROWTH * g.size))))
        new = np.asarray(more(k), dtype=float).reshape(-1)
        finite = np.isfinite(new)
        stop = new.size < k or not finite.all()
        g = np.concatenate([g, new[:np.argmin(finite) if not finite.all() else new.size]])
        if stop:
            iv = batch_means(g, confidence)
            return g, iv, iv.meets(rtol, atol)


@dataclass
class LyapunovResult:
    exponent: float  #: largest exponent per unit time
    per_period: float  #: largest exponent per forcing period (NaN without a period)
    exponents: np.ndarray  #: the k leading exponents per unit time (k = tangent vectors)
    times: np.ndarray  #: time since the start of the averaging at each renormalisation
    running: np.ndarray  #: running estimate of the largest exponent (per unit time)
    drift: float  #: max - min of ``running`` over the last half (per unit time)
    stderr: float  #: batch-means standard error (per unit time; :func:`batch_means`)
    ci_low: float  #: confidence interval of ``exponent`` (level :data:`CONFIDENCE`)
    ci_high: float
    converged: bool
    renorm_interval: float
    n_renorm: int
    transient: float
    period: float | None = None
    settings: dict = field(default_factory=dict)

    def to_dict(self, arrays: bool = False) -> dict:
        d = asdict(self)
        d["exponents"] = [float(v) for v in self.exponents]
        if arrays:
            d["times"] = self.times.tolist()
            d["running"] = self.running.tolist()
        else:
            del d["times"], d["running"]
        return d


def from_log_growth(log_growth, renorm_interval: float, *, period: float | None = None,
                    drift_atol: float | None = None, drift_rtol: float = 0.05,
                    transient: float = 0.0) -> LyapunovResult:
    """The estimate and its convergence diagnostic from the log growth factors of each
    renormalisation interval, (n,) for one tangent vector or (n, k) for k (QR) vectors.

    This is how a kernel that renormalises by itself (e.g. the CVBVS kernel's
    ``lyapunov_log_growth``, one value per forcing period) gets the same diagnostics.
    """
    logs = np.asarray(log_growth, dtype=float)
    if logs.ndim == 1:
        logs = logs.reshape(-1, 1)
    n_renorm = logs.shape[0]
    times = renorm_interval * np.arange(1, n_renorm + 1)
    running = np.cumsum(logs[:, 0]) / times
    exponents = np.sum(logs, axis=0) / times[-1]
    half = running[n_renorm // 2:]
    drift = float(np.max(half) - np.min(half)) if half.size else np.nan
    iv = batch_means(logs[:, 0] / renorm_interval)
    lam = float(exponents[0])
    if drift_atol is None:
        drift_atol = 0.01 / period if period else 0.01
    converged = bool(np.isfinite(drift) and drift <= drift_atol + drift_rtol * abs(lam))
    return LyapunovResult(
        exponent=lam, per_period=lam * period if period else np.nan, exponents=exponents,
        times=times, running=running, drift=drift, stderr=iv.stderr, ci_low=iv.low,
        ci_high=iv.high, converged=converged,
        renorm_interval=float(renorm_interval), n_renorm=int(n_renorm),
        transient=float(transient), period=period,
        settings={"drift_atol": drift_atol, "drift_rtol": drift_rtol})
