"""Parameter studies: a plain mapping (one entry of the pipeline's config) -> validated points.

A study sweeps one parameter over a grid at one or more excitation frequencies, holding the
others fixed::

    kbN:
      profile: literal            # built-in name or YAML path
      parameter: kbN              # any cvbvs.model.dimensionless.OVERRIDABLE name
      grid: {step: 1.4725e10, first: 2, last: 140}     # values k * step, k = first..last
      omegas: [1.58, 1.95, 3.15]
      fixed: {mu: 5.3e-2, fp: 3.1e-2, b: 0.25, x0: 0.5}
      options: {cubic_projection: eq7_printed}         # optional, over the profile's options
      settings: {sampled_periods: 400}                 # optional, over the global settings
      batch: 50                   # optional: values per job (default 1, a job per value)
      continuation: both          # optional: up, down or both (see below)
      map: true                   # optional: also a 2-D regime map over omegas x values

``parameter: omega`` sweeps the excitation frequency itself (an up and down sweep in omega,
``continuation: both``, is the brute-force frequency response): such a study has no
``omegas``; its one row of files is named by its first omega.

A grid (of values, or of omegas) is ``{step, first, last}`` (integer multiples: exact, and
extending it keeps the values already computed), ``{values: [...]}`` (strictly increasing),
or ``{from, to, num, spacing}`` (``spacing`` linear or log; values rounded to 7 significant
digits so that their file names are stable).  Each point is named by its value, so a file
written for a value stays valid when the grid around it changes.

**Batches.**  ``batch: k`` runs k consecutive values of one omega in one job (one process),
which saves the ~0.25 s start-up of a job per value: what makes maps of 10^4 values cheap.
A changed value reruns its batch.

**Continuation.**  ``continuation: up`` runs the values of each omega in increasing order,
each starting from the previous value's final state (the first, and any value after an
unbounded one, from the settings' initial state); ``down`` in decreasing order; ``both``
makes two studies, ``<name>-up`` and ``<name>-down``, so that jumps and hysteresis show when
they are overlaid.  A continuation is one chain, so it runs as one batch per omega.

Nothing here knows about Snakemake; the workflow calls :func:`load_studies` and
:meth:`Study.points`.
"""

from __future__ import annotations

import hashlib
import json
import math
import os
import pickle
from contextlib import contextmanager
from pathlib import Path
from dataclasses import dataclass, field, replace
from typing import Any, Mapping

from .paths import format_number
from ..model.dimensionless import DX_SETS, OVERRIDABLE, coefficients, geometry_clash
from ..model.system import assemble
from ..model.profile import ProfileError, load_profile
from .config import ConfigError
from .jobs import BatchJob, PointJob
from ..solve.simulate import RunSettings
from ..solve.stability import steps_problem

#: significant digits of the values of a {from, to, num} grid (their file names must be stable)
GRID_DIGITS = 7
#: Limits that keep the config's validation and Snakemake's DAG from hanging without a word:
#: points (values x omegas) of one study -- Snakemake builds a job per value, ~1 ms each,
#: so 10^6 values take tens of minutes before the first job (the largest map here: 10^4) --
#: and Galerkin modes (the convergence study goes to n = 49; each extra mode makes every
#: point's system larger and its step shorter; 64 as issue 13 asks).
MAX_POINTS = 100_000
MAX_MODES = 64


@dataclass(frozen=True)
class Point:
    """One simulation job: a study, an omega and a value of the swept parameter."""

    study: str
    omega: float
    value: float | int
    key: str  #: file-name-safe, unique within the study: the value itself
    overrides: dict = field(hash=False)
    settings: dict = field(hash=False)
    profile: str = ""
    options: dict = field(default_factory=dict, hash=False)  #: over the profile's options
    batch: str = ""  #: the batch job this point runs in ("" : a job of its own)
    continues: bool = False  #: starts from the final state of the point before it in its batch
    starts: dict = field(default_factory=dict, hash=False)  #: several starts ({}: one)

    @property
    def omega_key(self) -> str:
        return format_number(self.omega)

    def job(self) -> "PointJob":
        """Everything that determines this point's result (see :mod:`cvbvs.pipeline.jobs`)."""
        return PointJob(self.profile, self.overrides, self.settings, self.options,
                        self.starts)


