"""Reading the YAML a user writes (pipeline configs, profiles): strictly, with line numbers.

Two ways plain ``yaml.safe_load`` turns a typo into wrong data without a word, refused or
fixed here for every file a user writes:

* a key given twice in one mapping (the second silently replaces the first): an error
  naming the key and both lines;
* ``1.4725e10`` (exponent, no dot) is a string under YAML 1.1, which PyYAML implements, but
  a number under YAML 1.2 and to every reader: read as a float.

A syntax error names the file, the line and the column.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any

import yaml


class YamlFileError(ValueError):
    """A YAML file cannot be read as written; the message names the file and the line."""


#: YAML 1.2's float (core schema): an exponent needs no dot ("1e10", "1.4725e10", "-2E-3").
_FLOAT_12 = re.compile(r"""^[-+]?(?:\.[0-9]+|[0-9]+(?:\.[0-9]*)?)(?:[eE][-+]?[0-9]+)?$""")


class StrictLoader(yaml.SafeLoader):
    """SafeLoader that refuses duplicate keys and reads YAML 1.2 floats."""

    def construct_mapping(self, node, deep=False):
        if isinstance(node, yaml.MappingNode):
            self.flatten_mapping(node)
            seen: dict[Any, Any] = {}
            for key_node, _value in node.value:
                key = self.construct_object(key_node, deep=True)
                try:
                    first = seen.get(key)
                except TypeError:  # an unhashable key: let the base class say so
                    break
                if first is not None:
                    raise yaml.constructor.ConstructorError(
                        None, None,
                        f"duplicate key {key!r} (first given on line {first.line + 1})",
                        key_node.start_mark)
                seen[key] = key_node.start_mark
        return super().construct_mapping(node, deep=deep)


# An implicit scalar matching YAML 1.2's float is a float (the 1.1 resolver needs a dot).
StrictLoader.yaml_implicit_resolvers = {
    k: list(v) for k, v in yaml.SafeLoader.yaml_implicit_resolvers.items()}
for _first in "-+.0123456789":
    StrictLoader.yaml_implicit_resolvers.setdefault(_first, []).insert(
        0, ("tag:yaml.org,2002:float", _FLOAT_12))
# ... but an integer stays an integer ("16" is not 16.0).
for _first in "-+0123456789":
    StrictLoader.yaml_implicit_resolvers[_first].insert(
        0, ("tag:yaml.org,2002:int", re.compile(r"^[-+]?[0-9]+$")))


def _where(err: yaml.YAMLError) -> str:
    mark = getattr(err, "problem_mark", None) or getattr(err, "context_mark", None)
    if mark is None:
        return ""
    return f"line {mark.line + 1}, column {mark.column + 1}: "


def loads(text: str, source: str = "<string>") -> Any:
    """Parse YAML ``text``; ``source`` names it in errors."""
    try:
        return yaml.load(text, Loader=StrictLoader)  # noqa: S506 (a SafeLoader subclass)
    except yaml.YAMLError as err:
        problem = getattr(err, "problem", None) or str(err).splitlines()[0]
        context = getattr(err, "context", None)
        if "duplicate key" in problem:
            raise YamlFileError(f"{source}: {_where(err)}{problem}") from None
        detail = problem + (f" ({context})" if context else "")
        raise YamlFileError(f"{source}: not valid YAML: {_where(err)}{detail}") from None


def load(path: str | Path) -> Any:
    """Parse the YAML file ``path`` (a missing or unreadable file is named too)."""
    try:
        text = Path(path).read_text(encoding="utf-8")
    except FileNotFoundError:
        raise YamlFileError(f"{path}: no such file") from None
    except (OSError, UnicodeDecodeError) as err:
        raise YamlFileError(f"{path}: cannot be read ({err})") from None
    return loads(text, str(path))
