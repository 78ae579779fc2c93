"""The cells of a regime map, one batch of them per job (issue 12, "store what is used").

A map cell is read for its motion label, period, lambda, status, spectral floor and
amplitude (:data:`cvbvs.analysis.regime_map.MAP_INPUTS`), never for its dense record.  So
the batch job of a ``map: true`` study simulates its points, gathers and analyses them in
the same process, and keeps only that: no per-value file, gathered or analysed dataset of a
map study is stored (the default config's maps hold 27 250 cells, ~100 kB of dense record
each), and no row pays a gather and an analysis job's start-up of its own.

The steps are the pipeline's own, in memory: each value's record as its per-value file
would give it back (:func:`~cvbvs.pipeline.pointfile.stored_point`), the gathered dataset
(:func:`~cvbvs.pipeline.gather.gather_records`), its analysis
(:func:`~cvbvs.analysis.study.analyse_study`) and the analysed file's content, merged as
the map reads them (:func:`~cvbvs.analysis.study.merge_analysed`).  Of what writing a
dataset to NetCDF and reading it back does, :func:`as_read_back` does what reaches the cells
(the ``history`` lines, NaN read back as the one NaN); :func:`map_cells_through_files` takes
the files' way, as the separate gather and analyse jobs do.  The two give the same cells
file, every value and attribute to the bit (tests/test_map_cells_memory.py; their
``ancillary_variables`` name only the variables kept: CF 3.4).
"""

from __future__ import annotations

import tempfile
from pathlib import Path

#: the names of the datasets on the way, as the files' way names its files (the cells keep
#: the analysed file's attribute ``gathered_dataset``)
GATHERED, ANALYSED = "gathered.nc", "analysed.nc"


def map_cells(records: list, parameter: str, study: dict):
    """What the regime map reads of the cells whose records are ``records`` (one batch of
    one omega, each value's (arrays, metadata) as
    :func:`~cvbvs.pipeline.pointfile.stored_point` gives them; ``study``: the gathered
    dataset's study record)."""
    from ..analysis.study import merge_analysed
    from .gather import gather_records

    gathered, analysed = _gather_and_analyse(gather_records(records, parameter, study),
                                             as_read_back)
    return _kept(merge_analysed(analysed, gathered, _map_inputs()))


def map_cells_through_files(point_files: list, parameter: str, study: dict, work: Path):
    """:func:`map_cells` of the per-value files ``point_files``, the gathered and analysed
    datasets written to the folder ``work`` and read back on the way (the reference)."""
    from ..analysis.study import open_analysed
    from .dataset import open_dataset, write_netcdf
    from .gather import study_dataset

    def through_file(ds, name, step):
        write_netcdf(ds, work / name, step=step)
        return open_dataset(work / name)

    _gather_and_analyse(study_dataset(point_files, parameter, study), through_file)
    return _kept(open_analysed(work / ANALYSED, _map_inputs()))


def as_read_back(ds, name: str, step: str):
    """``ds`` as :func:`~cvbvs.pipeline.dataset.write_netcdf` (``step``) writes it and
    :func:`~cvbvs.pipeline.dataset.open_dataset` reads it, in what reaches a map cell: the
    ``history`` line (its commit: the one ``ds`` records, read in this process moments ago,
    as the file's way reads it again)."""
    from .dataset import history

    out = ds.copy()
    out.attrs["history"] = history(ds.attrs, step, where=ds.attrs)
    return out


def _gather_and_analyse(gathered, store):
    """The gathered dataset and the analysed file's content as ``store(ds, name, step)``
    keeps and gives them back."""
    from ..analysis.study import analyse_study, analysed_file_content

    gathered = store(gathered, GATHERED, "gathered")
    analysis = analyse_study(gathered)
    return gathered, store(analysed_file_content(gathered, analysis, GATHERED), ANALYSED,
                           "analysed")


def _map_inputs():
    from ..analysis.regime_map import MAP_INPUTS

    return MAP_INPUTS


def _kept(cells):
    from ..analysis.regime_map import name_present_ancillaries

    name_present_ancillaries(cells)
    return cells


def write_map_cells(records: list, parameter: str, study: dict, out) -> Path:
    """Write the cells of ``records`` (:func:`map_cells`) to ``out``."""
    from .dataset import write_netcdf

    return write_netcdf(map_cells(records, parameter, study), out, step="map cells")


def write_map_cells_through_files(run_batch, parameter: str, study: dict, out) -> Path:
    """Run ``run_batch(folder)`` (it writes the batch's per-value files there and returns
    their paths), then write the cells to ``out`` (:func:`map_cells_through_files`); the
    folder is temporary, beside ``out``."""
    from .dataset import write_netcdf

    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(dir=out.parent, prefix=".cells-") as tmp:
        work = Path(tmp)
        cells = map_cells_through_files(run_batch(work), parameter, study, work)
    return write_netcdf(cells, out, step="map cells")
