"""Gathering one study's per-value files (:mod:`cvbvs.pipeline.pointfile`) into one dataset
per omega, in the layout of :mod:`cvbvs.pipeline.dataset`."""

from __future__ import annotations

import json
from typing import Any

import numpy as np

from .dataset import (PARAMETERS, STUDY_VARIABLES, VARIABLES, _attrs, _lyapunov_attributes,
                      attractor_attributes, attractor_variables, dof_names, floquet_attributes,
                      floquet_variables, lyapunov_variables, multiplier_rows, provenance,
                      stop_reason_attributes)


def read_study_points(paths: list, study: dict[str, Any]) -> list:
    """Every per-value file of a study, checked; one :class:`~cvbvs.pipeline.pointfile.PointFileError`
    names every file that is truncated, corrupt or does not fit the study's settings, with
    the command that regenerates them."""
    from .pointfile import (PointFileError, check_point_identity, check_point_shapes,
                            read_point_npz)

    records, problems = [], {}
    for path in paths:
        try:
            arrays, meta = read_point_npz(path)
        except PointFileError as err:
            problems.update(err.problems)
            continue
        why = check_point_shapes(arrays, meta, study["settings"]) if "settings" in study \
            else None
        if why is None and {"parameter", "omegas"} <= set(study):
            why = check_point_identity(path, meta, study)
        if why:
            problems[str(path)] = why
            continue
        records.append((arrays, meta))
    if problems:
        raise PointFileError(problems)
    if not records:
        raise ValueError("study_dataset: no per-value files")
    return records


def study_dataset(paths: list, parameter: str, study: dict[str, Any]) -> "xarray.Dataset":
    """Gather one study's per-value files (one omega) into a Dataset along ``parameter``
    (:func:`gather_records` of the files' :func:`read_study_points`)."""
    return gather_records(read_study_points(paths, study), parameter, study)


def gather_records(records: list, parameter: str, study: dict[str, Any]) -> "xarray.Dataset":
    """One study's values (one omega) as a Dataset along ``parameter``; ``records``: the
    (arrays, metadata) of each value, as :func:`~cvbvs.pipeline.pointfile.read_point_npz`
    reads them from its file (or :func:`~cvbvs.pipeline.pointfile.stored_point` gives them
    without one).

    Values are sorted so the coordinate is monotonic.  Values with fewer modes (a convergence
    study) are padded with NaN up to the largest n.
    """
    import xarray as xr

    values = [meta["overrides"][parameter] for _, meta in records]
    order = np.argsort(values, kind="stable")
    records = [records[i] for i in order]
    values = [values[i] for i in order]
    n_max = max(meta["coefficients"]["n_modes"] for _, meta in records)

    q_dense = _stack(records, "dense", "q", n_max + 2)
    multipliers = multiplier_rows([a["floquet_multipliers"] for a, _ in records],
                                  2 * (n_max + 2))
    growth, lyapunov = lyapunov_variables(parameter, [a["log_growth"] for a, _ in records],
                                          records[0][1]["settings"],
                                          exact=[_floquet_lyapunov(a, m) for a, m in records])
    with np.errstate(all="ignore"):
        ds = xr.Dataset({**_data_variables(records, parameter, n_max, q_dense, growth,
                                           lyapunov),
                         **floquet_variables((parameter, "multiplier"), multipliers)},
                        coords={**_coordinates(records, parameter, np.array(values), n_max,
                                               q_dense, growth),
                                "multiplier": ("multiplier", np.arange(multipliers.shape[1]))})
    _describe(ds, parameter)
    ds.attrs.update(_global_attributes(records, parameter, study))
    return ds


def _floquet_lyapunov(arrays, meta) -> float:
    """lambda = log |mu_1| / k of a value's accepted orbit (NaN: none)."""
    mu, k = arrays["floquet_multipliers"], meta["cycle_period"]
    return float(np.log(np.abs(mu[0])) / k) if mu.size and k else float("nan")


def _stack(records, name: str, split: str, m_max: int) -> np.ndarray:
    """The records' ``name`` arrays, q ("q") or q' ("v") half, NaN-padded to m_max columns."""
    out = []
    for arrays, meta in records:
        z = arrays[name]
        m = meta["coefficients"]["n_modes"] + 2
        part = z[:, :m] if split == "q" else z[:, m:]
        padded = np.full((z.shape[0], m_max), np.nan)
        padded[:, :m] = part
        out.append(padded)
    return np.stack(out)


def _per_value(records, key: str) -> np.ndarray:
    return np.array([meta[key] for _, meta in records], dtype=float)