@dataclass(frozen=True)
class Study:
    name: str
    profile: str
    parameter: str
    values: tuple
    omegas: tuple
    fixed: Mapping[str, Any]
    settings: Mapping[str, Any]
    description: str = ""
    options: Mapping[str, str] = field(default_factory=dict)
    batch: int = 1  #: values per job
    continuation: str | None = None  #: "up" or "down": each value starts where the last ended
    map: bool = False  #: a 2-D regime map over omegas x values is drawn
    #: several starts per value (cvbvs.pipeline.multistart; {}: the settings' start only)
    starts: Mapping[str, Any] = field(default_factory=dict)

    @property
    def batched(self) -> bool:
        return self.batch > 1 or self.continuation is not None

    def run_order(self) -> tuple:
        """The values in the order they run (a downward continuation runs them reversed)."""
        return self.values[::-1] if self.continuation == "down" else self.values

    def points(self, omega: float | None = None) -> list[Point]:
        omegas = self.omegas if omega is None else (omega,)
        size = len(self.values) if self.continuation else self.batch
        return [
            Point(study=self.name, omega=w, value=v, key=format_number(v),
                  overrides={**self.fixed, "omega": w, self.parameter: v},
                  settings=dict(self.settings), profile=self.profile,
                  options=dict(self.options),
                  batch=f"b{i // size:04d}" if self.batched else "",
                  continues=self.continuation is not None, starts=dict(self.starts))
            for w in omegas for i, v in enumerate(self.run_order())
        ]

    def batches(self, omega: float) -> dict[str, list[Point]]:
        """Batch key -> its points, in run order (empty unless the study is batched)."""
        out: dict[str, list[Point]] = {}
        for p in self.points(omega):
            if p.batch:
                out.setdefault(p.batch, []).append(p)
        return out

    def to_dict(self) -> dict[str, Any]:
        return {"name": self.name, "profile": self.profile, "parameter": self.parameter,
                "values": list(self.values), "omegas": list(self.omegas),
                "fixed": dict(self.fixed), "options": dict(self.options),
                "settings": dict(self.settings), "description": self.description,
                "batch": self.batch, "continuation": self.continuation, "map": self.map,
                **({"starts": dict(self.starts)} if self.starts else {})}

    def omega_record(self, omega: float) -> str:
        """The study as one omega's dataset records it (JSON; a batch job's ``--cells``):
        with that omega only, so that adding a row to a map does not re-gather the others."""
        return json.dumps({**self.to_dict(), "omegas": [omega]})


def batch_job(points: list[Point]) -> BatchJob:
    """The job of a batch: its points in run order, and whether they continue."""
    return BatchJob.from_points(points)


# The shapes, types and ranges of a config are checked once, by the schema
# (cvbvs.pipeline.config.check_config, config.schema.yaml); the functions below assume a config
# that passed it and check only what the schema cannot say: relations between fields, finite
# numbers, and what needs the model (profiles, derived positions, step stability).


def _finite(path: str, values) -> None:
    for i, v in enumerate(values):
        if not math.isfinite(v):
            raise ConfigError(f"{path}[{i}]: expected a finite number, got {v!r}")


def _spaced_values(path: str, grid: Mapping[str, Any]) -> tuple:
    """``{from, to, num, spacing}``: num values from..to, evenly or geometrically spaced."""
    lo, hi, num = grid["from"], grid["to"], grid["num"]
    spacing = grid.get("spacing", "linear")
    for name, v in (("from", lo), ("to", hi)):
        if not math.isfinite(v):
            raise ConfigError(f"{path}.{name}: expected a finite number, got {v!r}")
    if not hi > lo:
        raise ConfigError(f"{path}.to: must be > from ({lo}), got {hi!r}")
    if spacing == "log" and not lo > 0:
        raise ConfigError(f"{path}.from: log spacing needs from > 0, got {lo!r}")
    t = [k / (num - 1) for k in range(num)]
    raw = ([lo * (hi / lo) ** u for u in t] if spacing == "log"
           else [lo + (hi - lo) * u for u in t])
    return tuple(float(f"{v:.{GRID_DIGITS}g}") for v in raw)


