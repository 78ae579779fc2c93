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

Convergence diagnostic: the running estimate after every renormalisation is kept; its drift is
max - min of the running estimate over the last half of the run (a converged estimate moves
little there), and a standard error comes from the spread of 10 batch means of the local
growth rates.  ``converged`` is True when the drift is below ``drift_atol + drift_rtol |lambda|``
(defaults: 0.01 per forcing period when a period is given, else 0.01 per unit time; drift_rtol
0.05).  A periodic orbit with a neutral direction (an autonomous flow, a quasi-periodic torus)
converges slowly, like log(t)/t: judge "approximately zero" with that in mind.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field

import numpy as np

@dataclass
class LyapunovResult:
    exponent: float  #: largest exponent per unit time
    per_period: float  #: largest exponent per forcing period (NaN without a period)
    exponents: np.ndarray  #: the k leading exponents per unit time (k = tangent vectors)
    times: np.ndarray  #: time since the start of the averaging at each renormalisation
    running: np.ndarray  #: running estimate of the largest exponent (per unit time)
    drift: float  #: max - min of ``running`` over the last half (per unit time)
    stderr: float  #: standard error from 10 batch means (per unit time)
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
    nb = 10 if n_renorm >= 20 else max(1, n_renorm // 2)
    batches = np.array([b.mean() for b in np.array_split(logs[:, 0], nb)]) / renorm_interval
    stderr = float(np.std(batches, ddof=1) / np.sqrt(nb)) if nb > 1 else np.nan
    lam = float(exponents[0])
    if drift_atol is None:
        drift_atol = 0.01 / period if period else 0.01
    converged = bool(np.isfinite(drift) and drift <= drift_atol + drift_rtol * abs(lam))
    return LyapunovResult(
        exponent=lam, per_period=lam * period if period else np.nan, exponents=exponents,
        times=times, running=running, drift=drift, stderr=stderr, converged=converged,
        renorm_interval=float(renorm_interval), n_renorm=int(n_renorm),
        transient=float(transient), period=period,
        settings={"drift_atol": drift_atol, "drift_rtol": drift_rtol})
