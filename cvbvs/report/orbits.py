"""The chapter "Periodic orbits and their bifurcations": every continuation of the results
folder (``results/orbits/<name>``, :mod:`cvbvs.pipeline.orbits`) with its figure and the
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


def orbit_folders(results: str | Path) -> list[Path]:
    root = in_results(results, paths.orbits_dir("x")).parent
    return sorted(p for p in root.glob("*") if (p / "points.nc").is_file())


def _critical(modulus: np.ndarray, argument: np.ndarray) -> tuple[float, float]:
    """The multiplier nearest the unit circle: (modulus, argument in degrees)."""
    i = int(np.argmin(np.abs(modulus - 1.0)))
    return float(modulus[i]), float(np.degrees(argument[i]))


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
                     "branch": b, "periods": int(branches[b].attrs["periods"]),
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
    headers = (["type", f"{TEXT_SYMBOLS.get(parameter, parameter)}{unit}", "branch (period)",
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


def bracket_rows(changes, located, scale) -> list[list[str]]:
    """Each label change with the located points inside its bracket, or the nearest one
    and its distance in grid steps."""
    rows = []
    for c in changes:
        inside = [p for p in located if c["lower"] <= p["value"] <= c["upper"]]
        if inside:
            found = ", ".join(f"{p['kind']} at {scaled(p['value'], scale, 7)}" for p in inside)
            verdict = "bracketed"
        elif located:
            step = c["upper"] - c["lower"]
            near = min(located, key=lambda p: min(abs(p["value"] - c["lower"]),
                                                  abs(p["value"] - c["upper"])))
            dist = min(abs(near["value"] - c["lower"]), abs(near["value"] - c["upper"])) / step
            found = (f"none; nearest: {near['kind']} at {scaled(near['value'], scale, 7)}, "
                     f"{num(dist, 3)} grid steps outside")
            verdict = "not bracketed"
        else:
            found, verdict = "none located", "not bracketed"
        rows.append([f"[{scaled(c['lower'], scale, 6)}, {scaled(c['upper'], scale, 6)}]",
                     esc(f"{c['from']} → {c['to']}"), found, verdict])
    return rows


def comparison_md(results: Path, folder: Path, branches, points, studies: dict) -> str:
    """The located points of one continuation against every brute-force study of the same
    profile, parameter and omega (not its up/down sweeps: those are in the figure)."""
    import json

    job = json.loads(points.attrs["job"])
    parameter, omega = job["parameter"], job["fixed"].get("omega")
    scale = display_scale(parameter)
    located = [r for r in points_rows(branches, points) if r["kind"] in EXPLAINING]
    lo, hi = min(job["start"], job["stop"]), max(job["start"], job["stop"])
    out = []
    for name, rec in studies.items():
        if (rec.get("parameter") != parameter or rec.get("profile_name", rec.get("profile"))
                != points.attrs["profile_name"] or rec.get("map") or rec.get("continuation")
                or omega not in rec.get("omegas", [])):
            continue
        path = in_results(results, paths.analysed_file(name, paths.format_number(omega)))
        if not path.is_file():
            continue
        ds = load_analysed(path)
        changes = [c for c in label_changes(ds, parameter)
                   if lo <= c["lower"] and c["upper"] <= hi]
        rows = bracket_rows(changes, located, scale)
        n_in = sum(r[-1] == "bracketed" for r in rows)
        out.append(f"**Against the brute-force study `{name}`**: {len(changes)} label changes between neighbouring grid values inside the "
                   f"continued range, {n_in} of them with a located point (fold, period "
                   f"doubling, Neimark–Sacker or branch point) between the two values.\n")
        if rows:
            out.append(table([f"bracket of {TEXT_SYMBOLS.get(parameter, parameter)}"
                              + _unit(parameter),
                              "label change", "located points inside", "verdict"], rows) + "\n")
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


def orbits_md(results: str | Path, studies: dict, fold_verdicts: dict,
              claims_by_id: dict) -> str:
    """The generated part of the chapter."""
    import json

    from ..pipeline.orbits import read_orbits

    results = Path(results)
    out = []
    for folder in orbit_folders(results):
        branches, points = read_orbits(folder)
        job = json.loads(points.attrs["job"])
        name = folder.name
        parameter = job["parameter"]
        sym = TEXT_SYMBOLS.get(parameter, parameter)
        at = "" if parameter == "omega" else f" at ω = {num(job['fixed'].get('omega'))}"
        kinds = ", ".join(f"{len(b.step)} period-{b.attrs['periods']} orbits "
                          f"(stopped: {b.attrs['stop_reason']})" for b in branches)
        scale = display_scale(parameter)
        out.append(f"## `{name}`: {sym} from {scaled(job['start'], scale)} to "
                   f"{scaled(job['stop'], scale)}{_unit(parameter)}{at}, profile "
                   f"{points.attrs['profile_name']}\n")
        out.append(f"Branches: {kinds}.\n")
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
