"""The one place that defines how cvbvs figures look.

* :data:`RC` -- matplotlib rcParams, applied only inside the figure functions
  (:func:`styled`), so importing cvbvs.plots never changes the caller's global state;
* sizes for a book page about 16 cm wide (:data:`FULL_WIDTH`);
* a colour per motion type (:func:`motion_colour`), read from a ``motion`` variable's
  ``flag_values`` / ``flag_meanings`` when the analysis has added one;
* :func:`label`, the axis label of a variable built from the dataset's ``long_name`` and
  ``units`` attributes, with a power-of-ten scale note (:func:`scale_axis`) instead of tick
  labels such as 0.000006.

Figures are :class:`matplotlib.figure.Figure` objects made without pyplot (no global figure
manager, no GUI backend needed); :func:`save` writes a PNG and a vector file.
"""

from __future__ import annotations

import functools
import json
import math
import textwrap
from pathlib import Path
from typing import Any, Iterable

import matplotlib as mpl
import numpy as np

from ..pipeline.dataset import format_number  # noqa: F401  (re-exported: file names of the pipeline)
from ..paper.vocabulary import (CHAOTIC, MATH_SYMBOLS, PARAMETER_EXPONENT, PERIOD_PREFIX,
                                QUASI_PERIODIC, UNBOUNDED, UNDECIDED, label_of_flag, period_of)
from matplotlib.figure import Figure
from matplotlib.ticker import Formatter

CM = 1 / 2.54
FULL_WIDTH = 16.0 * CM  #: book text width, inches
HALF_WIDTH = 7.8 * CM
DPI = 150
VECTOR_FORMAT = "svg"

RC: dict[str, Any] = {
    "font.size": 8,
    "axes.titlesize": 8,
    "axes.labelsize": 8,
    "xtick.labelsize": 7,
    "ytick.labelsize": 7,
    "legend.fontsize": 7,
    "legend.frameon": False,
    "legend.handletextpad": 0.3,
    "legend.borderaxespad": 0.3,
    "legend.columnspacing": 1.0,
    "figure.titlesize": 9,
    "axes.linewidth": 0.6,
    "lines.linewidth": 0.9,
    "lines.markersize": 3,
    "xtick.major.width": 0.6,
    "ytick.major.width": 0.6,
    "xtick.major.size": 2.5,
    "ytick.major.size": 2.5,
    "xtick.direction": "in",
    "ytick.direction": "in",
    "xtick.top": True,
    "ytick.right": True,
    "axes.grid": False,
    "axes.formatter.useoffset": False,
    "axes.formatter.limits": (-3, 4),
    "axes.formatter.use_mathtext": True,
    "mathtext.default": "regular",
    "savefig.dpi": DPI,
    "savefig.bbox": "tight",
    "savefig.pad_inches": 0.03,
    "svg.fonttype": "none",
    "svg.hashsalt": "cvbvs",  # the ids of markers and clips: from the figure, not random
    "pdf.fonttype": 42,
    "figure.dpi": DPI,
    "figure.constrained_layout.h_pad": 0.03,
    "figure.constrained_layout.w_pad": 0.03,
}

#: Powers of ten on the parameter axes (PARAMETER_EXPONENT, as the paper prints them) and
#: the mathtext symbols of coordinates and parameters: the paper's facts, from the vocabulary.
SYMBOLS = MATH_SYMBOLS

# --- motion types ----------------------------------------------------------------------------

_PERIOD_COLOURS = ["#1f77b4", "#2ca02c", "#ff7f0e", "#17becf", "#8c564b", "#e377c2",
                   "#bcbd22", "#393b79", "#637939", "#843c39"]
#: Colours and legend texts by motion label (the flag meanings of a dataset are converted
#: to labels first, see :func:`cvbvs.paper.vocabulary.label_of_flag`).
MOTION_COLOURS = {
    QUASI_PERIODIC: "#9467bd",
    CHAOTIC: "#d62728",
    UNBOUNDED: "#000000",
    UNDECIDED: "#a0a0a0",
}
MOTION_SHORT = {QUASI_PERIODIC: "QP", CHAOTIC: "chaos", UNBOUNDED: "unbounded",
                UNDECIDED: "undecided", "ok": "ok"}
