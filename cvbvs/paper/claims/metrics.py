"""Per-dataset quantities the trend claims are judged on.

An :class:`Entry` is one study dataset (one omega) with its coordinate sorted, its motion
labels and its peak-to-peak amplitudes; a metric (:data:`METRICS`) maps an entry, a mask of
grid values and a dof to one number: the chaotic / non-period-1 / periodic fraction, the
switch rate (share of neighbouring grid values with different labels), the number of
different labels, the first chaotic value, the mean amplitude (overall or over chaotic
values), the largest relative amplitude jump and the share of jumps, and where the final
periodic stretch begins.
"""

from __future__ import annotations

import math
from typing import Callable

import numpy as np

from ..vocabulary import (CHAOTIC, COORDINATES, EDGE_TOL, JUMP_RELATIVE, NOT_DECIDED,
                          display_scale, is_periodic, period_label)
from .labels import decode_labels, inside, omega_of, study_of


class Entry:
    """One dataset with its study, omega, coordinate values and labels (sorted)."""

    def __init__(self, ds, motion_var: str):
        self.ds = ds
        self.study = study_of(ds)
        self.coord = COORDINATES[self.study]
        self.omega = omega_of(ds)
        x = np.asarray(ds[self.coord].values, dtype=float)
        order = np.argsort(x, kind="stable")
        self.order = order
        self.x = x[order]
        self.labels = (decode_labels(ds, motion_var)[order] if motion_var in ds else None)

    def amplitude(self, dof: str) -> np.ndarray:
        """Peak-to-peak displacement per value: a time-series variable (e.g. ``yb_midspan``)
        or ``displacement_max - displacement_min`` of a dof (``|displacement_max|`` alone
        when there is no minimum)."""
        ds = self.ds
        if dof in ds.data_vars:
            v = ds[dof]
            other = [d for d in v.dims if d != self.coord]
            a = (v.max(dim=other) - v.min(dim=other)).values
        else:
            hi = ds["displacement_max"].sel(dof=dof).values
            a = hi - ds["displacement_min"].sel(dof=dof).values if "displacement_min" in ds \
                else np.abs(hi)
        return np.asarray(a, dtype=float)[self.order]


def region(e: Entry, claim, scale_tol=True) -> np.ndarray:
    lo, hi = claim.get("lower"), claim.get("upper")
    tol = EDGE_TOL * display_scale(e.study) if scale_tol else 0.0
    lo = -np.inf if lo is None else lo
    hi = np.inf if hi is None else hi
    return inside(e.x, lo, hi, tol)


def decided(labels: np.ndarray) -> np.ndarray:
    return np.array([s not in NOT_DECIDED for s in labels], dtype=bool)


def _m_fraction(pred):
    def metric(e, mask, dof):
        lab = e.labels[mask & decided(e.labels)]
        return float(np.mean([pred(s) for s in lab])) if lab.size else math.nan
    return metric


def _m_switch_rate(e, mask, dof):
    lab = [s for s in e.labels[mask] if s not in NOT_DECIDED]
    if len(lab) < 2:
        return math.nan
    return float(np.mean([a != b for a, b in zip(lab[:-1], lab[1:])]))


def _m_n_types(e, mask, dof):
    return float(len({s for s in e.labels[mask] if s not in NOT_DECIDED}))


def _m_first_chaotic(e, mask, dof):
    x = e.x[mask][e.labels[mask] == CHAOTIC]
    return float(x[0]) if x.size else math.nan


def _m_chaotic_amplitude(e, mask, dof):
    a = e.amplitude(dof)[mask][e.labels[mask] == CHAOTIC]
    return float(np.mean(a)) if a.size else math.nan


def _m_amplitude(e, mask, dof):
    a = e.amplitude(dof)[mask]
    return float(np.nanmean(a)) if a.size else math.nan


def relative_jumps(a: np.ndarray) -> np.ndarray:
    with np.errstate(all="ignore"):
        return np.abs(np.diff(a)) / np.maximum(np.abs(a[:-1]), np.abs(a[1:]))


def _m_max_jump(e, mask, dof):
    a = e.amplitude(dof)[mask]
    return float(np.nanmax(relative_jumps(a))) if a.size > 1 else math.nan


def _m_jump_rate(e, mask, dof):
    a = e.amplitude(dof)[mask]
    return float(np.mean(relative_jumps(a) >= JUMP_RELATIVE)) if a.size > 1 else math.nan


def _m_periodic_onset_end(e, mask, dof):
    """Parameter value where the final run of periodic labels (up to the end) starts."""
    keep = mask & decided(e.labels)
    x, lab = e.x[keep], e.labels[keep]
    if not lab.size or not is_periodic(lab[-1]):
        return math.nan
    i = lab.size - 1
    while i > 0 and is_periodic(lab[i - 1]):
        i -= 1
    return float(x[i])


#: Per-dataset metrics used by the trend hooks: name -> f(entry, mask, dof) -> float.
METRICS: dict[str, Callable] = {
    "chaotic_fraction": _m_fraction(lambda s: s == CHAOTIC),
    "complex_fraction": _m_fraction(lambda s: s != period_label(1)),
    "periodic_fraction": _m_fraction(is_periodic),
    "switch_rate": _m_switch_rate,
    "n_types": _m_n_types,
    "first_chaotic": _m_first_chaotic,
    "chaotic_amplitude": _m_chaotic_amplitude,
    "amplitude": _m_amplitude,
    "max_jump": _m_max_jump,
    "jump_rate": _m_jump_rate,
    "periodic_onset_end": _m_periodic_onset_end,
}
CHAOS_METRICS = ("chaotic_fraction", "first_chaotic", "chaotic_amplitude")
