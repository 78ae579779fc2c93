"""cvbvs.plots: the figures of the replication, from the study datasets (never simulates).

Every figure function takes xarray Datasets in the layout of :mod:`cvbvs.pipeline.dataset` and returns
a :class:`matplotlib.figure.Figure` (made without pyplot); :func:`save` writes PNG + SVG.

=====================  ===========================================================
bifurcation            Poincare samples of y2, yb1 against the parameter (one omega)
bifurcation_omegas     the same at several omegas (Figs 9, 14, 19, 24)
spectrum_3d            waterfall of amplitude spectra, frequency / f x parameter
spectrum_map           the same as a log-amplitude heat map
four_panel             waveform, spectrum, phase diagram, Poincare map of one value
convergence            Fig. 3: responses for n = 1, 2, 3 and a convergence measure vs n
envelope               max_tau |y_b(x, tau)| along the beam, position of the maximum
=====================  ===========================================================

:func:`make_figure` (kind, datasets, out_stem) and :data:`PAPER_FIGURES` /
:func:`paper_figure` (fig03, fig05a, ...) are the entry points of the pipeline;
``python -m cvbvs.plots --help`` is the command line.
"""

from .bifurcation import bifurcation, bifurcation_omegas, poincare_points
from .convergence import convergence, convergence_measure
from .envelope import beam_displacement, envelope, envelope_of, peak_positions, positions
from .panels import four_panel, value_index
from .registry import (FIGURES, PAPER_FIGURES, dataset_path, load, make_figure, paper_figure,
                       paper_inputs)  # PAPER_FIGURES: from cvbvs.pipeline.figures
from .spectra import (amplitude_spectrum, spectra, spectrum_3d, spectrum_3d_omegas,
                      spectrum_map, spectrum_map_omegas)
from .style import label, save


__all__ = [
    "FIGURES", "PAPER_FIGURES", "amplitude_spectrum", "beam_displacement", "bifurcation",
    "bifurcation_omegas", "convergence", "convergence_measure", "dataset_path", "envelope",
    "envelope_of", "four_panel", "label", "load", "make_figure", "paper_figure",
    "paper_inputs", "peak_positions", "poincare_points", "positions", "save", "spectra",
    "spectrum_3d", "spectrum_3d_omegas", "spectrum_map", "spectrum_map_omegas",
    "value_index",
]
