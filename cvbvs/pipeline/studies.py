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

import math
from dataclasses import dataclass, field, replace
from typing import Any, Mapping

from .paths import format_number
from ..model.dimensionless import OVERRIDABLE, coefficients
from ..model.system import assemble
from ..model.profile import ProfileError, load_profile
from .config import ConfigError
from .jobs import BatchJob, PointJob
from ..solve.simulate import SETTING_NAMES, RunSettings
from ..solve.stability import MIN_STEPS_PER_PERIOD, steps_problem

STUDY_KEYS = {"profile", "parameter", "grid", "omegas", "fixed", "options", "settings",
              "description", "batch", "continuation", "map", "starts"}
CONTINUATION = ("up", "down", "both")
#: significant digits of the values of a {from, to, num} grid (their file names must be stable)
GRID_DIGITS = 7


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


def batch_job(points: list[Point]) -> BatchJob:
    """The job of a batch: its points in run order, and whether they continue."""
    return BatchJob.from_points(points)


def _spaced_values(path: str, grid: Mapping[str, Any]) -> tuple:
    """``{from, to, num, spacing}``: num values from..to, evenly or geometrically spaced."""
    allowed = {"from", "to", "num", "spacing"}
    missing, extra = {"from", "to", "num"} - set(grid), set(grid) - allowed
    if missing or extra:
        raise ConfigError(f"{path}: needs from, to, num and optionally spacing (missing "
                           f"{sorted(missing)}, unknown {sorted(extra)})")
    lo, hi, num = grid["from"], grid["to"], grid["num"]
    spacing = grid.get("spacing", "linear")
    for name, v in (("from", lo), ("to", hi)):
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
            raise ConfigError(f"{path}.{name}: expected a finite number, got {v!r}")
    if isinstance(num, bool) or not isinstance(num, int) or num < 2:
        raise ConfigError(f"{path}.num: expected an integer >= 2, got {num!r}")
    if not hi > lo:
        raise ConfigError(f"{path}.to: must be > from ({lo}), got {hi!r}")
    if spacing not in ("linear", "log"):
        raise ConfigError(f"{path}.spacing: must be one of ['linear', 'log'], got {spacing!r}")
    if spacing == "log" and not lo > 0:
        raise ConfigError(f"{path}.from: log spacing needs from > 0, got {lo!r}")
    t = [k / (num - 1) for k in range(num)]
    raw = ([lo * (hi / lo) ** u for u in t] if spacing == "log"
           else [lo + (hi - lo) * u for u in t])
    return tuple(float(f"{v:.{GRID_DIGITS}g}") for v in raw)


def _grid_values(path: str, grid: Any, parameter: str) -> tuple:
    if not isinstance(grid, Mapping):
        raise ConfigError(f"{path}: expected a mapping with 'values' or 'step/first/last'")
    if "values" in grid:
        if set(grid) != {"values"}:
            raise ConfigError(f"{path}: 'values' cannot be combined with {sorted(set(grid) - {'values'})}")
        values = grid["values"]
        if not isinstance(values, list) or not values:
            raise ConfigError(f"{path}.values: expected a non-empty list of strictly "
                               f"increasing numbers, got {values!r}")
        for i, v in enumerate(values):
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
                raise ConfigError(f"{path}.values[{i}]: expected a finite number, got {v!r}")
        for i in range(1, len(values)):
            if not values[i] > values[i - 1]:
                raise ConfigError(f"{path}.values: must be strictly increasing, got {values!r}"
                                   f" ({values[i]!r} at [{i}] follows {values[i - 1]!r})")
        out = tuple(values)
    elif {"from", "to", "num"} & set(grid):
        out = _spaced_values(path, grid)
    else:
        missing = {"step", "first", "last"} - set(grid)
        extra = set(grid) - {"step", "first", "last"}
        if missing or extra:
            raise ConfigError(f"{path}: needs exactly step, first, last (missing "
                               f"{sorted(missing)}, unknown {sorted(extra)})")
        step, first, last = grid["step"], grid["first"], grid["last"]
        if isinstance(step, bool) or not isinstance(step, (int, float)) or not step > 0:
            raise ConfigError(f"{path}.step: expected a number > 0, got {step!r}")
        for name, k in (("first", first), ("last", last)):
            if isinstance(k, bool) or not isinstance(k, int):
                raise ConfigError(f"{path}.{name}: expected an integer, got {k!r}")
        if last < first:
            raise ConfigError(f"{path}.last: must be >= first ({first}), got {last}")
        out = tuple(k * step for k in range(first, last + 1))
    if parameter == "n_modes":
        bad = [v for v in out if not isinstance(v, int)]
        if bad:
            raise ConfigError(f"{path}: n_modes values must be integers, got {bad[0]!r}")
    keys = [format_number(v) for v in out]
    if len(set(keys)) != len(keys):
        raise ConfigError(f"{path}: values repeat")
    return out


