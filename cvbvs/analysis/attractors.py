"""Coexisting attractors: which runs of one forced system end on the same attractor.

Pure functions on Poincare samples (one state per forcing period), for any forced system;
the CVBVS driver is :mod:`cvbvs.pipeline.multistart`, the test systems use them directly.

**Identity of two attractors** (:func:`same_attractor`), distances scaled per column by the
common ``scale`` (the size of all the attractors found together, so that one tolerance is
"relative to range"):

* *period-k* (both the same k): the k points of one cycle equal those of the other up to a
  cyclic shift, within ``tol`` [1e-2] of the scale in every column (largest scaled difference,
  as in :mod:`cvbvs.analysis.classify`).  The classifier calls a sequence period-k at a
  residual of 1e-3 of its size; two settled runs on one orbit differ by about that, while two
  distinct orbits of the same period differ by a fraction of their size.
* *non-periodic* (quasi-periodic, chaotic, undecided, transient: any of these, since a short
  window classified without lambda does not tell them apart reliably -- measured: one
  chaotic attractor of the diagnostic CVBVS gave all three labels in 100-sample windows from
  different starts; the label recorded is the rerun's, with lambda): merged when the Poincare
  clouds overlap as much as each overlaps itself.  The distance of two clouds is
  the larger of the median distances from a point of either to the nearest point of the other
  (scaled by the range of both together); the clouds are the same attractor when the
  distance of their last n points is at most ``cloud_factor`` [1.5] times the larger of each
  cloud's distance between its own two halves (n points each).  A finite sample of one
  chaotic attractor is a cloud with gaps of its own (measured on the diagnostic CVBVS at
  kbN = 1.03075e12: 0.12 of the range between two windows of one run, 0.11-0.12 between
  runs from different starts, 100 points each), so a fixed tolerance would split it; two
  distinct attractors lie apart by more than their own sampling.  A periodic and a
  non-periodic run are never merged, nor two orbits of different periods.
* *unbounded*: all unbounded runs are one outcome ("escape to infinity").

**Finding attractors with an early stop** (:func:`find_attractors`), after Attractors.jl's
``AttractorsViaRecurrences`` (Datseris & Wagemakers 2022, Chaos 32, 023104): each start is
integrated in chunks of ``chunk`` forcing periods; after each chunk, when its last samples
repeat a known periodic attractor (the cycle test above, on the chunk's tail) the start is
assigned to it and stopped; when the chunk is periodic by the classifier it becomes a new
attractor; otherwise the run goes on, up to ``max_chunks`` chunks, and the last chunk is
classified as it is (non-periodic attractors are matched by the cloud rule, on the samples
of the last two chunks).  Unlike
``AttractorsViaRecurrences`` the state space is not tessellated: recurrence is tested on the
stroboscopic samples themselves (the CVBVS state has 2(n+2) >= 8 dimensions, a grid of cells
would be mostly empty).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable, Sequence

import numpy as np

from ..paper.vocabulary import UNBOUNDED, period_of
from .classify import attractor_scale, classify

TOL = 1e-2  #: cycle identity, fraction of the scale
CLOUD_FACTOR = 1.5  #: cloud overlap, relative to each cloud's overlap with itself


@dataclass
class Attractor:
    """One distinct attractor: its label, its Poincare samples (a representative run's) and
    the starts that reached it."""

    label: str
    samples: np.ndarray  #: (N, d) Poincare samples of the first start that reached it
    final_state: np.ndarray  #: that start's state at the end of its run (for a rerun)
    starts: list = field(default_factory=list)  #: indices of the starts that reached it

    @property
    def period(self) -> int | None:
        return period_of(self.label)

    def cycle(self) -> np.ndarray:
        """The last k samples of a period-k attractor (all samples otherwise)."""
        k = self.period
        return self.samples[-k:] if k else self.samples


def common_scale(sample_sets: Sequence[np.ndarray]) -> np.ndarray:
    """Per-column size of several attractors together (non-finite samples left out)."""
    finite = [np.asarray(s, float)[np.isfinite(s).all(axis=1)] for s in sample_sets]
    finite = [s for s in finite if s.size]
    if not finite:
        return np.ones(np.asarray(sample_sets[0]).shape[1])
    s = attractor_scale(np.vstack(finite))
    return np.maximum(s, 1e-6 * s.max())


def cycle_distance(a: np.ndarray, b: np.ndarray, scale: np.ndarray) -> float:
    """Smallest over cyclic shifts of the largest scaled difference of two k-point cycles."""
    a, b = np.asarray(a, float) / scale, np.asarray(b, float) / scale
    if a.shape != b.shape:
        return np.inf
    return float(min(np.max(np.abs(a - np.roll(b, s, axis=0))) for s in range(len(b))))


def cloud_distance(a: np.ndarray, b: np.ndarray, scale: np.ndarray | None = None) -> float:
    """The larger of the two median nearest-point distances between two clouds, scaled per
    column by ``scale`` (default: the range of both together)."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    a, b = a[np.isfinite(a).all(axis=1)], b[np.isfinite(b).all(axis=1)]
    if not (a.size and b.size):
        return np.inf
    scale = common_scale([a, b]) if scale is None else scale
    a, b = a / scale, b / scale
    d = np.max(np.abs(a[:, None, :] - b[None, :, :]), axis=2)
    return float(max(np.median(d.min(axis=1)), np.median(d.min(axis=0))))


def same_cloud(a: np.ndarray, b: np.ndarray, cloud_factor: float = CLOUD_FACTOR) -> bool:
    """Whether two non-periodic clouds overlap as much as each overlaps itself."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    n = min(len(a), len(b)) // 2
    if n < 2:
        return False
    scale = common_scale([a[-2 * n:], b[-2 * n:]])
    own = max(cloud_distance(x[-2 * n:-n], x[-n:], scale) for x in (a, b))
    return cloud_distance(a[-n:], b[-n:], scale) <= cloud_factor * own


def same_attractor(label_a: str, samples_a, label_b: str, samples_b, scale, *,
                   tol: float = TOL, cloud_factor: float = CLOUD_FACTOR) -> bool:
    """Whether two runs ended on the same attractor (the rules of the module docstring)."""
    if UNBOUNDED in (label_a, label_b):
        return label_a == label_b
    k = period_of(label_a)
    if k or period_of(label_b):
        return label_a == label_b and cycle_distance(
            np.asarray(samples_a)[-k:], np.asarray(samples_b)[-k:], scale) <= tol
    # two non-periodic runs: the label of a short window without lambda does not tell a
    # chaotic cloud from a quasi-periodic or transient-looking one, the clouds do
    return same_cloud(samples_a, samples_b, cloud_factor)


def group(labels: Sequence[str], sample_sets: Sequence[np.ndarray], final_states=None, *,
          scale=None, tol: float = TOL, cloud_factor: float = CLOUD_FACTOR) -> list[Attractor]:
    """The distinct attractors reached by several finished runs (in order of first arrival)."""
    scale = common_scale(sample_sets) if scale is None else np.asarray(scale, float)
    found: list[Attractor] = []
    for i, (label, samples) in enumerate(zip(labels, sample_sets)):
        for att in found:
            if same_attractor(att.label, att.samples, label, samples, scale, tol=tol,
                              cloud_factor=cloud_factor):
                att.starts.append(i)
                break
        else:
            final = None if final_states is None else np.asarray(final_states[i], float)
            found.append(Attractor(label, np.asarray(samples, float), final, [i]))
    return found


def shares(attractors: Sequence[Attractor], n_starts: int) -> np.ndarray:
    """Fraction of the starts that reached each attractor."""
    return np.array([len(a.starts) / n_starts for a in attractors])


#: advance(z, n_periods) -> (samples (n_periods, d) at the start of each period, z at the
#: end, status: 0 ok, else unbounded)
Advance = Callable[[np.ndarray, int], tuple[np.ndarray, np.ndarray, int]]


@dataclass
class Outcome:
    """What :func:`find_attractors` found."""

    attractors: list  #: [Attractor], in order of discovery
    reached: np.ndarray  #: (n_starts,) index of the attractor each start reached
    periods: np.ndarray  #: (n_starts,) forcing periods each start was integrated
    scale: np.ndarray


def find_attractors(advance: Advance, starts: Sequence[np.ndarray], *, chunk: int,
                    max_chunks: int, scale=None, known: Sequence[Attractor] = (),
                    columns=None, tol: float = TOL, cloud_factor: float = CLOUD_FACTOR,
                    **classify_options) -> Outcome:
    """Run every start until it reaches an attractor (see the module docstring).

    ``known``: attractors found before (e.g. by the multi-start run of a basin figure's
    point); a start that reaches one of them stops early and counts for it.  ``columns``:
    which state columns are compared (default all).  ``scale``: the common scale of the
    identity tests, per column (default: the known attractors', else the first finished
    start's); each chunk is classified on its own scale, as a single run is.
    """
    attractors = [Attractor(a.label, a.samples, a.final_state, []) for a in known]
    if scale is None and attractors:
        scale = common_scale([a.samples for a in attractors])
    elif scale is not None:  # a coordinate the motion barely moves must not decide
        scale = np.asarray(scale, float)
        scale = np.maximum(scale, 1e-6 * scale.max())
    reached = np.full(len(starts), -1)
    periods = np.zeros(len(starts), dtype=int)
    cols = slice(None) if columns is None else list(columns)
    for i, z0 in enumerate(starts):
        z = np.array(z0, float)
        before = None  # the chunk before: a non-periodic cloud keeps the last two
        for c in range(max_chunks):
            samples, z, status = advance(z, chunk)
            periods[i] += chunk
            x = samples[:, cols]
            last_two = x if before is None else np.vstack([before, x])
            before = x
            if status != 0 or not np.isfinite(x).all():
                label = UNBOUNDED
            else:
                # the motion by the classifier's own scale (the chunk's), the identity by
                # the common one
                label = classify(x, **classify_options).motion
                s = attractor_scale(x) if scale is None else scale
                if period_of(label) is None and c + 1 < max_chunks and not any(
                        a.period and cycle_distance(x[-a.period:], a.cycle(), s) <= tol
                        for a in attractors):
                    continue  # not settled, and not on a known cycle yet: integrate on
            if scale is None and label != UNBOUNDED:
                scale = common_scale([x])
            if period_of(label) is None and label != UNBOUNDED:
                x = last_two
            j = _match(attractors, label, x, scale, tol, cloud_factor)
            if j is None:
                attractors.append(Attractor(label, x.copy(), z.copy(), []))
                j = len(attractors) - 1
            attractors[j].starts.append(i)
            reached[i] = j
            break
    return Outcome(attractors, reached, periods,
                   np.ones(1) if scale is None else np.asarray(scale))


def _match(attractors, label, x, scale, tol, cloud_factor) -> int | None:
    for j, att in enumerate(attractors):
        if same_attractor(att.label, att.samples, label, x, scale,
                                                 tol=tol, cloud_factor=cloud_factor):
            return j
    # a non-periodic chunk whose tail sits on a known cycle (the chunk is still settling on it)
    for j, att in enumerate(attractors):
        k = att.period
        if k and label != UNBOUNDED and np.isfinite(x).all() and \
                cycle_distance(x[-k:], att.cycle(), scale) <= tol:
            return j
    return None
