"""Continuation seeded from a brute-force bifurcation diagram, as a nonlinear-dynamics
researcher would do it: every attractor the diagram found becomes the start of a branch.

A brute-force sweep labels each grid value with its motion ("period-2", "chaotic", ...) and
keeps its settled state.  :func:`seeds_from_labels` takes one seed per maximal run of equal
period-k labels (the state at the run's middle value: far from the run's ends, where the orbit
bifurcates and Newton's method converges slowest); :func:`trace_seeds` continues each seed both
ways -- until the branch loses stability (settings.max_unstable) or ends -- and switches at its
period doublings and branch points (:func:`switch_all`).  A seed whose orbit already lies on a
traced branch (another run of the same attractor) is not traced again.

Generic like :mod:`.arclength`: any family of period maps (the CVBVS's in :mod:`.orbits`, a
test's scipy oscillator).
"""

from __future__ import annotations

import re
from dataclasses import dataclass

import numpy as np

from .arclength import (ContinuationError, Failure, MapFamily, Tracer, switch_at_branch_point,
                        switch_at_doubling, trace_branch)
from .branch import Branch, ContinuationSettings

#: the labels of the brute-force classifier (cvbvs.analysis) that name a periodic motion
PERIODIC_LABEL = re.compile(r"^period-(\d+)$")
#: kinds of point a seeded branch is switched at
SWITCH_KINDS = ("period-doubling", "branch-point")
#: an orbit lies on a traced branch when its state is within this fraction of the branch's
#: state scale of the branch interpolated at its parameter (the seeds' orbits converge to
#: newton_tol; the linear interpolation errs by the branch's curvature over one step)
SAME_ORBIT = 1e-2


def label_period(label: str) -> int | None:
    """k of a "period-k" label; None for any other (chaotic, quasi-periodic ...)."""
    m = PERIODIC_LABEL.match(str(label))
    return int(m.group(1)) if m else None


@dataclass(frozen=True)
class Seed:
    value: float  #: the parameter value of the brute-force state
    state: np.ndarray  #: its settled stroboscopic state
    periods: int  #: k of its label
    run: tuple[float, float]  #: the first and last values of its run of equal labels

    def to_dict(self) -> dict:
        return {"value": self.value, "periods": self.periods, "run": list(self.run)}


def seeds_from_labels(values, labels, states) -> list[Seed]:
    """One seed per maximal run of equal period-k labels along ``values`` (ascending): the
    state at the run's middle value."""
    values = np.asarray(values, float)
    out, i = [], 0
    while i < values.size:
        j = i
        while j + 1 < values.size and labels[j + 1] == labels[i]:
            j += 1
        k = label_period(labels[i])
        if k is not None:
            mid = (i + j) // 2
            out.append(Seed(float(values[mid]), np.asarray(states[mid], float), k,
                            (float(values[i]), float(values[j]))))
        i = j + 1
    return out


def on_branch(branch: Branch, value: float, z: np.ndarray) -> bool:
    """Whether the orbit z at ``value`` lies on ``branch`` (between two of its points)."""
    v, s = branch.values, branch.states
    scale = float(branch.stats.get("state_scale") or 1.0)
    for i in range(len(v) - 1):
        lo, hi = sorted((v[i], v[i + 1]))
        if lo <= value <= hi:
            f = 0.0 if v[i + 1] == v[i] else (value - v[i]) / (v[i + 1] - v[i])
            if np.max(np.abs(s[i] + f * (s[i + 1] - s[i]) - z)) <= SAME_ORBIT * scale:
                return True
    return False


def _orbit_points(family: MapFamily, z: np.ndarray, value: float, k: int) -> list:
    """The k stroboscopic points of the period-k orbit through z."""
    pmap, out = family.period_map(value), [z]
    for _ in range(k - 1):
        out.append(pmap(out[-1], 1).state)
    return out


def switch_all(family: MapFamily, name: str, branches: list, *,
               settings: ContinuationSettings, kinds: tuple[str, ...] = SWITCH_KINDS,
               frontier: list[int] | None = None):
    """``branches`` ([(branch, origin)]) and every branch switched onto at the points of
    ``kinds`` of those ``frontier`` indexes (default: all), settings.switch_depth deep,
    breadth first; a switched branch's origin is (the index of its branch, the index of the
    point).  Also the switches that failed: [(origin, reason)]."""
    out, failures = list(branches), []
    frontier = list(range(len(out))) if frontier is None else list(frontier)
    for _depth in range(settings.switch_depth):
        new = []
        for b in frontier:
            for j, point in enumerate(out[b][0].points):
                if point.kind not in kinds or point.periods != out[b][0].periods:
                    continue  # (a period doubling met along the doubled branch: it is born)
                switch = (switch_at_branch_point if point.kind == "branch-point"
                          else switch_at_doubling)
                try:
                    child = switch(family, name, point, out[b][0], settings=settings)
                except ContinuationError as err:
                    failures.append(((b, j), str(err)))
                    continue
                child.overrides = out[b][0].overrides
                out.append((child, (b, j)))
                new.append(len(out) - 1)
        frontier = new
    return out, failures


def trace_seeds(family: MapFamily, name: str, seeds: list[Seed], start: float, stop: float, *,
                settings: ContinuationSettings, kinds: tuple[str, ...] = SWITCH_KINDS,
                progress=None):
    """Every seed's branch traced from its value towards ``start`` and towards ``stop`` (two
    branches, each with ``Branch.seed`` set), then switched (:func:`switch_all`) before the
    next seed.  Returns ([(branch, origin)], failures [(what, reason)]): a seed that
    converged to no orbit, or whose orbit lies on a branch traced already (a seed's or a
    switched one), and a switch that failed, each with its reason.  ``progress(seed,
    [(branch, origin)])`` is called after each traced seed with its branches."""
    pairs, failures = [], []
    for seed in seeds:
        same = [b for b, _ in pairs if b.periods == seed.periods]
        if same:
            orbit = _orbit_points(family, _polished(family, seed, start, stop, settings),
                                  seed.value, seed.periods)
            if any(on_branch(b, seed.value, z) for b in same for z in orbit):
                failures.append((seed.to_dict(), "on a branch traced already"))
                continue
        first = len(pairs)
        for bound in (start, stop):
            if bound == seed.value:
                continue
            try:
                branch = trace_branch(family, name, seed.state, seed.value, bound,
                                      periods=seed.periods, settings=settings)
            except ContinuationError as err:
                failures.append((seed.to_dict(), str(err)))
                break
            branch.seed = seed.to_dict()
            pairs.append((branch, None))
        pairs, failed = switch_all(family, name, pairs, settings=settings, kinds=kinds,
                                   frontier=range(first, len(pairs)))
        failures += [({"origin": list(o)}, r) for o, r in failed]
        if progress is not None:
            progress(seed, pairs[first:])
    return pairs, failures


def _polished(family, seed: Seed, start, stop, settings) -> np.ndarray:
    """The seed's orbit by Newton at its value (its brute-force state when that fails)."""
    bound = stop if seed.value != stop else start
    tracer = Tracer(family, seed.periods, seed.value, bound, settings)
    try:
        return tracer.first_point(seed.state).z
    except Failure:
        return seed.state