def _grid_size(grid: Mapping[str, Any]) -> int | None:
    """How many values a grid makes, known before making them (None: not a valid grid)."""
    try:
        if "values" in grid:
            return len(grid["values"])
        if "num" in grid:
            return int(grid["num"])
        return int(grid["last"]) - int(grid["first"]) + 1
    except (TypeError, ValueError, KeyError):
        return None


def _grid_values(path: str, grid: Mapping[str, Any], parameter: str) -> tuple:
    if "values" in grid:
        values = grid["values"]
        _finite(f"{path}.values", values)
        for i in range(1, len(values)):
            if not values[i] > values[i - 1]:
                raise ConfigError(f"{path}.values: must be strictly increasing, got {values!r}"
                                   f" ({values[i]!r} at [{i}] follows {values[i - 1]!r})")
        out = tuple(values)
    elif "from" in grid:
        out = _spaced_values(path, grid)
    else:
        step, first, last = grid["step"], grid["first"], grid["last"]
        if last < first:
            raise ConfigError(f"{path}.last: must be >= first ({first}), got {last}")
        out = tuple(k * step for k in range(first, last + 1))
    if parameter == "n_modes":
        bad = [v for v in out if not isinstance(v, int)]
        if bad:
            raise ConfigError(f"{path}: n_modes values must be integers, got {bad[0]!r}")
        if max(out) > MAX_MODES:
            raise ConfigError(f"{path}: n_modes up to {MAX_MODES} (the limit of "
                              f"cvbvs.pipeline.studies.MAX_MODES), got {max(out)}")
    keys = [format_number(v) for v in out]
    if len(set(keys)) != len(keys):
        raise ConfigError(f"{path}: values repeat")
    return out


#: steps_problem's answers, by what it reads of the system: the default config asks 924
#: times (every omega of the maps, at both ends of each grid), 665 of them on distinct
#: systems (fp, the harmonic amplitude, leaves the linearisation and the step's matrices
#: alone), and each answer costs two matrix exponentials: seconds of every Snakemake start
#: (README "Where the time goes"); :func:`step_check_cache` keeps them between runs.
_STEP_CHECKS: dict[str, str | None] = {}


def _steps_problem(system, method: str, steps_per_period: int) -> str | None:
    """:func:`cvbvs.solve.stability.steps_problem`, remembered: keyed by every field of the
    system but the harmonic load ``f_dyn`` and the coefficients it was assembled from (the
    check reads neither: the static equilibrium, its linearisation and the step's matrices
    are built from the arrays)."""
    key = hashlib.sha256(pickle.dumps(
        (replace(system, coeffs=None, f_dyn=None), method, steps_per_period),
        protocol=4)).hexdigest()
    if key not in _STEP_CHECKS:
        _STEP_CHECKS[key] = steps_problem(system, method, steps_per_period)
    return _STEP_CHECKS[key]


def _numerics_fingerprint() -> str:
    """The code and the numpy the step checks' answers come from (model/ and solve/)."""
    import numpy

    root = Path(__file__).resolve().parents[1]
    digest = hashlib.sha256(numpy.__version__.encode())
    for path in sorted(p for folder in ("model", "solve") for p in (root / folder).rglob("*")
                       if p.suffix in (".py", ".yaml") and "__pycache__" not in p.parts):
        digest.update(str(path.relative_to(root)).encode() + path.read_bytes())
    return digest.hexdigest()


@contextmanager
def step_check_cache(path):
    """Within it, the step checks' answers are read from and kept in the JSON file ``path``
    (the workflow's .snakemake/cvbvs-step-checks.json), under the fingerprint of the code and
    numpy they come from: a file of another fingerprint, unreadable or absent, counts as
    empty.  Written atomically, and only when an answer was added."""
    path = Path(path)
    fingerprint = _numerics_fingerprint()
    try:
        stored = json.loads(path.read_text(encoding="utf-8"))
        known = stored["checks"] if stored.get("fingerprint") == fingerprint else {}
    except (OSError, ValueError, KeyError, AttributeError):
        known = {}
    _STEP_CHECKS.update(known)
    try:
        yield
    finally:
        if len(_STEP_CHECKS) > len(known):
            try:
                path.parent.mkdir(parents=True, exist_ok=True)
                tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
                tmp.write_text(json.dumps({"fingerprint": fingerprint,
                                           "checks": _STEP_CHECKS}), encoding="utf-8")
                os.replace(tmp, path)
            except OSError:  # a read-only checkout: the next run checks again
                pass


