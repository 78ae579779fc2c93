"""Every kind of NetCDF file cvbvs writes passes compliance-checker cf:1.8 with no error or
warning, and the CF encoding changes no value.

The point file here; the gathered, analysed, map and continuation datasets of a real run in
tests/test_pipeline_maps.py (test_every_netcdf_file_of_a_run_is_cf), which has them all.
"""

import numpy as np
import pytest
import xarray as xr

from cf_check import cf_problems
from cvbvs import simulate
from cvbvs.pipeline.dataset import cf_encode, point_dataset, write_netcdf


@pytest.fixture(scope="module")
def point(tmp_path_factory):
    result = simulate("literal", transient_periods=2, sampled_periods=4, dense_periods=2)
    path = write_netcdf(point_dataset(result), tmp_path_factory.mktemp("cf") / "p.nc",
                        step="cvbvs point")
    return result, path


def test_a_point_file_is_cf(point):
    assert cf_problems(point[1]) == []


def test_the_encoding_keeps_every_value_and_the_names(point):
    result, path = point
    with xr.open_dataset(path) as ds:
        assert list(ds["dof"].values) == ["y1", "y2", "yb1", "yb2", "yb3", "yb4"][:ds.sizes["dof"]]
        assert np.array_equal(ds["tau"].values, result.dense_time)
        np.testing.assert_array_equal(ds["displacement"].values, result.dense[:, :result.m])
        assert ds["period"].dtype == np.int32
    import netCDF4

    with netCDF4.Dataset(path) as nc:
        assert "_FillValue" not in nc["tau"].ncattrs() and "_FillValue" not in nc["period"].ncattrs()
        assert nc["dof"].dtype == "S1" and nc["dof"].dimensions[0] == "dof"
    with xr.open_dataset(path) as ds:
        assert ds.attrs["history"].startswith("cvbvs point by cvbvs ")


@pytest.mark.parametrize("values, ok", [([1, 2, 3], True), ([0, 2**31], False)])
def test_integers_are_stored_32_bit_or_refused(values, ok):
    ds = xr.Dataset(coords={"n": ("n", np.array(values, dtype=np.int64))})
    if ok:
        assert cf_encode(ds)["n"].encoding["dtype"] == "int32"
    else:
        with pytest.raises(ValueError, match="beyond int32"):
            cf_encode(ds)


def test_history_is_appended_to(point):
    with xr.open_dataset(point[1]) as ds:
        again = cf_encode(ds.load(), step="analysed")
    lines = again.attrs["history"].splitlines()
    assert len(lines) == 2 and lines[1].startswith("analysed by cvbvs")


@pytest.mark.parametrize("bad, complaint", [
    ("int64", "int64"),
    ("fill", "_FillValue"),
])
def test_the_checker_finds_what_the_encoding_prevents(tmp_path, bad, complaint):
    """The judge can fail: files written without the encoding are caught."""
    ds = xr.Dataset({"a": ("x", np.arange(3.0), {"units": "1", "long_name": "a"})},
                    coords={"x": ("x", np.arange(3), {"units": "1", "long_name": "x"})},
                    attrs={"Conventions": "CF-1.8", "history": "test"})
    encoding = {"x": {"_FillValue": -1}} if bad == "fill" else {}
    if bad == "fill":
        ds["x"] = ds["x"].astype(np.int32)
    ds.to_netcdf(tmp_path / "bad.nc", encoding=encoding)
    assert any(complaint in p for p in cf_problems(tmp_path / "bad.nc"))


def test_floquet_multipliers_of_a_shot_orbit_are_cf_in_point_and_study_files(tmp_path):
    from cvbvs.pipeline.gather import study_dataset
    from cvbvs.pipeline.pointfile import write_point_npz

    result = simulate("literal", kbN=1.045475e12, omega=1.95, stop="settled", shooting=True,
                      lyapunov=True, transient_periods=20, sampled_periods=20, dense_periods=4)
    assert result.stop_reason == "shooting"
    point = write_netcdf(point_dataset(result), tmp_path / "p.nc", step="cvbvs point")
    study = {"name": "shot", "settings": result.settings.to_dict()}
    ds = study_dataset([write_point_npz(result, tmp_path / "v.npz")], "kbN", study)
    gathered = write_netcdf(ds, tmp_path / "d.nc", step="gathered")
    for path in (point, gathered):
        assert cf_problems(path) == []
        with xr.open_dataset(path) as back:
            mu = result.floquet_multipliers
            modulus = back["floquet_multiplier_modulus"].values.reshape(-1)[:mu.size]
            argument = back["floquet_multiplier_argument"].values.reshape(-1)[:mu.size]
            np.testing.assert_array_equal(modulus * np.exp(1j * argument),
                                          np.abs(mu) * np.exp(1j * np.angle(mu)))
            assert back["floquet_multiplier_argument"].attrs["units"] == "radian"
