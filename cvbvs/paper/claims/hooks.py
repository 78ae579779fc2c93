"""Trend and general claims: the hooks that judge them, and :func:`evaluate_trend`.

A claim's ``hook: {name: ..., **parameters}`` names one function of :data:`TREND_HOOKS`;
it compares metrics (:mod:`.metrics`) across omegas, along the swept parameter, between the
halves of a sweep, or looks for motion types, transitions, jumps and symmetry.  A claim's
``lower``/``upper`` restrict a trend to a region.
"""

from __future__ import annotations

import math
from typing import Any, Callable, Mapping

import numpy as np

from ..vocabulary import (AGREE_FRACTION, CHAOTIC, CONVERGENCE_RTOL, COORDINATES, EDGE_TOL,
                          JUMP_RELATIVE, NOT_DECIDED, OMEGA_TOL, POINT_TOL, RHO_AGREE,
                          RHO_PARTLY, display_scale, is_periodic)
from .labels import aggregate, judge, matches, verdict_from_fraction
from .metrics import CHAOS_METRICS, METRICS, Entry, region, relative_jumps  # noqa: F401


def _pick(entries: list[Entry], studies=None, omegas=None) -> list[Entry]:
    out = [e for e in entries if studies is None or e.study in studies]
    if omegas is not None:
        out = [e for e in out if e.omega is not None
               and any(abs(e.omega - w) <= OMEGA_TOL for w in omegas)]
    return out


def _by_study(entries: list[Entry]) -> dict[str, list[Entry]]:
    groups: dict[str, list[Entry]] = {}
    for e in entries:
        groups.setdefault(e.study, []).append(e)
    for g in groups.values():
        g.sort(key=lambda e: e.omega if e.omega is not None else math.inf)
    return groups


def _trend_verdict(vals: list[float], expect: str, omegas: list[float], at=None) -> str:
    v = np.asarray(vals, dtype=float)
    if expect in ("increasing", "decreasing"):
        d = np.diff(v) if expect == "increasing" else -np.diff(v)
        if np.all(d > 0):
            return "agrees"
        ends = v[-1] - v[0] if expect == "increasing" else v[0] - v[-1]
        return "partly" if ends > 0 else "disagrees"
    i = int(np.argmin([abs(w - at) for w in omegas]))
    if abs(omegas[i] - at) > OMEGA_TOL:
        return "not testable"
    others = np.delete(v, i)
    better = others < v[i] if expect == "max_at" else others > v[i]
    return "agrees" if better.all() else ("partly" if better.any() else "disagrees")


def _hook_across_omega(claim, entries, metric, expect, studies=None, omegas=None, at=None,
                       dof="yb1"):
    """A per-dataset metric compared across omega, study by study."""
    details, verdicts = {}, []
    for study, group in _by_study(_pick(entries, studies, omegas)).items():
        if len(group) < 2:
            details[study] = "fewer than two omegas"
            verdicts.append("not testable")
            continue
        if metric in CHAOS_METRICS and not any((e.labels == CHAOTIC).any() for e in group):
            details[study] = "no chaotic value at any omega"
            verdicts.append("not testable")
            continue
        ws = [e.omega for e in group]
        vals = [METRICS[metric](e, region(e, claim), dof) for e in group]
        if any(math.isnan(x) for x in vals):
            verdict = "not testable"
        else:
            verdict = _trend_verdict(vals, expect, ws, at)
        details[study] = {"omega": ws, metric: vals, "verdict": verdict}
        verdicts.append(verdict)
    return aggregate(verdicts), f"{metric} {expect} with omega", details


def _spearman(x: np.ndarray, y: np.ndarray) -> float:
    ok = np.isfinite(x) & np.isfinite(y)
    x, y = x[ok], y[ok]
    if x.size < 3:
        return math.nan

    def rank(a):
        order = np.argsort(a, kind="stable")
        r = np.empty(a.size)
        r[order] = np.arange(a.size)
        for val in np.unique(a):  # average ranks of ties
            tie = a == val
            r[tie] = r[tie].mean()
        return r
    rx, ry = rank(x), rank(y)
    if rx.std() == 0 or ry.std() == 0:
        return math.nan
    return float(np.corrcoef(rx, ry)[0, 1])


