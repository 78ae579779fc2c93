"""What the parameters chapter reports, computed from the profiles the configured studies use.

Only linear algebra (static equilibrium by Newton's method, eigenvalues of the linearised
system), no time integration: :func:`book_parameters` takes the studies of a pipeline config
(``Study.to_dict()`` of each) and returns a JSON-ready mapping with

``profiles``
    for the ``literal`` profile (Table 1 as printed, always present as the reference) and
    every profile a study uses: Table 1 in SI units with units and meanings, the options, the
    dimensionless overrides, ``implied`` (every value :func:`cvbvs.dimensionless.report` gives
    from the SI values alone, overrides removed) and ``effective`` (with the overrides);
``studies``
    per study: its config (profile, parameter, grid ends and count, omegas, fixed values,
    settings), the linearisation (natural frequencies |lambda|, damped frequencies Im lambda,
    damping ratios, stability, static equilibrium) at the study's fixed parameters with the
    swept parameter at its first, middle and last value, and for each omega where it sits:
    omega in tau units over each natural frequency;
``reference`` and ``option_effects``
    the reference point (the first swept study's profile, fixed values, middle value and first
    omega) and, for every option of :data:`cvbvs.profile.OPTIONS` and each of its values, the
    linearisation there -- what changing that option does before any simulation;
``options``
    the options table (allowed values, default, reason);
``paper``
    the paper's swept ranges, grid steps and omegas (from :mod:`cvbvs.paper.vocabulary`).
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any, Mapping

import numpy as np

from ..paper.claims import load_claims
from ..paper.vocabulary import PAPER_GRID_STEPS, SWEEP_RANGES
from ..pipeline.dataset import dof_names
from ..model.dimensionless import coefficients, report
from ..model.system import assemble, linearise
from ..model.profile import _NUMERIC_FIELDS, OPTIONS, Profile, load_profile

#: The profile that is Table 1 as printed; always reported, as the reference.
REFERENCE_PROFILE = "literal"
TABLE1_SECTIONS = ("beam", "vehicle", "load", "geometry")


def _clean(obj: Any) -> Any:
    """numpy scalars and arrays -> plain Python, for JSON."""
    if isinstance(obj, Mapping):
        return {str(k): _clean(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_clean(v) for v in obj]
    if isinstance(obj, np.ndarray):
        return [_clean(v) for v in obj.tolist()]
    if isinstance(obj, (np.bool_, bool)):
        return bool(obj)
    if isinstance(obj, (np.integer,)):
        return int(obj)
    if isinstance(obj, (np.floating, float)):
        return float(obj)
    return obj


def without_overrides(profile: Profile) -> Profile:
    """The profile with its ``dimensionless`` section emptied: what its SI values imply."""
    data = profile.to_dict()
    data["dimensionless"] = {}
    if data["options"].get("omega_unit", "Omega").startswith("natural"):
        data["options"]["omega_unit"] = "Omega"  # a natural-frequency unit needs an omega
    return Profile.from_dict(data)


def profile_record(profile: Profile) -> dict[str, Any]:
    table1 = {
        section: {key: {"value": getattr(profile, section)[key], "unit": unit,
                        "meaning": meaning}
                  for key, (_kind, unit, meaning) in _NUMERIC_FIELDS[section].items()}
        for section in TABLE1_SECTIONS
    }
    return {
        "name": profile.name,
        "description": " ".join(profile.description.split()),
        "table1": table1,
        "options": dict(profile.options),
        "dimensionless_overrides": dict(profile.dimensionless),
        "implied": report(without_overrides(profile)),
        "effective": report(profile),
    }


def linear_point(profile: Profile, overrides: Mapping[str, Any]) -> dict[str, Any]:
    """The linearisation of one parameter point, and its forcing frequency in tau units."""
    coeffs = coefficients(profile, **overrides)
    system = assemble(coeffs)
    lin = linearise(system)
    return {
        "frequencies": lin.frequencies,
        "damped": np.abs(lin.eigenvalues.imag),
        "damping_ratios": lin.damping_ratios,
        "real_parts": lin.eigenvalues.real,
        "max_real": float(np.max(lin.eigenvalues.real)),
        "stable": lin.stable,
        "omega_tau": system.omega_tau,
        "q_static": dict(zip(dof_names(coeffs.n_modes), lin.q_static.tolist())),
        "b": coeffs.b, "x0": coeffs.x0, "n_modes": coeffs.n_modes,
    }


def _position(omega_tau: float, freqs: np.ndarray) -> str:
    """Where a forcing frequency sits among the natural frequencies, in words."""
    freqs = np.sort(np.asarray(freqs))
    k = int(np.searchsorted(freqs, omega_tau))
    if k == 0:
        return "below the lowest"
    if k == freqs.size:
        return "above the highest"
    return f"between modes {k} and {k + 1}"


def _sample_indices(n: int) -> list[int]:
    return sorted({0, (n - 1) // 2, n - 1})


def study_record(study: Mapping[str, Any], profile: Profile) -> dict[str, Any]:
    values = list(study["values"])
    parameter = study["parameter"]
    fixed = dict(study.get("fixed") or {})
    omegas = list(study["omegas"])
    samples = []
    for i in _sample_indices(len(values)):
        v = values[i]
        point = linear_point(profile, {**fixed, parameter: v, "omega": omegas[0]})
        point["value"] = v
        point["index"] = i
        per_omega = []
        for w in omegas:
            w_tau = assemble(coefficients(profile, **{**fixed, parameter: v, "omega": w})
                             ).omega_tau
            f = np.asarray(point["frequencies"])
            per_omega.append({"omega": w, "omega_tau": w_tau, "ratios": (w_tau / f).tolist(),
                              "position": _position(w_tau, f)})
        point["omegas"] = per_omega
        samples.append(point)
    return {
        "name": study["name"],
        "profile": study["profile"],
        "profile_name": profile.name,
        "options": dict(study.get("options") or {}),
        "parameter": parameter,
        "n_values": len(values),
        "first": values[0],
        "last": values[-1],
        "values": values if len(values) <= 16 else None,
        "omegas": omegas,
        "fixed": fixed,
        "settings": dict(study.get("settings") or {}),
        "description": study.get("description", ""),
        "map": bool(study.get("map")),
        "continuation": study.get("continuation"),
        "linearisation": samples,
    }


def reference_point(studies: Mapping[str, Mapping[str, Any]]) -> dict[str, Any] | None:
    """The first swept study (not n_modes) at its middle value and first omega."""
    for name, s in studies.items():
        if s["parameter"] == "n_modes":
            continue
        values = list(s["values"])
        return {"study": name, "profile": s["profile"],
                "overrides": {**(s.get("fixed") or {}),
                              s["parameter"]: values[(len(values) - 1) // 2],
                              "omega": s["omegas"][0]}}
    for name, s in studies.items():
        return {"study": name, "profile": s["profile"],
                "overrides": {**(s.get("fixed") or {}), "omega": s["omegas"][0]}}
    return None


def option_effects(profile: Profile, overrides: Mapping[str, Any]) -> dict[str, Any]:
    """The linearisation at ``overrides`` for each value of each option."""
    out: dict[str, Any] = {}
    for option, (allowed, _default, _why) in OPTIONS.items():
        rows = {}
        for value in allowed:
            changes: dict[str, Any] = {"options": {option: value}}
            if value.startswith("natural") and "omega" in overrides:
                changes["dimensionless"] = {"omega": overrides["omega"]}
            try:
                variant = profile.replace(**changes)
                rows[value] = linear_point(variant, overrides)
            except (ValueError, RuntimeError, np.linalg.LinAlgError) as err:
                rows[value] = {"error": str(err)}
        out[option] = {"current": profile.options[option], "values": rows}
    return out


def paper_omegas() -> dict[str, list[float]]:
    """The omegas the paper uses, per study: those of its claims (claims.yaml) and of its
    figures (:data:`cvbvs.plots.registry.PAPER_FIGURES`, e.g. Fig. 24 at 1.07 and 2.98)."""
    out: dict[str, set] = {}
    for c in load_claims():
        if c["omega"] is not None and c["study"] in SWEEP_RANGES:
            out.setdefault(c["study"], set()).add(float(c["omega"]))
    try:
        from ..pipeline.figures import PAPER_FIGURES
    except ImportError:  # matplotlib missing: the claims' omegas only
        PAPER_FIGURES = {}
    for spec in PAPER_FIGURES.values():
        for study, omega in spec["inputs"]:
            if study in SWEEP_RANGES:
                out.setdefault(study, set()).add(float(omega))
    return {k: sorted(v) for k, v in out.items()}


def study_profile(study: Mapping[str, Any]) -> tuple[str, Profile]:
    """The profile a study runs with (its ``options`` applied) and a label naming it."""
    profile = load_profile(study["profile"])
    options = dict(study.get("options") or {})
    if not options:
        return profile.name, profile
    label = profile.name + " (" + ", ".join(f"{k}: {v}" for k, v in options.items()) + ")"
    return label, profile.replace(options=options)


def book_parameters(studies: Mapping[str, Mapping[str, Any]]) -> dict[str, Any]:
    """Everything the parameters chapter reports (see the module docstring)."""
    profiles: dict[str, Profile] = {REFERENCE_PROFILE: load_profile(REFERENCE_PROFILE)}
    labels: dict[str, str] = {}
    for name, s in studies.items():
        label, p = study_profile(s)
        labels[name] = label
        profiles.setdefault(label, p)
    ref = reference_point(studies)
    ref_profile = study_profile(studies[ref["study"]])[1] if ref else profiles[REFERENCE_PROFILE]
    records = {}
    for name, s in studies.items():
        label, p = study_profile(s)
        records[name] = study_record(s, p)
        records[name]["profile_name"] = label
    out = {
        "profiles": {label: {**profile_record(p), "label": label}
                     for label, p in profiles.items()},
        "studies": records,
        "reference": ref,
        "option_effects": option_effects(ref_profile, ref["overrides"]) if ref else {},
        "options": [{"name": k, "allowed": list(a), "default": d, "why": why}
                    for k, (a, d, why) in OPTIONS.items()],
        "paper": {"sweep_ranges": {k: list(v) for k, v in SWEEP_RANGES.items()},
                  "grid_steps": dict(PAPER_GRID_STEPS), "omegas": paper_omegas()},
    }
    return _clean(out)


def write_parameters(path: str | Path, studies: Mapping[str, Mapping[str, Any]]) -> Path:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    data = book_parameters(studies)
    tmp = path.with_name(f".{path.name}.tmp")
    tmp.write_text(json.dumps(data, indent=1, allow_nan=True), encoding="utf-8")
    tmp.replace(path)
    return path


def finite(x: Any) -> bool:
    return isinstance(x, (int, float)) and math.isfinite(x)
