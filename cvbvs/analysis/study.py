"""Analyse a whole study dataset (layout of :func:`cvbvs.pipeline.gather.study_dataset`): one motion
label, its evidence and the main frequency components per swept value.

The result is an xarray Dataset along the study's parameter, with ``long_name`` and ``units``
on every variable, that merges into the study dataset (``study.merge(analysis)``).  The motion
is stored three ways: ``motion`` (int16 code, k for period-k, 100 quasi-periodic, 101
chaotic, 102 transient, 103 unbounded, 0 undecided; CF ``flag_values`` / ``flag_meanings``
period_1 .. period_12 quasi_periodic ..., the form :mod:`cvbvs.plots` colours by),
``motion_label`` (the string "period-3", ...) and ``motion_kind`` (periodic / quasi-periodic /
... without k).

Per value i:

* classification (:func:`cvbvs.analysis.classify.classify`) of the Poincare samples of
  displacement and velocity of ``dofs`` (default: every coordinate), scaled by the range of
  the dense record of the same columns, with the integration status and, when available, the
  largest Lyapunov exponent per forcing period (argument ``lyapunov``, else a variable
  ``lyapunov_per_period`` of the study dataset, with its interval ``lyapunov_ci_low`` /
  ``lyapunov_ci_high`` when the dataset has them, else none);
* frequency components (:func:`cvbvs.analysis.spectrum.frequency_components`) of the dense
  displacement record of ``component_dof`` (default yb1, the coordinate of the paper's 3-D
  spectra), at ``dense_per_period`` samples per period (the dataset's ``settings``);
* when the study dataset holds ``lyapunov_log_growth`` (param, lyapunov_period) -- the CVBVS
  kernel's log growth of the tangent vector over each period used (``lyapunov_periods``) --
  the convergence diagnostic of :func:`cvbvs.analysis.lyapunov.from_log_growth` (drift over
  the last half).  The standard error and interval are the study dataset's own
  (:func:`cvbvs.dataset.lyapunov_variables`).
"""

from __future__ import annotations

import json

import numpy as np

from ..paper.vocabulary import MOTION_KINDS, flag_word
from .classify import DEFAULTS as CLASSIFY_DEFAULTS
from .classify import classify, motion_flags
from .lyapunov import from_log_growth
from .spectrum import DEFAULTS as SPECTRUM_DEFAULTS
from .spectrum import frequency_components

LYAPUNOV_VARIABLE = "lyapunov_per_period"

#: name -> (long_name, units) of every variable :func:`analyse_study` writes
ANALYSIS_VARIABLES: dict[str, tuple[str, str]] = {
    "motion": ("motion type (code k: period-k)", "1"),
    "motion_label": ("motion type: period-k, quasi-periodic, chaotic, unbounded, transient "
                     "or undecided", "1"),
    "motion_kind": ("motion kind flag", "1"),
    "motion_period": ("period k of a periodic motion in forcing periods (transient: the "
                      "candidate k; 0: none)", "1"),
    "period_residual": ("max over samples of |x(i+k) - x(i)| / attractor size at that k "
                        "(non-periodic: smallest over k)", "1"),
    "second_half_residual": ("period residual over the second half of the Poincare window "
                             "at the transient-check k", "1"),
    "poincare_broadband": ("continuous fraction of the spectrum of the Poincare sequence",
                           "1"),
    "classification_reason": ("evidence behind the motion label", "1"),
    "main_components": ("main frequency components of the dense record (multiples of the "
                        "excitation frequency f)", "1"),
    "spectrum_continuous_fraction": ("fraction of the spectral energy in the continuous floor "
                                     "of the dense record", "1"),
    "spectrum_broadband": ("dense spectrum flagged continuous (1) or discrete (0)", "1"),
    "spectral_flatness": ("geometric / arithmetic mean of the dense power spectrum", "1"),
    "n_peaks": ("number of spectral lines found", "1"),
    "n_irrational_peaks": ("number of spectral lines that are no rational multiple of f", "1"),
    "dominant_ratio": ("frequency / f of the largest spectral line", "1"),
    LYAPUNOV_VARIABLE: ("largest Lyapunov exponent per forcing period used by the "
                        "classification", "1"),
    "lyapunov_drift": ("max - min of the running Lyapunov estimate over the last half of the "
                       "sampled periods, per forcing period", "1"),
    "lyapunov_converged": ("Lyapunov drift below 0.01 + 0.05 |lambda| per period (1) or not "
                           "(0); -1: no estimate", "1"),
}
GROWTH_VARIABLE = "lyapunov_log_growth"