UNBOUNDED_COLOUR = "#000000"
DOT_COLOUR = "#1a1a1a"


def motion_colour(meaning: str) -> str:
    """Colour of one motion type, a flag meaning or a label (period-k: one colour per k)."""
    label = label_of_flag(meaning)
    if label in MOTION_COLOURS:
        return MOTION_COLOURS[label]
    k = period_of(label)
    if k is not None:
        return _PERIOD_COLOURS[(k - 1) % len(_PERIOD_COLOURS)]
    return MOTION_COLOURS[UNDECIDED]


def motion_name(meaning: str) -> str:
    """Legend text of a motion type: period_3 -> P3, quasi_periodic -> QP ..."""
    label = label_of_flag(meaning)
    if label.startswith(PERIOD_PREFIX):
        return "P" + label[len(PERIOD_PREFIX):]
    return MOTION_SHORT.get(label, meaning.replace("_", " "))


def motion_of(ds) -> tuple[np.ndarray, dict[int, str]] | None:
    """Per-value motion codes and the code -> meaning map, or None without a ``motion``
    variable carrying ``flag_values`` and ``flag_meanings``."""
    if "motion" not in ds.variables:
        return None
    var = ds["motion"]
    values = var.attrs.get("flag_values")
    meanings = var.attrs.get("flag_meanings")
    if values is None or meanings is None:
        return None
    values = np.atleast_1d(np.asarray(values)).astype(int).tolist()
    meanings = str(meanings).split()
    if len(values) != len(meanings):
        return None
    codes = np.asarray(var.values)
    return codes, dict(zip(values, meanings))


def unbounded_mask(ds) -> np.ndarray:
    """True for values that did not stay bounded (``status`` 1, or motion ``unbounded``)."""
    p = parameter_name(ds)
    n = ds.sizes[p]
    mask = np.zeros(n, dtype=bool)
    if "status" in ds.variables:
        mask |= np.asarray(ds["status"].values) != 0
    mot = motion_of(ds)
    if mot is not None:
        codes, meaning = mot
        mask |= np.array([meaning.get(int(c), "") == "unbounded" if np.isfinite(c) else False
                          for c in codes.astype(float)])
    return mask


# --- dataset helpers -------------------------------------------------------------------------

def parameter_name(ds) -> str:
    """The swept parameter (the study's coordinate)."""
    name = ds.attrs.get("parameter")
    if name and name in ds.dims:
        return name
    for dim in ds["poincare_displacement"].dims:
        if dim not in ("period", "dof", "sample", "tau"):
            return dim
    raise ValueError("dataset has no parameter dimension")


def study_info(ds) -> dict[str, Any]:
    try:
        return json.loads(ds.attrs.get("study", "{}"))
    except (TypeError, ValueError):
        return {}


def settings(ds) -> dict[str, Any]:
    try:
        return json.loads(ds.attrs.get("settings", "{}"))
    except (TypeError, ValueError):
        return {}


def omega_of(ds) -> float:
    return float(ds.attrs.get("omega", np.nan))


def omega_text(ds) -> str:
    return rf"$\omega$ = {omega_of(ds):g}"


def value_text(ds, index: int, digits: int = 6) -> str:
    """'kbN = 55.96 x 10^10' for the ``index``-th value of the study."""
    p = parameter_name(ds)
    x = float(ds[p].values[index])
    k = PARAMETER_EXPONENT.get(p, None)
    if k is None:
        k = exponent_for(ds[p].values)
    sym = SYMBOLS.get(p, p)
    if p == "n_modes":
        return f"{sym} = {int(x)}"
    mant = f"{x / 10.0**k:.{digits}g}"
    return f"{sym} = {mant}" + (rf"$\times10^{{{k}}}$" if k else "")


# --- labels and scales -----------------------------------------------------------------------

def exponent_for(values: Iterable[float] | np.ndarray) -> int:
    """Power of ten k such that the largest |value| / 10^k lies in [1, 10) (0 when the values
    are already of order one, between 0.01 and 1000)."""
    a = np.abs(np.asarray(values, dtype=float))
    a = a[np.isfinite(a)]
    if a.size == 0 or a.max() == 0:
        return 0
    big = a.max()
    if 1e-2 <= big < 1e3:
        return 0
    return int(math.floor(math.log10(big)))


