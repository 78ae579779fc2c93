"""Several starts per parameter value, and basin-of-attraction slices, for the CVBVS.

Built on :func:`cvbvs.solve.simulate.run` with a given ``z0`` (the run itself is unchanged)
and on the pure identity rules of :mod:`cvbvs.analysis.attractors`.

**The starts of a value** (:func:`start_states`), in this order:

1. ``rest``: the settings' initial state (the static equilibrium at rest): today's start;
2. ``continuation``: the state the value's continuation sweep arrived with (the final state
   of the value before it in its batch), when there is one;
3. ``random-1 .. random-R``: z = z_s + u * a, u uniform on [-3, 3] per coordinate from
   ``numpy.random.default_rng(seed + value index 0)`` (reproducible), z_s the static
   equilibrium (velocities 0) and a the amplitude of each coordinate (displacements and
   velocities) in the *linearised* forced response at the static equilibrium,
   |(i omega I - A)^-1 F|.  Three times the linear response reaches the large orbits a
   hardening foundation bends into resonance, and it scales with every profile (the
   diagnostic profile has no static deflection to scale by).

Identity of attractors is judged on the scale of the linearised response amplitudes (one
scale for every start, whatever the order in which they arrive).  Each start runs for at most the study's transient + sampled periods, in chunks of
``chunk`` [100] periods, and stops early on reaching a known attractor
(:func:`cvbvs.analysis.attractors.find_attractors`).  Every distinct attractor is then run once
more from where its first start ended, over the study's sampled periods with the study's
Lyapunov settings: its label (with lambda), lambda per period with its 95 % interval, and its
Poincare samples come from that run.

**Robustness** (``robustness: true``): every start is run again at twice the steps per period
(the same start, chunks and budget).  A start is robust when both step sizes take it to the
same attractor (:func:`cvbvs.analysis.attractors.same_attractor`, the two outcomes' attractors
compared on the one scale); an attractor is robust when every start that reached it is.  It
doubles the cost, so it runs only where a study asks.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Any, Sequence

import numpy as np

from ..analysis.attractors import Attractor, Outcome, find_attractors, same_attractor, shares
from ..analysis.classify import classify
from ..model.system import System, static_equilibrium, tangent_stiffness
from ..solve.simulate import RunSettings, run

#: a start's random offset, in units of the linearised response amplitude
RANDOM_SPREAD = 3.0
#: periods per chunk between two recurrence checks
CHUNK = 100
#: the starts of a study when it asks for several (config key ``starts``)
DEFAULT_STARTS = {"random": 4, "seed": 1, "continuation": True, "robustness": False}


def linear_amplitudes(system: System) -> np.ndarray:
    """|Z| of the linearised forced response z' = A z + F sin(omega tau) per coordinate."""
    m = system.m
    q_s = static_equilibrium(system)
    A = system.first_order_matrix(tangent_stiffness(system, q_s))
    F = np.concatenate([np.zeros(m), system.Minv @ system.f_dyn])
    Z = np.linalg.solve(1j * system.omega_tau * np.eye(2 * m) - A, F)
    return np.abs(Z)


def start_states(system: System, settings: RunSettings, *, random: int, seed: int,
                 continuation_state: np.ndarray | None = None
                 ) -> tuple[list[str], list[np.ndarray]]:
    """(names, states) of the starts of one value (see the module docstring)."""
    from ..solve.simulate import _initial_state

    names, states = ["rest"], [_initial_state(system, settings)]
    if continuation_state is not None:
        names.append("continuation")
        states.append(np.asarray(continuation_state, float))
    m = system.m
    z_s = np.concatenate([static_equilibrium(system), np.zeros(m)])
    a = linear_amplitudes(system)
    rng = np.random.default_rng(seed)
    for i in range(random):
        names.append(f"random-{i + 1}")
        states.append(z_s + rng.uniform(-RANDOM_SPREAD, RANDOM_SPREAD, 2 * m) * a)
    return names, states


