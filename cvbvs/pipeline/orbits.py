"""Continuation of periodic orbits as a pipeline kind (config ``continuation``): one run of the
core (:mod:`cvbvs.continuation`) per entry, a CF NetCDF per branch and a table of its
bifurcation points.

An entry::

    continuation:
      fr-literal:
        profile: literal
        fixed: {kbN: 1.045475e+12, mu: 5.3e-2, fp: 3.1e-2, b: 0.25, x0: 0.5}
        parameter: omega          # any overridable parameter; omega: a frequency response
        start: 0.5
        stop: 20.0
        periods: 1                # orbits of period k
        sweep: fr-literal-sweep   # a study whose brute-force diagram the figure overlays
        settings: {max_points: 400, switch_depth: 1}   # cvbvs.continuation.ContinuationSettings
        seeds: sweep              # optional: start from the attractors of the `sweep` study

With ``seeds: sweep`` the branches start not from rest at ``start`` but from the brute-force
diagram of ``sweep`` (its analysed dataset, an input of the job): one seed per maximal run of
equal period-k labels, traced both ways within [start, stop] until it loses stability
(settings.max_unstable), switched at its period doublings and branch points
(:mod:`cvbvs.continuation.seeds`).

Its output is a folder (:func:`cvbvs.pipeline.paths.orbits_dir`): ``branch00.nc`` ... (one
per branch: the first from ``start``, or every branch :func:`frequency_response` finds, then
the switched ones) and ``points.nc`` (every located bifurcation point, along ``point``).
A start with no orbit (Newton fails there) is a result, not an error: no branch file, a
``points.nc`` with no point, its ``status`` "no-orbit" and ``stop_reason`` the reason.
The job's JSON (:meth:`OrbitJob.to_json`) is the rule's parameter: a change of one entry
reruns only it.
"""

from __future__ import annotations

import json
import math
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any, Mapping

import numpy as np

from .config import ConfigError

BRANCH_FILE = "branch{:02d}.nc"
POINTS_FILE = "points.nc"


@dataclass(frozen=True)
class OrbitJob:
    """Everything that determines one continuation's results (not its description)."""

    profile: str
    parameter: str
    start: float
    stop: float
    fixed: dict = field(default_factory=dict)  #: the other overrides (omega among them)
    options: dict = field(default_factory=dict)
    periods: int = 1
    settings: dict = field(default_factory=dict)  #: fields of ContinuationSettings

    def to_json(self) -> str:
        return json.dumps(asdict(self), sort_keys=True)

    @classmethod
    def from_json(cls, text: str) -> "OrbitJob":
        return cls(**json.loads(text))

    #: the analysed dataset of the brute-force study whose attractors the branches start
    #: from (config ``seeds: sweep``, cvbvs.continuation.seeds); None: from rest at start
    seeds: str | None = None

    def run(self, progress=None) -> "OrbitRun":
        """The branch from ``start``, then those switched onto at period doublings
        (settings.switch_depth deep; in omega the branches of :func:`frequency_response`); a
        switched branch's origin is (the index of the branch, the index of its point) it
        started from, None for the others.  With ``seeds``, the branches of every seed that
        dataset gives (:func:`seeds_of`).  No orbit at the start (a
        :class:`ContinuationError`) is a result too: no branch, and why.  ``progress``:
        called after each seed (:func:`cvbvs.continuation.seeds.trace_seeds`)."""
        from .. import continuation as core
        from ..continuation.seeds import switch_all
        from .jobs import _profile

        profile = _profile(self.profile, self.options)
        settings = core_settings(self.settings)
        if self.seeds is not None:
            seeds = seeds_of(self.seeds, self.parameter, self.start, self.stop)
            pairs, failures = core.seeded_orbits(profile, self.fixed, self.parameter, seeds,
                                                 self.start, self.stop, settings=settings,
                                                 progress=progress or _log_seed)
            reason = "" if pairs else ("; ".join(r for _, r in failures)
                                       or "the sweep has no period-k label to seed from")
            return OrbitRun(pairs, [{"at": w, "reason": r} for w, r in failures], reason)
        try:
            main = core.continue_orbits(profile, self.fixed, self.parameter, self.start,
                                        self.stop, periods=self.periods, settings=settings)
        except core.ContinuationError as err:
            return OrbitRun([], [], str(err))
        # as frequency_response does in omega, but a switch that fails is recorded, and the
        # branches traced are kept
        family = core.orbits.OrbitFamily(profile, self.fixed, self.parameter, settings)
        pairs, failed = switch_all(family, self.parameter, [(main, None)], settings=settings,
                                   kinds=("period-doubling",))
        return OrbitRun(pairs, [{"at": list(o), "reason": r} for o, r in failed])


