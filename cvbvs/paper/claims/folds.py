"""The paper's jump claims judged on folds located by continuation of periodic orbits.

A brute-force sweep sees a jump as a large change of amplitude between two grid values; a
jump of a forced oscillator is a fold (saddle-node) of its periodic orbits, where the
attractor it was on ceases to exist.  A claim with a ``folds:`` entry (claims.yaml) is
judged on the points tables of the continuations (``results/orbits/<name>/points.nc``,
:mod:`cvbvs.pipeline.orbits`) that continue the claim's parameter for the given profile at
the claim's omega (or ``omegas``):

* ``agrees`` -- a fold lies in the claim's region: [lower - within, upper + within] (a
  point claim ``lower == upper`` with ``within`` its grid step: between its neighbours), or
  anywhere on the continued range when the claim names no region;
* ``disagrees`` -- a branch of such a continuation covers the region and no fold lies in it;
* ``not testable`` -- no continuation covers the region.

The folds of every continuation that covers it are listed, each with its branch's period.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any, Iterable

import numpy as np

from ..vocabulary import COORDINATES, OMEGA_TOL, display_scale
from .labels import aggregate


def load_orbits(folders: Iterable[str | Path]) -> list[dict[str, Any]]:
    """Each continuation folder as {name, profile, parameter, omega, range, folds}, read from
    its points table and branch files."""
    from ...pipeline.orbits import read_orbits, point_kind

    out = []
    for folder in folders:
        branches, points = read_orbits(folder)
        job = json.loads(points.attrs["job"])
        parameter = job["parameter"]
        covered = [(float(np.nanmin(b[parameter].values)), float(np.nanmax(b[parameter].values)),
                    int(b.attrs["periods"])) for b in branches if b.sizes["step"]]
        folds = [{"value": float(points[parameter].values[i]),
                  "branch": int(points["branch"].values[i]),
                  "periods": int(branches[int(points["branch"].values[i])].attrs["periods"])}
                 for i in range(points.sizes["point"]) if point_kind(points, i) == "fold"]
        out.append({"name": points.attrs["continuation"], "profile": points.attrs["profile_name"],
                    "parameter": parameter, "omega": job["fixed"].get("omega"),
                    "covered": covered, "folds": folds})
    return out


def judge_folds(claim: dict[str, Any], orbits: list[dict[str, Any]]) -> dict[str, Any]:
    """The verdict of one claim with ``folds`` on the continuations ``orbits``."""
    spec = claim["folds"]
    parameters = spec.get("parameters") or [COORDINATES[claim["study"]]]
    omegas = spec.get("omegas") or ([claim["omega"]] if claim.get("omega") else None)
    within = float(spec.get("within", 0.0))
    profile = spec.get("profile", "literal")
    lo = claim.get("lower")
    hi = claim.get("upper")
    verdicts, details = [], {}
    for c in orbits:
        if c["parameter"] not in parameters or c["profile"] != profile:
            continue
        if omegas is not None and not any(c["omega"] is not None
                                          and abs(c["omega"] - w) <= OMEGA_TOL for w in omegas):
            continue
        region = (-np.inf, np.inf) if lo is None else (lo - within, hi + within)
        covers = any(a <= region[0] and region[1] <= b for a, b, _ in c["covered"]) \
            if lo is not None else bool(c["covered"])
        inside = [f for f in c["folds"] if region[0] <= f["value"] <= region[1]]
        if inside:
            v = "agrees"
        elif covers:
            v = "disagrees"
        else:
            v = "not testable"
        scale = display_scale(c["parameter"])
        details[c["name"]] = {
            "verdict": v, "omega": c["omega"],
            "region": None if lo is None else [region[0] / scale, region[1] / scale],
            "folds": [f["value"] / scale for f in c["folds"]],
            "folds_in_region": [f["value"] / scale for f in inside],
            "covered": [[a / scale, b / scale] for a, b, _ in c["covered"]],
            "unit": scale}
        verdicts.append(v)
    if not verdicts:
        return {"id": claim["id"], "verdict": "not testable",
                "reason": f"no continuation of {parameters} for profile {profile} at omega "
                          f"{omegas}", "details": {}}
    return {"id": claim["id"], "verdict": aggregate(verdicts),
            "reason": "a located fold in the claim's region" + (
                f" (widened by {within:g})" if within else ""), "details": details}


def fold_verdicts(claims: list[dict[str, Any]], folders: Iterable[str | Path]
                  ) -> dict[str, Any]:
    """claim id -> fold verdict, for every claim with ``folds`` ({} without continuations)."""
    orbits = load_orbits(folders)
    return {c["id"]: judge_folds(c, orbits) for c in claims if c.get("folds") is not None}
