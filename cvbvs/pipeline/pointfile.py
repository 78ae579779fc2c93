"""The light per-value file of a sweep job (.npz): written with numpy only, so that a job
imports neither xarray nor netCDF4; :func:`cvbvs.pipeline.gather.study_dataset` gathers them.
"""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any

import numpy as np

from .paths import regenerate_command

POINT_ARRAYS = ("poincare", "dense", "poincare_time", "dense_time", "q_static", "log_growth")


def write_point_npz(result, path: str | os.PathLike, job: str = "", found=None) -> Path:
    """Write one sweep value atomically.  ``job`` is the point's job as JSON
    (:meth:`cvbvs.pipeline.jobs.PointJob.to_json`); it is stored as the metadata's "spec".
    ``found``: the :class:`~cvbvs.pipeline.multistart.Found` of several starts, stored as
    the metadata's "attractors" (one record per distinct attractor) and "starts"."""
    from ..model.system import static_equilibrium

    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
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
    }
    if result.settings.lyapunov:
        from ..analysis.lyapunov import summary

        meta["lyapunov"] = summary(result.log_growth, result.settings.lyapunov_rtol,
                                   result.settings.lyapunov_atol)
    if found is not None:
        meta["attractors"] = found.records
        meta["starts"] = {"names": found.names, "reached": found.outcome.reached.tolist(),
                          "periods": found.outcome.periods.tolist(),
                          "kernel_seconds": found.kernel_seconds}
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    try:
        with open(tmp, "wb") as fh:
            np.savez(fh, poincare=result.poincare, dense=result.dense,
                     poincare_time=result.poincare_time, dense_time=result.dense_time,
                     q_static=static_equilibrium(result.system), log_growth=result.log_growth,
                     meta=np.array(json.dumps(meta)))
        os.replace(tmp, path)
    finally:
        if tmp.exists():
            tmp.unlink()
    return path


#: Keys every per-value file's metadata carries (see :func:`write_point_npz`).
META_KEYS = ("status", "stopped_at_period", "profile", "overrides", "settings", "coefficients",
             "omega_tau", "kernel_seconds")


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