def _log_seed(seed, pairs) -> None:
    """A line on stderr per traced seed (the job's log)."""
    import sys

    print(f"seed at {seed.value:.6g} (period {seed.periods}): " + (", ".join(
        f"period-{b.periods} {b.values.min():.6g} .. {b.values.max():.6g} ({b.stop_reason}, "
        f"{len(b.points)} points, {b.stats.get('seconds', 0):.1f} s)" for b, _ in pairs)
        or "no branch"), file=sys.stderr, flush=True)


@dataclass
class OrbitRun:
    """What a job found: [(branch, origin)], the seeds and switches that failed
    ([{"at", "reason"}]), and, when there is no branch, why (``no_orbit``)."""

    branches: list
    failures: list = field(default_factory=list)
    no_orbit: str = ""

    @property
    def status(self) -> str:
        return "ok" if self.branches else "no-orbit"

    def __iter__(self):  # (branch, origin) pairs, as `cvbvs continue` reports them
        return iter(self.branches)


def seeds_of(path: str | Path, parameter: str, start: float, stop: float) -> list:
    """The seeds (:func:`cvbvs.continuation.seeds_from_labels`) of a brute-force study's
    analysed dataset within [start, stop]: its motion labels and the last Poincare sample of
    each value (the settled state)."""
    from ..analysis.study import open_analysed
    from ..continuation import seeds_from_labels

    ds = open_analysed(path, ("motion_label", "poincare_displacement", "poincare_velocity"))
    x = np.asarray(ds[parameter].values, float)
    lo, hi = min(start, stop), max(start, stop)
    keep = np.flatnonzero((x >= lo) & (x <= hi))
    keep = keep[np.argsort(x[keep])]
    labels = [str(v) for v in np.atleast_1d(ds["motion_label"].values)]
    q = ds["poincare_displacement"].transpose(parameter, "period", "dof").values
    v = ds["poincare_velocity"].transpose(parameter, "period", "dof").values
    states = []
    for i in keep:  # the last finite sample (a value's record may be padded with NaN)
        ok = np.flatnonzero(np.all(np.isfinite(q[i]), axis=1))
        states.append(np.concatenate([q[i, ok[-1]], v[i, ok[-1]]]) if ok.size else
                      np.full(2 * q.shape[2], np.nan))
    # a value without a settled state seeds nothing and ends its run
    labels = [labels[i] if np.all(np.isfinite(z)) else "no state" for i, z in zip(keep, states)]
    return seeds_from_labels(x[keep], labels, states)


@dataclass(frozen=True)
class Continuation:
    name: str
    job: OrbitJob
    description: str = ""
    sweep: str | None = None  #: a configured study the figure overlays

    @property
    def omega(self) -> float | None:
        return self.job.fixed.get("omega")


