"""The Benettin algorithm for any system (test-only: it checks :mod:`cvbvs.analysis.lyapunov`
and the kernel's tangent propagation against systems with published exponents)."""

from __future__ import annotations

from typing import Any, Callable

import numpy as np

from cvbvs.analysis.lyapunov import (LyapunovResult, extend_until_precise,  # noqa: F401
                                     from_log_growth)

Advance = Callable[[Any, np.ndarray, float], tuple[Any, np.ndarray]]


def _renormalise(V: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Orthonormal basis of span(V) and the log growth of each direction."""
    if V.ndim == 1:
        norm = np.linalg.norm(V)
        return V / norm, np.array([np.log(norm)])
    Q, R = np.linalg.qr(V)
    d = np.diag(R)
    sign = np.sign(d)
    sign[sign == 0] = 1.0
    return Q * sign, np.log(np.abs(d))


def benettin(advance: Advance, state, *, renorm_interval: float, n_renorm: int,
             n_transient: int = 0, tangent: np.ndarray | None = None, n_exponents: int = 1,
             dim: int | None = None, period: float | None = None, seed: int = 0,
             drift_atol: float | None = None, drift_rtol: float = 0.05,
             rtol: float | None = None, atol: float = 0.0, max_renorm: int | None = None,
             ) -> tuple[LyapunovResult, Any]:
    """Leading Lyapunov exponent(s) of the system behind ``advance``.

    state: initial state (already on the attractor, or let ``n_transient`` renormalisation
        intervals run first: they also align the tangent with the most unstable direction and
        are left out of the average).
    renorm_interval: time between renormalisations (for a forced system, the forcing period
        or a divisor of it).
    n_renorm: number of averaged intervals; total averaging time n_renorm * renorm_interval.
    tangent: initial tangent vector(s), (n,) or (n, k); default a seeded random orthonormal set
        of ``n_exponents`` vectors in dimension ``dim``.
    period: the forcing period, to report the exponent per period as well.
    rtol, atol, max_renorm: with ``rtol``, go on after ``n_renorm`` intervals until the
        interval of the largest exponent (per unit time) has a half-width <= max(rtol |lambda|,
        atol), or ``max_renorm`` intervals (:func:`extend_until_precise`).

    Returns (result, final state).
    """
    if tangent is None:
        if dim is None:
            raise ValueError("give the initial tangent or the dimension")
        rng = np.random.default_rng(seed)
        V = rng.standard_normal((dim, n_exponents))
        V, _ = _renormalise(V)
        if n_exponents == 1:
            V = V[:, 0]
    else:
        V, _ = _renormalise(np.asarray(tangent, dtype=float))
    for _ in range(n_transient):
        state, V = advance(state, V, renorm_interval)
        V, _ = _renormalise(V)
    rows = []
    run = {"state": state, "V": V}

    def more(k: int) -> np.ndarray:
        """The next k renormalisations; the leading log growth per unit time of each."""
        first = len(rows)
        for _ in range(k):
            run["state"], W = advance(run["state"], run["V"], renorm_interval)
            if not np.all(np.isfinite(W)):
                rows.append(np.full(1 if W.ndim == 1 else W.shape[1], np.nan))
                break
            run["V"], growth = _renormalise(W)
            rows.append(growth)
        return np.array([r[0] for r in rows[first:]]) / renorm_interval

    first = more(n_renorm)
    logs = np.array(rows)
    if rtol is not None and first.size == n_renorm and np.all(np.isfinite(first)):
        used, _, _ = extend_until_precise(first, more, rtol=rtol, atol=atol,
                                          max_n=max(n_renorm, max_renorm or n_renorm))
        logs = np.array(rows[:used.size])  # a non-finite extension is dropped
    if logs.shape[0] < n_renorm:  # a non-finite tangent ended the fixed-length run
        logs = np.vstack([logs, np.full((n_renorm - logs.shape[0], logs.shape[1]), np.nan)])
    res = from_log_growth(logs, renorm_interval, period=period, drift_atol=drift_atol,
                          drift_rtol=drift_rtol, transient=n_transient * renorm_interval)
    res.settings["seed"] = seed
    if rtol is not None:
        res.settings.update(rtol=rtol, atol=atol, max_renorm=max_renorm)
    return res, run["state"]
