"""The Benettin algorithm for any system (test-only: it checks :mod:`cvbvs.analysis.lyapunov`
and the kernel's tangent propagation against systems with published exponents)."""

from __future__ import annotations

from typing import Any, Callable

import numpy as np

from cvbvs.analysis.lyapunov import LyapunovResult, from_log_growth  # noqa: F401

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
    logs = np.empty((n_renorm, 1 if V.ndim == 1 else V.shape[1]))
    for i in range(n_renorm):
        state, V = advance(state, V, renorm_interval)
        if not np.all(np.isfinite(V)):
            logs[i:] = np.nan
            break
        V, logs[i] = _renormalise(V)
    res = from_log_growth(logs, renorm_interval, period=period, drift_atol=drift_atol,
                          drift_rtol=drift_rtol, transient=n_transient * renorm_interval)
    res.settings["seed"] = seed
    return res, state
