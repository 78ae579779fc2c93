"""Where along the bridge the displacement peaks.

From the dense modal record, y_b(x, tau) = sum_r sin(r pi x) y_br(tau) over each value's own
modes (a convergence study pads the missing modes with NaN; they are left out).  The envelope
max_tau |y_b(x, tau)| and the extremes min_tau / max_tau y_b(x, tau) are drawn along
x in [0, 1] for representative values of a study, with the position of the maximum (refined
beyond the grid) and midspan marked; a second panel shows that position against the
parameter for every bounded value.  The abstract claims the maximum is not at the centre.
"""

from __future__ import annotations

import json
from typing import Sequence

import numpy as np

from . import style as st

ABOUT = ("total", "static", "mean")


def modal_record(ds, index: int) -> np.ndarray:
    """(time, n) modal coordinates yb1..ybn of value ``index`` (padding dropped)."""
    p = st.parameter_name(ds)
    dofs = [str(d) for d in ds["dof"].values]
    cols = [j for j, d in enumerate(dofs) if d.startswith("yb")]
    q = ds["displacement"].isel({p: index}).values[:, cols].astype(float)
    n = n_modes_of(ds, index, q)
    return q[:, :n]


def n_modes_of(ds, index: int, q: np.ndarray | None = None) -> int:
    """The number of modes of value ``index``: the parameter in a convergence study, else the
    count of modal columns that are not padding."""
    p = st.parameter_name(ds)
    if p == "n_modes":
        return int(ds[p].values[index])
    if q is None:
        dofs = [str(d) for d in ds["dof"].values]
        cols = [j for j, d in enumerate(dofs) if d.startswith("yb")]
        q = ds["displacement"].isel({p: index}).values[:, cols]
    finite = np.isfinite(q).any(axis=0)
    return int(np.flatnonzero(finite).max() + 1) if finite.any() else 0


def _static_modes(ds, index, n):
    p = st.parameter_name(ds)
    if "q_static" not in ds:
        return np.zeros(n)
    qs = ds["q_static"].isel({p: index}).values.astype(float)[2:2 + n]
    return np.nan_to_num(qs)


def beam_displacement(ds, index: int, x: np.ndarray, about: str = "total") -> np.ndarray:
    """y_b(x, tau), shape (time, x).  ``about``: ``total`` (as recorded), ``static`` (minus
    the static equilibrium shape), ``mean`` (minus the time mean at each x)."""
    q = _modal_about(ds, index, about)
    n = q.shape[1]
    phi = np.sin(np.pi * np.outer(np.arange(1, n + 1), np.asarray(x, dtype=float)))
    return q @ phi


def _modal_about(ds, index: int, about: str) -> np.ndarray:
    """The modal record of value ``index`` (time, mode), measured from what ``about`` says."""
    q = modal_record(ds, index)
    if about == "static":
        return q - _static_modes(ds, index, q.shape[1])[None, :]
    if about == "mean":
        return q - q.mean(axis=0, keepdims=True)
    if about != "total":
        raise ValueError(f"about must be one of {ABOUT}")
    return q


def envelope_of(ds, index: int, nx: int = 401, about: str = "total") -> dict:
    """Envelope of value ``index``: x, max|y_b|, min and max over tau, and the position and
    value of the maximum of max|y_b| (refined between grid points)."""
    x = np.linspace(0.0, 1.0, nx)
    y = beam_displacement(ds, index, x, about)
    absmax = np.abs(y).max(axis=0)
    j = int(np.argmax(absmax))
    x_peak, peak = _refine(ds, index, x, j, about, absmax[j])
    return {"x": x, "absmax": absmax, "min": y.min(axis=0), "max": y.max(axis=0),
            "x_peak": x_peak, "peak": peak}


def _refine(ds, index, x, j, about, value):
    from scipy.optimize import minimize_scalar

    lo, hi = x[max(j - 1, 0)], x[min(j + 1, x.size - 1)]
    if hi <= lo:
        return float(x[j]), float(value)
    q = _modal_about(ds, index, about)
    r = np.arange(1, q.shape[1] + 1)

    def neg(xx):
        return -np.abs(q @ np.sin(np.pi * r * xx)).max()

    res = minimize_scalar(neg, bounds=(lo, hi), method="bounded",
                          options={"xatol": 1e-7})
    if res.success and -res.fun >= value:
        return float(res.x), float(-res.fun)
    return float(x[j]), float(value)