def _hook_along_parameter(claim, entries, expect, studies=None, omegas=None,
                          dofs=("y2", "yb1")):
    """Monotone trend of the amplitude against the swept parameter (Spearman rho)."""
    details, verdicts = {}, []
    sign = 1.0 if expect == "increasing" else -1.0
    for e in _pick(entries, studies, omegas):
        mask = region(e, claim)
        for dof in dofs:
            rho = _spearman(e.x[mask], e.amplitude(dof)[mask])
            if math.isnan(rho):
                v = "not testable"
            else:
                s = sign * rho
                v = "agrees" if s >= RHO_AGREE else ("partly" if s >= RHO_PARTLY else "disagrees")
            details[f"{e.study} omega={e.omega} {dof}"] = {"rho": rho, "verdict": v}
            verdicts.append(v)
    return aggregate(verdicts), f"amplitude {expect} along the parameter", details


def _hook_halves(claim, entries, metric, expect, studies=None, omegas=None, dof="yb1"):
    """A metric in the lower half of the (region of the) sweep against the upper half."""
    details, verdicts = {}, []
    for e in _pick(entries, studies, omegas):
        mask = region(e, claim)
        x = e.x[mask]
        if x.size < 4:
            verdicts.append("not testable")
            continue
        mid = 0.5 * (x[0] + x[-1])
        low = METRICS[metric](e, mask & (e.x <= mid), dof)
        high = METRICS[metric](e, mask & (e.x > mid), dof)
        if math.isnan(low) or math.isnan(high):
            v = "not testable"
        else:
            first, second = (low, high) if expect == "lower_higher" else (high, low)
            v = "agrees" if first > second else "disagrees"
        details[f"{e.study} omega={e.omega}"] = {"lower_half": low, "upper_half": high,
                                                  "verdict": v}
        verdicts.append(v)
    return aggregate(verdicts), f"{metric}: {expect.replace('_', ' ')}", details


def _hook_types_present(claim, entries, types=(), studies=None, omegas=None, min_distinct=0,
                        per="study"):
    """The listed motions (``periodic`` = any period_k) occur, per study or per dataset."""
    details, verdicts = {}, []
    picked = _pick(entries, studies, omegas)
    groups = (_by_study(picked) if per == "study"
              else {f"{e.study} omega={e.omega}": [e] for e in picked})
    for key, group in groups.items():
        found = {str(s) for e in group for s in e.labels if s not in NOT_DECIDED}
        missing = [t for t in types if not any(matches(s, t) for s in found)]
        ok_types = len(types) - len(missing)
        enough = len(found) >= min_distinct
        if not missing and enough:
            v = "agrees"
        elif ok_types or (not types and len(found) > 1):
            v = "partly"
        else:
            v = "disagrees"
        details[key] = {"found": sorted(found), "missing": missing, "verdict": v}
        verdicts.append(v)
    return aggregate(verdicts), "motion types present", details


def _hook_transition(claim, entries, from_types, to_types, studies=None, omegas=None):
    """Some sweep passes directly from one of ``from_types`` to one of ``to_types``."""
    found = []
    for e in _pick(entries, studies, omegas):
        lab = [(x, s) for x, s in zip(e.x, e.labels) if s not in NOT_DECIDED]
        for (x0, a), (x1, b) in zip(lab[:-1], lab[1:]):
            if matches(a, list(from_types)) and matches(b, list(to_types)) and a != b:
                found.append(f"{e.study} omega={e.omega}: {a} -> {b} at {x1:.6g}")
    if not _pick(entries, studies, omegas):
        return "not testable", "no dataset", {}
    return ("agrees" if found else "disagrees"), "transition present", {"found": found[:20]}


def _hook_alternation(claim, entries, studies=None, omegas=None, min_changes=2):
    """Periodic and non-periodic stretches alternate at least ``min_changes`` times."""
    details, verdicts = {}, []
    for study, group in _by_study(_pick(entries, studies, omegas)).items():
        best = 0
        for e in group:
            per = [is_periodic(s) for s in e.labels if s not in NOT_DECIDED]
            best = max(best, sum(a != b for a, b in zip(per[:-1], per[1:])))
        v = "agrees" if best >= min_changes else "disagrees"
        details[study] = {"changes": best, "verdict": v}
        verdicts.append(v)
    return aggregate(verdicts), "periodic / non-periodic alternation", details


def _hook_jump(claim, entries, studies=None, omegas=None, at=None, dof="yb1"):
    """A relative amplitude jump >= JUMP_RELATIVE in the claim's region (or next to ``at``)."""
    details, verdicts = {}, []
    for e in _pick(entries, studies, omegas):
        a = e.amplitude(dof)
        jumps = relative_jumps(a)
        if at is not None:
            i = int(np.argmin(np.abs(e.x - at)))
            sel = jumps[max(i - 1, 0):i + 1]
        else:
            mask = region(e, claim)
            pair = mask[:-1] & mask[1:]
            sel = jumps[pair]
        if sel.size == 0 or np.all(np.isnan(sel)):
            v, biggest = "not testable", math.nan
        else:
            biggest = float(np.nanmax(sel))
            v = "agrees" if biggest >= JUMP_RELATIVE else "disagrees"
        details[f"{e.study} omega={e.omega}"] = {"largest_relative_jump": biggest, "verdict": v}
        verdicts.append(v)
    return aggregate(verdicts), f"amplitude jump >= {JUMP_RELATIVE}", details


