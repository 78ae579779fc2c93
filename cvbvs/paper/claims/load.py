"""Reading ``cvbvs/paper/claims.yaml`` and checking every entry.

Each field is checked by a JSON schema (:data:`CLAIM_SCHEMA`, with jsonschema); what one
field cannot say alone -- which fields a kind of claim needs, lower <= upper, exceptions
inside the interval, a hook's parameters -- is checked in code after it.  Either way a bad
entry raises :class:`ValueError` as ``claim '<id>', field '<field>': <what is wrong>``.
"""

from __future__ import annotations

import inspect
import math
from pathlib import Path
from typing import Any, Iterable, Mapping

import jsonschema
import yaml

from ..vocabulary import (CLAIM_MOTIONS, CLAIM_STUDIES, COORDINATES, EDGE_TOL, MIXED,
                          SECTIONS, display_scale)
from .hooks import CONVERGENCE_CHECKS, HOOK_EXPECT, TREND_HOOKS
from .metrics import METRICS

CLAIMS_FILE = Path(__file__).resolve().parents[1] / "claims.yaml"

#: What a claim is: a range or point of one motion, or a trend or general statement.
CLAIM_KINDS = ("interval", "point", "trend", "general")
BOUNDS = ("closed", "open", "half-open")
VARIABLES = ("y2", "yb1", "both")
REQUIRED = ("id", "section", "study", "kind", "quote")
OPTIONAL = ("omega", "lower", "upper", "bounds", "open_end", "motion", "exceptions",
            "variable", "note", "testable", "how", "why_not", "hook", "folds")
FIELDS = REQUIRED + OPTIONAL


def _nullable(schema: dict) -> dict:
    return {"anyOf": [{"type": "null"}, schema]}


_TEXT = {"type": "string", "minLength": 1}
_NUMBER = {"type": "number", "not": {"type": "boolean"}}
#: One entry of claims.yaml, field by field (the rules between fields are in validate_claim).
CLAIM_SCHEMA = {
    "type": "object",
    "required": list(REQUIRED),
    "additionalProperties": False,
    "properties": {
        "id": _TEXT,
        "section": {"enum": list(SECTIONS)},
        "study": {"enum": list(CLAIM_STUDIES)},
        "kind": {"enum": list(CLAIM_KINDS)},
        "quote": _TEXT,
        "note": _nullable({"type": "string"}),
        "how": _nullable({"type": "string"}),
        "why_not": _nullable({"type": "string"}),
        "omega": _nullable({**_NUMBER, "exclusiveMinimum": 0}),
        "lower": _nullable(_NUMBER),
        "upper": _nullable(_NUMBER),
        "bounds": _nullable({"enum": list(BOUNDS)}),
        "open_end": _nullable({"enum": ["lower", "upper"]}),
        "variable": _nullable({"enum": list(VARIABLES)}),
        "motion": _nullable({"anyOf": [
            {"enum": list(CLAIM_MOTIONS)},
            {"type": "array", "minItems": 2, "uniqueItems": True,
             "items": {"enum": [m for m in CLAIM_MOTIONS if m != MIXED]}}]}),
        "exceptions": _nullable({"type": "array", "items": _NUMBER}),
        "testable": _nullable({"type": "boolean"}),
        "hook": _nullable({"type": "object"}),
        # a jump claim judged again on the folds located by continuation (.folds)
        "folds": _nullable({
            "type": "object", "additionalProperties": False,
            "properties": {"profile": _TEXT,
                           "omegas": {"type": "array", "minItems": 1,
                                      "items": {**_NUMBER, "exclusiveMinimum": 0}},
                           "parameters": {"type": "array", "minItems": 1,
                                          "items": {"enum": ["kbN", "mu", "fp", "dx"]}},
                           "within": {**_NUMBER, "minimum": 0}}}),
    },
}
#: What each field must be, said the way the schema's rule would be explained to a person.
_EXPLAIN = {
    "id": "must be a string",
    "section": f"must be one of {SECTIONS}",
    "study": f"must be one of {CLAIM_STUDIES}",
    "kind": f"must be one of {CLAIM_KINDS}",
    "quote": "must be a string",
    "note": "must be a string", "how": "must be a string", "why_not": "must be a string",
    "omega": "must be a positive number or null",
    "lower": "must be a number or null (write 2.9e+10, not 2.9e10)",
    "upper": "must be a number or null (write 2.9e+10, not 2.9e10)",
    "bounds": f"must be one of {BOUNDS}",
    "open_end": "must be lower or upper",
    "variable": f"must be one of {VARIABLES}",
    "motion": ("a motion or a list of at least two different motions, each one of "
               + ", ".join(CLAIM_MOTIONS) + " (mixed not in a list)"),
    "exceptions": "a list of values, for interval claims only",
    "testable": "must be true or false",
    "hook": "must be a mapping with a name",
    "folds": "must be a mapping of profile, omegas, parameters and within",
}
_VALIDATOR = jsonschema.Draft202012Validator(CLAIM_SCHEMA)


