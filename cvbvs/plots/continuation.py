"""Continuation diagrams: an upward and a downward sweep of one study overlaid, so that
jumps and hysteresis (coexisting attractors) show.  Inputs: the analysed datasets of
``<name>-up`` and ``<name>-down`` (any number of omegas, in any order)."""

from __future__ import annotations

from typing import Sequence

import numpy as np
from matplotlib.lines import Line2D

from . import style as st
from .bifurcation import LYAPUNOV, mark_unbounded, poincare_points

DIRECTION_STYLE = {"up": dict(color="#1f77b4", marker="o", label="up (increasing)"),
                   "down": dict(color="#d62728", marker="x", label="down (decreasing)")}


def pair_by_omega(datasets: Sequence) -> list[tuple[float, dict]]:
    """[(omega, {"up": ds, "down": ds}), ...] sorted by omega."""
    pairs: dict[float, dict] = {}
    for ds in datasets:
        direction = st.study_info(ds).get("continuation")
        if direction not in DIRECTION_STYLE:
            raise ValueError(f"dataset of study {st.study_info(ds).get('name')!r} is not a "
                             f"continuation (continuation={direction!r})")
        pairs.setdefault(st.omega_of(ds), {})[direction] = ds
    return sorted(pairs.items())


@st.styled
def continuation(datasets: Sequence, dofs: Sequence[str] = ("y2", "yb1"), title: bool = True):
    """A column per omega; rows: the Poincare samples of each coordinate from both sweeps,
    then both sweeps' largest Lyapunov exponents."""
    pairs = pair_by_omega(datasets)
    nr, nc = len(dofs) + 1, len(pairs)
    fig = st.new_figure(st.FULL_WIDTH, 1.8 * len(dofs) + 1.3)
    axes = fig.subplots(nr, nc, sharex="col", squeeze=False,
                        height_ratios=[1.0] * len(dofs) + [0.6])
    for c, (omega, sweeps) in enumerate(pairs):
        for r, dof in enumerate(dofs):
            ax = axes[r, c]
            for direction, ds in sweeps.items():
                x, y, _ = poincare_points(ds, dof)
                sty = DIRECTION_STYLE[direction]
                ax.scatter(x, y, s=5 if direction == "up" else 6, c=sty["color"],
                           marker=sty["marker"], linewidths=0.4 if direction == "down" else 0,
                           alpha=0.8, rasterized=True).set_gid(f"sweep:{direction}")
                mark_unbounded(ax, ds)
            k = st.exponent_for(np.concatenate(
                [poincare_points(ds, dof)[1] for ds in sweeps.values()]))
            st.scale_axis(ax.yaxis, k)
            if c == 0:
                ax.set_ylabel(st.label(next(iter(sweeps.values())), "poincare_displacement",
                                       dof=dof, exponent=k, wrap=22))
            swept_omega = st.parameter_name(next(iter(sweeps.values()))) == "omega"
            st.panel_letter(ax, f"({chr(ord('a') + r)}{c + 1})" + (
                "" if swept_omega else f" $\\omega$ = {omega:g}"))
        ax = axes[-1, c]
        for direction, ds in sweeps.items():
            if LYAPUNOV in ds.variables:
                p = st.parameter_name(ds)
                ax.plot(ds[p].values, ds[LYAPUNOV].values, "-", lw=0.7,
                        color=DIRECTION_STYLE[direction]["color"])
        ax.axhline(0.0, color="0.5", lw=0.5, ls="--")
        if c == 0:
            ax.set_ylabel("largest Lyapunov\nexponent / period")
        ds = next(iter(sweeps.values()))
        st.scale_axis(ax.xaxis, st.parameter_exponent(ds))
        ax.set_xlabel(st.parameter_label(ds, wrap=60 // nc))
    handles = [Line2D([], [], ls="none", marker=s["marker"], color=s["color"], label=s["label"])
               for s in DIRECTION_STYLE.values()]
    fig.legend(handles=handles, loc="outside right upper", title="sweep", title_fontsize=7)
    if title:
        name = st.study_info(pairs[0][1][next(iter(pairs[0][1]))]).get("name", "")
        fig.suptitle(f"Continuation up and down, study {name.rsplit('-', 1)[0]}")
    return st.tag_source(fig, [d for _, s in pairs for d in s.values()])