def load_study(name: str, entry: Mapping[str, Any], global_settings: Mapping[str, Any],
               path: str = "studies") -> Study:
    """One study of a config that passed the schema; every error names the config field."""
    here = f"{path}.{name}"
    parameter = entry["parameter"]
    profile = entry_profile(here, entry)
    options = dict(entry.get("options") or {})
    n_values = _grid_size(entry["grid"]) if isinstance(entry["grid"], Mapping) else None
    omegas_entry = entry.get("omegas", [])
    n_omegas = (len(omegas_entry) if isinstance(omegas_entry, list)
                else _grid_size(omegas_entry) if isinstance(omegas_entry, Mapping) else 1) or 1
    if n_values and n_omegas and n_values * n_omegas > MAX_POINTS:
        raise ConfigError(f"{here}.grid: {n_values} values x {n_omegas} omegas = "
                          f"{n_values * n_omegas} points, more than the {MAX_POINTS} one study "
                          f"may have (Snakemake would spend minutes per 10^5 jobs before "
                          f"starting): split the study, or coarsen its grids")
    values = _grid_values(f"{here}.grid", entry["grid"], parameter)
    if parameter == "omega":
        omegas = _omega_sweep_row(here, entry, values)
    else:
        omegas = entry["omegas"]
    if isinstance(omegas, Mapping):  # a grid of omegas: a map's rows
        omegas = list(_grid_values(f"{here}.omegas", omegas, "omega"))
    _finite(f"{here}.omegas", omegas)
    fixed = dict(entry.get("fixed") or {})
    if parameter in fixed:
        raise ConfigError(f"{here}.fixed.{parameter}: not a fixed parameter of this study "
                           f"(allowed: {[p for p in OVERRIDABLE if p not in ('omega', parameter)]})")
    check_geometry(here, profile, fixed, parameter, "grid")
    settings = {**global_settings, **(entry.get("settings") or {})}
    try:
        run_settings = RunSettings(**settings)  # the relations between settings
    except ProfileError as err:
        raise ConfigError(f"{here}.{err}") from None
    # Every point's parameters must be valid; checking the grid's ends and each omega
    # catches range errors (b outside [0, 1], mu <= 0 ...) before any job starts, and a step
    # too long for the method's stability (cheap linear algebra: no job runs for it).
    check_points(here, profile, [{**fixed, "omega": w, parameter: v} for w in omegas
                                 for v in dict.fromkeys((values[0], values[-1]))],
                 fixed, parameter, "grid", run_settings.method, run_settings.steps_per_period)
    continuation = entry.get("continuation")
    if continuation is not None and parameter == "n_modes":
        raise ConfigError(f"{here}.continuation: n_modes changes the state's size, so a "
                           f"value cannot start from the last one's state")
    return Study(name=name, profile=str(entry["profile"]), parameter=parameter, values=values,
                 omegas=tuple(omegas), fixed=fixed, settings=settings,
                 description=str(entry.get("description", "")), options=options,
                 batch=entry.get("batch", 1), continuation=continuation,
                 map=bool(entry.get("map", False)),
                 starts=_starts(f"{here}.starts", entry.get("starts")))


def entry_profile(here: str, entry: Mapping[str, Any]):
    """The profile an entry (a study, a continuation) names, with its ``options``."""
    try:
        profile = load_profile(entry["profile"])
    except ProfileError as err:
        raise ConfigError(f"{here}.profile: {err}") from None
    options = dict(entry.get("options") or {})
    if options:
        try:
            profile = profile.replace(options=options)
        except ProfileError as err:  # "profile.options.x: ..." -> "studies.s.options.x: ..."
            raise ConfigError(f"{here}.{str(err).removeprefix('profile.')}") from None
    return profile


def check_geometry(here: str, profile, fixed: Mapping[str, Any], parameter: str,
                   where: str) -> None:
    """The positions b, x0, dx an entry sets must agree with the profile's dx_moves
    (``where``: the field holding the swept ``parameter``'s values)."""
    geometry = {k: where if k == parameter else f"fixed.{k}"
                for k in ("b", "x0", "dx") if k == parameter or k in fixed}
    clash = geometry_clash(profile.options["dx_moves"], geometry)
    if clash:
        named = [k for k in geometry if k == "dx" or k in DX_SETS[profile.options["dx_moves"]]]
        fields = " and ".join(f"{here}.{geometry[k]}" for k in named)
        raise ConfigError(f"{fields}: {clash}")


