"""The CVBVS entry points: branches of periodic orbits of a profile, in any overridable
parameter (omega included, where the forcing period itself changes)."""

from __future__ import annotations

from typing import Any

import numpy as np

from .branch import BifurcationPoint, Branch, ContinuationSettings

DEFAULT_SETTINGS = ContinuationSettings()


def continue_orbits(profile, overrides: dict[str, Any], parameter: str, start: float,
                    stop: float, *, periods: int = 1, z0: np.ndarray | None = None,
                    settings: ContinuationSettings = DEFAULT_SETTINGS) -> Branch:
    """The branch of period-``periods`` orbits through the orbit at ``parameter = start``
    (found from ``z0``, or from the static equilibrium after settings.transient_periods),
    traced by pseudo-arclength towards ``stop`` until a parameter bound, max_points, or a
    failure (``Branch.stop_reason``).  ``overrides`` fixes the other parameters."""
    raise NotImplementedError


def switch_branch(profile, overrides: dict[str, Any], parameter: str,
                  point: BifurcationPoint, branch: Branch, *,
                  settings: ContinuationSettings = DEFAULT_SETTINGS) -> Branch:
    """The period-2k branch born at the period doubling ``point`` of ``branch`` (a period-k
    branch): started off the point along the critical eigenvector, traced within the
    parameter bounds of ``branch``."""
    raise NotImplementedError


def frequency_response(profile, overrides: dict[str, Any], omega_start: float,
                       omega_stop: float, *,
                       settings: ContinuationSettings = DEFAULT_SETTINGS) -> list[Branch]:
    """The period-1 branch in omega from ``omega_start`` to ``omega_stop``, then the
    period-2k branches switched onto at its period doublings (settings.switch_depth deep):
    the main branch first."""
    raise NotImplementedError
