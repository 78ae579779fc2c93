"""The chapter "Periodic orbits and their bifurcations": every continuation the book is
handed (the configured ones' folders ``results/orbits/<name>``, :mod:`cvbvs.pipeline.orbits`;
not whatever else lies there) with its figure and the
table of its located points; on the diagnostic kbN continuation the comparison of the
located points with the label changes of the brute-force diagram; the jump claims' verdicts
on the folds (``fold_verdicts`` of the claims file).  Reads files only.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from ..paper.vocabulary import TEXT_SYMBOLS, display_scale
from ..pipeline import paths
from .bookdata import in_results, load_analysed
from .fmt import esc, num, power, scaled, table
from .fragments.prose import claim_ref, figure_md

#: the continuation whose points are compared with the brute-force diagram's label changes
COMPARED = {"profile": "diagnostic", "parameter": "kbN"}
#: kinds of point that can explain a change of the brute-force label (a fold: a jump to
#: another attractor; a period doubling: period-k to period-2k; Neimark-Sacker: to a torus;
#: a branch point: another branch of orbits crosses, which the attractor may follow)
EXPLAINING = ("fold", "period-doubling", "neimark-sacker", "branch-point")


def orbit_folders(folders) -> list[Path]:
    """The continuation folders the book was handed (the configured continuations, the
    book rule's inputs) that hold a points table; never the results folder's whole
    ``orbits`` tree, where the folders of removed entries may linger."""
    return [Path(p) for p in folders or () if (Path(p) / "points.nc").is_file()]


def _critical(modulus: np.ndarray, argument: np.ndarray) -> tuple[float, float]:
    """The multiplier nearest the unit circle: (modulus, argument in degrees)."""
    i = int(np.argmin(np.abs(modulus - 1.0)))
    return float(modulus[i]), float(np.degrees(argument[i]))


def _point_periods(branches, points, i: int) -> int:
    """k of the orbit at point i (files without ``periods``: its branch's)."""
    if "periods" in points:
        return int(points["periods"].values[i])
    return int(branches[int(points["branch"].values[i])].attrs["periods"])


def points_rows(branches, points) -> list[dict[str, Any]]:
    """One row per located point: kind, parameter, the branch's period, the critical
    multiplier, the largest modulus, the amplitudes."""
    from ..pipeline.orbits import point_kind

    parameter = points.attrs["parameter"]
    names = [str(n) for n in points["amplitude_name"].values]
    rows = []
    for i in range(points.sizes["point"]):
        modulus = points["multiplier_modulus"].values[i]
        mod, arg = _critical(modulus, points["multiplier_argument"].values[i])
        b = int(points["branch"].values[i])
        rows.append({"kind": point_kind(points, i), "value": float(points[parameter].values[i]),
                     "branch": b, "periods": _point_periods(branches, points, i),
                     "critical_modulus": mod, "critical_degrees": arg,
                     "largest_modulus": float(modulus.max()),
                     "amplitude": dict(zip(names, points["amplitude"].values[i].tolist()))})
    return rows


def _unit(parameter: str) -> str:
    """The paper's display unit of a parameter as a heading note: ' (×10¹⁰)' or ''."""
    scale = display_scale(parameter)
    return f" (×{power(scale)})" if scale != 1 else ""


def points_table_md(branches, points) -> str:
    parameter = points.attrs["parameter"]
    scale = display_scale(parameter)
    unit = _unit(parameter)
    rows = points_rows(branches, points)
    if not rows:
        return "No bifurcation point was located on its branches.\n"
    names = list(rows[0]["amplitude"])
    headers = (["type", f"{TEXT_SYMBOLS.get(parameter, parameter)}{unit}", "branch (period of the orbit)",
                "critical multiplier |λ|, arg λ", "largest |λ|"]
               + [f"amplitude {n}" for n in names])
    body = [[r["kind"], scaled(r["value"], scale, 7), f"{r['branch']} ({r['periods']})",
             f"{num(r['critical_modulus'], 6)}, {num(r['critical_degrees'], 4)}°",
             num(r["largest_modulus"]), *[num(r["amplitude"][n]) for n in names]]
            for r in rows]
    return table(headers, body) + "\n"


def label_changes(ds, parameter: str) -> list[dict[str, Any]]:
    """Neighbouring grid values of a brute-force diagram whose motion labels differ."""
    from .bookdata import motion_labels

    x = np.asarray(ds[parameter].values, float)
    labels = motion_labels(ds)
    return [{"lower": float(x[i]), "upper": float(x[i + 1]), "from": labels[i],
             "to": labels[i + 1]} for i in range(x.size - 1) if labels[i] != labels[i + 1]]


#: why a label change has no located point between its two grid values (the keys of the
#: summary; :func:`classify_changes`)
UNBRACKETED = {
    "non-periodic": "between two non-periodic motions: no periodic-orbit bifurcation need "
                    "lie there",
    "coexisting": "coexisting attractors: a traced stable orbit of the one side's period "
                  "goes on across the change (the brute-force start reached another "
                  "attractor)",
    "to non-periodic": "between a periodic and a non-periodic motion, the periodic orbit's "
                       "loss of stability not located inside",
    "multistable starts": "multistability of the brute-force starts: no stable traced "
                          "orbit across, but the starts found the one side's motion at the "
                          "other value too",
    "periodic": "between two periodic motions, no located point inside and no stable "
                "traced orbit across",
}


def _stable_at(ds, parameter: str, x: float) -> bool:
    """Whether a branch dataset has a stable orbit at parameter value x (two neighbouring
    stable points around it, or one exactly at it)."""
    v, st = np.asarray(ds[parameter].values, float), np.asarray(ds["stable"].values, bool)
    if np.any((v == x) & st):
        return True
    lo, hi = np.minimum(v[:-1], v[1:]), np.maximum(v[:-1], v[1:])
    return bool(np.any((lo <= x) & (x <= hi) & st[:-1] & st[1:]))


def classify_changes(changes, branches, located, parameter: str,
                     starts: dict | None = None) -> list[dict[str, Any]]:
    """Each label change with its verdict: "bracketed" (the located points between its two
    values) or the key of :data:`UNBRACKETED` why not, with the nearest located point.
    ``starts``: value -> the motions the brute-force study's several starts reached there."""
    from ..continuation.seeds import label_period

    starts = starts or {}
    out = []
    for c in changes:
        inside = [p for p in located if c["lower"] <= p["value"] <= c["upper"]]
        found = (starts.get(c["lower"], []), starts.get(c["upper"], []))
        row = {**c, "inside": inside, "nearest": None, "across": [], "starts": found}
        k_from, k_to = label_period(c["from"]), label_period(c["to"])
        # a point of the orbits that change: of period k_from or k_to, or a period doubling
        # of period k/2 into one of them
        row["related"] = any(p["periods"] in (k_from, k_to) or (
            p["kind"] == "period-doubling" and 2 * p["periods"] in (k_from, k_to))
            for p in inside)
        if inside:
            row["verdict"] = "bracketed"
        elif k_from is None and k_to is None:
            row["verdict"] = "non-periodic"
        else:
            # the orbit of the one side still stable at the other side's value
            row["across"] = [i for i, b in enumerate(branches)
                             for k, x in ((k_from, c["upper"]), (k_to, c["lower"]))
                             if k is not None and int(b.attrs["periods"]) == k
                             and _stable_at(b, parameter, x)]
            both = c["from"] in found[1] or c["to"] in found[0]
            row["starts_agree"] = both  # the starts found one side's motion at the other too
            row["verdict"] = ("coexisting" if row["across"] else
                              "multistable starts" if both else
                              "to non-periodic" if None in (k_from, k_to) else "periodic")
        if not inside and located:
            step = c["upper"] - c["lower"]
            near = min(located, key=lambda p: min(abs(p["value"] - c["lower"]),
                                                  abs(p["value"] - c["upper"])))
            row["nearest"] = (near, min(abs(near["value"] - c["lower"]),
                                        abs(near["value"] - c["upper"])) / step)
        out.append(row)
    return out


def bracket_rows(classified, scale) -> list[list[str]]:
    """The table's rows of :func:`classify_changes`."""
    rows = []
    for r in classified:
        if r["verdict"] == "bracketed":
            # one entry per point: a point met again on a switched branch is listed once
            named = dict.fromkeys(f"{p['kind']} (period {p['periods']}) at "
                                  f"{scaled(p['value'], scale, 7)}" for p in r["inside"])
            found = ", ".join(named)
            why = "bracketed"
        else:
            found = "none"
            if r["nearest"]:
                near, dist = r["nearest"]
                found += (f"; nearest: {near['kind']} (period {near['periods']}) at "
                          f"{scaled(near['value'], scale, 7)}, {num(dist, 3)} grid steps "
                          f"outside")
            why = UNBRACKETED[r["verdict"]]
            if r["across"]:
                why += " (branch " + ", ".join(str(i) for i in sorted(set(r["across"]))) + ")"
                why += ("; the starts found both" if r.get("starts_agree") else
                        "; the starts did not find both")
        starts = " | ".join(", ".join(m) or "–" for m in r["starts"])
        rows.append([f"[{scaled(r['lower'], scale, 6)}, {scaled(r['upper'], scale, 6)}]",
                     esc(f"{r['from']} → {r['to']}"), esc(starts), found, why])
    return rows


def start_motions(ds, parameter: str) -> dict[float, list[str]]:
    """value -> the motions of the distinct attractors the several starts of a study reached
    there ({} for a study of one start)."""
    if "attractor_motion" not in ds:
        return {}
    attrs = ds["attractor_motion"].attrs
    names = dict(zip(np.asarray(attrs["flag_values"]).tolist(),
                     [m.replace("_", "-") for m in attrs["flag_meanings"].split()]))
    out = {}
    for x, codes in zip(np.asarray(ds[parameter].values, float),
                        np.asarray(ds["attractor_motion"].values, float)):
        out[float(x)] = list(dict.fromkeys(names.get(int(c), str(int(c)))
                                           for c in codes if np.isfinite(c) and c >= 0))
    return out


def bracket_counts(classified) -> dict[str, int]:
    """{"changes": n, "bracketed": n, <UNBRACKETED key>: n ...}."""
    counts = {"changes": len(classified), "bracketed": 0,
              "bracketed by the changing periods": 0, **{k: 0 for k in UNBRACKETED},
              "coexisting, the starts found both": 0}
    for r in classified:
        counts[r["verdict"]] += 1
        counts["bracketed by the changing periods"] += bool(r["inside"] and r["related"])
        counts["coexisting, the starts found both"] += bool(r["verdict"] == "coexisting"
                                                            and r.get("starts_agree"))
    return counts


def compare_with_sweep(path: Path, branches, points) -> tuple[list, dict[str, int]]:
    """The label changes of the brute-force diagram at ``path`` inside the continued range,
    classified (:func:`classify_changes`), and their counts."""
    import json

    job = json.loads(points.attrs["job"])
    parameter = job["parameter"]
    located = [r for r in points_rows(branches, points) if r["kind"] in EXPLAINING]
    lo, hi = min(job["start"], job["stop"]), max(job["start"], job["stop"])
    ds = load_analysed(path, ("attractor_motion",))
    changes = [c for c in label_changes(ds, parameter) if lo <= c["lower"] and c["upper"] <= hi]
    classified = classify_changes(changes, branches, located, parameter,
                                  start_motions(ds, parameter))
    return classified, bracket_counts(classified)


def comparison_md(results: Path, folder: Path, branches, points, studies: dict) -> str:
    """The located points of one continuation against every brute-force study of the same
    profile, parameter and omega (not its up/down sweeps: those are in the figure)."""
    import json

    job = json.loads(points.attrs["job"])
    parameter, omega = job["parameter"], job["fixed"].get("omega")
    scale = display_scale(parameter)
    out = []
    for name, rec in studies.items():
        if (rec.get("parameter") != parameter or rec.get("profile_name", rec.get("profile"))
                != points.attrs["profile_name"] or rec.get("map") or rec.get("continuation")
                or omega not in rec.get("omegas", [])):
            continue
        path = in_results(results, paths.analysed_file(name, paths.format_number(omega)))
        if not path.is_file():
            continue
        classified, counts = compare_with_sweep(path, branches, points)
        why = "; ".join(f"{counts[k]} {UNBRACKETED[k].split(':')[0]}" for k in UNBRACKETED
                        if counts[k])
        if counts["coexisting"]:
            why += (f" ({counts['coexisting, the starts found both']} of them with both "
                    f"found by the study's several starts too)")
        out.append(f"**Against the brute-force study `{name}`**: {counts['changes']} label "
                   f"changes between neighbouring grid values inside the continued range, "
                   f"{counts['bracketed']} of them with a located point (fold, period "
                   f"doubling, Neimark–Sacker or branch point) between the two values "
                   f"({counts['bracketed by the changing periods']} with one on an orbit of "
                   f"the period of either label, or a period doubling into it)"
                   + (f"; not bracketed: {why}" if why else "") + ".\n")
        if classified:
            out.append(table([f"bracket of {TEXT_SYMBOLS.get(parameter, parameter)}"
                              + _unit(parameter),
                              "label change", "the starts' attractors (lower | upper)",
                              "located points inside", "verdict"],
                             bracket_rows(classified, scale)) + "\n")
    return "\n".join(out) or (f"No brute-force study of `{folder.name}`'s profile, parameter "
                              f"and ω was in the results to compare with.\n")


def fold_verdicts_md(fold_verdicts: dict, claims_by_id: dict) -> str:
    if not fold_verdicts:
        return "No jump claim was judged on folds (no claims file with fold verdicts).\n"
    rows = []
    for cid, v in fold_verdicts.items():
        parts = []
        for name, d in v.get("details", {}).items():
            region = ("" if d.get("region") is None else
                      f" in [{num(d['region'][0], 5)}, {num(d['region'][1], 5)}]")
            folds = ", ".join(num(f, 6) for f in d["folds"]) or "none"
            parts.append(f"`{name}`: folds at {folds}{region} → {d['verdict']}")
        rows.append([claim_ref(cid), esc(claims_by_id.get(cid, {}).get("quote", "")),
                     v["verdict"], "; ".join(parts) or esc(v.get("reason", ""))])
    return table(["claim", "the paper's words", "verdict on folds", "continuations"], rows) + "\n"


def _branches_md(branches) -> str:
    """What was traced: each branch, or (many branches) counts by period and stop reason."""
    from collections import Counter

    if len(branches) <= 6:
        return ", ".join(f"{len(b.step)} period-{b.attrs['periods']} orbits "
                         f"(stopped: {b.attrs['stop_reason']})" for b in branches)
    count = Counter((int(b.attrs["periods"]), b.attrs["stop_reason"]) for b in branches)
    orbits = sum(len(b.step) for b in branches)
    return (f"{len(branches)} branches, {orbits} orbits; by period and stop: "
            + ", ".join(f"period {k} stopped {why}: {n}" for (k, why), n in sorted(count.items())))


def _failures_md(failures: list, parameter: str) -> str:
    """The seeds not traced and the switches that failed (the points file's ``failures``)."""
    scale = display_scale(parameter)
    sym = TEXT_SYMBOLS.get(parameter, parameter)
    known = [f["at"] for f in failures if "value" in f["at"]
             and f["reason"] == "on a branch traced already"]
    other = [f for f in failures if "value" in f["at"] and f not in
             [g for g in failures if g["at"] in known]]
    switches = [f for f in failures if "origin" in f["at"]]
    out = []
    if known:
        out.append(f"Seeds whose orbit lies on a branch traced already ({len(known)}), at "
                   f"{sym}{_unit(parameter)} = " + ", ".join(
                       f"{scaled(a['value'], scale, 6)} (period {a['periods']})" for a in known)
                   + ".")
    if other:
        out.append(f"Seeds that converged to no orbit ({len(other)}): " + "; ".join(
            f"{scaled(f['at']['value'], scale, 6)} (period {f['at']['periods']}): "
            f"{esc(f['reason'])}" for f in other) + ".")
    if switches:
        out.append(f"Switches that found no branch ({len(switches)}): " + "; ".join(
            f"branch {f['at']['origin'][0]}, point {f['at']['origin'][1]}: "
            f"{esc(f['reason'].removeprefix('switch_branch: '))}" for f in switches) + ".")
    return "\n\n".join(out) + "\n"


def orbits_md(results: str | Path, studies: dict, fold_verdicts: dict,
              claims_by_id: dict, folders=()) -> str:
    """The generated part of the chapter: the continuations of ``folders``."""
    import json

    from ..pipeline.orbits import read_orbits

    results = Path(results)
    out = []
    for folder in orbit_folders(folders):
        branches, points = read_orbits(folder)
        job = json.loads(points.attrs["job"])
        name = folder.name
        parameter = job["parameter"]
        sym = TEXT_SYMBOLS.get(parameter, parameter)
        at = "" if parameter == "omega" else f" at ω = {num(job['fixed'].get('omega'))}"
        scale = display_scale(parameter)
        out.append(f"## `{name}`: {sym} from {scaled(job['start'], scale)} to "
                   f"{scaled(job['stop'], scale)}{_unit(parameter)}{at}, profile "
                   f"{points.attrs['profile_name']}\n")
        if job.get("seeds"):
            out.append("Seeded from the brute-force study's attractors: one seed per run of "
                       "equal period-k labels, traced both ways until it loses stability, "
                       "switched at its period doublings and branch points.\n")
        if points.attrs.get("status", "ok") == "no-orbit":
            out.append(f"No orbit found at the start: {esc(points.attrs['stop_reason'])}.\n")
        else:
            out.append(f"Branches: {_branches_md(branches)}.\n")
        failures = json.loads(points.attrs.get("failures", "[]"))
        if failures and points.attrs.get("status", "ok") != "no-orbit":
            out.append(_failures_md(failures, parameter))
        stem = paths.orbits_figure_stem(name)
        if in_results(results, stem + ".png").is_file():
            caption = (f"Continuation {name}: stable orbits solid, unstable dashed, located "
                       f"points marked by type, brute-force sweeps as dots")
            out.append(figure_md(f"orbits/{name}", caption))
        out.append(points_table_md(branches, points))
        if all(points.attrs["profile_name"] == v if k == "profile" else parameter == v
               for k, v in COMPARED.items()):
            out.append(comparison_md(results, folder, branches, points, studies))
    body = "\n".join(out) or "No continuation of periodic orbits was configured.\n"
    return body + "\n## The jump claims on folds\n\n" + fold_verdicts_md(fold_verdicts,
                                                                       claims_by_id)
