"""A sequence of parameter points in one process, optionally as a continuation.

A continuation runs the values in the given order and starts each from the final state of the
one before, so that the sweep follows one attractor until it ceases to exist: jumps and
hysteresis appear when an upward and a downward sweep are overlaid.  Without continuation
each point starts from the settings' initial state, exactly as a job of its own would, so a
batch gives the same numbers as separate jobs (tests/test_sweep.py checks this).

>>> from cvbvs.solve.sweep import sweep
>>> chain = sweep("literal", [{"kbN": 1e12, "omega": 1.95}, {"kbN": 1.1e12, "omega": 1.95}],
...               transient_periods=20, sampled_periods=10, continuation=True)
>>> [(r.status, r.continued_from is not None) for r in chain]
[('ok', False), ('ok', True)]
"""

from __future__ import annotations

from typing import Any, Iterable, Iterator

from ..model.dimensionless import coefficients
from ..model.system import assemble
from ..model.profile import Profile, load_profile
from .simulate import Result, RunSettings, run


def sweep(profile: Profile | str | dict, overrides: Iterable[dict[str, Any]],
          settings: RunSettings | None = None, *, continuation: bool = False,
          **setting_kwargs: Any) -> Iterator[Result]:
    """Simulate each override set in turn; yields a :class:`Result` per point.

    With ``continuation`` a point starts from the previous point's final state, unless that
    point was unbounded (then from the settings' initial state again).  Each result's
    ``continued_from`` holds the overrides it continued from (None: a fresh start).
    """
    profile = load_profile(profile)
    if settings is None:
        settings = RunSettings(**setting_kwargs)
    elif setting_kwargs:
        settings = RunSettings(**{**settings.to_dict(), **setting_kwargs})
    previous = None
    for ov in overrides:
        system = assemble(coefficients(profile, **ov))
        start = previous.final_state if previous is not None else None
        result = run(system, settings, profile=profile, overrides=ov, z0=start)
        result.continued_from = dict(previous.overrides) if previous is not None else None
        previous = result if continuation and result.status == "ok" else None
        yield result
