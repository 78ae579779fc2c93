"""The light per-value file of a sweep job (.npz, deflated: a settled run's record repeats one
cycle, which compresses ~10-fold): written with numpy only, so that a job
imports neither xarray nor netCDF4; :func:`cvbvs.pipeline.gather.study_dataset` gathers them.
"""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any

import numpy as np

from .output import atomic_write
from .paths import regenerate_command

POINT_ARRAYS = ("poincare", "dense", "poincare_time", "dense_time", "q_static", "log_growth",
                "floquet_multipliers")


def run_length(result) -> dict[str, Any]:
    """How long a run integrated and why it stopped (point files and attributes; here, not
    in dataset.py, so that a per-value job does not import the NetCDF layout)."""
    return {"periods_integrated": int(result.periods_integrated),
            "stop_reason": result.stop_reason, "cycle_period": int(result.cycle_period)}


def point_record(result, job: str = "", found=None) -> tuple[dict[str, np.ndarray], str]:
    """The arrays and the metadata (as JSON) of one sweep value, as :func:`write_point_npz`
    stores them.  ``job`` is the point's job as JSON
    (:meth:`cvbvs.pipeline.jobs.PointJob.to_json`); it is stored as the metadata's "spec".
    ``found``: the :class:`~cvbvs.pipeline.multistart.Found` of several starts, stored as
    the metadata's "attractors" (one record per distinct attractor) and "starts"."""
    from ..model.system import static_equilibrium

    meta = {
        "status": result.status,
        "stopped_at_period": result.stopped_at_period,
        "profile": result.profile.to_yaml() if result.profile else "",
        "overrides": result.overrides,
        "settings": result.settings.to_dict(),
        "coefficients": result.coeffs.to_dict(),
        "omega_tau": float(result.system.omega_tau),
        "kernel_seconds": float(result.wall_time),
        "spec": job,  # the key of the file format, kept: the point's job
        "continued_from": result.continued_from,
        **run_length(result),
    }
    if result.settings.lyapunov:
        from ..analysis.lyapunov import summary

        meta["lyapunov"] = summary(result.log_growth, result.settings.lyapunov_rtol,
                                   result.settings.lyapunov_atol,
                                   exact=result.floquet_lyapunov)
    if found is not None:
        meta["attractors"] = found.records
        meta["starts"] = {"names": found.names, "reached": found.outcome.reached.tolist(),
                          "periods": found.outcome.periods.tolist(),
                          "kernel_seconds": found.kernel_seconds}
    arrays = dict(poincare=result.poincare, dense=result.dense,
                  poincare_time=result.poincare_time, dense_time=result.dense_time,
                  q_static=static_equilibrium(result.system), log_growth=result.log_growth,
                  floquet_multipliers=np.asarray(result.floquet_multipliers, dtype=complex))
    return arrays, json.dumps(meta)


def write_point_npz(result, path: str | os.PathLike, job: str = "", found=None) -> Path:
    """Write one sweep value atomically (:func:`point_record`: ``job``, ``found``)."""
    arrays, meta = point_record(result, job, found)

    def write(tmp: Path) -> None:
        with open(tmp, "wb") as fh:
            # a settled record repeats one cycle
            np.savez_compressed(fh, **arrays, meta=np.array(meta))

    return atomic_write(path, write)


def stored_point(result, job: str = "", found=None) -> tuple[dict[str, np.ndarray],
                                                             dict[str, Any]]:
    """What :func:`read_point_npz` gives of the file :func:`write_point_npz` writes, without
    the file: the arrays copied as ``np.save`` lays them out (Fortran order kept only for an
    array that is Fortran- and not C-contiguous), the metadata through the same JSON."""
    arrays, meta = point_record(result, job, found)
    return {k: np.array(v, order="A") for k, v in arrays.items()}, json.loads(meta)


#: Keys every per-value file's metadata carries (see :func:`write_point_npz`).
META_KEYS = ("status", "stopped_at_period", "profile", "overrides", "settings", "coefficients",
             "omega_tau", "kernel_seconds", "periods_integrated", "stop_reason", "cycle_period")


