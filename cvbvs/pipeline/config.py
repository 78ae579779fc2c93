"""The one gate of a pipeline config: ``config.schema.yaml`` checked with jsonschema, its
defaults applied, then the checks that need the model (:func:`cvbvs.pipeline.studies.load_studies`).

Every error is one line, ``<field path>: <what is wrong> (<what is allowed>)``; the workflow
prints it as ``cvbvs: invalid configuration: ...`` before any job starts.
"""

from __future__ import annotations

import functools
from pathlib import Path
from typing import Any, Iterator, Mapping, MutableMapping

SCHEMA_FILE = Path(__file__).with_name("config.schema.yaml")


class ConfigError(ValueError):
    """A pipeline config (or a study in it) is invalid; the message names the field."""


@functools.cache
def schema() -> dict[str, Any]:
    import yaml

    return yaml.safe_load(SCHEMA_FILE.read_text())


@functools.cache
def _validator():
    import jsonschema

    cls = jsonschema.validators.validator_for(schema())
    return cls(schema())


def field_path(parts) -> str:
    """("studies", "kbN", "omegas", 1) -> "studies.kbN.omegas[1]"."""
    out = ""
    for p in parts:
        out += f"[{p}]" if isinstance(p, int) else (f".{p}" if out else str(p))
    return out


def _expected(sub: dict[str, Any]) -> str:
    """What a leaf schema allows, in words: "a number > 0", "an integer >= 16" ..."""
    if "enum" in sub:
        return f"one of {sub['enum']}"
    kinds = sub.get("type", "value")
    kinds = [kinds] if isinstance(kinds, str) else kinds
    words = {"number": "a number", "integer": "an integer", "string": "a string",
             "boolean": "true or false", "array": "a list", "object": "a mapping",
             "null": "null", "value": "a value"}
    text = " or ".join(words[k] for k in kinds)
    item_type = sub.get("items", {}).get("type")
    if kinds == ["array"] and item_type in ("number", "integer", "string"):
        text += f" of {item_type}s"
    if "minimum" in sub and "maximum" in sub:
        return f"{text} in [{sub['minimum']}, {sub['maximum']}]"
    bounds = [(">=", "minimum"), (">", "exclusiveMinimum"), ("<=", "maximum"),
              ("<", "exclusiveMaximum")]
    text += "".join(f" {op} {sub[k]}" for op, k in bounds if k in sub)
    if sub.get("minItems") == 1:
        text = f"a non-empty {text.removeprefix('a ')}"
    return text


_JSON_TYPES = {dict: "object", list: "array", str: "string", bool: "boolean"}


def _json_type(instance) -> str:
    for py, name in _JSON_TYPES.items():
        if isinstance(instance, py):
            return name
    return "integer" if isinstance(instance, int) else "number"


def _branch_fits(sub: dict[str, Any], instance) -> bool:
    kinds = sub.get("type")
    if kinds is None:
        return True
    kinds = [kinds] if isinstance(kinds, str) else kinds
    kind = _json_type(instance)
    return kind in kinds or (kind == "integer" and "number" in kinds)


def _leaf(error):
    """For a oneOf over shapes (a list or a grid), the error inside the shape the value has."""
    while error.validator in ("oneOf", "anyOf") and error.context:
        branches = error.validator_value
        fitting = [e for e in error.context
                   if _branch_fits(_resolve(branches[e.schema_path[0]]), error.instance)]
        if not fitting:
            return error
        error = max(fitting, key=lambda e: len(e.absolute_path))
    return error


def _resolve(sub: dict[str, Any]) -> dict[str, Any]:
    ref = sub.get("$ref", "")
    if ref.startswith("#/$defs/"):
        return schema()["$defs"][ref.removeprefix("#/$defs/")]
    return sub


#: what an unknown key is called, by the mapping it is found in
_UNKNOWN = {"": "unknown top-level key", "settings": "unknown run setting"}


def _message(error) -> str:
    error = _leaf(error)
    path = list(error.absolute_path)
    where = field_path(path)
    if error.validator == "additionalProperties" and isinstance(error.instance, dict):
        allowed = list(error.schema.get("properties", {}))
        extra = [k for k in error.instance if k not in allowed]
        what = _UNKNOWN.get(str(path[-1]) if path else "", "unknown key")
        return f"{field_path([*path, extra[0]])}: {what} (allowed: {allowed})"
    if error.validator == "required":
        missing = [k for k in error.validator_value if k not in error.instance]
        return f"{field_path([*path, missing[0]])}: missing"
    if error.validator == "enum":
        return f"{where}: must be one of {error.validator_value}, got {error.instance!r}"
    return f"{where}: expected {_expected(error.schema)}, got {error.instance!r}"