def _hook_argmax_away(claim, entries, value=0.0, studies=("dx",), omegas=None,
                      dofs=("y2", "yb1")):
    """The largest amplitude is more than one grid step away from ``value``."""
    details, verdicts = {}, []
    for e in _pick(entries, studies, omegas):
        step = float(np.median(np.diff(e.x))) if e.x.size > 1 else math.inf
        for dof in dofs:
            a = e.amplitude(dof)
            if np.all(np.isnan(a)):
                v, where = "not testable", math.nan
            else:
                where = float(e.x[int(np.nanargmax(a))])
                v = "agrees" if abs(where - value) > step * (1 + 1e-9) else "disagrees"
            details[f"{e.study} omega={e.omega} {dof}"] = {"argmax": where, "verdict": v}
            verdicts.append(v)
    return aggregate(verdicts), f"maximum amplitude away from {value}", details


def _hook_symmetry(claim, entries, studies=("dx",), omegas=None):
    """Labels at +x and -x agree for at least AGREE_FRACTION of the mirrored pairs."""
    details, verdicts = {}, []
    for e in _pick(entries, studies, omegas):
        tol = EDGE_TOL * display_scale(e.study)
        same = []
        for x, s in zip(e.x, e.labels):
            if x <= tol:
                continue
            j = np.flatnonzero(np.abs(e.x + x) <= tol)
            if j.size and s not in NOT_DECIDED and e.labels[j[0]] not in NOT_DECIDED:
                same.append(s == e.labels[j[0]])
        if not same:
            v, frac = "not testable", math.nan
        else:
            frac = float(np.mean(same))
            v = verdict_from_fraction(frac)
        details[f"{e.study} omega={e.omega}"] = {"pairs": len(same), "fraction_equal": frac,
                                                  "verdict": v}
        verdicts.append(v)
    return aggregate(verdicts), "mirror symmetry of the labels", details


def _hook_omega_sensitivity(claim, entries, studies=None, omegas=None,
                            expect="lower_higher"):
    """Fraction of grid values whose label differs between omegas, lower vs upper half."""
    details, verdicts = {}, []
    for study, group in _by_study(_pick(entries, studies, omegas)).items():
        if len(group) < 2:
            verdicts.append("not testable")
            continue
        ref = group[0]
        tol = POINT_TOL * display_scale(study)
        differ, xs = [], []
        for x in ref.x:
            labs = []
            for e in group:
                i = int(np.argmin(np.abs(e.x - x)))
                if abs(e.x[i] - x) <= tol and e.labels[i] not in NOT_DECIDED:
                    labs.append(e.labels[i])
            if len(labs) == len(group):
                differ.append(len(set(labs)) > 1)
                xs.append(x)
        if len(xs) < 4:
            verdicts.append("not testable")
            continue
        xs, differ = np.array(xs), np.array(differ)
        mid = 0.5 * (xs[0] + xs[-1])
        low, high = differ[xs <= mid].mean(), differ[xs > mid].mean()
        first, second = (low, high) if expect == "lower_higher" else (high, low)
        v = "agrees" if first > second else "disagrees"
        details[study] = {"lower_half": float(low), "upper_half": float(high), "verdict": v}
        verdicts.append(v)
    return aggregate(verdicts), "sensitivity of the labels to omega", details


def _hook_region_motion(claim, entries, motion, studies=None, omegas=None):
    """The claim's region shows ``motion`` at every omega (each judged as an interval claim)."""
    details, verdicts = {}, []
    for e in _pick(entries, studies, omegas):
        lab = [str(s) for s in e.labels[region(e, claim)] if s not in NOT_DECIDED]
        if not lab:
            v, fraction = "not testable", None
        else:
            v, fraction, _, _ = judge(motion, lab)
        details[f"{e.study} omega={e.omega}"] = {"fraction": fraction, "verdict": v}
        verdicts.append(v)
    return aggregate(verdicts), f"{motion} in the region at every omega", details