def load_continuations(config: Mapping[str, Any], studies: Mapping[str, Any]
                       ) -> list[Continuation]:
    """The ``continuation`` entries of a config that passed the schema (those ``only`` names,
    when it is set; every entry is checked); errors name the field."""
    from ..solve.simulate import RunSettings
    from .studies import check_geometry, check_points, entry_profile

    out = []
    for name, entry in (config.get("continuation") or {}).items():
        here = f"continuation.{name}"
        from .paths import study_name_problem

        problem = study_name_problem(name)
        if problem:
            raise ConfigError(f"continuation.{name!r}: {problem}")
        parameter = entry["parameter"]
        fixed = dict(entry.get("fixed") or {})
        if parameter in fixed:
            raise ConfigError(f"{here}.fixed.{parameter}: the continued parameter (start and "
                              f"stop give its values)")
        if parameter != "omega" and "omega" not in fixed:
            raise ConfigError(f"{here}.fixed.omega: missing (the forcing frequency of a "
                              f"continuation in {parameter})")
        start, stop = float(entry["start"]), float(entry["stop"])
        for key, v in (("start", start), ("stop", stop)):
            if not math.isfinite(v):
                raise ConfigError(f"{here}.{key}: expected a finite number, got {v!r}")
        if start == stop:
            raise ConfigError(f"{here}.stop: must differ from start ({start!r})")
        profile = entry_profile(here, entry)
        check_geometry(here, profile, fixed, parameter, "start")
        settings = dict(entry.get("settings") or {})
        core_settings = _core_settings(here, settings)
        defaults = RunSettings()
        method = getattr(core_settings, "method", defaults.method)
        steps = getattr(core_settings, "steps_per_period", defaults.steps_per_period)
        check_points(here, profile, [{**fixed, parameter: v} for v in (start, stop)], fixed,
                     parameter, "start", method, steps)
        sweep = entry.get("sweep")
        if sweep is not None:
            _check_sweep(f"{here}.sweep", sweep, parameter, fixed.get("omega"), config, studies)
        seeds = None
        if entry.get("seeds") is not None:
            _check_seeds(here, entry, parameter, config)
            phase = [st.settings.get("poincare_phase", 0.0) for st in _sweeps(sweep, studies)]
            if phase and phase[0] != getattr(core_settings, "poincare_phase", 0.0):
                raise ConfigError(f"{here}.settings.poincare_phase: the seeds are the sweep's "
                                  f"Poincare samples, at phase {phase[0]}")
            from .paths import analysed_file, format_number

            seeds = analysed_file(sweep, format_number(fixed["omega"]))
        job = OrbitJob(profile=str(entry["profile"]), parameter=parameter, start=start,
                       stop=stop, fixed=fixed, options=dict(entry.get("options") or {}),
                       periods=int(entry.get("periods", 1)), settings=settings, seeds=seeds)
        out.append(Continuation(name, job, str(entry.get("description", "")), sweep))
    only = config.get("only")
    return out if only is None else [c for c in out if c.name in only]


def _core_settings(here: str, settings: dict):
    """The core's settings object (its own checks of relations, e.g. ds_min <= ds_max)."""
    from ..model.profile import ProfileError

    try:
        return core_settings(settings)
    except ProfileError as err:  # "continuation.ds: ..." -> "continuation.<name>.settings.ds: ..."
        raise ConfigError(f"{here}.settings.{str(err).removeprefix('continuation.')}") from None


def core_settings(settings: Mapping[str, Any]):
    """The core's settings from their JSON (lists back to the tuples they were)."""
    from ..continuation import ContinuationSettings

    return ContinuationSettings(**{k: tuple(v) if isinstance(v, list) else v
                                   for k, v in settings.items()})


def _check_sweep(here: str, sweep: str, parameter: str, omega, config, studies) -> None:
    configured = config.get("studies") or {}
    if sweep not in configured:
        raise ConfigError(f"{here}: unknown study {sweep!r} (one of {sorted(configured)})")
    if configured[sweep]["parameter"] != parameter:
        raise ConfigError(f"{here}: study {sweep!r} sweeps {configured[sweep]['parameter']}, "
                          f"not {parameter}")
    for s in _sweeps(sweep, studies):
        if parameter != "omega" and not any(abs(w - omega) <= 1e-12 * abs(omega)
                                            for w in s.omegas):
            raise ConfigError(f"{here}: study {sweep!r} has no omega {omega} (its omegas: "
                              f"{list(s.omegas)})")