def analyse_study(ds, *, component_dof: str = "yb1", dofs=None, lyapunov=None,
                  spectrum_options: dict | None = None,
                  classify_options: dict | None = None):
    """Per-value analysis of a study dataset; returns an xarray Dataset along its parameter."""
    parameter = ds.attrs.get("parameter") or next(d for d in ds["status"].dims)
    settings = json.loads(ds.attrs["settings"]) if "settings" in ds.attrs else {}
    s = int(settings.get("dense_per_period", 0))
    spectrum_opts = dict(spectrum_options or {})
    cls_opts = dict(classify_options or {})
    all_dofs = [str(d) for d in ds["dof"].values]
    dofs = list(dofs) if dofs is not None else all_dofs
    values = ds[parameter].values
    n = values.size
    from_dataset = lyapunov is None and LYAPUNOV_VARIABLE in ds
    if lyapunov is None and from_dataset:
        lyapunov = ds[LYAPUNOV_VARIABLE].values
    lyap = np.full(n, np.nan) if lyapunov is None else np.asarray(lyapunov, float).reshape(n)

    poincare_displacement = ds["poincare_displacement"].sel(dof=dofs).values
    poincare_velocity = ds["poincare_velocity"].sel(dof=dofs).values
    dense_displacement = ds["displacement"].sel(dof=dofs).values
    dense_velocity = ds["velocity"].sel(dof=dofs).values
    comp = ds["displacement"].sel(dof=component_dof).values
    status = ds["status"].values

    growth = ds[GROWTH_VARIABLE].values if GROWTH_VARIABLE in ds else None
    used = (ds["lyapunov_periods"].values if "lyapunov_periods" in ds
            else np.full(n, 0 if growth is None else growth.shape[1]))
    interval = (np.c_[ds["lyapunov_ci_low"].values, ds["lyapunov_ci_high"].values]
                if from_dataset and "lyapunov_ci_low" in ds else np.full((n, 2), np.nan))

    out = {k: [] for k in ANALYSIS_VARIABLES}
    for i in range(n):
        row = _lyapunov_convergence(growth[i, :used[i]] if growth is not None else np.zeros(0))
        rec = comp[i]
        spectrum = None
        if status[i] == 0 and s > 0 and np.all(np.isfinite(rec)):
            spectrum = frequency_components(rec, s, **spectrum_opts)
        c = classify(np.concatenate([poincare_displacement[i], poincare_velocity[i]], axis=1),
                     dense=np.concatenate([dense_displacement[i], dense_velocity[i]], axis=1),
                     status=int(status[i]), lyapunov=None if np.isnan(lyap[i]) else lyap[i],
                     lyapunov_interval=tuple(interval[i]), spectrum=spectrum,
                     **cls_opts)
        row.update(_classification_row(c))
        row.update(_spectrum_row(spectrum, c))
        row[LYAPUNOV_VARIABLE] = lyap[i]
        for k, v in row.items():
            out[k].append(v)

    res = _encode(out, ds, parameter, values,
                  keep_lyapunov=not (lyapunov is None or from_dataset),
                  keep_growth=growth is not None)
    _add_flags(res, cls_opts)
    res["main_components"].attrs["dof"] = component_dof
    res.attrs.update({
        "parameter": parameter,
        "omega": float(ds.attrs.get("omega", np.nan)),
        "analysis_component_dof": component_dof,
        "analysis_classification_dofs": json.dumps(dofs),
        "analysis_classify_settings": json.dumps({**CLASSIFY_DEFAULTS, **cls_opts}),
        "analysis_spectrum_settings": json.dumps({**SPECTRUM_DEFAULTS, **spectrum_opts}),
        "analysis_lyapunov_source": ("none" if not np.any(np.isfinite(lyap)) else
                                     LYAPUNOV_VARIABLE if from_dataset else "argument"),
    })
    return res


def _lyapunov_convergence(g: np.ndarray) -> dict:
    """The drift diagnostic of one value's log growths (none for fewer than two)."""
    if g.size >= 2 and np.all(np.isfinite(g)):
        lr = from_log_growth(g, 1.0)  # one renormalisation per forcing period
        return {"lyapunov_drift": lr.drift, "lyapunov_converged": int(lr.converged)}
    return {"lyapunov_drift": np.nan, "lyapunov_converged": -1}


def _classification_row(c) -> dict:
    return {"motion": c.code, "motion_label": c.motion, "motion_kind": c.flag,
            "motion_period": c.period, "period_residual": c.period_residual,
            "second_half_residual": c.second_half_residual,
            "poincare_broadband": c.poincare_broadband, "classification_reason": c.reason}


def _spectrum_row(spectrum, c) -> dict:
    """The spectrum's variables of one value (the placeholders when there is none)."""
    if spectrum is None:
        return {"main_components": "unbounded" if c.kind == "unbounded" else "",
                "spectrum_continuous_fraction": np.nan, "spectral_flatness": np.nan,
                "dominant_ratio": np.nan, "spectrum_broadband": -1, "n_peaks": 0,
                "n_irrational_peaks": 0}
    top = max(spectrum.peaks, key=lambda p: p.amplitude) if spectrum.peaks else None
    return {"main_components": spectrum.label(),
            "spectrum_continuous_fraction": spectrum.continuous_fraction,
            "spectral_flatness": spectrum.flatness,
            "spectrum_broadband": int(spectrum.broadband), "n_peaks": len(spectrum.peaks),
            "n_irrational_peaks": len(spectrum.irrational),
            "dominant_ratio": top.ratio if top else np.nan}


