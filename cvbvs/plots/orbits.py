"""Branches of periodic orbits (a continuation's folder, :mod:`cvbvs.pipeline.orbits`) with
their bifurcation points, over the brute-force sweep of the same parameter.

Top panel: in omega a frequency-response curve (the half peak-to-peak amplitude of one
measure; the sweeps' the same measure over their dense steady-state records), in any other
parameter the orbit's Poincare coordinate (the sweeps' Poincare samples, as a bifurcation
diagram).  Stable orbits are solid lines, unstable ones dashed; each located point is marked
by its type.  Bottom panel: the largest Floquet multiplier modulus, against the unit circle.
"""

from __future__ import annotations

import json
from typing import Sequence

import numpy as np
from matplotlib.lines import Line2D
from matplotlib.ticker import LogFormatter, LogLocator, NullFormatter

from . import style as st

#: marker and colour of each kind of bifurcation point (cvbvs.continuation.KINDS)
POINT_STYLE = {
    "fold": dict(marker="s", color="#d62728", label="fold"),
    "branch-point": dict(marker="D", color="#9467bd", label="branch point"),
    "period-doubling": dict(marker="^", color="#2ca02c", label="period doubling"),
    "neimark-sacker": dict(marker="o", color="#ff7f0e", label="Neimark-Sacker"),
}
#: colour of a branch by the period of its orbits (other periods: OTHER_PERIODS in turn)
PERIOD_COLOURS = {1: "#1a1a1a", 2: "#1f77b4", 4: "#17becf", 8: "#8c564b"}
OTHER_PERIODS = ("#e377c2", "#bcbd22", "#9467bd", "#ff7f0e", "#2ca02c", "#d62728",
                 "#7f7f7f", "#aec7e8")
#: legend entries beyond which the legend stands below the axes, not over the curves
LEGEND_INSIDE = 10


def period_colour(k: int, periods: Sequence[int]) -> str:
    """The colour of period k among the periods drawn (sorted)."""
    if k in PERIOD_COLOURS:
        return PERIOD_COLOURS[k]
    others = [j for j in sorted(set(periods)) if j not in PERIOD_COLOURS]
    return OTHER_PERIODS[others.index(k) % len(OTHER_PERIODS)]
SWEEP_STYLE = {"up": dict(color="#1f77b4", marker="o", label="brute force, up"),
               "down": dict(color="#d62728", marker="x", label="brute force, down"),
               None: dict(color="#7f7f7f", marker=".", label="brute force")}
#: the amplitude drawn (the first of these the continuation measured)
AMPLITUDE_PREFERENCE = ("y2", "midspan", "y1")
AMPLITUDE_SYMBOLS = {"y1": "$y_1$", "y2": "$y_2$", "midspan": r"$y_b(1/2,\tau)$"}
POINCARE_DOF = "y2"


def _runs(stable: np.ndarray):
    """(start, stop, stable) slices of constant stability, each overlapping the next by one
    point so that the curve stays connected."""
    edges = [0] + [i for i in range(1, stable.size) if stable[i] != stable[i - 1]] + [stable.size]
    return [(a, min(b + 1, stable.size), bool(stable[a])) for a, b in zip(edges, edges[1:])]


def _measure(names: Sequence[str], wanted: str | None) -> str:
    if wanted is not None:
        return wanted
    return next((n for n in AMPLITUDE_PREFERENCE if n in names), names[0])


def _sweep_amplitude(ds, name: str) -> np.ndarray:
    """Half peak-to-peak of a measure over each value's dense steady-state record."""
    x = (ds["yb_midspan"] if name == "midspan" else ds["displacement"].sel(dof=name)).values
    return 0.5 * (np.nanmax(x, axis=1) - np.nanmin(x, axis=1))


def _scaled(parameter: str, values) -> np.ndarray:
    return np.asarray(values, float) / 10.0 ** st.PARAMETER_EXPONENT.get(parameter, 0)


