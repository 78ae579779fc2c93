"""The one place that defines the layout of cvbvs's NetCDF outputs.

A point dataset (``cvbvs point``) holds, for one parameter point:

* coordinate ``dof``: the generalised coordinates y1, y2, yb1 .. ybn;
* ``poincare_displacement`` / ``poincare_velocity`` (period, dof): one stroboscopic sample per
  forcing period;
* ``displacement`` / ``velocity`` (tau, dof): the dense steady-state record, along the
  dimensionless time ``tau`` (a study dataset has an index ``sample`` there instead, and
  each value's times in ``dense_time``);
* ``yb_midspan``, ``yb_vehicle``, ``yb_exciter`` (tau): the beam's physical displacement
  y_b(x, tau) at x = 1/2, b and x0 (for n >= 3 these differ from any modal coordinate);
* attributes: status, the profile (YAML), run settings and coefficients (JSON), the package
  versions and the git commit.

Writers use :func:`write_netcdf`, which writes to a temporary file and renames it, so an
interrupted run never leaves a truncated file under the final name, and encodes every file
the way the CF conventions 1.8 want (:func:`cf_encode`; tests/test_cf.py runs the IOOS
compliance-checker on every kind of file).
"""

from __future__ import annotations

import functools
import json
import os
import subprocess
import sys
from pathlib import Path
from typing import Any

import numpy as np

from .output import OutputError, atomic_write  # noqa: F401  (OutputError: re-exported)
from .paths import format_number, regenerate_command  # noqa: F401  (format_number: re-exported)
from .pointfile import run_length
from ..analysis.lyapunov import CONFIDENCE, summary

DISPLACEMENT_UNITS = "1"  # every length is divided by the beam length L (Eq. 5)

#: name -> (long_name, units).  Every variable a cvbvs file carries is described here.
VARIABLES: dict[str, tuple[str, str]] = {
    "poincare_displacement": ("displacement / L sampled once per forcing period", "1"),
    "poincare_velocity": ("velocity / (L Omega) sampled once per forcing period", "1"),
    "displacement": ("displacement / L, dense steady-state record", "1"),
    "velocity": ("velocity / (L Omega), dense steady-state record", "1"),
    "yb_midspan": ("beam displacement y_b(1/2, tau) / L", "1"),
    "yb_vehicle": ("beam displacement under the vehicle y_b(b, tau) / L", "1"),
    "yb_exciter": ("beam displacement under the exciter y_b(x0, tau) / L", "1"),
    "poincare_time": ("dimensionless time tau = Omega t of each Poincare sample", "1"),
    "tau": ("dimensionless time tau = Omega t", "1"),
    "sample": ("index of the dense sample", "1"),
    "period": ("index of the sampled forcing period", "1"),
    "dof": ("generalised coordinate: y1 unsprung, y2 sprung, ybr r-th beam mode", "1"),
    "q_static": ("static equilibrium displacement / L", "1"),
}


def dof_names(n_modes: int) -> list[str]:
    return ["y1", "y2"] + [f"yb{r}" for r in range(1, n_modes + 1)]


def provenance() -> dict[str, str]:
    """Package versions and the git commit, for the attributes of every output."""
    return {"versions": _versions(), "git_commit": git_commit()}


@functools.cache  # a process runs the packages it imported: their versions do not change
def _versions() -> str:
    import importlib.metadata as md

    versions = {}
    for pkg in ("cvbvs", "numpy", "scipy", "numba", "xarray", "netCDF4"):
        try:
            versions[pkg] = md.version(pkg)
        except md.PackageNotFoundError:
            versions[pkg] = "absent"
    versions["python"] = sys.version.split()[0]
    return json.dumps(versions)


def git_commit() -> str:
    here = Path(__file__).resolve().parents[1]  # the package, not only this folder
    try:
        out = subprocess.run(["git", "rev-parse", "HEAD"], cwd=here, capture_output=True,
                             text=True, timeout=5)
        dirty = subprocess.run(["git", "status", "--porcelain", "--", "."], cwd=here,
                               capture_output=True, text=True, timeout=5).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return "unknown"
    if out.returncode != 0:
        return "unknown"
    return out.stdout.strip() + ("-dirty" if dirty else "")