def scale_note(exponent: int, units: str = "1") -> str:
    """The journal way: ' ($10^{-6}$)', ' ($10^{-6}$ m)', ' (m)' or '' (dimensionless,
    unscaled) -- the values are shown in units of the factor."""
    u = "" if units in ("1", "", None) else str(units)
    s = rf"$10^{{{exponent}}}$" if exponent else ""
    inner = " ".join(t for t in (s, u) if t)
    return f" ({inner})" if inner else ""


#: variables drawn as the time-derivative of their coordinate, and the time-like ones
_RATES = ("velocity", "poincare_velocity")
_TIMES = ("tau", "dense_time", "poincare_time")


def symbol(var: str, dof: str | None = None) -> str | None:
    """The typeset symbol of a variable (of one generalised coordinate), or None:
    ('displacement', 'y2') -> '$y_2$', ('velocity', 'yb1') -> '$\\dot{y}_{b1}$',
    'kbN' -> '$k_{bN}$', 'dense_time' -> '$\\tau$'."""
    if var in _TIMES:
        return r"$\tau$"
    if dof is None:
        return SYMBOLS.get(var)
    sub = dof[1:] if dof.startswith("y") else None
    if not sub:
        return None
    head = r"\dot{y}" if var in _RATES else "y"
    return f"${head}_{sub}$" if len(sub) == 1 else f"${head}_{{{sub}}}$"


def label(ds, var: str, dof: str | None = None, exponent: int = 0, short: bool = False,
          wrap: int | None = 46) -> str:
    """Axis label of ``var`` (a data variable or coordinate of ``ds``) from its attributes.

    A variable with a symbol (:func:`symbol`) is labelled by it: "$y_2$ ($10^{-6}$)".
    Otherwise ``long_name`` and ``units`` come from the dataset; ``dof`` prefixes the coordinate's name
    (y2, yb1 ...); ``exponent`` adds the power-of-ten note of a scaled axis; ``short`` keeps
    the part of the long name before its first top-level comma, " sampled" or " =" (for
    small panels); ``wrap`` breaks lines longer than that many characters (never inside
    parentheses)."""
    attrs = ds[var].attrs if var in ds.variables else {}
    long_name = str(attrs.get("long_name", var))
    units = str(attrs.get("units", "1"))
    typeset = symbol(var, dof)
    if typeset:  # a symbol and its scale and units, as a journal prints an axis
        return typeset + scale_note(exponent, units)
    if short:
        long_name = short_name(long_name)
    head = f"{dof}: {long_name}" if dof else long_name
    return wrap_text(head + scale_note(exponent, units), wrap)


def short_name(long_name: str) -> str:
    """The head of a long name: up to its first comma outside parentheses, " sampled" or
    " ="."""
    depth = 0
    for i, ch in enumerate(long_name):
        depth += ch == "("
        depth -= ch == ")"
        if ch == "," and depth == 0:
            long_name = long_name[:i]
            break
    return long_name.split(" sampled")[0].split(" =")[0].strip()


def symbol_name(ds, var: str) -> str:
    """The symbol a long name defines ('... kbN = kb2 L^2/...' -> 'kbN'), else ``var``."""
    long_name = str(ds[var].attrs.get("long_name", var)) if var in ds.variables else var
    head = long_name.split(" =")[0].split()
    return head[-1] if " =" in long_name and head else var


def wrap_text(text: str, width: int | None) -> str:
    """Break ``text`` at spaces into lines of at most ``width`` characters, keeping
    parenthesised groups and the scale note ``[...]`` whole."""
    if not width or len(text) <= width:
        return text
    protected, depth = [], 0
    for ch in text:
        depth += ch in "(["
        depth -= ch in ")]"
        protected.append("\u00a0" if ch == " " and depth > 0 else ch)
    lines = textwrap.wrap("".join(protected), width, break_long_words=False,
                          break_on_hyphens=False)
    return "\n".join(lines).replace("\u00a0", " ")


def parameter_label(ds, wrap: int | None = 60, short: bool = False) -> str:
    p = parameter_name(ds)
    k = parameter_exponent(ds)
    return label(ds, p, exponent=k, wrap=wrap, short=short)


