"""A map's cells gathered and analysed in memory (cvbvs.pipeline.mapcells.map_cells, what
``cvbvs batch --cells`` runs) equal the cells the files' way gives (per-value files, the
gathered dataset written and read back, its analysis, the analysed file, open_analysed):
the cells files hold the same variables, dtypes, values to the bit and attributes (they
are the same bytes).

Both ways are fed the same runs (a batch's results are replayed), so that the wall times
they record (attribute ``kernel_seconds``) are the same too."""

import json

import netCDF4
import numpy as np
import pytest

from cvbvs import cli
from cvbvs.pipeline.config import check_config
from cvbvs.pipeline.jobs import BatchJob
from cvbvs.pipeline.studies import batch_job

SETTINGS = {"transient_periods": 20, "sampled_periods": 24, "steps_per_period": 128,
            "dense_per_period": 16, "dense_periods": 12, "lyapunov": True,
            "lyapunov_max_periods": 60}
#: a literal and a diagnostic row, each with a value whose motion is unbounded (the largest fp)
STUDIES = {
    "lit": {"profile": "literal", "parameter": "fp", "grid": {"values": [1e-3, 3e-2, 1e3]},
            "omegas": [11.0], "fixed": {"kbN": 1.045475e+12, "mu": 5.3e-2, "b": 0.25,
                                        "x0": 0.5}, "batch": 3, "map": True},
    "diag": {"profile": "diagnostic", "parameter": "fp",
             "grid": {"values": [1e-3, 3e-2, 1e3]}, "omegas": [38.7],
             "fixed": {"kbN": 1.045475e+12, "b": 0.25, "x0": 0.5}, "batch": 3, "map": True},
}


def batch(name: str):
    """The batch job and the study record of the one row of study ``name`` (as the
    workflow's map_cells rule passes them)."""
    study = check_config({"settings": SETTINGS, "studies": {name: STUDIES[name]}})[name]
    (points,) = study.batches(study.omegas[0]).values()
    return batch_job(points), {**study.to_dict(), "omegas": [study.omegas[0]]}


def cells_both_ways(name, tmp_path, monkeypatch, perturb=None):
    """The cells files of the batch of ``name``: (the files' way, in memory), from one run."""
    from cvbvs.pipeline.dataset import write_netcdf
    from cvbvs.pipeline.mapcells import map_cells_through_files

    job, study = batch(name)
    runs = list(job.run())
    monkeypatch.setattr(BatchJob, "run", lambda self: iter(runs))
    folder, new = tmp_path / f"{name}-points", tmp_path / f"{name}-memory.nc"
    assert cli.main(["batch", "-q", "--job", job.to_json(), "-o", str(folder)]) == 0
    files = sorted(folder.glob("*.npz"), key=lambda p: [k for k, _ in job.points].index(p.stem))
    work = tmp_path / f"{name}-work"
    work.mkdir()
    old = write_netcdf(map_cells_through_files(files, "fp", study, work),
                       tmp_path / f"{name}-files.nc", step="map cells")
    if perturb:
        perturb()
    assert cli.main(["batch", "-q", "--job", job.to_json(), "--cells", json.dumps(study),
                     "-o", str(new)]) == 0
    return old, new, runs


def differences(old, new) -> list:
    """Every difference between two NetCDF files as stored (no decoding): dimensions,
    variables (dtype, dimensions, bytes), attributes of both (_FillValue included)."""
    out = []
    with netCDF4.Dataset(old) as a, netCDF4.Dataset(new) as b:
        for ds in (a, b):
            ds.set_auto_maskandscale(False)
            ds.set_auto_chartostring(False)
        if {k: len(v) for k, v in a.dimensions.items()} != \
                {k: len(v) for k, v in b.dimensions.items()}:
            out.append(("dimensions", a.dimensions, b.dimensions))
        if list(a.variables) != list(b.variables):
            out.append(("variables", list(a.variables), list(b.variables)))
        for where, x, y in [("global", a, b)] + [(n, a[n], b[n]) for n in a.variables
                                                  if n in b.variables]:
            if x.ncattrs() != y.ncattrs():
                out.append((where, "attributes", x.ncattrs(), y.ncattrs()))
            for key in set(x.ncattrs()) & set(y.ncattrs()):
                u, v = np.asarray(x.getncattr(key)), np.asarray(y.getncattr(key))
                if u.dtype != v.dtype or u.shape != v.shape or u.tobytes() != v.tobytes():
                    out.append((where, key, u, v))
            if where != "global":
                layout = [(v.dtype, v.dimensions, v.filters(), v.chunking()) for v in (x, y)]
                if layout[0] != layout[1] or x[...].tobytes() != y[...].tobytes():
                    out.append((where, layout, x[...], y[...]))
    return out


@pytest.mark.parametrize("name", list(STUDIES))
def test_cells_in_memory_equal_the_cells_through_files(name, tmp_path, monkeypatch):
    from cvbvs.analysis.regime_map import MAP_INPUTS
    from cvbvs.pipeline.dataset import open_dataset

    old, new, runs = cells_both_ways(name, tmp_path, monkeypatch)
    assert [r.status for _, _, r in runs] == ["ok", "ok", "unbounded"]
    assert differences(old, new) == []
    assert old.read_bytes() == new.read_bytes()  # the same library writing the same content
    a, b = open_dataset(old), open_dataset(new)
    assert a.identical(b)
    assert set(MAP_INPUTS) <= set(b.data_vars)


def test_a_perturbed_value_is_a_difference(tmp_path, monkeypatch):
    """The comparison sees one value changed by one ulp (a test that can fail)."""
    def perturb():
        import cvbvs.pipeline.gather as gather

        original = gather._data_variables

        def nudged(*args, **kwargs):
            out = original(*args, **kwargs)
            dims, values = out["displacement_max"]
            values = values.copy()
            values[0, 0] = np.nextafter(values[0, 0], np.inf)
            return {**out, "displacement_max": (dims, values)}

        monkeypatch.setattr(gather, "_data_variables", nudged)

    old, new, _ = cells_both_ways("lit", tmp_path, monkeypatch, perturb)
    assert [d[0] for d in differences(old, new)] == ["displacement_max"]