def _attrs(name: str) -> dict[str, str]:
    long_name, units = VARIABLES[name]
    return {"long_name": long_name, "units": units}


def point_dataset(result) -> "xarray.Dataset":
    """The :class:`~cvbvs.solve.simulate.Result` of one point as an xarray Dataset."""
    import xarray as xr

    from ..model.system import static_equilibrium

    m = result.m
    n = result.system.n_modes
    dofs = dof_names(n)
    c = result.coeffs
    q_dense = result.dense[:, :m]
    ds = xr.Dataset(
        {
            "poincare_displacement": (("period", "dof"), result.poincare[:, :m]),
            "poincare_velocity": (("period", "dof"), result.poincare[:, m:]),
            "displacement": (("tau", "dof"), q_dense),
            "velocity": (("tau", "dof"), result.dense[:, m:]),
            "yb_midspan": ("tau", result.system.beam_displacement(q_dense[:, 2:], 0.5)),
            "yb_vehicle": ("tau", result.system.beam_displacement(q_dense[:, 2:], c.b)),
            "yb_exciter": ("tau", result.system.beam_displacement(q_dense[:, 2:], c.x0)),
            "q_static": ("dof", static_equilibrium(result.system)),
        },
        coords={
            "dof": ("dof", dofs),
            "period": ("period", np.arange(result.poincare.shape[0])),
            "poincare_time": ("period", result.poincare_time),
            "tau": ("tau", result.dense_time),
        },
    )
    for name in ds.variables:
        ds[name].attrs.update(_attrs(name))
    if result.settings.lyapunov:
        growth, lyap = lyapunov_variables("value", [result.log_growth],
                                          result.settings.to_dict(),
                                          exact=[result.floquet_lyapunov])
        ds["lyapunov_log_growth"] = ("lyapunov_period", growth[0])
        for name, (_, values) in lyap.items():
            ds[name] = ((), values[0])
        _lyapunov_attributes(ds)
    if result.floquet_multipliers.size:
        rows = multiplier_rows([result.floquet_multipliers], result.floquet_multipliers.size)
        for name, (_, values) in floquet_variables(("multiplier",), rows).items():
            ds[name] = ("multiplier", values[0])
        ds = ds.assign_coords(multiplier=("multiplier", np.arange(rows.shape[1])))
        floquet_attributes(ds)
    ds.attrs.update(point_attributes(result))
    return ds


def _lyapunov_attributes(ds) -> None:
    """long_name, units, flags and the interval's level on the Lyapunov variables of ``ds``."""
    for name in ds.variables:
        if name.startswith("lyapunov_") and name in STUDY_VARIABLES:
            long_name, units = STUDY_VARIABLES[name]
            ds[name].attrs.update(long_name=long_name, units=units)
    ds["lyapunov_tolerance_met"].attrs.update(flag_values=np.array([-1, 0, 1], dtype=np.int8),
                                              flag_meanings="no_estimate not_met met")
    ds["lyapunov_per_period"].attrs["ancillary_variables"] = (
        "lyapunov_stderr lyapunov_ci_low lyapunov_ci_high lyapunov_periods "
        "lyapunov_tolerance_met")
    for bound in ("lyapunov_ci_low", "lyapunov_ci_high"):
        ds[bound].attrs["confidence_level"] = CONFIDENCE


