"""The light per-value file of a sweep job (.npz): written with numpy only, so that a job
imports neither xarray nor netCDF4; :func:`cvbvs.dataset.study_dataset` gathers them.
"""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any

import numpy as np

POINT_ARRAYS = ("poincare", "dense", "poincare_time", "dense_time", "q_static", "log_growth")


def write_point_npz(result, path: str | os.PathLike, spec: str = "") -> Path:
    """Write one sweep value atomically.  ``spec`` is the job's JSON description."""
    from .model import static_equilibrium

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
        "spec": spec,
        "continued_from": result.continued_from,
    }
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


def read_point_npz(path: str | os.PathLike) -> tuple[dict[str, np.ndarray], dict[str, Any]]:
    with np.load(path) as data:
        arrays = {k: data[k] for k in POINT_ARRAYS}
        meta = json.loads(str(data["meta"]))
    return arrays, meta