def _fail(cid: Any, field: str, msg: str):
    raise ValueError(f"claim {cid!r}, field {field!r}: {msg}")


def _is_number(x: Any) -> bool:
    return isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)


def _schema_field(error: jsonschema.ValidationError) -> tuple[str, str]:
    """The field a schema error is about, and what to say about it."""
    if error.path:
        field = str(error.path[0])
        if field in REQUIRED and error.instance in (None, ""):
            return field, "missing"
        return field, f"{_EXPLAIN.get(field, error.message)}, got {error.instance!r}"
    if error.validator == "required":
        return next(f for f in REQUIRED if f in error.message), "missing"
    if error.validator == "additionalProperties":
        field = next(f for f in error.instance if f not in FIELDS)
        return field, f"unknown field (known: {', '.join(FIELDS)})"
    return "id", error.message


def _check_fields(raw: Mapping[str, Any]) -> None:
    """The schema, reporting the first bad field in the order of :data:`FIELDS`."""
    errors = [(*_schema_field(e), e) for e in _VALIDATOR.iter_errors(dict(raw))]
    if errors:
        order = {f: i for i, f in enumerate(FIELDS)}
        field, msg, _ = min(errors, key=lambda e: order.get(e[0], -1))
        _fail(raw.get("id"), field, msg)


def validate_claim(raw: Mapping[str, Any]) -> dict[str, Any]:
    """Check one claim and return it with every optional field present (None if absent)."""
    if not isinstance(raw, Mapping):
        raise ValueError(f"claim entry is not a mapping: {raw!r}")
    _check_fields(raw)
    cid = raw["id"]
    c = {f: raw.get(f) for f in FIELDS}
    if c["lower"] is not None and c["upper"] is not None and c["lower"] > c["upper"]:
        _fail(cid, "lower", f"lower {c['lower']} > upper {c['upper']}")
    if c["bounds"] == "half-open":
        if c["open_end"] is None:
            _fail(cid, "open_end", "half-open bounds need open_end: lower or upper")
    elif c["open_end"] is not None:
        _fail(cid, "open_end", "only for half-open bounds")
    if c["kind"] in ("interval", "point"):
        _check_interval_or_point(cid, c)
    else:
        _check_trend_or_general(cid, c)
    return c


def _check_interval_or_point(cid: Any, c: Mapping[str, Any]) -> None:
    kind = c["kind"]
    if c["omega"] is None:
        _fail(cid, "omega", f"an {kind} claim needs omega")
    if c["study"] not in ("kbN", "mu", "fp", "dx"):
        _fail(cid, "study", f"an {kind} claim needs a swept parameter")
    if c["motion"] is None:
        _fail(cid, "motion", f"an {kind} claim needs a motion")
    if c["lower"] is None or c["upper"] is None:
        _fail(cid, "lower" if c["lower"] is None else "upper", f"an {kind} claim needs it")
    if kind == "point" and c["lower"] != c["upper"]:
        _fail(cid, "upper", "a point claim has lower == upper (the point)")
    if kind == "interval" and c["bounds"] is None:
        _fail(cid, "bounds", "an interval claim needs bounds")
    if c["exceptions"] is not None:
        tol = EDGE_TOL * display_scale(c["study"])
        if kind != "interval":
            _fail(cid, "exceptions", "a list of values, for interval claims only")
        for x in c["exceptions"]:
            if not c["lower"] - tol <= x <= c["upper"] + tol:
                _fail(cid, "exceptions", f"{x!r} is not a number inside [lower, upper]")
    for f in ("testable", "how", "why_not", "hook", "folds"):
        if c[f] is not None:
            _fail(cid, f, "only for trend/general claims")