def positions(ds, index: int) -> dict[str, float]:
    """Vehicle (b) and exciter (x0) positions of value ``index``, as far as the dataset tells
    (a dx sweep moves them according to the profile's option dx_moves)."""
    p = st.parameter_name(ds)
    try:
        first = json.loads(ds.attrs.get("coefficients_first_value", "{}"))
    except ValueError:
        first = {}
    fixed = st.study_info(ds).get("fixed", {})
    b = fixed.get("b", first.get("b"))
    x0 = fixed.get("x0", first.get("x0"))
    value = float(ds[p].values[index])
    if p == "b":
        b = value
    elif p == "x0":
        x0 = value
    elif p == "dx":
        moves = _dx_moves(ds)
        if moves == "vehicle" and x0 is not None:
            b = x0 + value
        elif moves == "exciter" and b is not None:
            x0 = b - value
        elif moves == "both":
            b, x0 = 0.5 + value / 2, 0.5 - value / 2
        else:
            b = x0 = None
    out = {}
    if b is not None:
        out["vehicle"] = float(b)
    if x0 is not None:
        out["exciter"] = float(x0)
    return out


def _dx_moves(ds) -> str:
    text = ds.attrs.get("profile", "")
    try:
        import yaml

        prof = yaml.safe_load(text) or {}
        return str(prof.get("options", {}).get("dx_moves", "vehicle"))
    except Exception:  # noqa: BLE001 -- a profile we cannot read: the documented default
        return "vehicle"


def representative(ds, count: int = 4) -> list[int]:
    """Up to ``count`` bounded values spread evenly over the study."""
    bad = st.unbounded_mask(ds)
    good = np.flatnonzero(~bad)
    if good.size <= count:
        return good.tolist()
    pick = np.round(np.linspace(0, good.size - 1, count)).astype(int)
    return good[np.unique(pick)].tolist()


_POS_STYLE = {"vehicle": dict(marker="^", color="tab:green"),
              "exciter": dict(marker="v", color="tab:purple")}


@st.styled
def envelope(ds, values: Sequence[float] | None = None, indices: Sequence[int] | None = None,
             count: int = 4, nx: int = 401, about: str = "total", extremes: bool = True,
             summary: bool = True, title: bool = True):
    """Envelopes along the beam for representative values (``values`` on the parameter
    coordinate, ``indices``, or ``count`` spread over the study), and (``summary``) the
    position of the maximum against the parameter for every bounded value."""
    from .panels import value_index

    p = st.parameter_name(ds)
    if indices is None:
        indices = [value_index(ds, v) for v in values] if values is not None \
            else representative(ds, count)
    indices = list(indices)
    show_summary = summary and ds.sizes[p] > 1
    fig = st.new_figure(st.FULL_WIDTH, 3.0)
    if show_summary:
        ax, bx = fig.subplots(1, 2, width_ratios=[1.5, 1])
    else:
        ax, bx = fig.subplots(1, 1), None
    envs = [envelope_of(ds, i, nx, about) for i in indices]
    allv = np.concatenate([np.concatenate([e["absmax"], e["min"], e["max"]]) for e in envs]) \
        if envs else np.zeros(1)
    k = st.exponent_for(allv)
    colours = [f"C{j % 10}" for j in range(len(indices))]
    for i, e, colour in zip(indices, envs, colours):
        line, = ax.plot(e["x"], e["absmax"], color=colour, lw=1.1,
                        label=st.value_text(ds, i))
        line.set_gid(f"absmax:{i}")
        if extremes:
            ax.fill_between(e["x"], e["min"], e["max"], color=colour, alpha=0.12, lw=0)
            for key in ("min", "max"):
                ln, = ax.plot(e["x"], e[key], color=colour, lw=0.4, ls=":")
                ln.set_gid(f"{key}:{i}")
        mk, = ax.plot([e["x_peak"]], [e["peak"]], marker="*", ms=7, color=colour,
                      mec="black", mew=0.4, ls="none")
        mk.set_gid(f"peak:{i}")
    mid = ax.axvline(0.5, color="0.4", lw=0.6, ls="--", label="midspan")
    mid.set_gid("midspan")
    _mark_positions(ax, ds, indices, colours)
    ax.set_xlim(0, 1)
    ax.set_xlabel("position along the beam x / L")
    what = {"total": "", "static": " minus static", "mean": " minus mean"}[about]
    units = ds["displacement"].attrs.get("units", "1")
    ax.set_ylabel(st.wrap_text("beam displacement $y_b(x,\\tau)$ / L" + what
                               + st.scale_note(k, units), 30))
    st.scale_axis(ax.yaxis, k)
    handles, labels = ax.get_legend_handles_labels()
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    handles += [Line2D([], [], color="0.3", lw=1.1), Line2D([], [], ls="none", marker="*",
                                                             ms=7, color="0.6", mec="black",
                                                             mew=0.4)]
    labels += ["max$_\\tau|y_b|$", "its maximum"]
    if extremes:
        handles.append(Patch(color="0.3", alpha=0.15, lw=0))
        labels.append("min$_\\tau$ .. max$_\\tau$ $y_b$")
    fig.legend(handles, labels, loc="outside lower center", fontsize=6,
               ncol=min(len(handles), 5))
    st.panel_letter(ax, "(a)")
    if bx is not None:
        draw_peak_positions(bx, ds, nx, about)
        st.panel_letter(bx, "(b) position of the maximum")
    if title:
        name = st.study_info(ds).get("name", p)
        fig.suptitle(f"Displacement along the beam, study {name}, {st.omega_text(ds)}")
    return st.tag_source(fig, [ds])


