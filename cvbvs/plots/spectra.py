"""Amplitude spectra of the dense record, against the swept parameter.

The dense record holds ``dense_per_period`` samples per forcing period over a whole number P
of periods, so FFT bin j is the frequency j/P in units of the excitation frequency f: the
harmonics and the subharmonics f/k (k dividing P) fall on bins.  The one-sided amplitude of a
component a cos(2 pi (j/P) f t) is a.

* :func:`spectrum_3d` -- the paper's "3-D frequency spectrum": a waterfall of the spectra,
  frequency / f on one axis, the parameter on the other, amplitude up;
* :func:`spectrum_map` -- the same data as a heat map (parameter x frequency / f, colour the
  log of the amplitude), which reads better;
* ``*_omegas`` variants: one coordinate (yb1 by default) at several omegas.
"""

from __future__ import annotations

import json
from typing import Sequence

import numpy as np
from matplotlib.colors import LogNorm
from matplotlib.transforms import blended_transform_factory

from . import style as st


def dense_per_period(ds) -> int:
    """Samples per forcing period of the dense record (settings, else from dense_time)."""
    spp = st.settings(ds).get("dense_per_period")
    if spp:
        return int(spp)
    try:
        spp = json.loads(ds.attrs.get("study", "{}")).get("settings", {}).get("dense_per_period")
    except ValueError:
        spp = None
    if spp:
        return int(spp)
    p = st.parameter_name(ds)
    t = ds["dense_time"].transpose(p, "sample").values[0]
    omega = float(ds["omega_tau"].values[0]) if "omega_tau" in ds else st.omega_of(ds)
    return int(round(2 * np.pi / omega / (t[1] - t[0])))


def series(ds, index: int, variable: str = "displacement", dof: str | None = None):
    """The dense record of value ``index``: ``variable`` (with ``dof`` for the modal
    records)."""
    p = st.parameter_name(ds)
    da = ds[variable].isel({p: index})
    if "dof" in da.dims:
        if dof is None:
            raise ValueError(f"{variable} needs a dof")
        da = da.sel(dof=dof)
    return np.asarray(da.values, dtype=float)