def check_points(here: str, profile, points: list, fixed: Mapping[str, Any], parameter: str,
                 where: str, method: str, steps_per_period: int) -> None:
    """Every override set in ``points`` gives valid coefficients and a stable step; an
    error names ``fixed`` or ``where`` (the field of the swept values)."""
    for overrides in points:
        try:
            coeffs = coefficients(profile, **overrides)
        except ProfileError as err:
            field_ = "fixed" if str(err).split(":")[0] in fixed else where
            raise ConfigError(f"{here}.{field_}: {err}") from None
        problem = _steps_problem(assemble(coeffs), method, steps_per_period)
        if problem:
            raise ConfigError(f"{here}.settings.steps_per_period: at omega="
                               f"{overrides['omega']}, {parameter}="
                               f"{format_number(overrides[parameter])}: {problem}")


def _omega_sweep_row(here: str, entry: Mapping[str, Any], values: tuple) -> list:
    """An omega sweep (``parameter: omega``) is one row: its values are the omegas, and its
    files are named by the first (``omega<first>``), as a row of another study by its omega."""
    if "omegas" in entry:
        raise ConfigError(f"{here}.omegas: an omega sweep has none (its grid's values are the "
                          f"omegas)")
    if entry.get("map"):
        raise ConfigError(f"{here}.map: a regime map needs a parameter other than omega")
    if not values[0] > 0:
        raise ConfigError(f"{here}.grid: omegas must be > 0, got {values[0]!r}")
    return [values[0]]


def _starts(here: str, spec) -> dict:
    """A study's ``starts`` with its defaults ({} when absent: one start per value)."""
    from .multistart import DEFAULT_STARTS

    if spec is None:
        return {}
    if not isinstance(spec, Mapping):
        raise ConfigError(f"{here}: expected a mapping {sorted(DEFAULT_STARTS)}, got {spec!r}")
    for key, value in spec.items():
        if key not in DEFAULT_STARTS:
            raise ConfigError(f"{here}.{key}: unknown key (allowed: {sorted(DEFAULT_STARTS)})")
        if type(value) is not type(DEFAULT_STARTS[key]) or (isinstance(value, int)
                                                           and value < 0):
            raise ConfigError(f"{here}.{key}: expected a "
                               f"{type(DEFAULT_STARTS[key]).__name__} >= 0, got {value!r}")
    return {**DEFAULT_STARTS, **spec}


def continuation_pair(study: Study) -> tuple[Study, Study]:
    """``continuation: both`` -> the upward and the downward study."""
    return tuple(replace(study, name=f"{study.name}-{d}", continuation=d)
                 for d in ("up", "down"))


def load_studies(config: Mapping[str, Any]) -> dict[str, Study]:
    """The studies of a pipeline config that passed the schema (:func:`cvbvs.pipeline.config.
    check_config` calls this after it): ``config["studies"]``, ``config["settings"]``.

    Every study is checked for what needs the model; with ``config["only"]`` (a list of study names) only those
    are returned, so the pipeline runs just them.
    """
    global_settings = config.get("settings") or {}
    studies = config["studies"]
    out: dict[str, Study] = {}
    for name, entry in studies.items():
        study = load_study(name, entry, dict(global_settings))
        for s in continuation_pair(study) if study.continuation == "both" else (study,):
            if s.name in out or s.name in studies and s is not study:
                raise ConfigError(f"studies.{name}.continuation: makes a study {s.name!r}, "
                                   f"which is configured too: rename one")
            out[s.name] = s
    only = config.get("only")
    if only is None:
        return out
    continuations = config.get("continuation") or {}
    for i, name in enumerate(only):
        if name not in studies and name not in continuations:
            raise ConfigError(f"only[{i}]: unknown study {name!r} (one of "
                              f"{list(studies) + list(continuations)})")
    # a continuation pair is selected by its configured name
    return {n: s for n, s in out.items()
            if n in only or (s.continuation and n.rsplit("-", 1)[0] in only)}