def load_study(name: str, spec: Mapping[str, Any], global_settings: Mapping[str, Any],
               path: str = "studies") -> Study:
    """Validate one study; every error names the config field."""
    here = f"{path}.{name}"
    if not isinstance(spec, Mapping):
        raise ConfigError(f"{here}: expected a mapping")
    for key in spec:
        if key not in STUDY_KEYS:
            raise ConfigError(f"{here}.{key}: unknown key (allowed: {sorted(STUDY_KEYS)})")
    for key in ("profile", "parameter", "grid", "omegas"):
        if key not in spec:
            raise ConfigError(f"{here}.{key}: missing")
    parameter = spec["parameter"]
    if parameter not in OVERRIDABLE or parameter == "omega":
        raise ConfigError(f"{here}.parameter: must be one of "
                           f"{[p for p in OVERRIDABLE if p != 'omega']}, got {parameter!r}")
    try:
        profile = load_profile(spec["profile"])
    except ProfileError as err:
        raise ConfigError(f"{here}.profile: {err}") from None
    if not isinstance(spec.get("options") or {}, Mapping):
        raise ConfigError(f"{here}.options: expected a mapping of option -> value "
                           f"(see `cvbvs profile fields`), got {spec['options']!r}")
    options = dict(spec.get("options") or {})
    if options:
        try:
            profile = profile.replace(options=options)
        except ProfileError as err:  # "profile.options.x: ..." -> "studies.s.options.x: ..."
            raise ConfigError(f"{here}.{str(err).removeprefix('profile.')}") from None
    values = _grid_values(f"{here}.grid", spec["grid"], parameter)
    omegas = spec["omegas"]
    if isinstance(omegas, Mapping):  # a grid of omegas: a map's rows
        omegas = list(_grid_values(f"{here}.omegas", omegas, "omega"))
    if not isinstance(omegas, list) or not omegas:
        raise ConfigError(f"{here}.omegas: expected a non-empty list of numbers")
    for i, w in enumerate(omegas):
        if isinstance(w, bool) or not isinstance(w, (int, float)) or not w > 0:
            raise ConfigError(f"{here}.omegas[{i}]: expected a number > 0, got {w!r}")
    for key in ("fixed", "settings"):
        if not isinstance(spec.get(key) or {}, Mapping):
            raise ConfigError(f"{here}.{key}: expected a mapping, got {spec[key]!r}")
    fixed = dict(spec.get("fixed") or {})
    for key in fixed:
        if key not in OVERRIDABLE or key in ("omega", parameter):
            raise ConfigError(f"{here}.fixed.{key}: not a fixed parameter of this study "
                               f"(allowed: {[p for p in OVERRIDABLE if p not in ('omega', parameter)]})")
    settings = {**global_settings, **(spec.get("settings") or {})}
    for key in settings:
        if key not in SETTING_NAMES:
            raise ConfigError(f"{here}.settings.{key}: unknown run setting "
                               f"(allowed: {list(SETTING_NAMES)})")
    try:
        run_settings = RunSettings(**settings)
    except ProfileError as err:
        raise ConfigError(f"{here}.{err}") from None
    # Every point's parameters must be valid; checking the grid's ends and each omega
    # catches range errors (b outside [0, 1], mu <= 0 ...) before any job starts, and a step
    # too long for the method's stability (cheap linear algebra: no job runs for it).
    if run_settings.steps_per_period < MIN_STEPS_PER_PERIOD:
        raise ConfigError(f"{here}.settings.steps_per_period: must be >= "
                           f"{MIN_STEPS_PER_PERIOD} (the forcing period must be resolved), "
                           f"got {run_settings.steps_per_period}")
    for w in omegas:
        for v in dict.fromkeys((values[0], values[-1])):
            try:
                coeffs = coefficients(profile, **{**fixed, "omega": w, parameter: v})
            except ProfileError as err:
                where = "fixed" if str(err).split(":")[0] in fixed else "grid"
                raise ConfigError(f"{here}.{where}: {err}") from None
            problem = steps_problem(assemble(coeffs), run_settings.method,
                                    run_settings.steps_per_period)
            if problem:
                raise ConfigError(f"{here}.settings.steps_per_period: at omega={w}, "
                                   f"{parameter}={format_number(v)}: {problem}")
    batch = spec.get("batch", 1)
    if isinstance(batch, bool) or not isinstance(batch, int) or batch < 1:
        raise ConfigError(f"{here}.batch: expected an integer >= 1 (values per job), "
                           f"got {batch!r}")
    continuation = spec.get("continuation")
    if continuation is not None:
        if continuation not in CONTINUATION:
            raise ConfigError(f"{here}.continuation: must be one of {list(CONTINUATION)}, "
                               f"got {continuation!r}")
        if parameter == "n_modes":
            raise ConfigError(f"{here}.continuation: n_modes changes the state's size, so a "
                               f"value cannot start from the last one's state")
    if not isinstance(spec.get("map", False), bool):
        raise ConfigError(f"{here}.map: must be true or false, got {spec['map']!r}")
    starts = _starts(f"{here}.starts", spec.get("starts"))
    return Study(name=name, profile=str(spec["profile"]), parameter=parameter, values=values,
                 omegas=tuple(omegas), fixed=fixed, settings=settings,
                 description=str(spec.get("description", "")), options=options,
                 batch=batch, continuation=continuation, map=bool(spec.get("map", False)),
                 starts=starts)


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
    """The studies of a pipeline config (``config["studies"]``, ``config["settings"]``).

    Every study is validated; with ``config["only"]`` (a list of study names) only those
    are returned, so the pipeline runs just them.
    """
    if not isinstance(config, Mapping):
        raise ConfigError(f"config: expected a mapping, got {type(config).__name__}")
    global_settings = config.get("settings") or {}
    if not isinstance(global_settings, Mapping):
        raise ConfigError(f"settings: expected a mapping of run settings "
                           f"(allowed: {list(SETTING_NAMES)}), got {global_settings!r}")
    studies = config.get("studies")
    if not isinstance(studies, Mapping) or not studies:
        raise ConfigError("studies: expected a non-empty mapping of study name -> study")
    out: dict[str, Study] = {}
    for name, spec in studies.items():
        study = load_study(name, spec, dict(global_settings))
        for s in continuation_pair(study) if study.continuation == "both" else (study,):
            if s.name in out or s.name in studies and s is not study:
                raise ConfigError(f"studies.{name}.continuation: makes a study {s.name!r}, "
                                   f"which is configured too: rename one")
            out[s.name] = s
    only = config.get("only")
    if only is None:
        return out
    if not isinstance(only, list) or not only or not all(isinstance(n, str) for n in only):
        raise ConfigError(f"only: expected a non-empty list of study names (one of "
                           f"{list(studies)}), got {only!r}")
    for i, name in enumerate(only):
        if name not in studies:
            raise ConfigError(f"only[{i}]: unknown study {name!r} (one of {list(studies)})")
    # a continuation pair is selected by its configured name
    return {n: s for n, s in out.items()
            if n in only or (s.continuation and n.rsplit("-", 1)[0] in only)}
