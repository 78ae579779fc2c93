"""Regime maps (omega x parameter): the motion type of every cell, and the largest Lyapunov
exponent.  Input: a map dataset of :func:`cvbvs.analysis.regime_map.regime_map`."""

from __future__ import annotations

import numpy as np
from matplotlib.colors import BoundaryNorm, ListedColormap, SymLogNorm
from matplotlib.patches import Patch
from matplotlib.ticker import NullFormatter, ScalarFormatter

from . import style as st


#: below this |lambda| per period the colour scale is linear (the classifier's "zero")
LINEAR_LYAPUNOV = 0.05


def cell_edges(centres: np.ndarray) -> np.ndarray:
    """Edges of the cells around ``centres``: midpoints, geometric ones on a log grid."""
    c = np.asarray(centres, dtype=float)
    if c.size == 1:
        return np.array([c[0] * 0.9, c[0] * 1.1]) if c[0] else np.array([-0.5, 0.5])
    log = np.all(c > 0) and np.allclose(np.diff(np.log(c)), np.log(c[1] / c[0]), rtol=1e-3) \
        and not np.allclose(np.diff(c), c[1] - c[0], rtol=1e-3)
    x = np.log(c) if log else c
    mid = 0.5 * (x[1:] + x[:-1])
    edges = np.concatenate([[2 * x[0] - mid[0]], mid, [2 * x[-1] - mid[-1]]])
    return np.exp(edges) if log else edges


def _is_log(values: np.ndarray) -> bool:
    e = cell_edges(values)
    return bool(np.all(e > 0) and not np.allclose(np.diff(e), e[1] - e[0], rtol=1e-3))


def _categories(ds):
    """(index per cell, colours, legend names) of the motion types present."""
    codes = np.asarray(ds["motion"].values).astype(int)
    meaning = dict(zip(np.atleast_1d(ds["motion"].attrs["flag_values"]).astype(int).tolist(),
                       str(ds["motion"].attrs["flag_meanings"]).split()))
    present = sorted(set(codes.ravel().tolist()))
    index = np.vectorize({c: i for i, c in enumerate(present)}.get)(codes)
    names = [meaning.get(c, "undecided") for c in present]
    return index, [st.motion_colour(n) for n in names], [st.motion_name(n) for n in names]


@st.styled
def regime_map_figure(ds, title: bool = True):
    """Two panels over (parameter, omega): (a) motion type, (b) largest Lyapunov exponent per
    forcing period (blue: contracting, red: expanding; grey: no estimate)."""
    p = ds.attrs["parameter"]
    x, w = ds[p].values.astype(float), ds["omega"].values.astype(float)
    xe, we = cell_edges(x), cell_edges(w)
    fig = st.new_figure(st.FULL_WIDTH, 0.9 * st.FULL_WIDTH)
    axes = fig.subplots(2, 1, sharex=True)
    index, colours, names = _categories(ds)
    cmap = ListedColormap(colours)
    norm = BoundaryNorm(np.arange(len(colours) + 1) - 0.5, len(colours))
    axes[0].pcolormesh(xe, we, index, cmap=cmap, norm=norm, rasterized=True)
    axes[0].legend(handles=[Patch(color=c, label=n) for c, n in zip(colours, names)],
                   loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=6, title="motion", title_fontsize=7,
                   borderaxespad=0.0)
    lam = np.asarray(ds["lyapunov_per_period"].values, dtype=float)
    finite = lam[np.isfinite(lam)]
    span = max(float(np.max(np.abs(finite))) if finite.size else 1.0, 1e-3)
    # symmetric-log: contraction rates reach -10 per period at low omega (a long period),
    # while the sign change near 0 is what matters; linear within |lambda| < 0.05
    norm = SymLogNorm(linthresh=LINEAR_LYAPUNOV, vmin=-span, vmax=span, base=10)
    axes[1].set_facecolor("0.75")  # cells without an estimate
    mesh = axes[1].pcolormesh(xe, we, np.ma.masked_invalid(lam), cmap="RdBu_r", norm=norm,
                              rasterized=True)
    fig.colorbar(mesh, ax=axes[1], label="largest Lyapunov exponent\nper forcing period")
    for ax, letter in zip(axes, "ab"):
        if _is_log(w):
            ax.set_yscale("log")
            ax.yaxis.set_major_formatter(ScalarFormatter())
            ax.yaxis.set_minor_formatter(NullFormatter())
        ax.set_ylabel(r"$\omega$")
        st.panel_letter(ax, f"({letter})")
    if _is_log(x):
        axes[1].set_xscale("log")
    else:
        st.scale_axis(axes[1].xaxis, st.PARAMETER_EXPONENT.get(p, st.exponent_for(x)))
    k = st.PARAMETER_EXPONENT.get(p, st.exponent_for(x)) if not _is_log(x) else 0
    axes[1].set_xlabel(f"{st.SYMBOLS.get(p, p)}" + (f" ($\\times 10^{{{k}}}$)" if k else ""))
    if title:
        info = st.study_info(ds)
        fig.suptitle(f"{info.get('name', '')}: profile {info.get('profile', '')}, "
                     f"{w.size} omegas x {x.size} values of {p}", fontsize=8)
    fig.cvbvs_source = f"cvbvs regime map {st.study_info(ds).get('name', '?')} " \
                       f"commit={ds.attrs.get('git_commit', '?')}"
    return fig
