"""Galerkin truncation (the paper's Fig. 3 and its extension to larger n).

* time responses for n = 1, 2, 3 overlaid as the paper draws them (n = 1 dashed, n = 2
  circles, n = 3 solid);
* a convergence measure against n: the largest difference of the response from the one with
  the most modes, over the reference's range (``waveform``), or the relative difference of the
  peak-to-peak range (``range``, meaningful for non-periodic motion too), on a log scale, for
  the modal coordinate yb1 and the physical beam displacement under the vehicle and the
  exciter;
* the error of the peak-to-peak range against its *extrapolated* limit n -> infinity
  (:func:`cvbvs.analysis.truncation.extrapolate`: a power law a_inf + C n^-p fitted to the
  tail), log-log, with the fitted law dashed and the 1 % level dotted, for y2 and the physical
  beam displacement at midspan, under the vehicle and under the exciter.
"""

from __future__ import annotations

from typing import Sequence

import numpy as np

from ..analysis.truncation import extrapolate
from . import style as st
from .spectra import dense_per_period

#: (variable, dof) of the responses: a modal record needs a dof, the physical ones do not.
RESPONSES = (("displacement", "y2"), ("displacement", "yb1"), ("yb_vehicle", None))
MEASURED = (("displacement", "y2"), ("displacement", "yb1"), ("yb_vehicle", None),
            ("yb_exciter", None))
#: responses whose range is extrapolated in the last panel
EXTRAPOLATED = (("displacement", "y2"), ("yb_midspan", None), ("yb_vehicle", None),
                ("yb_exciter", None))
#: the convergence level the book reports the n of
CONVERGED_RTOL = 0.01
_N_STYLE = {1: dict(ls="--", color="tab:blue", lw=0.9),
            2: dict(ls="none", marker="o", mfc="none", color="tab:orange", ms=3, mew=0.6),
            3: dict(ls="-", color="black", lw=0.8)}


def _record(ds, index, variable, dof):
    p = st.parameter_name(ds)
    da = ds[variable].isel({p: index})
    if dof is not None:
        da = da.sel(dof=dof)
    return np.asarray(da.values, dtype=float)


def _name(variable, dof):
    return dof if dof else variable


def convergence_measure(ds, variable: str = "displacement", dof: str | None = "yb1",
                        measure: str = "waveform", reference: int | None = None):
    """(n values, measure) of one response against the value ``reference`` (default: the
    largest n).  ``waveform``: max_tau |r_n - r_ref| / (max r_ref - min r_ref);
    ``range``: |ptp(r_n) - ptp(r_ref)| / ptp(r_ref).  The reference itself gives NaN."""
    p = st.parameter_name(ds)
    n_values = ds[p].values
    ref_i = int(np.argmax(n_values)) if reference is None else \
        int(np.flatnonzero(n_values == reference)[0])
    ref = _record(ds, ref_i, variable, dof)
    span = np.nanmax(ref) - np.nanmin(ref)
    out = np.full(n_values.size, np.nan)
    for i in range(n_values.size):
        if i == ref_i:
            continue
        r = _record(ds, i, variable, dof)
        if r.size != ref.size or not np.all(np.isfinite(r)) or span == 0:
            continue
        if measure == "waveform":
            out[i] = np.max(np.abs(r - ref)) / span
        elif measure == "range":
            out[i] = abs((r.max() - r.min()) - span) / span
        else:
            raise ValueError(f"unknown measure {measure!r}")
    return n_values, out


def range_sequence(ds, variable: str, dof: str | None):
    """(n values, peak-to-peak range of the response) over the study's dense records."""
    p = st.parameter_name(ds)
    n_values = ds[p].values
    ranges = np.array([np.ptp(_record(ds, i, variable, dof)) for i in range(n_values.size)])
    return n_values, ranges


def limit_error(ds, variable: str, dof: str | None):
    """(n values, |range(n) - extrapolated range| / extrapolated range, the Extrapolation)."""
    n, a = range_sequence(ds, variable, dof)
    ex = extrapolate(n, a)
    return n, ex.error(a), ex