def _encode(out: dict, ds, parameter: str, values, *, keep_lyapunov: bool, keep_growth: bool):
    """The per-value lists as typed variables along ``parameter``, with long_name and units.

    ``lyapunov_per_period`` only if it came from an argument (else it is nothing or already in
    the study dataset); the other ``lyapunov_*`` only when there were log growths.
    """
    import xarray as xr

    dtypes = {"motion": np.int16, "motion_kind": np.int8, "lyapunov_converged": np.int8,
              "motion_period": np.int16, "spectrum_broadband": np.int8, "n_peaks": np.int16,
              "n_irrational_peaks": np.int16}
    strings = ("motion_label", "classification_reason", "main_components")
    data = {}
    for k, v in out.items():
        if k == LYAPUNOV_VARIABLE and not keep_lyapunov:
            continue
        if k.startswith("lyapunov_") and k != LYAPUNOV_VARIABLE and not keep_growth:
            continue
        arr = np.array(v, dtype=object) if k in strings else np.array(v, dtype=dtypes.get(k,
                                                                                       float))
        data[k] = ((parameter,), arr)
    res = xr.Dataset(data, coords={parameter: (parameter, values)})
    for k in res.data_vars:
        long_name, units = ANALYSIS_VARIABLES[k]
        res[k].attrs.update(long_name=long_name, units=units)
    res[parameter].attrs.update(ds[parameter].attrs)
    return res


def _add_flags(res, cls_opts: dict) -> None:
    """CF flag_values / flag_meanings of the coded variables, and the period tolerance."""
    codes, meanings = motion_flags(int(cls_opts.get("max_period",
                                                    CLASSIFY_DEFAULTS["max_period"])))
    res["motion"].attrs.update(flag_values=np.array(codes, dtype=np.int16),
                               flag_meanings=meanings)
    res["motion_kind"].attrs.update(
        flag_values=np.arange(len(MOTION_KINDS), dtype=np.int8),
        flag_meanings=" ".join(flag_word(k) for k in MOTION_KINDS))
    res["spectrum_broadband"].attrs.update(flag_values=np.array([-1, 0, 1], dtype=np.int8),
                                           flag_meanings="no_spectrum discrete continuous")
    if "lyapunov_converged" in res:
        res["lyapunov_converged"].attrs.update(
            flag_values=np.array([-1, 0, 1], dtype=np.int8),
            flag_meanings="no_estimate not_converged converged")
    res["period_residual"].attrs["tolerance"] = float(
        cls_opts.get("rtol", CLASSIFY_DEFAULTS["rtol"]))


#: attribute of an analysed file: the gathered study dataset it analyses, relative to it.  An
#: analysed file holds only the analysis (the record stays in the gathered file, once);
#: :func:`open_analysed` merges the two.
GATHERED_ATTRIBUTE = "gathered_dataset"


def analysed_file_content(ds, analysis, gathered_relative: str):
    """What an analysed file stores: ``analysis`` (of the gathered dataset ``ds``) with the
    gathered dataset's attributes, the analysis's own, and the path of the gathered file
    relative to the analysed one."""
    out = analysis.copy()
    out.attrs = {**ds.attrs, **analysis.attrs, GATHERED_ATTRIBUTE: gathered_relative}
    return out


def open_analysed(path, variables=None):
    """An analysed dataset with the gathered study dataset it analyses merged in, loaded
    (attributes: the gathered file's, then the analysed file's).  ``variables``: only those
    of them that are present (coordinates come along)."""
    from pathlib import Path

    import xarray as xr

    path = Path(path)
    with xr.open_dataset(path) as a:
        gathered = a.attrs.get(GATHERED_ATTRIBUTE)
        if not gathered:  # a file that holds both (written by hand or by older code)
            analysis = _pick(a, variables).load()
            analysis.attrs = dict(a.attrs)
            return analysis
        with xr.open_dataset(path.parent / gathered) as g:
            return merge_analysed(a, g, variables).load()


def _pick(ds, variables, skip=()):
    names = [v for v in (ds.data_vars if variables is None else variables)
             if v in ds.data_vars and v not in skip]
    return ds[names]


def merge_analysed(analysed, gathered, variables=None):
    """The analysed dataset ``analysed`` (an analysed file's content) with the gathered
    dataset it analyses merged in, as :func:`open_analysed` reads the two files."""
    import xarray as xr

    analysis = _pick(analysed, variables)
    out = xr.merge([_pick(gathered, variables, skip=analysis.data_vars), analysis],
                   combine_attrs="override")
    out.attrs = {**gathered.attrs, **analysed.attrs}
    return out


def analyse_file(path, **kwargs):
    """Open a study NetCDF file and analyse it (see :func:`analyse_study`)."""
    import xarray as xr

    with xr.open_dataset(path) as ds:
        return analyse_study(ds.load(), **kwargs)
