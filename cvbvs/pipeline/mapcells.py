"""The cells of a regime map, one batch of them per job (issue 12, "store what is used").

A map cell is read for its motion label, period, lambda, status, spectral floor and
amplitude (:data:`cvbvs.analysis.regime_map.MAP_INPUTS`), never for its dense record.  So
the batch job of a ``map: true`` study simulates its points, gathers and analyses them in
the same process, and keeps only that: no per-value file, gathered or analysed dataset of a
map study is stored (the default config's maps hold 27 250 cells, ~100 kB of dense record
each), and no row pays a gather and an analysis job's start-up of its own.

The steps are the pipeline's own, files and all: the per-value files
(:func:`~cvbvs.pipeline.pointfile.write_point_npz`), the gathered dataset
(:func:`~cvbvs.pipeline.gather.study_dataset`, written and read back as NetCDF), its analysis
(:func:`~cvbvs.analysis.study.analyse_study`) and the analysed file, opened as the map
reads it (:func:`~cvbvs.analysis.study.open_analysed`) -- in a temporary folder.  The cells
are therefore the values the separate gather and analyse jobs gave, to the bit (their
``ancillary_variables`` name only the variables kept: CF 3.4).
"""

from __future__ import annotations

import tempfile
from pathlib import Path

GATHERED, ANALYSED = "gathered.nc", "analysed.nc"


def map_cells(point_files: list, parameter: str, study: dict, work: Path):
    """What the regime map reads of the cells whose per-value files are ``point_files``
    (one batch of one omega; ``study``: the gathered dataset's study record), the gathered
    and analysed datasets written to the folder ``work`` on the way."""
    from ..analysis.regime_map import MAP_INPUTS, name_present_ancillaries
    from ..analysis.study import analyse_study, analysed_file_content, open_analysed
    from .dataset import open_dataset, write_netcdf
    from .gather import study_dataset

    write_netcdf(study_dataset(point_files, parameter, study), work / GATHERED, step="gathered")
    gathered = open_dataset(work / GATHERED)
    analysis = analyse_study(gathered)
    write_netcdf(analysed_file_content(gathered, analysis, GATHERED), work / ANALYSED,
                 step="analysed")
    cells = open_analysed(work / ANALYSED, MAP_INPUTS)
    name_present_ancillaries(cells)
    return cells


def write_map_cells(run_batch, parameter: str, study: dict, out) -> Path:
    """Run ``run_batch(folder)`` (it writes the batch's per-value files there and returns
    their paths), then write the cells to ``out``; the folder is temporary, beside ``out``."""
    from .dataset import write_netcdf

    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(dir=out.parent, prefix=".cells-") as tmp:
        work = Path(tmp)
        cells = map_cells(run_batch(work), parameter, study, work)
    return write_netcdf(cells, out, step="map cells")