def _check_seeds(here: str, entry, parameter: str, config) -> None:
    """``seeds: sweep`` needs one brute-force study to seed from: ``sweep``, of the same
    profile, swept from fresh starts (not an up/down pair, not a map), not in omega."""
    sweep = entry.get("sweep")
    if sweep is None:
        raise ConfigError(f"{here}.seeds: 'sweep' seeds from the study `sweep` names, and "
                          f"there is none")
    study = (config.get("studies") or {})[sweep]
    if study.get("continuation") or study.get("map"):
        raise ConfigError(f"{here}.seeds: study {sweep!r} is an up/down pair or a map; seeds "
                          f"come from a plain sweep")
    if parameter == "omega":
        raise ConfigError(f"{here}.seeds: seeds along omega are not supported (each value "
                          f"of an omega sweep is its own study row)")
    if study.get("profile") != entry.get("profile"):
        raise ConfigError(f"{here}.seeds: study {sweep!r} is of profile "
                          f"{study.get('profile')!r}, not {entry.get('profile')!r}")
    if entry.get("periods", 1) != 1:
        raise ConfigError(f"{here}.periods: seeds take their period from the sweep's labels")


def _sweeps(sweep: str, studies: Mapping[str, Any]) -> list:
    return [s for n, s in studies.items()
            if n == sweep or (s.continuation and n.rsplit("-", 1)[0] == sweep)]


def sweep_rows(c: Continuation, studies: Mapping[str, Any]) -> list[tuple[str, float]]:
    """(study, omega) of every brute-force row the figure overlays: the ``-up`` and
    ``-down`` sweeps of a pair, at the continuation's omega (an omega sweep's one row); []
    without a sweep or when ``only`` leaves it out."""
    if c.sweep is None:
        return []
    return [(s.name, s.omegas[0] if s.parameter == "omega" else
             min(s.omegas, key=lambda w: abs(w - c.omega))) for s in _sweeps(c.sweep, studies)]


# --- the NetCDF layout ---------------------------------------------------------------------

#: name -> (long_name, units) of every variable of a branch or points file
ORBIT_VARIABLES: dict[str, tuple[str, str]] = {
    "step": ("index of the orbit along the branch", "1"),
    "arclength": ("pseudo-arclength along the branch (state and parameter)", "1"),
    "dof": ("generalised coordinate: y1 unsprung, y2 sprung, ybr r-th beam mode", "1"),
    "displacement": ("displacement / L of the orbit's point on the Poincare section", "1"),
    "velocity": ("velocity / (L Omega) of the orbit's point on the Poincare section", "1"),
    "amplitude": ("amplitude of the orbit (see amplitude_name)", "1"),
    "amplitude_name": ("what each amplitude measures", "1"),
    "multiplier": ("index of the Floquet multiplier (of the period-k map)", "1"),
    "multiplier_modulus": ("modulus of the Floquet multiplier", "1"),
    "multiplier_argument": ("argument of the Floquet multiplier", "radian"),
    "stable": ("every multiplier inside the unit circle", "1"),
    "newton_iterations": ("Newton iterations of the orbit's corrector", "1"),
    "residual": ("residual max |P^k(z) - z| of the orbit's period-k map", "1"),
    "point": ("index of the bifurcation point", "1"),
    "kind": ("type of the bifurcation point", "1"),
    "branch": ("index of the branch the point was located on (branchNN.nc)", "1"),
    "index": ("step of the branch after which the point lies", "1"),
    "periods": ("period k of the orbit at the point, in forcing periods (at a period "
                "doubling: of the orbit that doubles)", "1"),
    "test_value": ("value of the test function at the located point", "1"),
}


def _attrs(name: str) -> dict[str, str]:
    long_name, units = ORBIT_VARIABLES[name]
    return {"long_name": long_name, "units": units}


def _parameter_attrs(parameter: str) -> dict[str, str]:
    from .dataset import PARAMETERS

    long_name, units = PARAMETERS[parameter]
    return {"long_name": long_name, "units": units}


