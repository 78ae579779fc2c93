"""Interval and point claims against one study dataset; every claim against many.

Verdicts (:data:`~cvbvs.paper.vocabulary.VERDICTS`): ``agrees`` when at least
``AGREE_FRACTION`` of the decided grid values inside the interval match the claimed motion (a
point claim: the nearest grid value matches), ``partly`` between ``DISAGREE_FRACTION`` and
``AGREE_FRACTION``, ``disagrees`` below ``DISAGREE_FRACTION``, ``not testable`` when no grid
value falls inside the interval (or none is decided), or the claim is a trend/general
statement without a ``how``.

Matching rules: ``periodic`` matches any ``period-k``; a list of motions ("various types of
motions including ...") matches a value whose label is any listed type, and agrees only when
at least two different types occur; ``mixed`` agrees when at least two different types occur
and disagrees otherwise.  ``undecided`` and ``transient`` values (``NOT_DECIDED``) are left
out of the fraction (they are counted and reported); ``unbounded`` counts as a decided,
non-matching label.

Open bounds (``bounds: open``, or ``half-open`` with ``open_end``) exclude grid values on the
printed bound (within ``EDGE_TOL``) unless ``honour_open=False``; closed bounds include them.
The values an interval claim names as ``exceptions`` ("... expect at kbN=117.8 and 119.273,
where ...") have point claims of their own and are left out of the interval's fraction unless
``drop_exceptions=False``.
"""

from __future__ import annotations

from collections import Counter
from typing import Any, Mapping

import numpy as np

from ..vocabulary import EDGE_TOL, MIXED, NOT_DECIDED, OMEGA_TOL, POINT_TOL, display_scale
from .hooks import evaluate_trend
from .labels import coordinate, decode_labels, empty, inside, judge, omega_of, study_of
from .load import load_claims


def evaluate(claim: Mapping[str, Any], ds, motion_var: str = "motion", *,
             honour_open: bool = True, drop_exceptions: bool = True) -> dict[str, Any]:
    """Compare one claim with one study dataset (one omega) carrying motion labels.

    Returns a dict with ``id``, ``verdict``, ``reason``, ``motion`` (claimed), ``values``
    (grid values compared), ``labels`` (their labels), ``counts`` (label -> number),
    ``n_values``, ``n_decided``, ``n_match``, ``fraction``, ``excluded`` (grid values left
    out as the claim's named ``exceptions``, which have point claims of their own; keep them
    with ``drop_exceptions=False``) and, for a point claim, ``nearest`` and ``distance``.
    Trend/general claims are passed to :func:`evaluate_trend` with this one dataset.  A
    dataset of another study or omega raises ValueError.
    """
    kind = claim["kind"]
    if kind in ("trend", "general"):
        return evaluate_trend(claim, [ds], motion_var)
    coord = coordinate(ds, claim["study"])
    om = omega_of(ds)
    if om is not None and abs(om - claim["omega"]) > OMEGA_TOL:
        raise ValueError(f"claim {claim['id']!r} is at omega={claim['omega']}, "
                         f"the dataset at omega={om}")
    values = np.asarray(ds[coord].values, dtype=float)
    labels = decode_labels(ds, motion_var)
    scale = display_scale(claim["study"])
    out: dict[str, Any] = {"id": claim["id"], "kind": kind, "motion": claim["motion"],
                           "omega": claim["omega"], "lower": claim["lower"],
                           "upper": claim["upper"], "nearest": None, "distance": None,
                           "excluded": []}
    if kind == "point":
        if values.size == 0:
            return {**out, **empty("the dataset has no values")}
        i = int(np.argmin(np.abs(values - claim["lower"])))
        dist = float(abs(values[i] - claim["lower"]))
        out.update(nearest=float(values[i]), distance=dist)
        if dist > POINT_TOL * scale:
            return {**out, **empty(f"nearest grid value {values[i]:.6g} is {dist:.3g} away "
                                    f"(> {POINT_TOL} x {scale:g})")}
        idx = np.array([i])
    else:
        b = claim["bounds"]
        end = claim.get("open_end")
        open_lo = honour_open and (b == "open" or (b == "half-open" and end == "lower"))
        open_hi = honour_open and (b == "open" or (b == "half-open" and end == "upper"))
        idx = np.flatnonzero(inside(values, claim["lower"], claim["upper"], EDGE_TOL * scale,
                                     open_lo, open_hi))
        if idx.size == 0:
            return {**out, **empty("no grid value inside the interval")}
        if drop_exceptions and claim.get("exceptions"):
            drop = set()
            for x in claim["exceptions"]:
                j = int(np.argmin(np.abs(values - x)))
                if abs(values[j] - x) <= POINT_TOL * scale:
                    drop.add(j)
            out["excluded"] = sorted(float(values[j]) for j in drop if j in set(idx.tolist()))
            idx = np.array([j for j in idx if j not in drop], dtype=int)
            if idx.size == 0:
                return {**out, **empty("only the named exceptions lie inside the interval")}
    sel = [str(s) for s in labels[idx]]
    decided = [s for s in sel if s not in NOT_DECIDED]
    out.update(values=values[idx].tolist(), labels=sel, counts=dict(Counter(sel)),
               n_values=len(sel), n_decided=len(decided))
    if not decided:
        return {**out, "verdict": "not testable", "reason": "no decided label", "n_match": 0,
                "fraction": None}
    verdict, fraction, n_match, reason = judge(claim["motion"], decided)
    if kind == "point" and claim["motion"] != MIXED:
        verdict = "agrees" if n_match else "disagrees"
        reason = f"nearest value {values[idx[0]]:.6g} is {decided[0]}"
    return {**out, "verdict": verdict, "reason": reason, "n_match": n_match,
            "fraction": fraction}



def evaluate_all(datasets, claims: list[Mapping[str, Any]] | None = None,
                 motion_var: str = "motion") -> list[dict[str, Any]]:
    """Every claim against the datasets given (a list of study datasets, any studies/omegas).

    Interval and point claims use the dataset of their study and omega (``not testable`` if
    there is none); trend and general claims get all datasets.
    """
    claims = load_claims() if claims is None else claims
    if hasattr(datasets, "data_vars"):
        datasets = [datasets]
    elif isinstance(datasets, Mapping):
        datasets = list(datasets.values())
    datasets = list(datasets)
    out = []
    for c in claims:
        if c["kind"] in ("trend", "general"):
            out.append(evaluate_trend(c, datasets, motion_var))
            continue
        match = [ds for ds in datasets if study_of(ds) == c["study"]
                 and omega_of(ds) is not None and abs(omega_of(ds) - c["omega"]) <= OMEGA_TOL]
        if not match:
            out.append({"id": c["id"], "kind": c["kind"], **empty("no dataset for this study "
                                                                   "and omega")})
        else:
            out.append(evaluate(c, match[0], motion_var))
    return out
