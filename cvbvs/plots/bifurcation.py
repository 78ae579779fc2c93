"""Bifurcation diagrams: the Poincare samples of a coordinate against the control parameter
(Figs 5, 9, 10, 14, 15, 19, 20, 24 of the paper).

Without a ``motion`` variable every sample is a small dark dot.  With one (int codes with
``flag_values`` / ``flag_meanings``, added by the analysis step) the dots of each value take
the colour of its motion type and a legend names the types.  Values that did not stay bounded
(``status`` 1 or motion ``unbounded``) are marked by a cross at the foot of the panel.
"""

from __future__ import annotations

import re
from typing import Sequence

import numpy as np
from matplotlib.lines import Line2D
from matplotlib.transforms import blended_transform_factory

from . import style as st
from .multistability import NOT_ROBUST, OTHER_ATTRACTORS, draw_attractors


def poincare_points(ds, dof: str, variable: str = "poincare_displacement"):
    """(x, y, value_index) of every finite Poincare sample of ``dof``."""
    p = st.parameter_name(ds)
    data = ds[variable].sel(dof=dof).transpose(p, "period").values
    x = np.broadcast_to(ds[p].values[:, None], data.shape)
    idx = np.broadcast_to(np.arange(data.shape[0])[:, None], data.shape)
    ok = np.isfinite(data)
    return x[ok].astype(float), data[ok], idx[ok]


def _dot_size(n_points: int) -> float:
    return 4.0 if n_points < 3000 else (1.5 if n_points < 30000 else 0.6)


def draw_bifurcation(ax, ds, dof: str, variable: str = "poincare_displacement",
                     size: float | None = None, ylabel: bool = True) -> dict[str, str]:
    """Draw one bifurcation diagram on ``ax``; returns {legend text: colour} of what it drew."""
    x, y, idx = poincare_points(ds, dof, variable)
    s = _dot_size(x.size) if size is None else size
    legend: dict[str, str] = {}
    mot = st.motion_of(ds)
    if mot is None:
        coll = ax.scatter(x, y, s=s, c=st.DOT_COLOUR, marker=".", linewidths=0,
                          rasterized=True)
        coll.set_gid("poincare")
    else:
        codes, meaning = mot
        codes = np.asarray(codes, dtype=float)
        for code, name in meaning.items():
            sel = np.isfinite(codes[idx]) & (codes[idx] == code)
            if not sel.any():
                continue
            colour = st.motion_colour(name)
            coll = ax.scatter(x[sel], y[sel], s=s, c=colour, marker=".", linewidths=0,
                              rasterized=True)
            coll.set_gid(f"motion:{name}")
            legend[st.motion_name(name)] = colour
        rest = ~np.isin(codes[idx], list(meaning))
        if rest.any():
            coll = ax.scatter(x[rest], y[rest], s=s, c=st.MOTION_COLOURS["undecided"],
                              marker=".", linewidths=0, rasterized=True)
            coll.set_gid("motion:unclassified")
            legend["unclassified"] = st.MOTION_COLOURS["undecided"]
    mark_unbounded(ax, ds)
    if st.unbounded_mask(ds).any():
        legend.setdefault("unbounded", st.UNBOUNDED_COLOUR)
    if variable == "poincare_displacement":  # several starts per value (if the study ran them)
        legend.update(draw_attractors(ax, ds, dof, s))
    p = st.parameter_name(ds)
    st.scale_axis(ax.xaxis, st.parameter_exponent(ds))
    k = st.exponent_for(y)
    st.scale_axis(ax.yaxis, k)
    if ylabel:
        ax.set_ylabel(st.label(ds, variable, dof=dof, exponent=k, wrap=26))
    _minimum_span(ax, ds, dof, y)
    xv = ds[p].values.astype(float)
    if xv.size > 1:
        pad = 0.01 * (xv.max() - xv.min())
        ax.set_xlim(xv.min() - pad, xv.max() + pad)
    return legend


def _minimum_span(ax, ds, dof, y) -> None:
    """Keep the y window at least 2 % of the dense record's range (else a period-1 branch
    shows its round-off as scatter, with ten equal tick labels)."""
    if y.size == 0:
        return
    span = 0.0
    if "displacement_min" in ds and "displacement_max" in ds:
        lo = ds["displacement_min"].sel(dof=dof).values.astype(float)
        hi = ds["displacement_max"].sel(dof=dof).values.astype(float)
        with np.errstate(all="ignore"):
            span = float(np.nanmax(hi - lo)) if np.isfinite(hi - lo).any() else 0.0
    need = max(0.02 * span, 1e-9 * float(np.max(np.abs(y))), 1e-300)
    y0, y1 = ax.get_ylim()
    if y1 - y0 < need:
        mid = 0.5 * (float(np.min(y)) + float(np.max(y)))
        ax.set_ylim(mid - need / 2, mid + need / 2)


def mark_unbounded(ax, ds) -> None:
    """A cross at the foot of the panel for each value that did not stay bounded."""
    bad = st.unbounded_mask(ds)
    if not bad.any():
        return
    p = st.parameter_name(ds)
    xb = ds[p].values[bad].astype(float)
    trans = blended_transform_factory(ax.transData, ax.transAxes)
    line, = ax.plot(xb, np.full(xb.size, 0.03), ls="none", marker="x", ms=3.5, mew=0.8,
                    color=st.UNBOUNDED_COLOUR, transform=trans, clip_on=False)
    line.set_gid("unbounded")