def _apply_defaults(sub: dict[str, Any], instance) -> None:
    """Fill in the schema's ``default:`` values (of objects' properties and of the items of
    arrays, recursively)."""
    sub = _resolve(sub)
    if isinstance(instance, list) and isinstance(sub.get("items"), dict):
        for item in instance:
            _apply_defaults(sub["items"], item)
    if not isinstance(instance, MutableMapping):
        return
    for key, prop in sub.get("properties", {}).items():
        prop = _resolve(prop)
        if key not in instance and "default" in prop:
            import copy

            instance[key] = copy.deepcopy(prop["default"])
        if key in instance:
            _apply_defaults(prop, instance[key])
    extra = sub.get("additionalProperties")
    if isinstance(extra, dict):
        for key, value in instance.items():
            if key not in sub.get("properties", {}):
                _apply_defaults(extra, value)


def schema_errors(config: Any) -> Iterator[str]:
    """Every schema violation of ``config``, one line each, the most relevant first."""
    from jsonschema.exceptions import relevance

    for error in sorted(_validator().iter_errors(config), key=relevance, reverse=True):
        yield _message(error)


def merge(base: MutableMapping[str, Any], update: Mapping[str, Any]) -> None:
    """Update ``base`` with ``update`` recursively (Snakemake's rule for config files and
    ``--config``: a nested mapping is merged, anything else replaced)."""
    for key, value in update.items():
        if isinstance(value, Mapping) and isinstance(base.get(key), MutableMapping):
            merge(base[key], value)
        else:
            base[key] = value


def load_config(files: list, overrides: Mapping[str, Any] | None = None) -> dict[str, Any]:
    """The pipeline config from YAML ``files`` (later ones win, merged as Snakemake merges
    them) and ``--config`` ``overrides``; read strictly (:mod:`cvbvs.model.yamlfile`:
    duplicate keys refused, line and column of a syntax error, ``1e10`` a number), then
    numeric strings coerced where the schema wants a number (see :func:`coerce_numbers`).

    Snakemake reads config files itself, without these checks, so the workflow reads them
    again here: a duplicated study is an error, not a silently dropped one.
    """
    from ..model.yamlfile import YamlFileError, load

    config: dict[str, Any] = {}
    for path in files:
        try:
            data = load(path)
        except YamlFileError as err:
            raise ConfigError(str(err)) from None
        if data is None:
            continue
        if not isinstance(data, Mapping):
            raise ConfigError(f"{path}: expected a mapping of config keys, got "
                              f"{type(data).__name__}")
        merge(config, data)
    merge(config, dict(overrides or {}))
    return coerce_numbers(config)


def _number(text: str):
    from ..model.yamlfile import loads, YamlFileError

    try:
        value = loads(text)
    except YamlFileError:
        return None
    return value if isinstance(value, (int, float)) and not isinstance(value, bool) else None


def coerce_numbers(instance: Any, sub: dict[str, Any] | None = None, where=()) -> Any:
    """Numeric strings -> numbers wherever the schema wants a number and not a string.

    Snakemake passes a nested ``--config 'settings={steps_per_period: 512}'`` as strings
    ("512"); a string that is no number ("many") is left for the schema to refuse.
    """
    sub = _resolve(schema() if sub is None else sub)
    branches = [_resolve(b) for b in sub.get("oneOf", sub.get("anyOf", []))] or [sub]
    if isinstance(instance, str):
        kinds = set()
        for b in branches:
            kinds |= set([b["type"]] if isinstance(b.get("type"), str) else b.get("type", []))
        if kinds & {"number", "integer"} and "string" not in kinds:
            value = _number(instance.strip())
            if value is not None and ("number" in kinds or isinstance(value, int)):
                return value
        return instance
    if isinstance(instance, MutableMapping):
        for key in list(instance):
            for b in branches:
                prop = b.get("properties", {}).get(key)
                if prop is None and isinstance(b.get("additionalProperties"), dict):
                    prop = b["additionalProperties"]
                if prop is not None:
                    instance[key] = coerce_numbers(instance[key], prop, (*where, key))
                    break
    elif isinstance(instance, list):
        for b in branches:
            if "items" in b:
                instance[:] = [coerce_numbers(v, b["items"]) for v in instance]
                break
    return instance


def check_config(config: MutableMapping[str, Any]) -> dict:
    """Validate ``config`` (in place: the schema's defaults are filled in) and return its
    studies (name -> :class:`~cvbvs.pipeline.studies.Study`); raises :class:`ConfigError`
    naming the first bad field."""
    from ..model.profile import ProfileError
    from .studies import load_studies

    from .paths import study_name_problem

    studies = config.get("studies") if isinstance(config, Mapping) else None
    for name in studies if isinstance(studies, Mapping) else ():
        problem = study_name_problem(name)
        if problem:
            raise ConfigError(f"studies.{name!r}: {problem}")
    first = next(schema_errors(config), None)
    if first is not None:
        raise ConfigError(first)
    _apply_defaults(schema(), config)
    from .orbits import load_continuations

    try:
        studies = load_studies(config)
        load_continuations(config, studies)  # checked here, loaded again by the workflow
    except ProfileError as err:  # a profile's problem, found where a study names it
        raise ConfigError(str(err)) from None
    return studies
