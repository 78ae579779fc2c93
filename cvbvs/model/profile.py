"""Parameter profiles: Table 1 in SI units, the reading of every ambiguity, validation.

A profile is a small YAML mapping with five sections::

    name: literal
    description: free text
    beam:     {L, E, A, I, rho, cb, kb1, kb2}             # SI, Table 1
    vehicle:  {m1, m2, ks1, ks2, cs1, cs2, kt1, kt2, ct1, ct2, g}
    load:     {table1_load, omega0_hz}
    geometry: {n_modes, b, x0}
    options:  {...}                                      # see OPTIONS below
    dimensionless: {kbN, kbL, mu, fp, f0, omega}         # optional overrides

Everything the paper leaves open (shared/REPRODUCTION-NOTES.md, "Choices a faithful
replication must make explicit") is an entry of ``options`` with a default and a reason.
``dimensionless`` replaces a value that Table 1 would imply: the paper sweeps kbN, mu and fp
over ranges that Table 1 does not give (kbN ~ 1e10..1e12 against 1.46e6 from Table 1), so a
study sets them there.  Loading validates every field and names the one that is wrong.
"""

from __future__ import annotations

import copy
import functools
import json
import math
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Any, Mapping

import yaml

from . import yamlfile


#: to_yaml's results by profile: a map batch writes the same profile into each of its values
_YAML: dict[str, str] = {}


class ProfileError(ValueError):
    """A profile field is missing, unknown, of the wrong type or out of range."""


# --- the schema ----------------------------------------------------------------------------
# (section, key) -> (kind, unit, meaning).  kind: "pos" > 0, "nonneg" >= 0, "unit" in [0, 1],
# "int>=1", "real", or "optional-real" (may be null).

_NUMERIC_FIELDS: dict[str, dict[str, tuple[str, str, str]]] = {
    "beam": {
        "L": ("pos", "m", "beam length"),
        "E": ("pos", "N/m^2", "Young's modulus (Table 1 prints N/m)"),
        "A": ("pos", "m^2", "cross-sectional area"),
        "I": ("pos", "m^4", "second moment of area"),
        "rho": ("pos", "kg/m^3", "density"),
        "cb": ("nonneg", "N s/m^2", "viscous damping of the foundation, per unit length"),
        "kb1": ("nonneg", "N/m^2", "linear foundation stiffness, per unit length"),
        "kb2": ("nonneg", "N/m^4", "cubic foundation stiffness, per unit length"),
    },
    "vehicle": {
        "m1": ("pos", "kg", "unsprung mass"),
        "m2": ("pos", "kg", "sprung mass"),
        "ks1": ("pos", "N/m", "linear suspension stiffness"),
        "ks2": ("nonneg", "N/m^3", "cubic suspension stiffness"),
        "cs1": ("nonneg", "N s/m", "linear suspension damping"),
        "cs2": ("nonneg", "N s^3/m^3", "cubic suspension damping"),
        "kt1": ("pos", "N/m", "linear tire stiffness"),
        "kt2": ("nonneg", "N/m^3", "cubic tire stiffness"),
        "ct1": ("nonneg", "N s/m", "linear tire damping"),
        "ct2": ("nonneg", "N s^3/m^3", "cubic tire damping"),
        "g": ("nonneg", "m/s^2", "gravitational acceleration"),
    },
    "load": {
        "table1_load": ("nonneg", "N", "Table 1's 'Amplitude F0' row (see option table1_load_is)"),
        "omega0_hz": ("nonneg", "Hz", "exciter frequency of Table 1"),
    },
    "geometry": {
        "n_modes": ("int>=1", "1", "number of sine modes in the Galerkin expansion (Eq. 6)"),
        "b": ("unit", "1", "vehicle position x = B/L"),
        "x0": ("unit", "1", "exciter position x = X0/L"),
    },
    "dimensionless": {
        "kbN": ("nonneg", "1", "cubic foundation stiffness kb2 L^6/(EI) (Eq. 8)"),
        "kbL": ("nonneg", "1", "linear foundation stiffness kb1 L^4/(EI)"),
        "mu": ("pos", "1", "mass ratio m2/(rho A L) (Eq. 8)"),
        "fp": ("nonneg", "1", "excitation amplitude Fp/(rho A L^2 Omega^2) (Eq. 8)"),
        "f0": ("nonneg", "1", "mean excitation F0/(rho A L^2 Omega^2)"),
        "omega": ("pos", "1", "excitation frequency, in the unit chosen by option omega_unit"),
    },
}

