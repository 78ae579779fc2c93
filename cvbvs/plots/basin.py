"""Basin-of-attraction slices (:mod:`cvbvs.pipeline.basins`): each start of a 2-D grid of
initial conditions coloured by the attractor it reaches; the legend names each attractor
(motion, share of the point's several starts, share of the slice)."""

from __future__ import annotations

import json

import numpy as np
from matplotlib.colors import BoundaryNorm, ListedColormap
from matplotlib.patches import Patch

from . import style as st

#: distinct colours for two attractors of the same motion (a second P1 is lighter)
_SHADES = (1.0, 0.55, 0.3)


def _symbol(axis: str) -> str:
    """``y2`` -> $y_2(0)$, ``dyb1`` -> $y_{b1}'(0)$: the start's coordinate."""
    dof = axis.lstrip("d")
    base = {"y1": "y_1", "y2": "y_2"}.get(dof, f"y_{{b{dof[2:]}}}")
    return f"${base}'(0)$" if axis.startswith("d") else f"${base}(0)$"


def attractor_colours(labels) -> list:
    """A colour per attractor: its motion's colour, lighter for a second one of that motion."""
    from matplotlib.colors import to_rgb

    seen: dict[str, int] = {}
    out = []
    for label in labels:
        i = seen.get(label, 0)
        seen[label] = i + 1
        rgb = np.array(to_rgb(st.motion_colour(label)))
        f = _SHADES[i % len(_SHADES)]
        out.append(tuple(1 - f * (1 - rgb)))
    return out


@st.styled
def basin_figure(ds, title: bool = True):
    """The slice as a coloured map over its two axes, with a legend of the attractors."""
    labels = json.loads(ds.attrs["attractor_labels"])
    basin = json.loads(ds.attrs["basin"])
    colours = attractor_colours(labels)
    fig = st.new_figure(st.FULL_WIDTH * 0.75, st.FULL_WIDTH * 0.55)
    ax = fig.subplots()
    x, y = ds["axis1"].values, ds["axis2"].values
    kx, ky = st.exponent_for(x), st.exponent_for(y)
    n = len(labels)
    ax.pcolormesh(x / 10.0**kx, y / 10.0**ky, ds["basin"].values, shading="nearest",
                  cmap=ListedColormap(colours), norm=BoundaryNorm(np.arange(n + 1) - 0.5, n),
                  rasterized=True)
    unit = lambda k: "" if k == 0 else f" ($\\times 10^{{{k}}}$)"  # noqa: E731
    ax.set_xlabel(f"{_symbol(basin['axes'][0])}{unit(kx)}")
    ax.set_ylabel(f"{_symbol(basin['axes'][1])}{unit(ky)}")
    share = ds["attractor_share"].values
    in_slice = ds["attractor_basin_share"].values
    handles = [Patch(facecolor=colours[i], edgecolor="0.3", linewidth=0.4,
                     label=f"{st.motion_name(labels[i])}: {share[i]:.0%} of starts, "
                           f"{in_slice[i]:.0%} of slice")
               for i in range(n)]
    ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.02, 1.0), frameon=False)
    if title:
        ax.set_title(f"{basin['study']} at {basin['value']:g}, $\\omega$ = {basin['omega']:g}",
                     fontsize=8)
    return fig
