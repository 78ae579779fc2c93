"""Motion labels read from a dataset, and matched against what a claim says.

A dataset's int ``motion`` variable names its codes in the CF attributes ``flag_values`` and
``flag_meanings`` (words such as ``period_3``, see :mod:`cvbvs.paper.vocabulary`);
:func:`decode_labels` returns them as labels (``period-3``).  :func:`judge` turns the decided
labels of an interval into a verdict, :func:`aggregate` many verdicts into one.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ..vocabulary import (AGREE_FRACTION, COORDINATES, DISAGREE_FRACTION, MIXED, PERIODIC,
                          flag_word, is_label, is_periodic, label_of_flag)


def decode_labels(ds, motion_var: str = "motion") -> np.ndarray:
    """The motion variable as an array of label names (see :data:`LABELS`)."""
    if motion_var not in ds:
        raise ValueError(f"the dataset has no motion variable {motion_var!r}")
    var = ds[motion_var]
    values = np.atleast_1d(np.asarray(var.attrs["flag_values"])).astype(int).tolist()
    names = str(var.attrs["flag_meanings"]).split()
    if len(values) != len(names):
        raise ValueError(f"{motion_var}: flag_values and flag_meanings differ in length")
    names = [label_of_flag(n) for n in names]
    unknown = [flag_word(n) for n in names if not is_label(n)]
    if unknown:
        raise ValueError(f"{motion_var}: unknown motion names {unknown}")
    table = dict(zip(values, names))
    codes = np.asarray(var.values).astype(int).ravel()
    missing = sorted(set(codes.tolist()) - set(table))
    if missing:
        raise ValueError(f"{motion_var}: codes {missing} not in flag_values")
    return np.array([table[k] for k in codes.tolist()], dtype=object)


def matches(label: str, motion: str | list[str]) -> bool:
    """Whether one dataset label matches a claimed motion (or any of a list)."""
    if isinstance(motion, list):
        return any(matches(label, m) for m in motion)
    if motion == PERIODIC:
        return is_periodic(label)
    return label == motion


def coordinate(ds, study: str | None = None) -> str:
    if study is not None:
        coord = COORDINATES[study]
        if coord not in ds.coords:
            raise ValueError(f"dataset has no coordinate {coord!r} for study {study!r}")
        return coord
    for coord in COORDINATES.values():
        if coord in ds.coords and coord in ds.dims:
            return coord
    raise ValueError("dataset has none of the study coordinates " + ", ".join(COORDINATES.values()))


def study_of(ds) -> str:
    coord = coordinate(ds)
    return next(s for s, c in COORDINATES.items() if c == coord)


def omega_of(ds) -> float | None:
    om = ds.attrs.get("omega")
    return None if om is None else float(om)


def inside(values: np.ndarray, lower: float, upper: float, tol: float,
            open_lower: bool = False, open_upper: bool = False) -> np.ndarray:
    lo = values >= lower - tol if not open_lower else values > lower + tol
    hi = values <= upper + tol if not open_upper else values < upper - tol
    return lo & hi


def verdict_from_fraction(fraction: float) -> str:
    if fraction >= AGREE_FRACTION:
        return "agrees"
    if fraction >= DISAGREE_FRACTION:
        return "partly"
    return "disagrees"


def judge(motion, labels: list[str]) -> tuple[str, float | None, int, str]:
    """Verdict, fraction, number matching and reason for decided labels against a motion."""
    n = len(labels)
    distinct = set(labels)
    if motion == MIXED:
        ok = len(distinct) >= 2
        return ("agrees" if ok else "disagrees", None, n if ok else 0,
                f"{len(distinct)} different type(s) found")
    hit = [lab for lab in labels if matches(lab, motion)]
    fraction = len(hit) / n
    verdict = verdict_from_fraction(fraction)
    reason = f"{len(hit)} of {n} decided values match"
    if isinstance(motion, list) and verdict == "agrees" and len(set(hit)) < 2:
        verdict = "partly"
        reason += "; but only one of the listed types occurs"
    return verdict, fraction, len(hit), reason




def empty(reason: str) -> dict[str, Any]:
    return {"verdict": "not testable", "reason": reason, "values": [], "labels": [],
            "counts": {}, "n_values": 0, "n_decided": 0, "n_match": 0, "fraction": None}



def aggregate(verdicts: list[str]) -> str:
    v = [x for x in verdicts if x != "not testable"]
    if not v:
        return "not testable"
    if all(x == "agrees" for x in v):
        return "agrees"
    if all(x == "disagrees" for x in v):
        return "disagrees"
    return "partly"