#: option -> (allowed values, default, why the default).
OPTIONS: dict[str, tuple[tuple[str, ...], str, str]] = {
    "interaction_sign": (
        ("newton", "eq4"),
        "newton",
        "Sign of the vehicle-inertia term in the force the tire puts on the beam. 'newton' is "
        "Eq. 7: F_in = -(m1+m2) g - (m1 y1'' + m2 y2''), which equals the tire force by Newton's "
        "third law. 'eq4' is the second form of Eq. 4 (+ m1 y1'' + m2 y2''); it makes the "
        "linearised system unstable, so it is kept only to show that.",
    ),
    "gravity": (
        ("paper", "full", "off"),
        "paper",
        "'paper': as Eqs. 2 and 7 write it, the weight (m1+m2) g acts on the beam at b and not "
        "in the vehicle equations (vehicle coordinates measured from the vehicle's own "
        "equilibrium). 'full': gravity also acts on both vehicle masses, so the cubic springs "
        "carry the static sag. 'off': no weight at all (a diagnostic, not a reading).",
    ),
    "f0_direction": (
        ("as_printed", "downward"),
        "as_printed",
        "Eq. 7 adds F0 with the sign of Fp and opposite to the weight (upward). 'downward' "
        "points the exciter's mean force along gravity.",
    ),
    "table1_load_is": (
        ("F0", "Fp"),
        "F0",
        "Table 1's row is labelled 'Amplitude' but its notation is F0, which the nomenclature "
        "calls the mean excitation. 'F0' follows the notation (the paper's Fp is then unstated "
        "and set by dimensionless.fp); 'Fp' follows the label (F0 is then zero).",
    ),
    "mu_scope": (
        ("everywhere", "inertia_only"),
        "everywhere",
        "Setting mu = m2/(rho A L) changes m2 in the sprung-mass equation, in the inertia term "
        "of the interaction force and in the weight ('everywhere', self-consistent), or only in "
        "the inertia term of Eq. 7 ('inertia_only').",
    ),
    "cubic_projection": (
        ("galerkin", "eq7_printed"),
        "galerkin",
        "'galerkin' projects the foundation force exactly: kbN * int (sum phi_i y_bi)^3 phi_j "
        "dx. 'eq7_printed' is the form Eq. 7 prints, kbN * (sum_i int phi_i phi_j dx y_bi)^3 "
        "= kbN (y_bj/2)^3, which is not a Galerkin projection.",
    ),
    "omega_unit": (
        ("Omega", "pi_squared", "natural_1", "natural_2", "natural_3"),
        "Omega",
        "What the dimensionless omega is measured against. 'Omega' is Eq. 5 (omega = "
        "omega0/Omega, the forcing frequency in tau units). 'pi_squared' measures it in units "
        "of the bare beam's first frequency; 'natural_k' in units of the k-th natural "
        "frequency of the linearised coupled system (the paper's 'second order resonance "
        "frequency (about omega = 1.95)' suggests such a reading).",
    ),
    "dx_moves": (
        ("vehicle", "exciter", "both"),
        "vehicle",
        "Which position a Delta x = b - x0 sweep moves: the vehicle (b = x0 + dx, the exciter "
        "fixed, as Fig. 4's 'simulation condition' suggests), the exciter (x0 = b - dx), or "
        "both symmetrically about midspan.",
    ),
    "yb1_is": (
        ("modal", "midspan"),
        "modal",
        "What a figure or table calls 'yb1': the first modal coordinate (the paper's words, "
        "'the first generalized coordinate') or the midspan displacement (equal for n <= 2). "
        "Both are always computed; this only picks the one reported as yb1.",
    ),
}