def _provenance(c: Continuation) -> dict[str, Any]:
    from .dataset import provenance
    from .jobs import _profile

    profile = _profile(c.job.profile, c.job.options)
    return {"Conventions": "CF-1.8", "continuation": c.name, "job": c.job.to_json(), "parameter": c.job.parameter,
            "profile_name": profile.name, "profile": profile.to_yaml(),
            "options": json.dumps(profile.options, sort_keys=True),
            "overrides": json.dumps(c.job.fixed, sort_keys=True),
            "settings": json.dumps(c.job.settings, sort_keys=True), **provenance()}


def _dofs(dim: int) -> list[str]:
    from .dataset import dof_names

    return dof_names(dim // 2 - 2)


def _multiplier_columns(multipliers) -> dict[str, np.ndarray]:
    m = np.asarray(multipliers, dtype=complex)
    return {"multiplier_modulus": np.abs(m), "multiplier_argument": np.angle(m)}


def _convergence(branch, n: int) -> dict:
    """Newton iterations and residual per orbit, when the core reports them."""
    out = {}
    for name, dtype in (("newton_iterations", np.int32), ("residual", float)):
        values = np.asarray(getattr(branch, name, ()))
        if values.size == n:
            out[name] = ("step", values.astype(dtype))
    return out


def branch_dataset(c: Continuation, branch, origin=None) -> "xarray.Dataset":
    """One branch: along ``step``, the parameter, the orbit's state on the section, its
    amplitudes, multipliers and stability."""
    import xarray as xr

    states = np.asarray(branch.states, float)
    n, dim = states.shape
    m = dim // 2
    mult = _multiplier_columns(branch.multipliers)
    parameter = c.job.parameter
    ds = xr.Dataset(
        {
            parameter: ("step", np.asarray(branch.values, float)),
            "arclength": ("step", np.asarray(branch.arclength, float)),
            "displacement": (("step", "dof"), states[:, :m]),
            "velocity": (("step", "dof"), states[:, m:]),
            "amplitude": (("step", "amplitude_name"), np.asarray(branch.amplitude, float)),
            "multiplier_modulus": (("step", "multiplier"), mult["multiplier_modulus"]),
            "multiplier_argument": (("step", "multiplier"), mult["multiplier_argument"]),
            "stable": ("step", np.asarray(branch.stable, bool).astype(np.int8)),
            **_convergence(branch, n),
        },
        coords={"step": ("step", np.arange(n)), "dof": ("dof", _dofs(dim)),
                "amplitude_name": ("amplitude_name", list(branch.amplitude_names)),
                "multiplier": ("multiplier", np.arange(dim))},
    )
    for name in ds.variables:
        ds[name].attrs.update(_parameter_attrs(name) if name == parameter else _attrs(name))
    ds[parameter].attrs["ancillary_variables"] = "stable"
    ds["stable"].attrs.update(flag_values=np.array([0, 1], dtype=np.int8),
                              flag_meanings="unstable stable")
    ds["displacement"].attrs["coordinates"] = f"{parameter} arclength"
    ds.attrs.update({"title": f"cvbvs continuation {c.name}: a branch of period-"
                              f"{int(branch.periods)} orbits in {parameter}",
                     "periods": int(branch.periods), "stop_reason": str(branch.stop_reason),
                     "origin": json.dumps(origin), "n_points": len(branch.points),
                     "seed": json.dumps(getattr(branch, "seed", None)),
                     "stats": json.dumps(getattr(branch, "stats", {}) or {}, default=float),
                     **_provenance(c)})
    return ds


def points_dataset(c: Continuation, run: OrbitRun) -> "xarray.Dataset":
    """Every located bifurcation point of every branch, along ``point`` (a point dimension of
    length 0 when there is none, as when no orbit was found at the start); attributes
    ``status`` ("ok", "no-orbit"), ``stop_reason`` (why there is no branch, or "") and
    ``failures`` (the seeds and switches that failed, JSON)."""
    import xarray as xr

    from ..continuation import KINDS

    branches = run.branches
    rows = [(b, p) for b, (branch, _origin) in enumerate(branches) for p in branch.points]
    dim, names = _layout(c, branches)
    n = len(rows)
    state = np.array([np.asarray(p.state, float) for _, p in rows]).reshape(n, dim)
    mult = _multiplier_columns(np.array([np.asarray(p.multipliers, complex) for _, p in rows])
                               .reshape(n, dim))
    m = dim // 2
    parameter = c.job.parameter
    ds = xr.Dataset(
        {
            "kind": ("point", np.array([KINDS.index(p.kind) for _, p in rows], np.int8)),
            parameter: ("point", np.array([p.parameter for _, p in rows], float)),
            "branch": ("point", np.array([b for b, _ in rows], np.int32)),
            "index": ("point", np.array([p.index for _, p in rows], np.int32)),
            "periods": ("point", np.array([p.periods for _, p in rows], np.int32)),
            "test_value": ("point", np.array([p.test_value for _, p in rows], float)),
            "amplitude": (("point", "amplitude_name"),
                          np.array([np.asarray(p.amplitude, float) for _, p in rows])
                          .reshape(n, len(names))),
            "displacement": (("point", "dof"), state[:, :m]),
            "velocity": (("point", "dof"), state[:, m:]),
            **{k: (("point", "multiplier"), v) for k, v in mult.items()},
        },
        coords={"point": ("point", np.arange(n)), "dof": ("dof", _dofs(dim)),
                "amplitude_name": ("amplitude_name", names),
                "multiplier": ("multiplier", np.arange(dim))},
    )
    for name in ds.variables:
        ds[name].attrs.update(_parameter_attrs(name) if name == parameter else _attrs(name))
    ds["kind"].attrs.update(flag_values=np.arange(len(KINDS), dtype=np.int8),
                            flag_meanings=" ".join(k.replace("-", "_") for k in KINDS))
    ds.attrs.update({"title": f"cvbvs continuation {c.name}: located bifurcation points",
                     "n_branches": len(branches), "status": run.status,
                     "stop_reason": run.no_orbit,
                     "failures": json.dumps(run.failures, default=float), **_provenance(c)})
    return ds


def _layout(c: Continuation, branches: list) -> tuple[int, list[str]]:
    """(state dimension, amplitude names) of the branches, or of the job's system when
    there is none."""
    if branches:
        return (np.asarray(branches[0][0].states).shape[1],
                list(branches[0][0].amplitude_names))
    from ..model.dimensionless import coefficients
    from ..model.system import assemble
    from .jobs import _profile

    settings = core_settings(c.job.settings)
    values = {**c.job.fixed, c.job.parameter: c.job.start}
    system = assemble(coefficients(_profile(c.job.profile, c.job.options), **values))
    return 2 * (system.n_modes + 2), list(settings.amplitude_of)


def write_orbits(c: Continuation, run: OrbitRun, folder: str | Path) -> list[Path]:
    """The branch files and the points file of one continuation, into ``folder`` (only the
    points file when no orbit was found)."""
    from .dataset import write_netcdf

    run = run if isinstance(run, OrbitRun) else OrbitRun(list(run))  # [(branch, origin)]
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    step = f"cvbvs continue {c.name}"
    out = [write_netcdf(branch_dataset(c, b, origin), folder / BRANCH_FILE.format(i), step)
           for i, (b, origin) in enumerate(run.branches)]
    out.append(write_netcdf(points_dataset(c, run), folder / POINTS_FILE, step))
    return out


def read_orbits(folder: str | Path) -> tuple[list, "xarray.Dataset"]:
    """(the branch datasets in order, the points dataset) of one continuation's folder."""
    from .dataset import open_dataset

    folder = Path(folder)
    branches = [open_dataset(p) for p in sorted(folder.glob("branch*.nc"))]
    return branches, open_dataset(folder / POINTS_FILE)


def point_kind(ds, i: int) -> str:
    """The kind of point i of a points dataset ('fold', 'period-doubling' ...)."""
    from ..continuation import KINDS

    return KINDS[int(ds["kind"].values[i])]