def point_attributes(result) -> dict[str, Any]:
    """Provenance of one point: every choice that produced it."""
    return {
        "title": "cvbvs: one parameter point of the coupled vehicle-bridge vibration system",
        "Conventions": "CF-1.8",
        "status": result.status,
        "stopped_at_period": -1.0 if result.stopped_at_period is None
        else float(result.stopped_at_period),
        "profile_name": result.profile.name if result.profile else "",
        "profile": result.profile.to_yaml() if result.profile else "",
        "overrides": json.dumps(result.overrides),
        "settings": json.dumps(result.settings.to_dict()),
        "coefficients": json.dumps(result.coeffs.to_dict()),
        "omega_tau": float(result.system.omega_tau),
        "kernel_seconds": float(result.wall_time),
        **run_length(result),
        **provenance(),
    }


def stop_reason_attributes(ds) -> None:
    """The flag attributes of ``stop_reason`` (codes: the index in STOP_REASONS)."""
    from ..solve.simulate import STOP_REASONS

    ds["stop_reason"].attrs.update(flag_values=np.arange(len(STOP_REASONS), dtype=np.int8),
                                   flag_meanings=" ".join(STOP_REASONS))


def cf_encode(ds, step: str = "written") -> "xarray.Dataset":
    """``ds`` encoded as CF 1.8 wants, values unchanged (a shallow copy):

    * no ``_FillValue`` on a coordinate variable (CF 2.5.1: a coordinate has no missing
      values);
    * 64-bit integers stored as 32-bit (CF 2.2 before 1.9 has no int64; every integer here
      -- an index, n_modes, a count -- is far below 2^31, checked);
    * strings (the ``dof`` names) as fixed-width character arrays with a length dimension
      (CF 2.2: variable-length strings crash compliance-checker and cfchecker), read back as
      strings through their ``_Encoding``;
    * a ``history`` line saying what wrote it (CF 2.6.2), appended to any earlier one;
    * numeric arrays deflated (zlib level 1 with the shuffle filter, lossless): a settled
      run's record repeats one cycle, which compresses ~6-fold.
    """
    import numpy as np

    ds = ds.copy()
    for name, var in ds.variables.items():
        var.encoding = dict(var.encoding)
        if name in ds.dims:
            var.encoding["_FillValue"] = None
        if var.dtype == np.int64:
            if var.size and np.abs(var.values).max() >= 2**31:
                raise ValueError(f"{name}: integers beyond int32 cannot be stored CF 1.8")
            var.encoding["dtype"] = "int32"
        if var.dtype.kind in "fiu" and var.ndim and not var.encoding.get("zlib"):
            var.encoding.update(zlib=True, complevel=1, shuffle=True)
        if var.dtype.kind in "OU":
            var.encoding.update(dtype="S1", _Encoding="utf-8")
            var.encoding.pop("_FillValue", None)
    ds.attrs["history"] = history(ds.attrs, step)
    return ds


def history(attrs: dict, step: str, where: dict | None = None) -> str:
    """The ``history`` attribute of a file whose attributes are ``attrs``, after a line
    saying that ``step`` wrote it: the package version and the git commit of ``where``
    (:func:`provenance`'s attributes; default: this process's now)."""
    where = where or provenance()
    version = json.loads(where["versions"]).get("cvbvs", "absent")
    line = f"{step} by cvbvs {version} (git commit {where['git_commit']})"
    previous = attrs.get("history", "")
    return f"{previous}\n{line}" if previous else line


def write_netcdf(ds, path: str | os.PathLike, step: str = "written") -> Path:
    """Write ``ds`` to ``path`` atomically (temporary file in the same folder, then rename),
    CF-encoded (:func:`cf_encode`; ``step`` says what this writing is, for ``history``)."""
    encoded = cf_encode(ds, step)
    return atomic_write(path, lambda tmp: encoded.to_netcdf(tmp, engine="netcdf4"))


class DatasetFileError(ValueError):
    """A NetCDF output is truncated or not a NetCDF file at all."""


def open_dataset(path: str | os.PathLike) -> "xarray.Dataset":
    """Read a whole cvbvs NetCDF file into memory; a truncated or corrupt file raises
    :class:`DatasetFileError` naming it and the command that regenerates it."""
    import xarray as xr

    try:
        with xr.open_dataset(path) as ds:
            return ds.load()
    except (OSError, ValueError, RuntimeError, KeyError) as err:
        raise DatasetFileError(
            f"{path}: not a complete NetCDF file ({type(err).__name__}: {err}); regenerate "
            f"it with: {regenerate_command([path])}") from None