_SECTIONS = ("beam", "vehicle", "load", "geometry", "options", "dimensionless")


def _check_number(path: str, kind: str, value: Any) -> float | int:
    if kind == "int>=1":
        if isinstance(value, bool) or not isinstance(value, int):
            raise ProfileError(f"{path}: expected an integer, got {value!r}")
        if value < 1:
            raise ProfileError(f"{path}: must be >= 1, got {value}")
        return value
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ProfileError(f"{path}: expected a number, got {value!r}")
    value = float(value)
    if not math.isfinite(value):
        raise ProfileError(f"{path}: must be finite, got {value}")
    if kind == "pos" and value <= 0:
        raise ProfileError(f"{path}: must be > 0, got {value}")
    if kind == "nonneg" and value < 0:
        raise ProfileError(f"{path}: must be >= 0, got {value}")
    if kind == "unit" and not 0.0 <= value <= 1.0:
        raise ProfileError(f"{path}: must lie in [0, 1], got {value}")
    return value


@dataclass(frozen=True)
class Profile:
    """A validated parameter profile.  Build it with :func:`load_profile` or :meth:`from_dict`.

    ``beam``, ``vehicle``, ``load`` and ``geometry`` hold Table 1 in SI units; ``options`` the
    reading of each ambiguity (all keys of :data:`OPTIONS` present); ``dimensionless`` the
    dimensionless values that replace what Table 1 implies.
    """

    name: str
    description: str
    beam: Mapping[str, float]
    vehicle: Mapping[str, float]
    load: Mapping[str, float]
    geometry: Mapping[str, float]
    options: Mapping[str, str]
    dimensionless: Mapping[str, float]

    @classmethod
    def from_dict(cls, data: Mapping[str, Any], source: str = "profile") -> "Profile":
        if not isinstance(data, Mapping):
            raise ProfileError(f"{source}: expected a mapping, got {type(data).__name__}")
        known = {"name", "description", *_SECTIONS}
        for key in data:
            if key not in known:
                raise ProfileError(f"{source}.{key}: unknown key (allowed: {sorted(known)})")
        name = data.get("name", "unnamed")
        if not isinstance(name, str):
            raise ProfileError(f"{source}.name: expected a string, got {name!r}")
        description = data.get("description", "")
        if not isinstance(description, str):
            raise ProfileError(f"{source}.description: expected a string, got {description!r}")

        sections: dict[str, dict[str, Any]] = {}
        for section in _SECTIONS:
            given = data.get(section, {}) or {}
            path = f"{source}.{section}"
            if not isinstance(given, Mapping):
                raise ProfileError(f"{path}: expected a mapping, got {given!r}")
            if section == "options":
                sections[section] = _validate_options(path, given)
                continue
            schema = _NUMERIC_FIELDS[section]
            for key in given:
                if key not in schema:
                    raise ProfileError(f"{path}.{key}: unknown key (allowed: {sorted(schema)})")
            checked = {}
            for key, (kind, _unit, _meaning) in schema.items():
                if key in given:
                    checked[key] = _check_number(f"{path}.{key}", kind, given[key])
                elif section != "dimensionless":
                    raise ProfileError(f"{path}.{key}: missing")
            sections[section] = checked
        return cls(name=name, description=description, **sections)

    def to_dict(self) -> dict[str, Any]:
        """A plain mapping that :meth:`from_dict` turns back into an equal profile."""
        return {
            "name": self.name,
            "description": self.description,
            **{s: dict(getattr(self, s)) for s in _SECTIONS},
        }

    def to_yaml(self) -> str:
        """The profile as YAML, for an output's provenance (every value's file stores it)."""
        data = self.to_dict()
        key = json.dumps(data, default=str)  # ~0.05 ms; PyYAML's dump takes ~8 ms a value
        if key not in _YAML:
            _YAML[key] = yaml.safe_dump(data, sort_keys=False)
        return _YAML[key]

    def replace(self, **sections: Mapping[str, Any]) -> "Profile":
        """A new, re-validated profile with some sections' keys updated.

        ``profile.replace(options={"gravity": "off"}, beam={"A": 0.77})``
        """
        data = self.to_dict()
        for section, updates in sections.items():
            if section not in data:
                raise ProfileError(f"profile.{section}: unknown section")
            if section in ("name", "description"):
                data[section] = updates
            else:
                data[section] = {**data[section], **updates}
        return Profile.from_dict(data)


