"""Figure kinds, the paper's figures, and the driver a Snakemake rule calls.

* :data:`FIGURES` -- kind -> (function, arity): ``"one"`` takes one dataset, ``"many"`` a
  list (one per omega);
* :func:`make_figure` -- build one figure from datasets or NetCDF paths, optionally save it;
* :data:`PAPER_FIGURES` (from :mod:`cvbvs.pipeline.figures`) -- the paper's figure names
  (fig03, fig05a, ... fig24b_map) and the extra ones -> kind, input (study, omega) pairs;
* :func:`paper_figure` -- one named figure from its analysed datasets.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, Callable, Sequence

from . import style as st
from .bifurcation import bifurcation, bifurcation_omegas
from ..pipeline.figures import PAPER_FIGURES, dataset_path, paper_inputs  # noqa: F401
from .basin import basin_figure
from .continuation import continuation
from .convergence import convergence
from .envelope import envelope
from .orbits import orbits_figure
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
    "basin": (basin_figure, "one"),  # input: a slice of cvbvs.pipeline.basins
    # inputs: a continuation's folder (cvbvs.pipeline.orbits), then the sweeps it overlays
    "orbits": (orbits_figure, "folder"),
}


def load(path: str | Path):
    """An analysed study dataset, with the gathered one it analyses, read into memory (the
    files are closed again)."""
    from ..analysis.study import open_analysed

    return open_analysed(path)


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
    if arity == "folder":
        from ..pipeline.orbits import read_orbits

        orbits = read_orbits(datasets[0]) if isinstance(datasets[0], (str, Path)) \
            else datasets[0]
        datasets = datasets[1:]
    data = [_as_dataset(d) for d in datasets]
    if arity == "folder":
        fig = func(orbits, data, **options)
    elif arity == "one":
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


def paper_figure(name: str, inputs: str | Path | Sequence[str | Path] | None = None,
                 out_stem: str | Path | None = None,
                 formats: Sequence[str] = ("png", st.VECTOR_FORMAT), **overrides: Any):
    """Build (and save) one named figure of :data:`PAPER_FIGURES` from its input files (in
    the catalogue's order), or from the files under a root directory (default:
    ``results/analysed``)."""
    figure = PAPER_FIGURES[name]
    if inputs is None or isinstance(inputs, (str, Path)):
        inputs = paper_inputs(name, inputs)
    if len(inputs) != len(figure["inputs"]):
        raise ValueError(f"{name} reads {len(figure['inputs'])} datasets "
                         f"({figure['inputs']}), got {len(inputs)}")
    options = {k: v for k, v in figure["options"].items() if v is not None}
    options.update(overrides)
    return make_figure(figure["kind"], *inputs, out_stem=out_stem, formats=formats,
                       **options)