# --- gathering one study's per-value files (cvbvs.pipeline.pointfile) into one dataset per omega ---

#: Per-value variables of a study dataset: name -> (long_name, units).
STUDY_VARIABLES: dict[str, tuple[str, str]] = {
    "status": ("integration outcome", "1"),
    "stopped_at_period": ("forcing periods integrated before an unbounded stop (NaN: ran to "
                          "the end)", "1"),
    "continued_from": ("value of the swept parameter whose final state this value started "
                       "from (continuation; NaN: a fresh start)", "1"),
    "omega_tau": ("forcing frequency in tau units", "1"),
    "periods_integrated": ("forcing periods the state was integrated over (the Lyapunov "
                           "tangent's extension included)", "1"),
    "stop_reason": ("why the run stopped (settings.stop and settings.shooting)", "1"),
    "settled_cycle_period": ("period, in forcing periods, of the settled cycle whose "
                             "repetition fills the record (0: the record was integrated)",
                             "1"),
    "displacement_min": ("minimum of displacement / L over the dense record", "1"),
    "displacement_max": ("maximum of displacement / L over the dense record", "1"),
    "lyapunov_log_growth": ("log of the tangent vector's growth over each period from the "
                            "first sampled one on (a settled run that stopped before: from "
                            "settings.settle_min_periods on; renormalised every period; NaN "
                            "after the periods used)", "1"),
    "lyapunov_period": ("index of the tangent's period from the first sampled one", "1"),
    "lyapunov_per_period": ("largest Lyapunov exponent per forcing period (mean of "
                            "lyapunov_log_growth over the periods used)", "1"),
    "lyapunov_per_tau": ("largest Lyapunov exponent per unit tau", "1"),
    "lyapunov_stderr": ("batch-means standard error of lyapunov_per_period (floor(sqrt(N)) "
                        "periods per batch)", "1"),
    "lyapunov_ci_low": ("lower bound of the confidence interval of lyapunov_per_period "
                        "(Student t on the batch means)", "1"),
    "lyapunov_ci_high": ("upper bound of the confidence interval of lyapunov_per_period "
                         "(Student t on the batch means)", "1"),
    "lyapunov_periods": ("forcing periods the Lyapunov estimate averages (0: exact, log "
                         "|mu_1| / k from the Floquet multipliers of an orbit accepted by "
                         "shooting, its interval degenerate)", "1"),
    "lyapunov_tolerance_met": ("half-width of the Lyapunov interval within the settings' "
                               "lyapunov_rtol |lambda| or lyapunov_atol", "1"),
}

#: Units and long names of the swept parameters (the study coordinate).
PARAMETERS: dict[str, tuple[str, str]] = {
    "kbN": ("nonlinear foundation stiffness kbN = kb2 L^2/(rho A Omega^2)", "1"),
    "kbL": ("linear foundation stiffness kb1 L^4/(EI)", "1"),
    "mu": ("mass ratio mu = m2/(rho A L)", "1"),
    "fp": ("excitation amplitude fp = Fp/(rho A L^2 Omega^2)", "1"),
    "f0": ("mean excitation f0 = F0/(rho A L^2 Omega^2)", "1"),
    "dx": ("position relation dx = b - x0", "1"),
    "b": ("vehicle position b = B/L", "1"),
    "x0": ("exciter position x0 = X0/L", "1"),
    "n_modes": ("number of Galerkin modes n", "1"),
    "omega": ("excitation frequency omega (unit: the profile's option omega_unit)", "1"),
}