def _validate_options(path: str, given: Mapping[str, Any]) -> dict[str, str]:
    options = {}
    for key in given:
        if key not in OPTIONS:
            raise ProfileError(f"{path}.{key}: unknown option (allowed: {sorted(OPTIONS)})")
    for key, (allowed, default, _why) in OPTIONS.items():
        value = given.get(key, default)
        if not isinstance(value, str) or value not in allowed:
            raise ProfileError(f"{path}.{key}: must be one of {list(allowed)}, got {value!r}")
        options[key] = value
    return options


def builtin_profiles() -> list[str]:
    """Names of the profiles shipped in ``cvbvs/model/profiles``."""
    folder = resources.files("cvbvs.model") / "profiles"
    return sorted(p.name[:-5] for p in folder.iterdir() if p.name.endswith(".yaml"))


@functools.lru_cache(maxsize=64)
def _parsed(text: str, source: str):
    """The YAML ``text`` parsed, once per text: a config names a profile in every study and
    continuation (50 times in the default one), and PyYAML took 22 ms for each, a second
    of every Snakemake start.  Callers copy it (it is mutable)."""
    return yamlfile.loads(text, source)


def load_profile(name_or_path: str | Path | Mapping[str, Any]) -> Profile:
    """Load and validate a profile: a built-in name (``"literal"``), a YAML path, or a mapping."""
    if isinstance(name_or_path, Profile):
        return name_or_path
    if isinstance(name_or_path, Mapping):
        return Profile.from_dict(copy.deepcopy(dict(name_or_path)))
    text_path = str(name_or_path)
    if text_path in builtin_profiles():
        text = (resources.files("cvbvs.model") / "profiles" / f"{text_path}.yaml").read_text()
        source = f"profile {text_path!r}"
    else:
        path = Path(text_path)
        if not path.is_file():
            looks_like_a_file = path.suffix in (".yaml", ".yml") or "/" in text_path
            raise ProfileError(
                f"profile {text_path!r}: "
                + (f"no such file ({path.resolve()}); " if looks_like_a_file else "")
                + f"neither a built-in profile (one of {builtin_profiles()}) "
                "nor a readable YAML file"
            )
        text = path.read_text()
        source = f"profile {str(path)!r}"
    try:
        data = copy.deepcopy(_parsed(text, source))
    except yamlfile.YamlFileError as err:  # "profile 'x.yaml': line 3, column 1: ..."
        raise ProfileError(str(err)) from None
    try:
        return Profile.from_dict(data, source="profile")
    except ProfileError as err:  # name the file too: "profile 'x.yaml': profile.beam.E: ..."
        raise ProfileError(f"{source}: {err}") from None


def describe_fields() -> str:
    """A human-readable list of every field and option, for ``cvbvs profile --help``."""
    lines = []
    for section, schema in _NUMERIC_FIELDS.items():
        lines.append(f"{section}:")
        for key, (_kind, unit, meaning) in schema.items():
            lines.append(f"  {key:12s} [{unit}] {meaning}")
    lines.append("options:")
    for key, (allowed, default, why) in OPTIONS.items():
        lines.append(f"  {key} = {default}  (one of {', '.join(allowed)})")
        lines.append(f"      {why}")
    return "\n".join(lines)