def amplitude_spectrum(ds, index: int, dof: str | None = "y2", variable: str = "displacement",
                       window: str | None = None):
    """(frequency / f, one-sided amplitude) of the dense record of value ``index``.

    The mean is removed (bin 0 is zero).  ``window="hann"`` applies a Hann window (amplitudes
    are corrected by its coherent gain); the default is none: the record spans whole periods.
    A record with non-finite samples gives NaN amplitudes."""
    y = series(ds, index, variable, dof)
    n = y.size
    spp = dense_per_period(ds)
    periods = n / spp
    freq = np.arange(n // 2 + 1) / periods
    if not np.all(np.isfinite(y)) or n < 2:
        return freq, np.full(freq.size, np.nan)
    y = y - y.mean()
    if window == "hann":
        w = np.hanning(n)
        y = y * w
        gain = w.sum()
    else:
        gain = n
    amp = 2.0 * np.abs(np.fft.rfft(y)) / gain
    amp[0] = 0.0
    if n % 2 == 0:
        amp[-1] /= 2.0
    return freq, amp


def spectra(ds, dof: str | None = "y2", variable: str = "displacement", fmax: float = 4.0,
            window: str | None = None):
    """(parameter values, frequency / f up to fmax, amplitude (value, frequency))."""
    p = st.parameter_name(ds)
    rows = []
    freq = None
    for i in range(ds.sizes[p]):
        f, a = amplitude_spectrum(ds, i, dof, variable, window)
        keep = f <= fmax + 1e-12
        freq = f[keep] if freq is None else freq
        rows.append(a[keep][:freq.size])
    return ds[p].values.astype(float), freq, np.vstack(rows)


def _edges(x: np.ndarray) -> np.ndarray:
    if x.size == 1:
        h = 0.5 * (abs(x[0]) if x[0] else 1.0)
        return np.array([x[0] - h, x[0] + h])
    mid = 0.5 * (x[1:] + x[:-1])
    return np.concatenate([[x[0] - (mid[0] - x[0])], mid, [x[-1] + (x[-1] - mid[-1])]])


def _fmax(ds, fmax: float) -> float:
    return min(fmax, dense_per_period(ds) / 2.0)


def pool_max(freq: np.ndarray, amp: np.ndarray, max_rows: int):
    """Group the frequency bins ``factor`` at a time, keeping each group's largest amplitude,
    so that no more than ``max_rows`` rows remain (a line one bin wide stays visible in a
    raster image).  Returns (row edges in frequency / f, pooled amplitude (value, row))."""
    edges = _edges(freq)
    factor = max(int(np.ceil(freq.size / max(max_rows, 1))), 1)
    if factor == 1:
        return edges, amp
    n_groups = int(np.ceil(freq.size / factor))
    pad = n_groups * factor - freq.size
    a = np.pad(amp, ((0, 0), (0, pad)), constant_values=np.nan)
    with np.errstate(all="ignore"):
        pooled = np.nanmax(a.reshape(amp.shape[0], n_groups, factor), axis=2)
    row_edges = np.append(edges[::factor][:n_groups], edges[-1])
    return row_edges, pooled


def columns(x: np.ndarray):
    """Cell edges of the parameter values for a heat map, and which value each cell shows
    (-1: an empty cell).  A cell reaches at most half the median step beyond its value, so
    a gap in the grid (values missing from a partial run, scattered example values) stays
    empty instead of being filled by its neighbours."""
    x = np.asarray(x, dtype=float)
    if x.size == 1:
        return _edges(x), np.array([0])
    h = 0.5 * np.median(np.diff(x)) * 1.01
    edges, owner = [x[0] - min(h, 0.5 * (x[1] - x[0]))], []
    for i in range(x.size):
        right = x[i] + min(h, 0.5 * (x[i + 1] - x[i])) if i + 1 < x.size else x[i] + min(
            h, 0.5 * (x[i] - x[i - 1]))
        owner.append(i)
        edges.append(right)
        if i + 1 < x.size:
            left_next = x[i + 1] - min(h, 0.5 * (x[i + 1] - x[i]))
            if left_next - right > 1e-6 * h:
                owner.append(-1)
                edges.append(left_next)
    return np.array(edges), np.array(owner)


def draw_map(ax, ds, dof: str | None, variable: str = "displacement", fmax: float = 4.0,
             dynamic_range: float = 1e-5, window: str | None = None, cmap: str = "magma_r",
             max_rows: int = 120):
    """Heat map of log amplitude: parameter across, frequency / f up (bins max-pooled to at
    most ``max_rows`` rows; values missing from the grid left blank).  Returns the mesh."""
    import warnings

    import matplotlib as mpl

    x, f, amp = spectra(ds, dof, variable, _fmax(ds, fmax), window)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # all-NaN groups of unbounded values
        row_edges, pooled = pool_max(f, amp, max_rows)
    finite = pooled[np.isfinite(pooled) & (pooled > 0)]
    vmax = finite.max() if finite.size else 1.0
    norm = LogNorm(vmin=vmax * dynamic_range, vmax=vmax)
    col_edges, owner = columns(x)
    grid = np.full((owner.size, pooled.shape[1]), np.nan)
    grid[owner >= 0] = pooled[owner[owner >= 0]]
    data = np.ma.masked_invalid(np.where(grid > 0, grid, np.nan))
    base = mpl.colormaps[cmap]
    cm = base.with_extremes(under=base(0.0), bad="white")
    mesh = ax.pcolormesh(col_edges, row_edges, data.T, norm=norm, cmap=cm, shading="flat",
                         rasterized=True)
    mesh.set_gid("spectrum_map")
    mesh.cvbvs_columns = owner  # which value each column shows (-1: none)
    ax.set_ylim(0, f[-1])
    ax.set_xlim(col_edges[0], col_edges[-1])
    ax.set_ylabel("frequency / f")
    st.scale_axis(ax.xaxis, st.parameter_exponent(ds))
    _mark_unbounded(ax, ds)
    return mesh


def _mark_unbounded(ax, ds):
    bad = st.unbounded_mask(ds)
    if bad.any():
        p = st.parameter_name(ds)
        trans = blended_transform_factory(ax.transData, ax.transAxes)
        line, = ax.plot(ds[p].values[bad].astype(float), np.full(bad.sum(), 0.03), "x",
                        color="tab:cyan", ms=3.5, mew=0.8, transform=trans, clip_on=False)
        line.set_gid("unbounded")


def _amp_label(ds, variable, dof, exponent=0):
    short = st.label(ds, variable, short=True, wrap=None)
    head = f"amplitude of {dof}" if dof else "amplitude of " + short
    return head + st.scale_note(exponent, ds[variable].attrs.get("units", "1"))


def _map_figure(panels, fmax, dynamic_range, window, title):
    n = len(panels)
    fig = st.new_figure(st.FULL_WIDTH, 1.9 * n + 0.6)
    axes = fig.subplots(n, 1, sharex=True, squeeze=False)[:, 0]
    for i, (ax, (ds, dof, tag)) in enumerate(zip(axes, panels)):
        mesh = draw_map(ax, ds, dof, fmax=fmax, dynamic_range=dynamic_range, window=window)
        cb = fig.colorbar(mesh, ax=ax, pad=0.01, aspect=15, extend="min")
        cb.set_label(_amp_label(ds, "displacement", dof), fontsize=7)
        cb.ax.tick_params(labelsize=6)
        st.panel_letter(ax, f"({chr(ord('a') + i)}) {tag}")
    axes[-1].set_xlabel(st.parameter_label(panels[-1][0]))
    if title:
        fig.suptitle(title)
    return st.tag_source(fig, list({id(p[0]): p[0] for p in panels}.values()))


@st.styled
def spectrum_map(ds, dofs: Sequence[str] = ("y2", "yb1"), fmax: float = 4.0,
                 dynamic_range: float = 1e-5, window: str | None = None, title: bool = True):
    """Heat maps (one per coordinate) of the amplitude spectra against the parameter."""
    panels = [(ds, dof, dof) for dof in dofs]
    name = st.study_info(ds).get("name", st.parameter_name(ds))
    return _map_figure(panels, fmax, dynamic_range, window,
                       f"Amplitude spectra, study {name}, {st.omega_text(ds)}" if title else None)


@st.styled
def spectrum_map_omegas(datasets: Sequence, dof: str = "yb1", fmax: float = 4.0,
                        dynamic_range: float = 1e-5, window: str | None = None,
                        title: bool = True):
    """Heat maps of one coordinate's spectra, one per omega."""
    datasets = list(datasets)
    panels = [(ds, dof, f"{dof}, {st.omega_text(ds)}") for ds in datasets]
    name = st.study_info(datasets[0]).get("name", "")
    return _map_figure(panels, fmax, dynamic_range, window,
                       f"Amplitude spectra of {dof}, study {name}" if title else None)


def _subsample(n: int, max_lines: int) -> np.ndarray:
    if n <= max_lines:
        return np.arange(n)
    return np.unique(np.round(np.linspace(0, n - 1, max_lines)).astype(int))


def draw_waterfall(ax, ds, dof, variable="displacement", fmax=4.0, window=None,
                   max_lines: int = 70):
    """Waterfall of the spectra on a 3-D axes: frequency / f (x), parameter (y), amplitude
    (z).  Lines take the colour of the value's motion type when ``motion`` exists."""
    x, f, amp = spectra(ds, dof, variable, _fmax(ds, fmax), window)
    mot = st.motion_of(ds)
    k = st.exponent_for(amp)
    for i in _subsample(x.size, max_lines):
        if not np.all(np.isfinite(amp[i])):
            continue
        colour = "#202020"
        if mot is not None:
            code = mot[0][i]
            colour = st.motion_colour(mot[1].get(int(code), "undecided")) \
                if np.isfinite(code) else colour
        line, = ax.plot(f, np.full(f.size, x[i]), amp[i], color=colour, lw=0.5)
        line.set_gid(f"value:{i}")
    ax.set_xlim(0, f[-1])
    ax.set_zlim(0, None)
    kp = st.parameter_exponent(ds)
    st.scale_axis(ax.yaxis, kp)
    st.scale_axis(ax.zaxis, k)
    p = st.parameter_name(ds)
    ax.set_xlabel("frequency / f", labelpad=-5)
    ax.set_ylabel(st.symbol_name(ds, p)
                  + st.scale_note(kp, ds[p].attrs.get("units", "1")), labelpad=-3)
    ax.set_zlabel(_amp_label(ds, variable, dof, k), labelpad=-5)
    ax.tick_params(axis="both", which="major", pad=-2, labelsize=6)
    ax.view_init(elev=28, azim=-62)
    for axis in (ax.xaxis, ax.yaxis, ax.zaxis):
        axis.pane.set_facecolor((1, 1, 1, 0))
        axis._axinfo["grid"]["linewidth"] = 0.3
    return k


def _waterfall_figure(panels, fmax, window, max_lines, title):
    import mpl_toolkits.mplot3d  # noqa: F401  (registers the 3-D projection)
    from matplotlib.lines import Line2D

    entries = {}
    for ds, _, _ in panels:
        mot = st.motion_of(ds)
        if mot is not None:
            codes = mot[0].astype(float)
            for code in np.unique(codes[np.isfinite(codes)]):
                name = mot[1].get(int(code))
                if name:
                    entries[st.motion_name(name)] = st.motion_colour(name)
    n = len(panels)
    head = (0.3 if title else 0.0) + (0.2 if entries else 0.0)
    height = st.FULL_WIDTH / max(n, 1) * 0.78 + 0.05 + head
    fig = st.new_figure(st.FULL_WIDTH, height, layout=None)
    fig.subplots_adjust(left=0.0, right=0.96, bottom=0.04, top=1 - head / height,
                        wspace=0.08)
    for i, (ds, dof, tag) in enumerate(panels):
        ax = fig.add_subplot(1, n, i + 1, projection="3d")
        draw_waterfall(ax, ds, dof, fmax=fmax, window=window, max_lines=max_lines)
        ax.text2D(0.02, 0.95, f"({chr(ord('a') + i)}) {tag}", transform=ax.transAxes,
                  fontsize=7, fontweight="bold")
        ax.set_box_aspect(None, zoom=0.95)
    if entries:
        fig.legend(handles=[Line2D([], [], color=c, lw=1.5, label=k) for k, c in entries.items()],
                   loc="upper center", bbox_to_anchor=(0.5, 1 - (0.3 if title else 0) / height),
                   ncol=len(entries), fontsize=6)
    if title:
        fig.suptitle(title, y=0.995, va="top")
    return st.tag_source(fig, list({id(p[0]): p[0] for p in panels}.values()))


@st.styled
def spectrum_3d(ds, dofs: Sequence[str] = ("y2", "yb1"), fmax: float = 4.0,
                window: str | None = None, max_lines: int = 70, title: bool = True):
    """The paper's 3-D frequency spectrum, one 3-D panel per coordinate."""
    panels = [(ds, dof, dof) for dof in dofs]
    name = st.study_info(ds).get("name", st.parameter_name(ds))
    return _waterfall_figure(panels, fmax, window, max_lines,
                             f"3-D frequency spectra, study {name}, {st.omega_text(ds)}"
                             if title else None)


@st.styled
def spectrum_3d_omegas(datasets: Sequence, dof: str = "yb1", fmax: float = 4.0,
                       window: str | None = None, max_lines: int = 70, title: bool = True):
    """3-D frequency spectra of one coordinate, one panel per omega."""
    datasets = list(datasets)
    panels = [(ds, dof, f"{dof}, {st.omega_text(ds)}") for ds in datasets]
    name = st.study_info(datasets[0]).get("name", "")
    return _waterfall_figure(panels, fmax, window, max_lines,
                             f"3-D frequency spectra of {dof}, study {name}" if title else None)