def _hook_convergence(claim, entries, check, dofs=("y2", "yb1")):
    """Convergence study (coordinate n_modes), amplitude per dof or time-series variable.

    ``check``: ``n1_smaller`` (n=1 below n=2 and n=3), ``n2_n3_close`` (n=2 and n=3 within
    CONVERGENCE_RTOL) or ``n2_converged`` (n=2 within CONVERGENCE_RTOL of the largest n).
    """
    if check not in CONVERGENCE_CHECKS:
        raise ValueError(f"claim {claim['id']!r}: unknown convergence check {check!r}")
    details, verdicts = {}, []
    for e in _pick(entries, ("convergence",)):
        for dof in dofs:
            a = dict(zip(e.x.astype(int).tolist(), e.amplitude(dof).tolist()))
            if not {1, 2, 3} <= set(a):
                verdicts.append("not testable")
                continue
            ref = 3 if check == "n2_n3_close" else max(a)
            if check == "n1_smaller":
                v = "agrees" if a[1] < a[2] and a[1] < a[3] else "disagrees"
                info = {"n1": a[1], "n2": a[2], "n3": a[3]}
            else:
                rel = abs(a[2] - a[ref]) / max(abs(a[2]), abs(a[ref]), 1e-300)
                v = "agrees" if rel <= CONVERGENCE_RTOL else "disagrees"
                info = {"n2": a[2], f"n{ref}": a[ref], "relative_difference": rel}
            details[dof] = {**info, "verdict": v}
            verdicts.append(v)
    return aggregate(verdicts), check, details


#: Allowed values of ``expect`` per hook.
HOOK_EXPECT = {"across_omega": ("increasing", "decreasing", "max_at", "min_at"),
               "along_parameter": ("increasing", "decreasing"),
               "halves": ("lower_higher", "upper_higher"),
               "omega_sensitivity": ("lower_higher", "upper_higher")}
#: The checks of the convergence hook.
CONVERGENCE_CHECKS = ("n1_smaller", "n2_n3_close", "n2_converged")
#: Trend hooks: ``hook: {name: ..., **parameters}`` in claims.yaml.
TREND_HOOKS: dict[str, Callable] = {
    "across_omega": _hook_across_omega,
    "along_parameter": _hook_along_parameter,
    "halves": _hook_halves,
    "types_present": _hook_types_present,
    "transition": _hook_transition,
    "alternation": _hook_alternation,
    "jump": _hook_jump,
    "argmax_away": _hook_argmax_away,
    "symmetry": _hook_symmetry,
    "omega_sensitivity": _hook_omega_sensitivity,
    "region_motion": _hook_region_motion,
    "convergence": _hook_convergence,
}
#: Hooks that read no motion labels.
_LABEL_FREE_HOOKS = ("along_parameter", "argmax_away", "jump", "convergence")


def evaluate_trend(claim: Mapping[str, Any], datasets, motion_var: str = "motion"
                   ) -> dict[str, Any]:
    """Compare a trend or general claim with study datasets through the claim's ``hook``.

    ``datasets``: one Dataset, an iterable of Datasets or a mapping whose values are Datasets;
    each carries its swept coordinate, the ``omega`` attribute and (for label metrics) the
    motion variable.  Returns ``id``, ``verdict``, ``reason`` and ``details`` (the metric
    values per study/omega).  ``not testable`` when the claim is not testable, has no ``how``,
    has no hook (a manual check), or the datasets given cannot decide it.
    """
    out = {"id": claim["id"], "kind": claim["kind"], "details": {}}
    if claim["kind"] not in ("trend", "general"):
        raise ValueError(f"claim {claim['id']!r} is a {claim['kind']} claim: use evaluate()")
    if not claim.get("testable") or not claim.get("how"):
        return {**out, "verdict": "not testable",
                "reason": claim.get("why_not") or "no test described"}
    hook = claim.get("hook")
    if not hook:
        return {**out, "verdict": "not testable",
                "reason": "no automatic hook; check by hand: " + claim["how"]}
    if hasattr(datasets, "data_vars"):
        datasets = [datasets]
    elif isinstance(datasets, Mapping):
        datasets = list(datasets.values())
    entries = [Entry(ds, motion_var) for ds in datasets]
    params = {k: (tuple(v) if isinstance(v, list) else v) for k, v in hook.items()
              if k != "name"}
    if hook["name"] not in _LABEL_FREE_HOOKS:
        studies = params.get("studies") or tuple(s for s in COORDINATES if s != "convergence")
        used = _pick(entries, studies, params.get("omegas"))
        if any(e.labels is None for e in used):
            raise ValueError(f"claim {claim['id']!r}: a {studies} dataset has no motion "
                             f"variable {motion_var!r}")
        entries = [e for e in entries if e.labels is not None]
    verdict, reason, details = TREND_HOOKS[hook["name"]](claim, entries, **params)
    if not details and verdict == "not testable":
        reason = "no matching dataset: " + reason
    return {**out, "verdict": verdict, "reason": reason, "details": details}
