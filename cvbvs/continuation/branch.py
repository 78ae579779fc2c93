"""What a continuation run returns, and the settings that steer it.

A :class:`Branch` is a curve of period-k orbits of the forcing's stroboscopic map, one point
per converged continuation step, in the order of the arclength; :class:`BifurcationPoint`\\ s
are located on it.  Every array is indexed by the point along the branch.  The state z is the
stroboscopic sample at the forcing phase ``poincare_phase`` (of PeriodMap), z = (q, q').
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from typing import Any

import numpy as np

#: Kinds of bifurcation point, by where the critical Floquet multiplier(s) of the period-k map
#: cross the unit circle: +1 with the parameter turning back ("fold"), +1 with the parameter
#: going on (a "branch-point": symmetry breaking, a transcritical crossing), -1
#: ("period-doubling") or a complex pair ("neimark-sacker", onto a torus).
KINDS = ("fold", "branch-point", "period-doubling", "neimark-sacker")

#: Why a branch ended: a parameter bound reached (exactly, by a last corrector at the bound),
#: the number of points, the step fallen below ds_min (the corrector failed or the tangent
#: turned too sharply even then), or the motion left the bound of the period map.
#: "unstable": settings.max_unstable consecutive unstable orbits (a branch followed only while
#: it is an attractor, as from a brute-force seed).
STOP_REASONS = ("bound", "max_points", "ds_min", "unbounded", "unstable")


@dataclass(frozen=True)
class ContinuationSettings:
    """How a branch is traced.  Every field is recorded in the outputs' provenance.

    Arclength is measured in scaled variables: the parameter divided by |stop - start| and the
    state by ``state_scale`` (None: the largest peak-to-peak range of a state coordinate over
    the starting orbit), so ds = 0.01 is about 1 % of the parameter range when the state does
    not move.
    """

    ds: float = 0.01  #: first step (scaled arclength)
    ds_min: float = 1e-6  #: smallest step before giving up (stop_reason "ds_min")
    ds_max: float = 0.05  #: largest step
    max_points: int = 2000  #: points on one branch (stop_reason "max_points")
    #: Newton's corrector has converged when the map's residual |P^k(z) - z|_inf is at most
    #: newton_tol x the state scale
    newton_tol: float = 1e-11
    max_newton: int = 8  #: corrector iterations before the step is halved
    #: iterations at which the step grows (fewer or equal) and shrinks (more)
    grow_below: int = 3
    shrink_above: int = 5
    max_turn_deg: float = 30.0  #: largest angle between successive tangents before halving ds
    steps_per_period: int = 512  #: of the period map (cvbvs.solve.shooting.PeriodMap)
    method: str = "etdrk4"
    poincare_phase: float = 0.0
    bound: float = 1.0  #: |displacement|/L beyond which a map evaluation is "unbounded"
    #: a bifurcation point is located until its arclength bracket is at most this (scaled
    #: units): the parameter is then known to location_tol x |stop - start| or better
    location_tol: float = 1e-9
    #: relative step of the central difference dG/dp = (P(z; p+dp) - P(z; p-dp)) / 2 dp, with
    #: dp = fd_step x max(|p|, |stop - start|); eps^(1/3) balances truncation and rounding
    fd_step: float = 6e-6
    state_scale: float | None = None
    #: periods integrated from the static equilibrium before the first Newton solve when no
    #: start z0 is given
    transient_periods: int = 100
    dense_per_period: int = 64  #: samples per period for the amplitude (divides steps_per_period)
    #: what the amplitude measures: names of coordinates (y1, y2, midspan, yb1 .. ybn)
    amplitude_of: tuple[str, ...] = ("y1", "y2", "midspan")
    #: scaled distance of the first point off a period doubling along the critical
    #: eigenvector, when switching onto the period-2k branch
    switch_offset: float = 1e-3
    #: switch onto the period-2k branch at every period doubling found (frequency_response),
    #: up to this many doublings deep
    switch_depth: int = 1
    #: stop a branch after this many consecutive unstable orbits (stop_reason "unstable"),
    #: past the point where it lost stability; 0: never (the whole branch is traced)
    max_unstable: int = 0

    def __post_init__(self):
        from ..model.profile import ProfileError

        def bad(name, why):
            raise ProfileError(f"continuation.{name}: {why}, got {getattr(self, name)!r}")

        for name in ("ds", "ds_min", "ds_max", "newton_tol", "location_tol", "fd_step",
                     "switch_offset"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not 0 < v < np.inf:
                bad(name, "must be a number > 0")
        if not self.ds_min <= self.ds <= self.ds_max:
            bad("ds", f"must lie in [ds_min, ds_max] = [{self.ds_min}, {self.ds_max}]")
        for name in ("max_points", "max_newton", "grow_below", "shrink_above",
                     "steps_per_period", "dense_per_period"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, int) or v < 1:
                bad(name, "must be an integer >= 1")
        for name in ("transient_periods", "switch_depth", "max_unstable"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, int) or v < 0:
                bad(name, "must be an integer >= 0")
        if self.steps_per_period % self.dense_per_period:
            bad("dense_per_period", f"must divide steps_per_period={self.steps_per_period}")
        if not 0 < self.max_turn_deg < 180:
            bad("max_turn_deg", "must lie in (0, 180)")
        if self.state_scale is not None and not (isinstance(self.state_scale, (int, float))
                                                 and 0 < self.state_scale < np.inf):
            bad("state_scale", "must be a number > 0 or None")
        if not 0.0 <= self.poincare_phase < 1.0:
            bad("poincare_phase", "must lie in [0, 1)")

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


@dataclass
class BifurcationPoint:
    """A located bifurcation point of a branch of period-k orbits."""

    kind: str  #: one of KINDS
    parameter: float  #: the continuation parameter's value there
    state: np.ndarray  #: (dim,) the orbit's stroboscopic sample there
    multipliers: np.ndarray  #: (dim,) complex Floquet multipliers of the period-k map, |.| desc
    amplitude: np.ndarray  #: (n_amp,) as Branch.amplitude
    index: int  #: the branch point just before it (the point lies between index and index+1)
    test_value: float  #: the test function at the located point (~0)
    #: the critical multiplier and its eigenvector of the period-k map (for branch switching)
    critical: complex = 0.0
    eigenvector: np.ndarray | None = None
    arclength: float = float("nan")  #: scaled arclength along the branch
    #: k of the orbit there: the branch's, or half of it at a period doubling met along the
    #: doubled branch (Tracer.located_point)
    periods: int = 1

    def to_dict(self) -> dict[str, Any]:
        return {"kind": self.kind, "parameter": self.parameter, "state": self.state.tolist(),
                "multipliers": [[m.real, m.imag] for m in self.multipliers],
                "amplitude": self.amplitude.tolist(), "index": self.index,
                "test_value": self.test_value, "arclength": self.arclength,
                "periods": self.periods}


@dataclass
class Branch:
    """A branch of period-k orbits, point by point along the arclength."""

    parameter: str  #: name of the continuation parameter (an OVERRIDABLE name, e.g. "omega")
    values: np.ndarray  #: (N,) parameter values
    states: np.ndarray  #: (N, dim) stroboscopic samples
    periods: int  #: k: the orbit repeats after k forcing periods
    multipliers: np.ndarray  #: (N, dim) complex Floquet multipliers of the period-k map
    stable: np.ndarray  #: (N,) bool, every multiplier inside the unit circle
    amplitude: np.ndarray  #: (N, n_amp) half peak-to-peak over the orbit of each measure
    amplitude_names: tuple[str, ...]
    arclength: np.ndarray  #: (N,) scaled arclength from the first point
    points: list[BifurcationPoint] = field(default_factory=list)
    stop_reason: str = ""  #: one of STOP_REASONS
    newton_iterations: np.ndarray = field(default_factory=lambda: np.zeros(0, int))  #: (N,)
    residual: np.ndarray = field(default_factory=lambda: np.zeros(0))  #: (N,) |P^k(z)-z|_inf
    #: the period doubling this branch was switched from (None: traced from a start)
    origin: BifurcationPoint | None = None
    settings: ContinuationSettings | None = None
    overrides: dict = field(default_factory=dict)  #: the other parameters, fixed
    stats: dict = field(default_factory=dict)  #: map evaluations, periods integrated, seconds
    #: the brute-force seed it was traced from (cvbvs.continuation.seeds.Seed.to_dict)
    seed: dict | None = None

    def __len__(self) -> int:
        return int(self.values.size)