def _mark_positions(ax, ds, indices, colours):
    """Vehicle and exciter positions as triangles on the x axis: grey when every shown value
    has them at the same place, else in the colour of each value."""
    trans = ax.get_xaxis_transform()
    pos = [positions(ds, i) for i in indices]
    labelled = set()
    for what in ("vehicle", "exciter"):
        xs = [d[what] for d in pos if what in d]
        if not xs:
            continue
        same = np.allclose(xs, xs[0])
        for d, colour in zip(pos[:1] if same else pos, colours):
            if what not in d:
                continue
            style = dict(_POS_STYLE[what])
            if not same:
                style["color"] = colour
            ln, = ax.plot([d[what]], [0.025], ls="none", ms=5, transform=trans,
                          clip_on=False, mec="black", mew=0.4,
                          label=None if what in labelled else what, **style)
            ln.set_gid(f"position:{what}")
            labelled.add(what)


def peak_positions(ds, nx: int = 201, about: str = "total"):
    """(parameter values, x of the maximum of max|y_b|) for every value (NaN if unbounded)."""
    p = st.parameter_name(ds)
    bad = st.unbounded_mask(ds)
    xs = np.full(ds.sizes[p], np.nan)
    for i in range(ds.sizes[p]):
        if bad[i]:
            continue
        q = modal_record(ds, i)
        if q.size == 0 or not np.all(np.isfinite(q)):
            continue
        xs[i] = envelope_of(ds, i, nx, about)["x_peak"]
    return ds[p].values.astype(float), xs


def draw_peak_positions(ax, ds, nx: int = 201, about: str = "total"):
    xv, xs = peak_positions(ds, nx, about)
    line, = ax.plot(xv, xs, "o-", ms=2.5 if xv.size <= 40 else 1.5, lw=0.6, color="black",
                    label="max of max$_\\tau|y_b|$")
    line.set_gid("peak_positions")
    ax.axhline(0.5, color="0.4", lw=0.6, ls="--", label="midspan")
    pos = [positions(ds, i) for i in range(xv.size)]
    for what in ("vehicle", "exciter"):
        ys = np.array([d.get(what, np.nan) for d in pos])
        if np.isfinite(ys).any():
            ax.plot(xv, ys, lw=0.8, color=_POS_STYLE[what]["color"], label=what)
    ax.set_ylim(0, 1)
    ax.set_ylabel("x / L of the maximum")
    kp = st.parameter_exponent(ds)
    ax.set_xlabel(st.label(ds, st.parameter_name(ds), exponent=kp, short=True, wrap=34))
    st.scale_axis(ax.xaxis, kp)
    ax.legend(loc="best", fontsize=6)