def parameter_exponent(ds) -> int:
    p = parameter_name(ds)
    if p in PARAMETER_EXPONENT:
        return PARAMETER_EXPONENT[p]
    return exponent_for(ds[p].values)


def scale_axis(axis, exponent: int) -> None:
    """Tick labels of ``axis`` (ax.xaxis, ax.yaxis, ax.zaxis) in units of 10^exponent, with as
    many decimals as the tick spacing needs; the data stay as they are (the label carries
    the note, see :func:`label`)."""
    axis.set_major_formatter(ScaledFormatter(10.0 ** exponent))


class ScaledFormatter(Formatter):
    """Ticks divided by ``factor``, printed with the fewest decimals that tell them apart."""

    def __init__(self, factor: float = 1.0):
        self.factor = factor
        self.decimals = 2

    def set_locs(self, locs):
        super().set_locs(locs)
        v = np.asarray(locs, dtype=float) / self.factor
        v = v[np.isfinite(v)]
        if v.size < 2:
            return
        step = np.min(np.diff(np.unique(v))) if np.unique(v).size > 1 else abs(v[0]) or 1.0
        for d in range(0, 13):
            if np.all(np.abs(np.round(v, d) - v) <= 1e-6 * step):
                break
        self.decimals = d

    def __call__(self, x, pos=None):
        v = x / self.factor
        text = f"{v:.{self.decimals}f}"
        if float(text) == 0.0:
            text = "0" if self.decimals == 0 else f"{0:.{self.decimals}f}"
        return text.replace("-", "\u2212")


def panel_letter(ax, text: str, loc: str = "left") -> None:
    """The panel's letter (and tag) as a small bold title above its top-left corner."""
    ax.set_title(text, loc="right" if "right" in loc else "left", fontsize=7,
                 fontweight="bold", pad=2)


# --- figures ---------------------------------------------------------------------------------

def styled(func):
    """Run a figure function with :data:`RC` in force (text and lines take their sizes when
    they are created)."""

    @functools.wraps(func)
    def wrapper(*args, **kwargs):
        with mpl.rc_context(RC):
            return func(*args, **kwargs)

    return wrapper


def new_figure(width: float = FULL_WIDTH, height: float = FULL_WIDTH * 0.6,
               layout: str | None = "constrained") -> Figure:
    """A pyplot-free figure (no GUI backend; savefig uses Agg / the vector backends)."""
    return Figure(figsize=(width, height), layout=layout, dpi=DPI)


def save(fig: Figure, stem: str | Path, formats: Iterable[str] = ("png", VECTOR_FORMAT),
         dpi: int = DPI) -> list[Path]:
    """Write ``fig`` as ``stem``.png and ``stem``.svg (or the given formats); returns the
    paths.  Parent folders are created."""
    stem = Path(stem)
    if stem.suffix.lower() in (".png", ".svg", ".pdf"):
        stem = stem.with_suffix("")
    stem.parent.mkdir(parents=True, exist_ok=True)
    out = []
    with mpl.rc_context(RC):
        for fmt in formats:
            path = stem.with_name(f"{stem.name}.{fmt}")
            fig.savefig(path, format=fmt, dpi=dpi, metadata=_metadata(fig, fmt))
            out.append(path)
    return out


def _metadata(fig: Figure, fmt: str) -> dict[str, str | None] | None:
    """The file's metadata: the studies it shows (:func:`tag_source`), and no date in the
    vector formats (matplotlib writes the time of saving there unless told not to, so the
    same figure drawn twice gave two different files)."""
    info = getattr(fig, "cvbvs_source", None)
    if fmt == "png":  # no date by default
        return {"Description": info} if info else None
    if fmt == "svg":
        return {"Date": None, **({"Description": info} if info else {})}
    if fmt == "pdf":
        return {"CreationDate": None, **({"Subject": info} if info else {})}
    return None


def tag_source(fig: Figure, datasets) -> Figure:
    """Record which studies (name, omega, git commit) a figure shows, for the file metadata."""
    parts = []
    for ds in datasets:
        parts.append(f"{study_info(ds).get('name', '?')} omega={ds.attrs.get('omega', '?')} "
                     f"commit={ds.attrs.get('git_commit', '?')}")
    fig.cvbvs_source = "cvbvs figure from " + "; ".join(parts)
    return fig