def _check_trend_or_general(cid: Any, c: Mapping[str, Any]) -> None:
    if c["exceptions"] is not None:
        _fail(cid, "exceptions", "for interval claims only")
    if c["testable"] is None:
        _fail(cid, "testable", "trend/general claims need testable: true/false")
    if c["testable"] and not c["how"]:
        _fail(cid, "how", "a testable claim needs how")
    if not c["testable"] and not c["why_not"]:
        _fail(cid, "why_not", "an untestable claim needs why_not")
    if c["folds"] is not None and not c["testable"]:
        _fail(cid, "folds", "an untestable claim is not judged on folds either")
    if c["hook"] is not None:
        if not c["testable"]:
            _fail(cid, "hook", "an untestable claim has no hook")
        if c["hook"].get("name") not in TREND_HOOKS:
            _fail(cid, "hook", f"needs name: one of {sorted(TREND_HOOKS)}")
        _check_hook(cid, c["hook"])


def _check_hook(cid: Any, hook: Mapping[str, Any]) -> None:
    """Hook parameters must be parameters of the hook function, with known values."""
    name = hook["name"]
    params = inspect.signature(TREND_HOOKS[name]).parameters
    accepted = [p for p in params if p not in ("claim", "entries")]
    required = [p for p in accepted if params[p].default is inspect.Parameter.empty]
    for k in hook:
        if k != "name" and k not in accepted:
            _fail(cid, "hook", f"{name} takes no parameter {k!r} (takes: {', '.join(accepted)})")
    for k in required:
        if k not in hook:
            _fail(cid, "hook", f"{name} needs parameter {k!r}")
    for k, v in hook.items():
        if k in ("studies", "types", "from_types", "to_types", "omegas", "dofs") and \
                not isinstance(v, list):
            _fail(cid, "hook", f"{k} must be a list")
        if k == "studies" and [s for s in v if s not in COORDINATES]:
            _fail(cid, "hook", f"unknown studies {[s for s in v if s not in COORDINATES]}")
        if k == "motion" and v not in CLAIM_MOTIONS:
            _fail(cid, "hook", f"unknown motion {v!r}")
        if k in ("types", "from_types", "to_types") and [t for t in v if t not in CLAIM_MOTIONS]:
            _fail(cid, "hook", f"unknown motions {[t for t in v if t not in CLAIM_MOTIONS]}")
        if k == "metric" and v not in METRICS:
            _fail(cid, "hook", f"unknown metric {v!r} (known: {sorted(METRICS)})")
        if k == "expect" and v not in HOOK_EXPECT.get(name, ()):
            _fail(cid, "hook", f"{name}: expect {v!r} not in {HOOK_EXPECT.get(name)}")
        if k == "omegas" and not all(_is_number(w) for w in v):
            _fail(cid, "hook", "omegas must be numbers")
    if hook.get("expect") in ("max_at", "min_at") and not _is_number(hook.get("at")):
        _fail(cid, "hook", "expect max_at/min_at needs a numeric at")
    if name == "convergence" and hook["check"] not in CONVERGENCE_CHECKS:
        _fail(cid, "hook", f"unknown convergence check {hook['check']!r}")


def load_claims(path: str | Path | None = None) -> list[dict[str, Any]]:
    """Read ``claims.yaml`` (or ``path``), validate every entry, return the claims in order."""
    with open(path or CLAIMS_FILE, encoding="utf-8") as fh:
        doc = yaml.safe_load(fh)
    if not isinstance(doc, Mapping) or not isinstance(doc.get("claims"), list):
        raise ValueError("claims file needs a top-level 'claims' list")
    claims = [validate_claim(raw) for raw in doc["claims"]]
    seen: set[str] = set()
    for c in claims:
        if c["id"] in seen:
            _fail(c["id"], "id", "duplicate id")
        seen.add(c["id"])
    return claims


def claims_by_id(claims: Iterable[Mapping[str, Any]] | None = None) -> dict[str, dict]:
    return {c["id"]: c for c in (load_claims() if claims is None else claims)}