@st.styled
def convergence(ds, show: Sequence[int] = (1, 2, 3),
                responses: Sequence[tuple[str, str | None]] = RESPONSES,
                measured: Sequence[tuple[str, str | None]] = MEASURED,
                measure: str = "waveform", periods: int = 3, title: bool = True):
    """Time responses for the n in ``show`` (one panel per response) and the convergence
    measure against n (last panel)."""
    p = st.parameter_name(ds)
    n_values = ds[p].values
    n_panels = len(responses) + 2
    ncols = 2
    nrows = int(np.ceil(n_panels / ncols))
    fig = st.new_figure(st.FULL_WIDTH, 2.0 * nrows + 0.5)
    axes = fig.subplots(nrows, ncols, squeeze=False).ravel()
    for ax in axes[n_panels:]:
        ax.set_visible(False)
    spp = dense_per_period(ds)
    every = max(spp // 12, 1)
    for j, ((variable, dof), ax) in enumerate(zip(responses, axes)):
        records = []
        for n in show:
            where = np.flatnonzero(n_values == n)
            if where.size == 0:
                continue
            i = int(where[0])
            tau = ds["dense_time"].isel({p: i}).values.astype(float)
            y = _record(ds, i, variable, dof)
            w = slice(max(tau.size - periods * spp, 0), tau.size)
            records.append((n, tau[w], y[w]))
        k = st.exponent_for(np.concatenate([r[2] for r in records])) if records else 0
        for n, tau, y in records:
            style = dict(_N_STYLE.get(n, dict(ls="-", lw=0.6)))
            if style.get("marker"):
                style["markevery"] = every
            line, = ax.plot(tau, y, label=f"n = {n}", **style)
            line.set_gid(f"n={n}")
        ax.set_xlabel(st.label(ds, "dense_time", short=True))
        ax.set_ylabel(st.label(ds, variable, dof=dof, exponent=k, short=True, wrap=30))
        st.scale_axis(ax.yaxis, k)
        if records:
            ax.set_xlim(records[0][1][0], records[0][1][-1])
        st.panel_letter(ax, f"({chr(ord('a') + j)}) " + st.SYMBOLS.get(_name(variable, dof),
                                                                      _name(variable, dof)))
    handles, labels = axes[0].get_legend_handles_labels()
    if handles:
        fig.legend(handles, labels, loc="outside lower center", ncol=len(handles))
    ax = axes[len(responses)]
    ref = int(np.max(n_values))
    markers = "osD^v<>"
    for j, (variable, dof) in enumerate(measured):
        n, m = convergence_measure(ds, variable, dof, measure)
        ok = np.isfinite(m) & (m > 0)
        if not ok.any():
            continue
        # hollow markers of decreasing size, so that coinciding curves stay visible
        line, = ax.semilogy(n[ok], m[ok], marker=markers[j % len(markers)],
                            ms=6.0 - 1.2 * j, mfc="none", mew=0.8, lw=0.7,
                            ls=("-", "--", "-.", ":")[j % 4],
                            label=_measure_label(ds, variable, dof))
        line.set_gid(f"measure:{_name(variable, dof)}")
    ax.set_xlabel(st.label(ds, p, short=True))
    ax.set_xticks(n_values)
    ax.set_xlim(n_values.min() - 0.4, n_values.max() + 0.4)
    if measure == "waveform":
        ax.set_ylabel(f"max|r(n) − r({ref})| / range r({ref})")
    else:
        ax.set_ylabel(f"|range r(n) − range r({ref})| / range r({ref})")
    ax.legend(loc="best", fontsize=6)
    st.panel_letter(ax, f"({chr(ord('a') + len(responses))}) convergence to n = {ref}")
    _limit_panel(ds, axes[len(responses) + 1], f"({chr(ord('a') + len(responses) + 1)})")
    if title:
        fig.suptitle(f"Galerkin truncation, {st.omega_text(ds)}")
    return st.tag_source(fig, [ds])


def _measure_label(ds, variable, dof):
    if dof:
        return f"{dof} (modal)" if dof.startswith("yb") else dof
    return {"yb_vehicle": "$y_b$ at vehicle", "yb_exciter": "$y_b$ at exciter",
            "yb_midspan": "$y_b$ at midspan"}.get(variable, variable)


def _limit_panel(ds, ax, letter):
    p = st.parameter_name(ds)
    markers = "osD^"
    for j, (variable, dof) in enumerate(EXTRAPOLATED):
        try:
            n, err, ex = limit_error(ds, variable, dof)
        except (KeyError, ValueError):  # response not recorded, or too few changing points
            continue
        ok = np.isfinite(err) & (err > 0)
        line, = ax.loglog(n[ok], err[ok], marker=markers[j % 4], ms=5.0 - j, mfc="none",
                          mew=0.8, lw=0, label=f"{_measure_label(ds, variable, dof)}, "
                                                f"p = {ex.rate:.2f}")
        line.set_gid(f"limit:{_name(variable, dof)}")
        fit_n = np.linspace(min(ex.n_fit), max(n), 50)
        fit, = ax.loglog(fit_n, np.abs(ex.model(fit_n) - ex.limit) / abs(ex.limit), ls="--",
                         lw=0.6, color=line.get_color())
        fit.set_gid(f"fit:{_name(variable, dof)}")
    ax.axhline(CONVERGED_RTOL, ls=":", lw=0.6, color="0.4")
    ax.set_xlabel(st.label(ds, p, short=True))
    ax.set_ylabel("|range(n) − range(∞)| / range(∞)")
    ax.legend(loc="best", fontsize=5.5)
    st.panel_letter(ax, f"{letter} against the extrapolated limit, C n^−p")