def lyapunov_variables(parameter: str, log_growths: list, settings: dict[str, Any],
                       exact: list | None = None) -> tuple[np.ndarray, dict]:
    """The log growths of every value, NaN-padded to the longest, and the per-value estimate,
    interval, periods used and tolerance flag (:func:`cvbvs.analysis.lyapunov.summary`;
    ``exact``: per value, lambda from the Floquet multipliers of an accepted orbit, or NaN)."""
    from ..solve.simulate import RunSettings

    run = RunSettings(**settings)
    longest = max([g.size for g in log_growths] + [1])  # no zero-length dimension
    growth = np.full((len(log_growths), longest), np.nan)
    rows = []
    for i, g in enumerate(log_growths):
        growth[i, :g.size] = g
        rows.append(summary(g, run.lyapunov_rtol, run.lyapunov_atol,
                            exact=None if exact is None else exact[i]))
    met = [-1 if r["tolerance_met"] is None else int(r["tolerance_met"]) for r in rows]
    column = {k: (parameter, np.array([r[k] for r in rows], dtype=float))
              for k in ("estimate", "stderr", "ci_low", "ci_high")}
    return growth, {
        "lyapunov_per_period": column["estimate"],
        "lyapunov_stderr": column["stderr"],
        "lyapunov_ci_low": column["ci_low"],
        "lyapunov_ci_high": column["ci_high"],
        "lyapunov_periods": (parameter, np.array([r["periods"] for r in rows], dtype=np.int32)),
        "lyapunov_tolerance_met": (parameter, np.array(met, dtype=np.int8)),
    }


#: the Floquet multipliers of an orbit accepted by shooting (settings.shooting), along
#: `multiplier` (NaN: no accepted orbit, or fewer multipliers than the dimension's size)
FLOQUET_VARIABLES: dict[str, tuple[str, str]] = {
    "floquet_multiplier_modulus": ("modulus of the Floquet multipliers of the accepted period-k "
                                   "orbit (eigenvalues of the monodromy matrix of the discrete "
                                   "period-k map), largest first", "1"),
    "floquet_multiplier_argument": ("argument of the Floquet multipliers of the accepted "
                                    "period-k orbit, in (-pi, pi]", "radian"),
    "multiplier": ("index of the Floquet multiplier, by modulus, descending", "1"),
}


def multiplier_rows(multipliers: list, size: int) -> np.ndarray:
    """Each value's complex multipliers NaN-padded to ``size`` (a row of NaN: none)."""
    out = np.full((len(multipliers), size), np.nan + 0j)
    for i, mu in enumerate(multipliers):
        mu = np.asarray(mu, dtype=complex).reshape(-1)
        out[i, :mu.size] = mu
    return out


def floquet_variables(dims: tuple, rows: np.ndarray) -> dict:
    """The modulus and argument variables of :data:`FLOQUET_VARIABLES` (dims end in
    ``multiplier``)."""
    with np.errstate(invalid="ignore"):
        return {"floquet_multiplier_modulus": (dims, np.abs(rows)),
                "floquet_multiplier_argument": (dims, np.where(np.isnan(rows), np.nan,
                                                               np.angle(rows)))}


def floquet_attributes(ds) -> None:
    """long_name, units and the pairing of the two variables."""
    for name, (long_name, units) in FLOQUET_VARIABLES.items():
        if name in ds.variables:
            ds[name].attrs.update(long_name=long_name, units=units)
    if "floquet_multiplier_modulus" in ds.variables:
        ds["floquet_multiplier_modulus"].attrs["ancillary_variables"] = " ".join(
            n for n in ("floquet_multiplier_argument", "settled_cycle_period") if n in ds)


