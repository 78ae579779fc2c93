"""Figure kinds, the paper's figures, and the driver a Snakemake rule calls.

* :data:`FIGURES` -- kind -> (function, arity): ``"one"`` takes one dataset, ``"many"`` a
  list (one per omega);
* :func:`make_figure` -- build one figure from datasets or NetCDF paths, optionally save it;
* :data:`PAPER_FIGURES` -- the paper's figure names (fig03, fig05a, ... fig24b_map) and the
  extra ones (envelopes, all-omega diagrams) -> kind, input (study, omega) pairs, options;
* :func:`paper_figure` -- one named figure from the datasets under ``results/datasets``.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, Callable, Sequence

from . import style as st
from .bifurcation import bifurcation, bifurcation_omegas
from .continuation import continuation
from .convergence import convergence
from .envelope import envelope
from .panels import four_panel
from .regime_map import regime_map_figure
from .spectra import spectrum_3d, spectrum_3d_omegas, spectrum_map, spectrum_map_omegas

FIGURES: dict[str, tuple[Callable, str]] = {
    "bifurcation": (bifurcation, "one"),
    "bifurcation_omegas": (bifurcation_omegas, "many"),
    "spectrum_3d": (spectrum_3d, "one"),
    "spectrum_3d_omegas": (spectrum_3d_omegas, "many"),
    "spectrum_map": (spectrum_map, "one"),
    "spectrum_map_omegas": (spectrum_map_omegas, "many"),
    "four_panel": (four_panel, "one"),
    "convergence": (convergence, "one"),
    "envelope": (envelope, "one"),
    "regime_map": (regime_map_figure, "one"),  # input: a map of cvbvs.analysis.regime_map
    "continuation": (continuation, "many"),   # inputs: the -up and -down datasets
}


def load(path: str | Path):
    """A study dataset read into memory (the file is closed again)."""
    import xarray as xr

    with xr.open_dataset(path) as ds:
        return ds.load()


def _as_dataset(obj):
    return load(obj) if isinstance(obj, (str, Path)) else obj


def make_figure(kind: str, *datasets, out_stem: str | Path | None = None,
                formats: Sequence[str] = ("png", st.VECTOR_FORMAT), dpi: int = st.DPI,
                **options: Any):
    """Build the figure ``kind`` from ``datasets`` (xarray Datasets or NetCDF paths) and
    save it as ``out_stem``.png/.svg when given (``dpi`` for the PNG).  Returns the
    Figure."""
    try:
        func, arity = FIGURES[kind]
    except KeyError:
        raise KeyError(f"unknown figure kind {kind!r}; known: {sorted(FIGURES)}") from None
    if len(datasets) == 1 and isinstance(datasets[0], (list, tuple)):
        datasets = tuple(datasets[0])
    data = [_as_dataset(d) for d in datasets]
    if arity == "one":
        if len(data) != 1:
            raise ValueError(f"{kind} takes one dataset, got {len(data)}")
        fig = func(data[0], **options)
    else:
        if not data:
            raise ValueError(f"{kind} needs at least one dataset")
        fig = func(data, **options)
    if out_stem is not None:
        st.save(fig, out_stem, formats, dpi=dpi)
    return fig


def _paper(kind, inputs, caption, **options):
    return {"kind": kind, "inputs": list(inputs), "options": options, "caption": caption}


def _build_paper_figures() -> dict[str, dict[str, Any]]:
    figs: dict[str, dict[str, Any]] = {
        "fig03": _paper("convergence", [("convergence", 1.95)],
                        "Fig. 3: responses of y2 and yb for n = 1, 2, 3, convergence to the "
                        "largest n and against the extrapolated limit"),
    }
    bif = {  # figure number at omega = 1.95, figure number of the two other speeds
        "kbN": (5, 9, (1.58, 3.15)), "mu": (10, 14, (1.15, 3.15)),
        "fp": (15, 19, (1.15, 3.15)), "dx": (20, 24, (1.07, 2.98)),
    }
    for study, (n1, n2, others) in bif.items():
        one = [(study, 1.95)]
        two = [(study, w) for w in others]
        figs[f"fig{n1:02d}a"] = _paper("bifurcation", one,
                                       f"Fig. {n1}(a): bifurcation diagrams of y2, yb1 ({study})")
        figs[f"fig{n1:02d}b"] = _paper("spectrum_3d", one,
                                       f"Fig. {n1}(b): 3-D frequency spectra ({study})")
        figs[f"fig{n1:02d}b_map"] = _paper("spectrum_map", one,
                                           f"Fig. {n1}(b) as heat maps ({study})")
        figs[f"fig{n2:02d}a"] = _paper("bifurcation_omegas", two,
                                       f"Fig. {n2}(a1, a2): bifurcation diagrams of yb1 "
                                       f"({study})", dofs=["yb1"])
        figs[f"fig{n2:02d}b"] = _paper("spectrum_3d_omegas", two,
                                       f"Fig. {n2}(b1, b2): 3-D spectra of yb1 ({study})",
                                       dof="yb1")
        figs[f"fig{n2:02d}b_map"] = _paper("spectrum_map_omegas", two,
                                           f"Fig. {n2}(b) as heat maps ({study})", dof="yb1")
        allw = sorted(set(others) | {1.95})
        figs[f"{study}_omegas"] = _paper("bifurcation_omegas", [(study, w) for w in allw],
                                         f"Bifurcation diagrams of y2, yb1 at every omega "
                                         f"({study})", dofs=["y2", "yb1"])
        figs[f"{study}_envelope"] = _paper("envelope", one,
                                           f"Displacement along the beam ({study})")
    examples = {
        "kbN": [(6, 55.955e10, "quasi-periodic"), (7, 103.075e10, "chaotic"),
                (8, 176.7e10, "period-2 (value of the body text)")],
        "mu": [(11, 3.45e-2, "quasi-periodic"), (12, 5.573e-2, "period-3"),
               (13, 6.847e-2, "chaotic")],
        "fp": [(16, 0.926e-2, "period-1"), (17, 1.388e-2, "quasi-periodic"),
               (18, 2.609e-2, "chaotic")],
        "dx": [(21, -0.367, "quasi-periodic"), (22, -0.117, "period-3"),
               (23, -0.083, "chaotic")],
    }
    for study, rows in examples.items():
        src = [(f"examples-{study}", 1.95)]
        for num, value, claim in rows:
            figs[f"fig{num:02d}"] = _paper("four_panel", src,
                                           f"Fig. {num}: {study} = {value:g}, paper: {claim}",
                                           value=value)
        figs[f"examples_{study}_envelope"] = _paper(
            "envelope", src, f"Displacement along the beam at the example points ({study})",
            indices=None, count=4)
    figs["fig08_caption"] = _paper("four_panel", [("examples-kbN", 1.95)],
                                   "Fig. 8 at the caption's kbN = 17.67e10", value=17.67e10)
    # Our extensions at omega = 1.95: the diagnostic profile, and the kbN sweep under other
    # readings of the paper (config/config.yaml, "Extensions").
    extensions = {
        "diag-kbN": "diagnostic profile (not a reading of the paper), kbN sweep",
        "diag-fp": "diagnostic profile (not a reading of the paper), fp sweep",
        "kbN-eq7": "kbN sweep with the cubic term as Eq. 7 prints it",
        "kbN-gravity-full": "kbN sweep with gravity also on the vehicle masses",
        "kbN-light-beam": "kbN sweep with A = 0.77 m^2 (light-beam profile)",
    }
    for study, what in extensions.items():
        src = [(study, 1.95)]
        figs[f"{study}_bifurcation"] = _paper("bifurcation", src,
                                              f"Bifurcation diagrams of y2, yb1: {what}",
                                              lyapunov=True)
        figs[f"{study}_spectrum_map"] = _paper("spectrum_map", src,
                                               f"Frequency spectra as heat maps: {what}")
    return figs


PAPER_FIGURES: dict[str, dict[str, Any]] = _build_paper_figures()


def dataset_path(root: str | Path, study: str, omega: float) -> Path:
    """The pipeline's file of one study and omega: ``root/study/omega<omega>.nc``."""
    return Path(root) / study / f"omega{st.format_number(omega)}.nc"


def paper_inputs(name: str, root: str | Path = "results/datasets") -> list[Path]:
    """The dataset files the named figure reads (for a Snakemake rule's input)."""
    spec = PAPER_FIGURES[name]
    return [dataset_path(root, s, w) for s, w in spec["inputs"]]


def paper_figure(name: str, root: str | Path = "results/datasets",
                 out_stem: str | Path | None = None,
                 formats: Sequence[str] = ("png", st.VECTOR_FORMAT), **overrides: Any):
    """Build (and save) one named figure of :data:`PAPER_FIGURES`."""
    spec = PAPER_FIGURES[name]
    options = {k: v for k, v in spec["options"].items() if v is not None}
    options.update(overrides)
    return make_figure(spec["kind"], *paper_inputs(name, root), out_stem=out_stem,
                       formats=formats, **options)