def advance_function(system: System, settings: RunSettings):
    """``advance(z, n) -> (samples, z_end, status)`` of :mod:`cvbvs.analysis.attractors`."""
    def advance(z, n):
        s = replace(settings, transient_periods=0, sampled_periods=n, dense_periods=0,
                    lyapunov=False, lyapunov_max_periods=None, initial="static",
                    initial_state=None)
        res = run(system, s, z0=z)
        return res.poincare, res.final_state, 0 if res.status == "ok" else 1
    return advance


@dataclass
class Found:
    """Every distinct attractor of one value, with its rerun."""

    names: list  #: the starts' names
    outcome: Outcome
    records: list  #: per attractor: dict (label, share, lyapunov, interval, starts, poincare)
    kernel_seconds: float


def multistart(system: System, settings: RunSettings, *, random: int = 4, seed: int = 1,
               continuation_state: np.ndarray | None = None, robustness: bool = False,
               chunk: int = CHUNK, continuation: bool = True) -> Found:
    """Run the starts of one value and describe each distinct attractor they reach."""
    import time

    names, states = start_states(system, settings, random=random, seed=seed,
                                 continuation_state=continuation_state if continuation
                                 else None)
    budget = settings.transient_periods + settings.sampled_periods
    scale = linear_amplitudes(system)
    t0 = time.perf_counter()

    def outcome_at(s: RunSettings) -> Outcome:
        return find_attractors(advance_function(system, s), states, chunk=min(chunk, budget),
                               max_chunks=max(1, -(-budget // chunk)), scale=scale)

    outcome = outcome_at(settings)
    robust = [None] * len(outcome.attractors)
    if robustness:
        fine = outcome_at(replace(settings, steps_per_period=2 * settings.steps_per_period))
        robust = [all(_same_at_both(outcome, fine, i) for i in att.starts)
                  for att in outcome.attractors]
    records = [{**describe(system, settings, att, share, names), "robust": ok}
               for att, share, ok in zip(outcome.attractors,
                                         shares(outcome.attractors, len(states)), robust)]
    return Found(names, outcome, records, time.perf_counter() - t0)


def _same_at_both(coarse: Outcome, fine: Outcome, start: int) -> bool:
    a, b = coarse.attractors[coarse.reached[start]], fine.attractors[fine.reached[start]]
    return same_attractor(a.label, a.samples, b.label, b.samples, coarse.scale)


def describe(system: System, settings: RunSettings, att: Attractor, share: float,
             names: Sequence[str]) -> dict[str, Any]:
    """Rerun one attractor over the sampled periods, with lambda: its record."""
    from ..analysis.lyapunov import summary

    lam = {"lyapunov_per_period": np.nan, "lyapunov_ci_low": np.nan,
           "lyapunov_ci_high": np.nan}
    poincare, label = att.samples, att.label
    if att.final_state is not None and np.isfinite(att.final_state).all():
        res = run(system, replace(settings, transient_periods=0, initial="static",
                                  initial_state=None), z0=att.final_state)
        poincare = res.poincare
        interval = None
        if settings.lyapunov and res.status == "ok":
            s = summary(res.log_growth, settings.lyapunov_rtol, settings.lyapunov_atol,
                        exact=res.floquet_lyapunov)
            lam = {"lyapunov_per_period": s["estimate"], "lyapunov_ci_low": s["ci_low"],
                   "lyapunov_ci_high": s["ci_high"]}
            interval = (s["ci_low"], s["ci_high"])
        label = classify(poincare, status=0 if res.status == "ok" else 1,
                         lyapunov=lam["lyapunov_per_period"] if settings.lyapunov else None,
                         lyapunov_interval=interval).motion
    return {"label": label, "share": float(share), **{k: float(v) for k, v in lam.items()},
            "starts": [names[i] for i in att.starts], "poincare": np.asarray(poincare).tolist()}


def run_starts(result, starts: dict, continuation_state: np.ndarray | None = None) -> Found:
    """The several starts of a point's :class:`~cvbvs.solve.simulate.Result` (its system
    and settings) under a study's ``starts``; what a point file stores."""
    return multistart(result.system, result.settings, random=starts["random"],
                      seed=starts["seed"], continuation=starts["continuation"],
                      robustness=starts["robustness"],
                      continuation_state=continuation_state)
