"""Basin-of-attraction slices (config ``basins``): which attractor each start of a 2-D grid
of initial conditions reaches.

A slice varies two state coordinates (a dof, ``y2``, or its velocity, ``dy2``) over
``static value +- span * a`` (a: the coordinate's linearised response amplitude, as the random
starts of :mod:`cvbvs.pipeline.multistart`), every other coordinate at the static
equilibrium at rest.  The point's several starts run first (the study's ``starts``): their
attractors are the known ones, and each grid start stops as soon as its Poincare samples sit
on one of them (:func:`cvbvs.analysis.attractors.find_attractors`, chunks of ``CHUNK``
periods, at most ``periods``); an attractor only the grid reaches is added.
"""

from __future__ import annotations

import json
import re
from dataclasses import asdict, dataclass
from typing import Any, Mapping

import numpy as np

from .config import ConfigError
from .paths import format_number

CHUNK = 20  #: forcing periods between two recurrence checks of a grid start
AXIS = re.compile(r"^(d?)(y1|y2|yb[1-9][0-9]*)$")


@dataclass(frozen=True)
class Basin:
    study: str
    value: float
    omega: float
    axes: tuple
    grid: int
    span: float
    periods: int
    #: the point's job: PointJob JSON (profile, overrides, settings, options, starts)
    job: str

    @property
    def name(self) -> str:
        return f"{self.study}-{format_number(self.value)}-omega{format_number(self.omega)}"

    def to_json(self) -> str:
        return json.dumps(asdict(self), sort_keys=True)

    @classmethod
    def from_json(cls, text: str) -> "Basin":
        d = json.loads(text)
        return cls(**{**d, "axes": tuple(d["axes"])})


def load_basins(config: Mapping[str, Any], studies: Mapping[str, Any]) -> list[Basin]:
    """The basins of a checked config; errors name the field."""
    out = []
    for i, spec in enumerate(config.get("basins") or []):
        here = f"basins[{i}]"
        study = studies.get(spec["study"])
        if study is None and spec["study"] in (config.get("studies") or {}):
            continue  # a configured study that `only` leaves out: so is its basin
        if study is None:
            raise ConfigError(f"{here}.study: unknown study {spec['study']!r} "
                              f"(one of {sorted(config.get('studies') or {})})")
        if not study.starts:
            raise ConfigError(f"{here}.study: study {study.name!r} has no `starts` (the "
                              f"basin's attractors are its several starts)")
        omega = spec.get("omega", study.omegas[0])
        n_modes = int(study.fixed.get("n_modes", 0)) or None
        for j, axis in enumerate(spec["axes"]):
            m = AXIS.match(axis)
            if m is None or (n_modes and m.group(2).startswith("yb")
                             and int(m.group(2)[2:]) > n_modes):
                raise ConfigError(f"{here}.axes[{j}]: must be a dof (y1, y2, yb1 ..) or its "
                                  f"velocity (dy1, dy2, dyb1 ..), got {axis!r}")
        if spec["axes"][0] == spec["axes"][1]:
            raise ConfigError(f"{here}.axes: two different coordinates, got {spec['axes']}")
        point = next((p for p in study.points(omega)), None)
        job = point.job()
        job = type(job)(job.profile, {**job.overrides, study.parameter: spec["value"]},
                        job.settings, job.options, job.starts)
        out.append(Basin(study.name, float(spec["value"]), float(omega), tuple(spec["axes"]),
                         int(spec["grid"]), float(spec["span"]), int(spec["periods"]),
                         job.to_json()))
    return out


def axis_index(axis: str, m: int) -> int:
    """The state column of a coordinate name (``yb1`` -> 2, ``dy2`` -> m + 1)."""
    velocity, dof = AXIS.match(axis).groups()
    i = {"y1": 0, "y2": 1}.get(dof, None)
    i = 1 + int(dof[2:]) if i is None else i
    return i + (m if velocity else 0)