def _data_variables(records, parameter: str, n_max: int, q_dense, growth, lyapunov) -> dict:
    """The study dataset's data variables (dims, values), in the file's order."""
    from ..solve.simulate import STOP_REASONS

    m_max = n_max + 2
    ok = np.array([meta["status"] == "ok" for _, meta in records])
    coeffs = [meta["coefficients"] for _, meta in records]
    phi = {loc: np.stack([_modes_at(c, loc, n_max) for c in coeffs]) for loc in
           ("midspan", "vehicle", "exciter")}
    n_modes = [c["n_modes"] for c in coeffs]
    return {
        "poincare_displacement": ((parameter, "period", "dof"),
                                  _stack(records, "poincare", "q", m_max)),
        "poincare_velocity": ((parameter, "period", "dof"),
                              _stack(records, "poincare", "v", m_max)),
        "displacement": ((parameter, "sample", "dof"), q_dense),
        "velocity": ((parameter, "sample", "dof"), _stack(records, "dense", "v", m_max)),
        "yb_midspan": ((parameter, "sample"), _modal_sum(q_dense, phi["midspan"], n_modes)),
        "yb_vehicle": ((parameter, "sample"), _modal_sum(q_dense, phi["vehicle"], n_modes)),
        "yb_exciter": ((parameter, "sample"), _modal_sum(q_dense, phi["exciter"], n_modes)),
        "q_static": ((parameter, "dof"), np.stack([
            np.pad(a["q_static"], (0, m_max - a["q_static"].size),
                   constant_values=np.nan) for a, _ in records])),
        "status": (parameter, np.where(ok, 0, 1).astype(np.int8)),
        "stopped_at_period": (parameter, np.array(
            [np.nan if m["stopped_at_period"] is None else m["stopped_at_period"]
             for _, m in records])),
        "continued_from": (parameter, np.array(
            [np.nan if m.get("continued_from") is None else m["continued_from"][parameter]
             for _, m in records], dtype=float)),
        "omega_tau": (parameter, _per_value(records, "omega_tau")),
        "periods_integrated": (parameter, np.array(
            [m["periods_integrated"] for _, m in records], dtype=np.int32)),
        "stop_reason": (parameter, np.array(
            [STOP_REASONS.index(m["stop_reason"]) for _, m in records], dtype=np.int8)),
        "settled_cycle_period": (parameter, np.array(
            [m["cycle_period"] for _, m in records], dtype=np.int8)),
        "displacement_min": ((parameter, "dof"), np.nanmin(q_dense, axis=1)),
        "displacement_max": ((parameter, "dof"), np.nanmax(q_dense, axis=1)),
        "lyapunov_log_growth": ((parameter, "lyapunov_period"), growth),
        **lyapunov,
        # several starts per value (studies with `starts`): along `attractor`
        **attractor_variables(parameter, [m for _, m in records], m_max),
        "lyapunov_per_tau": (parameter, lyapunov["lyapunov_per_period"][1]
                             * _per_value(records, "omega_tau") / (2 * np.pi)),
    }


def _coordinates(records, parameter: str, x, n_max: int, q_dense, growth) -> dict:
    return {
        parameter: (parameter, x),
        "dof": ("dof", dof_names(n_max)),
        "period": ("period", np.arange(records[0][0]["poincare"].shape[0])),
        "lyapunov_period": ("lyapunov_period", np.arange(growth.shape[1])),
        "sample": ("sample", np.arange(q_dense.shape[1])),
        "poincare_time": ((parameter, "period"),
                          np.stack([a["poincare_time"] for a, _ in records])),
        "dense_time": ((parameter, "sample"),
                       np.stack([a["dense_time"] for a, _ in records])),
    }


def _describe(ds, parameter: str) -> None:
    """long_name, units and flags of every variable; compression of the padded log growth."""
    for name in ds.variables:
        if name in VARIABLES:
            ds[name].attrs.update(_attrs(name))
        elif name in STUDY_VARIABLES:
            long_name, units = STUDY_VARIABLES[name]
            ds[name].attrs.update(long_name=long_name, units=units)
    long_name, units = PARAMETERS[parameter]
    ds[parameter].attrs.update(long_name=long_name, units=units)
    ds["dense_time"].attrs.update(_attrs("tau"))
    ds["status"].attrs.update(flag_values=np.array([0, 1], dtype=np.int8),
                              flag_meanings="ok unbounded")
    _lyapunov_attributes(ds)
    stop_reason_attributes(ds)
    attractor_attributes(ds)
    floquet_attributes(ds)
    # padded to the longest run (up to lyapunov_max_periods): mostly NaN, which compresses
    ds["lyapunov_log_growth"].encoding.update(zlib=True, complevel=4)


def _global_attributes(records, parameter: str, study: dict[str, Any]) -> dict:
    first = records[0][1]
    return {
        "title": f"cvbvs study {study.get('name', '')}: {parameter} sweep",
        "Conventions": "CF-1.8",
        "study": json.dumps(study),
        "parameter": parameter,
        "omega": float(first["overrides"]["omega"]),
        "profile": first["profile"],
        "settings": json.dumps(first["settings"]),
        "coefficients_first_value": json.dumps(first["coefficients"]),
        # wall time, per value in the order of the coordinate: an attribute, not a data
        # variable, because it differs between identical runs (the data must not)
        "kernel_seconds": _per_value(records, "kernel_seconds"),
        **provenance(),
    }


def _modes_at(coeffs: dict[str, Any], where: str, n_max: int) -> np.ndarray:
    x = {"midspan": 0.5, "vehicle": coeffs["b"], "exciter": coeffs["x0"]}[where]
    n = coeffs["n_modes"]
    phi = np.zeros(n_max)
    phi[:n] = np.sin(np.pi * x * np.arange(1, n + 1))
    return phi


def _modal_sum(q_dense: np.ndarray, phi: np.ndarray, n_modes: list[int]) -> np.ndarray:
    """sum_r phi_r(x) y_br over each value's own modes (the NaN padding is left out)."""
    out = np.empty(q_dense.shape[:2])
    for i, n in enumerate(n_modes):
        out[i] = q_dense[i, :, 2:2 + n] @ phi[i, :n]
    return out
