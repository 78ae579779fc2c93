"""Continuation of periodic orbits of the forced CVBVS, with Floquet multipliers, located
bifurcation points and frequency-response curves (issue 14).

* :mod:`.branch` -- what a run returns (:class:`Branch`, :class:`BifurcationPoint`) and
  :class:`ContinuationSettings`;
* :mod:`.arclength` -- pseudo-arclength continuation of fixed points of a family of maps
  (generic: any period map with a monodromy, ours or a test's);
* :mod:`.bifurcations` -- test functions on the multipliers, detection and location;
* :mod:`.amplitude` -- the amplitude measures along an orbit;
* :mod:`.orbits` -- the CVBVS entry points: :func:`continue_orbits`, :func:`switch_branch`,
  :func:`frequency_response`, and the seeded ones :func:`seeded_orbits` (:mod:`.seeds`: from the attractors of a brute-force diagram).
"""

from .branch import KINDS, STOP_REASONS, BifurcationPoint, Branch, ContinuationSettings
from .arclength import ContinuationError
from .orbits import continue_orbits, frequency_response, seeded_orbits, switch_branch
from .seeds import Seed, seeds_from_labels

__all__ = ["KINDS", "STOP_REASONS", "BifurcationPoint", "Branch", "ContinuationSettings",
           "ContinuationError", "Seed", "continue_orbits", "frequency_response",
           "seeded_orbits", "seeds_from_labels", "switch_branch"]