@st.styled
def orbits_figure(orbits, sweeps: Sequence = (), amplitude: str | None = None,
                  title: bool = True):
    """``orbits``: (branch datasets, points dataset) of :func:`cvbvs.pipeline.orbits.
    read_orbits`; ``sweeps``: analysed datasets of the brute-force sweeps to overlay."""
    from ..pipeline.orbits import point_kind

    branches, points = orbits
    first = branches[0] if branches else points  # no branch: no orbit found at the start
    parameter = first.attrs["parameter"]
    response = parameter == "omega"
    names = [str(n) for n in first["amplitude_name"].values]
    measure = _measure(names, amplitude)
    fig = st.new_figure(st.FULL_WIDTH, 0.62 * st.FULL_WIDTH)
    top, bottom = fig.subplots(2, 1, sharex=True, height_ratios=[1.0, 0.45])

    def y_of(ds):
        if response:
            return ds["amplitude"].sel(amplitude_name=measure).values
        return ds["displacement"].sel(dof=POINCARE_DOF).values

    for ds in sweeps:
        direction = st.study_info(ds).get("continuation")
        style = SWEEP_STYLE.get(direction, SWEEP_STYLE[None])
        x = _scaled(parameter, ds[ds.attrs["parameter"]].values)
        if response:
            top.plot(x, _sweep_amplitude(ds, measure), ls="none", ms=2.5, mew=0.6,
                     alpha=0.8, marker=style["marker"], color=style["color"], zorder=1)
        else:
            p = ds["poincare_displacement"].sel(dof=POINCARE_DOF).values
            top.plot(np.repeat(x, p.shape[1]), p.ravel(), ls="none", ms=1.2, alpha=0.5,
                     marker=style["marker"], color=style["color"], zorder=1)
    periods_seen = sorted({int(ds.attrs["periods"]) for ds in branches})
    for ds in branches:
        k = int(ds.attrs["periods"])
        colour = period_colour(k, periods_seen)
        x = _scaled(parameter, ds[parameter].values)
        y = y_of(ds)
        rho = ds["multiplier_modulus"].max("multiplier").values
        for a, b, stable in _runs(ds["stable"].values.astype(bool)):
            ls = "-" if stable else "--"
            top.plot(x[a:b], y[a:b], ls=ls, color=colour, lw=1.0, zorder=2)
            bottom.plot(x[a:b], rho[a:b], ls=ls, color=colour, lw=0.9, zorder=2)
    kinds_seen = []
    for i in range(points.sizes["point"]):
        kind = point_kind(points, i)
        style = POINT_STYLE[kind]
        if kind not in kinds_seen:
            kinds_seen.append(kind)
        x = _scaled(parameter, points[parameter].values[i])
        y = (points["amplitude"].sel(amplitude_name=measure).values[i] if response
             else points["displacement"].sel(dof=POINCARE_DOF).values[i])
        rho = points["multiplier_modulus"].values[i].max()
        for ax, yy in ((top, y), (bottom, rho)):
            ax.plot([x], [yy], ls="none", marker=style["marker"], ms=4.5, mfc="none",
                    mew=1.0, color=style["color"], zorder=3)
    if not branches:
        top.text(0.5, 0.5, f"no orbit found at the start:\n{points.attrs.get('stop_reason', '')}",
                 transform=top.transAxes, ha="center", va="center", wrap=True)
    bottom.axhline(1.0, color="#7f7f7f", lw=0.6, zorder=0)
    bottom.set_yscale("log")
    bottom.yaxis.set_major_locator(LogLocator(subs=(1.0, 2.0, 5.0)))
    bottom.yaxis.set_major_formatter(LogFormatter(labelOnlyBase=False))
    bottom.yaxis.set_minor_formatter(NullFormatter())
    bottom.set_ylabel(r"max $|\lambda_i|$")
    exponent = st.PARAMETER_EXPONENT.get(parameter, 0)
    bottom.set_xlabel(st.label(first, parameter, exponent=exponent, wrap=None))
    drawn = np.concatenate([np.ravel(line.get_ydata()) for line in top.get_lines()] + [[0.0]])
    y_exponent = st.exponent_for(drawn[np.isfinite(drawn)])
    st.scale_axis(top.yaxis, y_exponent)
    note = st.scale_note(y_exponent)
    if response:
        top.set_ylabel(f"amplitude of {AMPLITUDE_SYMBOLS.get(measure, measure)}{note}")
    else:
        top.set_ylabel(f"{st.symbol('displacement', POINCARE_DOF)} at the Poincaré section"
                       f"{note}")
    handles = [Line2D([], [], color="#1a1a1a", ls="-", label="stable"),
               Line2D([], [], color="#1a1a1a", ls="--", label="unstable")]
    handles += [Line2D([], [], color=period_colour(k, periods_seen), label=f"period {k}")
                for k in periods_seen if k != 1]
    handles += [Line2D([], [], ls="none", marker=POINT_STYLE[k]["marker"], mfc="none",
                       color=POINT_STYLE[k]["color"], label=POINT_STYLE[k]["label"])
                for k in kinds_seen]
    directions = []
    for ds in sweeps:
        d = st.study_info(ds).get("continuation")
        if d not in directions:
            directions.append(d)
    handles += [Line2D([], [], ls="none", marker=SWEEP_STYLE.get(d, SWEEP_STYLE[None])["marker"],
                       color=SWEEP_STYLE.get(d, SWEEP_STYLE[None])["color"],
                       label=SWEEP_STYLE.get(d, SWEEP_STYLE[None])["label"]) for d in directions]
    if len(handles) > LEGEND_INSIDE:
        fig.legend(handles=handles, loc="outside lower center", ncols=6)
    else:
        top.legend(handles=handles, loc="best", ncols=2)
    if title:
        fixed = json.loads(first.attrs.get("overrides", "{}"))
        where = "" if response else f", $\\omega$ = {fixed.get('omega')}"
        top.set_title(f"{first.attrs['continuation']}: profile {first.attrs['profile_name']}"
                      f"{where}")
    fig.cvbvs_source = (f"cvbvs figure from continuation {first.attrs['continuation']} "
                        f"commit={first.attrs.get('git_commit', '?')}")
    return fig