#: the variables of several starts per value (cvbvs.pipeline.multistart), along `attractor`
ATTRACTOR_VARIABLES: dict[str, tuple[str, str]] = {
    "n_attractors": ("number of distinct attractors the starts of this value reached", "1"),
    "attractor_motion": ("motion of each distinct attractor (codes as motion)", "1"),
    "attractor_share": ("fraction of the starts of this value that reached the attractor", "1"),
    "attractor_lyapunov_per_period": ("largest Lyapunov exponent per forcing period on the "
                                      "attractor", "1"),
    "attractor_lyapunov_ci_low": ("lower bound of the confidence interval of "
                                  "attractor_lyapunov_per_period", "1"),
    "attractor_lyapunov_ci_high": ("upper bound of the confidence interval of "
                                   "attractor_lyapunov_per_period", "1"),
    "attractor_robust": ("every start that reached the attractor reaches it at twice the "
                         "steps per period too", "1"),
    "attractor_poincare_displacement": ("Poincare samples of displacement / L on the "
                                        "attractor", "1"),
}


def attractor_variables(parameter: str, metas: list, m_max: int) -> dict[str, tuple]:
    """The several-starts variables of a study (metadata "attractors" of its point files,
    see :func:`cvbvs.pipeline.pointfile.write_point_npz`), NaN/fill-padded to the most
    attractors of any value; {} when no point file has them."""
    from ..analysis.classify import motion_code

    rows = [meta.get("attractors") or [] for meta in metas]
    if not any(rows):
        return {}
    n_att = max(len(r) for r in rows)
    n_samp = max(len(a["poincare"]) for r in rows for a in r)
    shape = (len(rows), n_att)
    motion = np.full(shape, -1, dtype=np.int16)
    robust = np.full(shape, -1, dtype=np.int8)
    floats = {k: np.full(shape, np.nan) for k in ("share", "lyapunov_per_period",
                                                    "lyapunov_ci_low", "lyapunov_ci_high")}
    samples = np.full(shape + (n_samp, m_max), np.nan)
    for i, row in enumerate(rows):
        for j, a in enumerate(row):
            motion[i, j] = motion_code(a["label"])
            robust[i, j] = -1 if a.get("robust") is None else int(a["robust"])
            for k in floats:
                floats[k][i, j] = a[k]
            p = np.asarray(a["poincare"], float)
            m = p.shape[1] // 2
            samples[i, j, :p.shape[0], :m] = p[:, :m]
    return {
        "n_attractors": (parameter, np.array([len(r) for r in rows], dtype=np.int16)),
        "attractor_motion": ((parameter, "attractor"), motion),
        "attractor_robust": ((parameter, "attractor"), robust),
        **{f"attractor_{k}": ((parameter, "attractor"), v) for k, v in floats.items()},
        "attractor_poincare_displacement": ((parameter, "attractor", "attractor_period", "dof"),
                                            samples),
    }


def attractor_attributes(ds) -> None:
    """CF attributes of the variables of :func:`attractor_variables` (if present)."""
    from ..analysis.classify import motion_flags

    if "attractor_motion" not in ds:
        return
    for name, (long_name, units) in ATTRACTOR_VARIABLES.items():
        ds[name].attrs.update(long_name=long_name, units=units)
    values, meanings = motion_flags()
    ds["attractor_motion"].attrs.update(flag_values=np.array(values, dtype=np.int16),
                                        flag_meanings=meanings)
    ds["attractor_motion"].encoding["_FillValue"] = np.int16(-1)
    ds["attractor_robust"].attrs.update(flag_values=np.array([0, 1], dtype=np.int8),
                                        flag_meanings="not_robust robust")
    ds["attractor_robust"].encoding["_FillValue"] = np.int8(-1)
    ds["attractor_poincare_displacement"].encoding.update(zlib=True, complevel=4)
    for bound in ("attractor_lyapunov_ci_low", "attractor_lyapunov_ci_high"):
        ds[bound].attrs["confidence_level"] = CONFIDENCE
    ds["attractor"] = ("attractor", np.arange(ds.sizes["attractor"]))
    ds["attractor"].attrs.update(long_name="index of a distinct attractor of the value, in "
                                           "order of discovery (0: the one from rest)",
                                 units="1")
    ds["attractor_period"] = ("attractor_period", np.arange(ds.sizes["attractor_period"]))
    ds["attractor_period"].attrs.update(long_name="index of the attractor's Poincare sample",
                                        units="1")
