"""The amplitude of a periodic orbit: half the peak-to-peak range, over the whole orbit (its
dense record, PeriodMap(dense_per_period=...)), of chosen linear measures of the state.

A measure is a name: ``y1`` and ``y2`` (the vehicle's unsprung and sprung masses), ``midspan``
(the beam's displacement at x = 1/2, sum_r phi_r(1/2) y_br) or ``yb<j>`` (the j-th modal
coordinate).  Each is a row of a matrix W applied to the state z = (q, q').

The record holds N equally spaced samples of exactly one orbit (k periods, the end excluded),
so the measure is a periodic signal known to spectral accuracy between the samples: its
trigonometric interpolant (zero-padded FFT, UPSAMPLE times finer) is searched for its extremes,
each refined by the parabola through its three neighbours.  The samples' own extremes miss a
sinusoid's by up to 1 - cos(pi / N) (1.2e-3 at N = 64); the refined ones by about 1e-9
(measured in tests/test_continuation.py against the closed form of a linear oscillator).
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


UPSAMPLE = 16  #: refinement of the trigonometric interpolant before the parabolic step


def periodic_extremes(signal: np.ndarray) -> tuple[float, float]:
    """(min, max) of the trigonometric interpolant of one period of equally spaced samples."""
    n = signal.size
    if n < 4:
        return float(signal.min()), float(signal.max())
    spectrum = np.fft.rfft(signal)
    if n % 2 == 0:  # split the Nyquist term between +-n/2, as the interpolant of the samples
        spectrum[-1] *= 0.5
    fine = np.fft.irfft(spectrum, n * UPSAMPLE) * UPSAMPLE
    out = []
    for values in (-fine, fine):
        i = int(np.argmax(values))
        a, b, c = values[i - 1], values[i], values[(i + 1) % values.size]
        curvature = a - 2 * b + c
        shift = 0.5 * (a - c) / curvature if curvature < 0 else 0.0
        out.append(b - 0.25 * (a - c) * shift)
    return -out[0], out[1]


def half_range(dense: np.ndarray, W: np.ndarray) -> np.ndarray:
    """Half the peak-to-peak range of each measure over one orbit's dense record (rows:
    times; see the module docstring)."""
    signals = np.asarray(dense) @ W.T
    out = np.empty(signals.shape[1])
    for j in range(out.size):
        lo, hi = periodic_extremes(signals[:, j])
        out[j] = 0.5 * (hi - lo)
    return out
