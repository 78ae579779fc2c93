"""The amplitude of a periodic orbit: half the peak-to-peak range, over the whole orbit (its
dense record, PeriodMap(dense_per_period=...)), of chosen linear measures of the state.

A measure is a name: ``y1`` and ``y2`` (the vehicle's unsprung and sprung masses), ``midspan``
(the beam's displacement at x = 1/2, sum_r phi_r(1/2) y_br) or ``yb<j>`` (the j-th modal
coordinate).  Each is a row of a matrix W applied to the state z = (q, q').
"""

from __future__ import annotations

import re

import numpy as np

from ..model.galerkin import mode_shapes
from ..model.profile import ProfileError


def measure_matrix(names: tuple[str, ...], n_modes: int) -> np.ndarray:
    """W, (len(names), 2 (n_modes + 2)): row i gives measure i of a state."""
    m = n_modes + 2
    W = np.zeros((len(names), 2 * m))
    for i, name in enumerate(names):
        modal = re.fullmatch(r"yb([1-9][0-9]*)", name)
        if name == "y1":
            W[i, 0] = 1.0
        elif name == "y2":
            W[i, 1] = 1.0
        elif name == "midspan":
            W[i, 2:m] = mode_shapes(0.5, n_modes)
        elif modal and int(modal.group(1)) <= n_modes:
            W[i, 1 + int(modal.group(1))] = 1.0
        else:
            raise ProfileError(f"continuation.amplitude_of: {name!r} is not y1, y2, midspan or "
                               f"yb1 .. yb{n_modes}")
    return W


def half_range(dense: np.ndarray, W: np.ndarray) -> np.ndarray:
    """Half the peak-to-peak range of each measure over the dense record (rows: times)."""
    return 0.5 * np.ptp(np.asarray(dense) @ W.T, axis=0)