class PointFileError(ValueError):
    """One or more per-value files are truncated, corrupt or inconsistent with their study."""

    def __init__(self, problems: dict[str, str], output: str | None = None):
        self.problems = dict(problems)
        self.output = output
        lines = [f"{len(self.problems)} per-value file(s) cannot be read:"]
        lines += [f"  {path}: {why}" for path, why in self.problems.items()]
        lines.append("Regenerate them (in the project directory) with:")
        lines.append(f"  {regenerate_command(list(self.problems), output)}")
        super().__init__("\n".join(lines))


def read_point_npz(path: str | os.PathLike) -> tuple[dict[str, np.ndarray], dict[str, Any]]:
    """The arrays and metadata of one per-value file.

    Raises :class:`PointFileError` naming the file if it is truncated, not an .npz, or lacks
    an array or a metadata key.
    """
    import zipfile

    try:
        with np.load(path) as data:
            arrays = {k: data[k] for k in POINT_ARRAYS}
            meta = json.loads(str(data["meta"]))
    except FileNotFoundError:
        raise PointFileError({str(path): "missing"}) from None
    except KeyError as err:
        raise PointFileError({str(path): f"no array {err} (an incomplete file)"}) from None
    except (zipfile.BadZipFile, EOFError, OSError, ValueError) as err:
        raise PointFileError({str(path): f"truncated or corrupt ({type(err).__name__}: "
                                         f"{err})"}) from None
    lacking = [k for k in META_KEYS if not isinstance(meta, dict) or k not in meta]
    if lacking:
        raise PointFileError({str(path): f"metadata lacks {lacking}"})
    return arrays, meta


def check_point_shapes(arrays: dict[str, np.ndarray], meta: dict[str, Any],
                       settings: dict[str, Any]) -> str | None:
    """Why a file does not fit its study's run settings (None if it does)."""
    from ..solve.simulate import RunSettings

    expected = RunSettings(**settings)
    try:
        m = int(meta["coefficients"]["n_modes"]) + 2
    except (KeyError, TypeError, ValueError):
        return "metadata lacks coefficients.n_modes"
    shapes = {
        "poincare": (expected.sampled_periods, 2 * m),
        "dense": (expected.n_dense_periods * expected.dense_per_period, 2 * m),
        "poincare_time": (expected.sampled_periods,),
        "dense_time": (expected.n_dense_periods * expected.dense_per_period,),
        "q_static": (m,),
    }
    for name, shape in shapes.items():
        if arrays[name].shape != shape:
            return (f"array {name} has shape {arrays[name].shape}, the study's settings give "
                    f"{shape}")
    if meta["status"] not in ("ok", "unbounded"):
        return f"status {meta['status']!r} is neither 'ok' nor 'unbounded'"
    return None


def check_point_identity(path: str | os.PathLike, meta: dict[str, Any],
                         study: dict[str, Any]) -> str | None:
    """Why the file at ``path`` is not the point its name and study say it is (None if it
    is): its stored overrides must be the study's fixed values, its omega and the value its
    name gives, and the job stored in it must have the study's profile, options and
    settings.  A file copied over another value's name is caught here, not gathered as a
    repeated coordinate."""
    from .paths import format_number

    parameter = study["parameter"]
    stem = Path(path).stem
    expected = {**study.get("fixed", {}), "omega": study["omegas"][0]}
    stored = meta.get("overrides") or {}
    if format_number(stored.get(parameter, float("nan"))) != stem:
        return (f"holds {parameter}={stored.get(parameter)!r}, but its name says "
                f"{parameter}={stem}")
    expected[parameter] = stored[parameter]
    if set(stored) != set(expected) or any(
            format_number(stored[k]) != format_number(v) for k, v in expected.items()):
        return f"holds the point {stored}, the study gives {expected}"
    try:
        job = json.loads(meta.get("spec") or "{}")
    except ValueError:
        return "its stored job is not JSON"
    for key, default in (("profile", None), ("options", {}), ("settings", None)):
        if key in study and job and job.get(key, default) != study[key]:
            return (f"was run with {key} {job.get(key, default)!r}, the study gives "
                    f"{study[key]!r}")
    return None