def _legend(fig, entries: dict[str, str]) -> None:
    if not entries:
        return
    marker = {"unbounded": "x", NOT_ROBUST: "v"}
    handles = [Line2D([], [], ls="none", marker=marker.get(name, "o"), ms=4, color=colour,
                      label=name, fillstyle="none" if name == OTHER_ATTRACTORS else "full")
               for name, colour in entries.items()]
    fig.legend(handles=handles, loc="outside right upper", ncol=1, handletextpad=0.2,
               title="motion", title_fontsize=7)


@st.styled
def bifurcation(ds, dofs: Sequence[str] = ("y2", "yb1"),
                variable: str = "poincare_displacement", size: float | None = None,
                title: bool = True, lyapunov: bool = False):
    """One study at one omega: a panel per coordinate (default y2 above yb1) of the Poincare
    samples against the swept parameter.  ``lyapunov=True`` adds a panel of the largest
    Lyapunov exponent per forcing period (``lyapunov_per_period``) when the dataset has it."""
    extra = lyapunov and LYAPUNOV in ds.variables
    n = len(dofs) + int(extra)
    fig = st.new_figure(st.FULL_WIDTH, 2.0 * len(dofs) + 1.2 * int(extra) + 0.7)
    axes = fig.subplots(n, 1, sharex=True, squeeze=False,
                        height_ratios=[1.0] * len(dofs) + [0.6] * int(extra))[:, 0]
    legend: dict[str, str] = {}
    for i, (ax, dof) in enumerate(zip(axes, dofs)):
        legend.update(draw_bifurcation(ax, ds, dof, variable, size))
        st.panel_letter(ax, f"({chr(ord('a') + i)})")
    if extra:
        draw_lyapunov(axes[-1], ds)
        st.panel_letter(axes[-1], f"({chr(ord('a') + len(dofs))})")
    axes[-1].set_xlabel(st.parameter_label(ds))
    _legend(fig, legend)
    if title:
        fig.suptitle(_title(ds))
    return st.tag_source(fig, [ds])


LYAPUNOV = "lyapunov_per_period"


def draw_lyapunov(ax, ds) -> None:
    """The largest Lyapunov exponent against the parameter with its confidence interval as a
    band (when the dataset has ``lyapunov_ci_low`` / ``_high``), a zero line, and in the chaos
    colour the values that are positive with an interval that excludes zero."""
    p = st.parameter_name(ds)
    x = ds[p].values.astype(float)
    lam = ds[LYAPUNOV].values.astype(float)
    pos = lam > 0
    if "lyapunov_ci_low" in ds.variables:
        low = ds["lyapunov_ci_low"].values.astype(float)
        band = ax.fill_between(x, low, ds["lyapunov_ci_high"].values.astype(float),
                               color="0.6", alpha=0.5, lw=0)
        band.set_gid("lyapunov_interval")
        pos = pos & ~(low <= 0)  # NaN bounds (no interval) leave the estimate alone
    line, = ax.plot(x, lam, "-", color="0.3", lw=0.6)
    line.set_gid("lyapunov")
    ax.plot(x[pos], lam[pos], "o", ms=2, color=st.motion_colour("chaotic"), ls="none")
    ax.axhline(0.0, color="0.5", lw=0.5, ls="--")
    text = st.label(ds, LYAPUNOV, short=True, wrap=None)
    text = re.sub(r"(?<=\w) \([^()]*\)$", "", text)  # drop a trailing "(mean of ...)" note
    ax.set_ylabel(st.wrap_text(text, 24))
    st.scale_axis(ax.xaxis, st.parameter_exponent(ds))


@st.styled
def bifurcation_omegas(datasets: Sequence, dofs: Sequence[str] = ("yb1",),
                       variable: str = "poincare_displacement", size: float | None = None,
                       title: bool = True):
    """One study at several omegas (the paper's Figs 9, 14, 19, 24): a row per omega, a
    column per coordinate; the parameter axis is shared."""
    datasets = list(datasets)
    nr, nc = len(datasets), len(dofs)
    fig = st.new_figure(st.FULL_WIDTH, 2.0 * nr + 0.6)
    axes = fig.subplots(nr, nc, sharex=True, squeeze=False)
    legend: dict[str, str] = {}
    for r, ds in enumerate(datasets):
        for c, dof in enumerate(dofs):
            ax = axes[r, c]
            legend.update(draw_bifurcation(ax, ds, dof, variable, size))
            st.panel_letter(ax, f"({chr(ord('a') + c)}{r + 1}) {st.omega_text(ds)}")
    for c in range(nc):
        axes[-1, c].set_xlabel(st.parameter_label(datasets[-1], wrap=60 // nc))
    _legend(fig, legend)
    if title:
        name = st.study_info(datasets[0]).get("name", st.parameter_name(datasets[0]))
        fig.suptitle(f"Bifurcation diagrams, study {name}")
    return st.tag_source(fig, datasets)


def _title(ds) -> str:
    name = st.study_info(ds).get("name", st.parameter_name(ds))
    return f"Bifurcation diagram, study {name}, {st.omega_text(ds)}"