def compute_basin(basin: Basin) -> "xarray.Dataset":
    """The slice as a CF dataset: ``basin`` (axis 2, axis 1) = index of the attractor reached."""
    import time

    import xarray as xr

    from ..analysis.attractors import find_attractors
    from ..analysis.classify import motion_code, motion_flags
    from ..model.dimensionless import coefficients
    from ..model.system import assemble, static_equilibrium
    from ..solve.simulate import RunSettings
    from .dataset import provenance
    from .jobs import PointJob, _profile
    from .multistart import advance_function, describe, linear_amplitudes, multistart

    job = PointJob.from_json(basin.job)
    system = assemble(coefficients(_profile(job.profile, job.options), **job.overrides))
    settings = RunSettings(**job.settings)
    t0 = time.perf_counter()
    st = job.starts
    found = multistart(system, settings, random=st["random"], seed=st["seed"])
    m = system.m
    z_s = np.concatenate([static_equilibrium(system), np.zeros(m)])
    a = linear_amplitudes(system)
    cols = [axis_index(ax, m) for ax in basin.axes]
    u = np.linspace(-basin.span, basin.span, basin.grid)
    axis_values = [z_s[c] + u * a[c] for c in cols]
    starts = []
    for v2 in axis_values[1]:
        for v1 in axis_values[0]:
            z = z_s.copy()
            z[cols[0]], z[cols[1]] = v1, v2
            starts.append(z)
    out = find_attractors(advance_function(system, settings), starts, chunk=CHUNK,
                          max_chunks=max(1, basin.periods // CHUNK),
                          known=found.outcome.attractors, scale=found.outcome.scale)
    seconds = time.perf_counter() - t0
    n_known = len(found.records)
    # attractors only the grid reached: described like the point's own
    records = found.records + [describe(system, settings, att, 0.0, [f"grid-{i}" for i in range(len(starts))])
                               for att in out.attractors[n_known:]]
    grid_share = np.bincount(out.reached, minlength=len(records)) / len(starts)
    codes, meanings = motion_flags()
    ds = xr.Dataset(
        {
            "basin": (("axis2", "axis1"), out.reached.reshape(basin.grid, basin.grid)
                      .astype(np.int16)),
            "periods": (("axis2", "axis1"), out.periods.reshape(basin.grid, basin.grid)),
            "attractor_motion": ("attractor", np.array([motion_code(r["label"])
                                                        for r in records], np.int16)),
            "attractor_share": ("attractor", np.array([r["share"] for r in records])),
            "attractor_basin_share": ("attractor", grid_share),
            "attractor_lyapunov_per_period": ("attractor", np.array(
                [r["lyapunov_per_period"] for r in records])),
        },
        coords={"axis1": ("axis1", axis_values[0]), "axis2": ("axis2", axis_values[1]),
                "attractor": ("attractor", np.arange(len(records)))},
    )
    unit = "1"  # displacements / L, velocities in tau units: all dimensionless
    for i, ax in enumerate(basin.axes):
        kind = "velocity d/dtau of " if ax.startswith("d") else "displacement / L of "
        ds[f"axis{i + 1}"].attrs.update(long_name=f"initial {kind}{ax.lstrip('d')}",
                                        units=unit, coordinate=ax)
    ds["basin"].attrs.update(long_name="index of the attractor the start reaches", units="1")
    ds["periods"].attrs.update(long_name="forcing periods integrated before the start "
                                         "reached a known attractor", units="1")
    ds["attractor_motion"].attrs.update(long_name="motion of the attractor", units="1",
                                        flag_values=np.array(codes, np.int16),
                                        flag_meanings=meanings)
    ds["attractor_share"].attrs.update(long_name="fraction of the point's several starts "
                                                 "that reached it", units="1")
    ds["attractor_basin_share"].attrs.update(long_name="fraction of the slice's starts that "
                                                       "reached it", units="1")
    ds["attractor_lyapunov_per_period"].attrs.update(
        long_name="largest Lyapunov exponent per forcing period on the attractor", units="1")
    ds["attractor"].attrs.update(long_name="index of a distinct attractor", units="1")
    ds.attrs.update({"title": f"cvbvs basin of attraction: {basin.name}",
                     "Conventions": "CF-1.8", "basin": basin.to_json(),
                     "attractor_labels": json.dumps([r["label"] for r in records]),
                     "kernel_seconds": seconds, **provenance()})
    return ds
