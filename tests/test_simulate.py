"""The simulate API, the point CLI and the point dataset: behaviour, not numerics."""

import json
import subprocess
import sys

import numpy as np
import pytest
import xarray as xr
import yaml

from cvbvs.cli import main
from cvbvs.pipeline.dataset import VARIABLES, point_dataset, write_netcdf
from cvbvs.model.profile import ProfileError, load_profile
from cvbvs.solve.simulate import RunSettings, simulate

SHORT = dict(transient_periods=5, sampled_periods=6, steps_per_period=128, dense_per_period=16)


def test_poincare_samples_are_once_per_period_on_an_exact_clock():
    res = simulate("diagnostic", **SHORT)
    T = 2 * np.pi / res.system.omega_tau
    assert res.status == "ok"
    assert np.array_equal(res.poincare_time, (5 + np.arange(6)) * T)
    # the dense record starts at the first sampled period: every 16th sample is a Poincare one
    np.testing.assert_array_equal(res.dense[::16], res.poincare)
    assert res.dense.shape == (6 * 16, 8)
    np.testing.assert_allclose(np.diff(res.dense_time), T / 16, rtol=1e-12)


def test_progress_chunks_do_not_change_the_result():
    calls = []
    a = simulate("diagnostic", **SHORT)
    b = simulate("diagnostic", progress=calls.append, **SHORT)
    np.testing.assert_array_equal(a.poincare, b.poincare)
    np.testing.assert_array_equal(a.dense, b.dense)
    assert calls[-1] == 1.0 and calls == sorted(calls) and len(calls) == 20


def test_diverging_trajectory_is_reported_not_raised():
    # Eq. 4's sign of the inertia term makes the linearised system unstable (REPRODUCTION-NOTES)
    eq4 = load_profile("literal").replace(options={"interaction_sign": "eq4"})
    res = simulate(eq4, omega=1.95, transient_periods=50, sampled_periods=10,
                   steps_per_period=128, dense_per_period=16)
    assert res.status == "unbounded"
    assert 0 < res.stopped_at_period < 50
    assert np.isnan(res.poincare).all()
    ds = point_dataset(res)
    assert ds.attrs["status"] == "unbounded"


def test_bound_is_configurable():
    res = simulate("diagnostic", bound=1e-6, **SHORT)
    assert res.status == "unbounded"


@pytest.mark.parametrize(
    "kwargs, field",
    [
        (dict(steps_per_period=0), "settings.steps_per_period"),
        (dict(steps_per_period=100, dense_per_period=32), "settings.dense_per_period"),
        (dict(method="euler"), "settings.method"),
        (dict(initial="given"), "settings.initial_state"),
        (dict(poincare_phase=1.0), "settings.poincare_phase"),
        (dict(temperature=3), "'temperature'"),
    ],
)
def test_bad_settings_are_named(kwargs, field):
    with pytest.raises(ProfileError) as err:
        simulate("literal", **kwargs)
    assert str(err.value).startswith(field), str(err.value)


def test_given_initial_state_and_continuation():
    first = simulate("diagnostic", **SHORT)
    cont = simulate("diagnostic", initial="given", initial_state=tuple(first.final_state),
                    **{**SHORT, "transient_periods": 0})
    # the continued run starts where the first ended, but its clock restarts at tau = 0:
    # forcing is T-periodic and the first run ended on a whole period, so the phase matches
    np.testing.assert_array_equal(cont.poincare[0], first.final_state)
    with pytest.raises(ProfileError, match="initial_state"):
        simulate("diagnostic", initial="given", initial_state=(0.0,) * 3, **SHORT)


def test_point_dataset_layout(tmp_path):
    res = simulate("literal", omega=1.95, n_modes=3, **SHORT)
    path = write_netcdf(point_dataset(res), tmp_path / "p.nc")
    ds = xr.open_dataset(path)
    for name in ds.variables:
        assert name in VARIABLES, name
        assert ds[name].attrs["units"] and ds[name].attrs["long_name"], name
    assert list(ds.dof.values) == ["y1", "y2", "yb1", "yb2", "yb3"]
    prof = yaml.safe_load(ds.attrs["profile"])
    assert prof["name"] == "literal" and prof["options"]["cubic_projection"] == "galerkin"
    assert json.loads(ds.attrs["overrides"]) == {"omega": 1.95, "n_modes": 3}
    assert json.loads(ds.attrs["settings"])["steps_per_period"] == 128
    assert json.loads(ds.attrs["versions"])["numba"]
    # yb at midspan from the modes: sin(pi/2) yb1 + sin(pi) yb2 + sin(3 pi/2) yb3
    q = ds.displacement.values
    np.testing.assert_allclose(ds.yb_midspan.values, q[:, 2] - q[:, 4], atol=1e-18)
    assert not list(tmp_path.glob(".*tmp"))


def test_an_interrupted_write_leaves_no_partial_file(tmp_path):
    from cvbvs.pipeline.output import atomic_write

    def broken(path):  # what write_netcdf and write_point_npz hand to atomic_write
        open(path, "w").write("half")
        raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        atomic_write(tmp_path / "out.nc", broken)
    assert list(tmp_path.iterdir()) == []


def test_cli_point_writes_a_file(tmp_path, capsys):
    out = tmp_path / "pt.nc"
    rc = main(["point", "--profile", "diagnostic", "--set", "kbN=2e11", "--transient", "3",
               "--sampled", "4", "--steps-per-period", "64", "--dense-per-period", "8", "-q",
               "-o", str(out)])
    assert rc == 0
    ds = xr.open_dataset(out)
    assert ds.sizes["period"] == 4 and json.loads(ds.attrs["overrides"]) == {"kbN": 2e11}


def test_cli_point_takes_switches_as_true_or_false(tmp_path):
    out = tmp_path / "shot.nc"
    rc = main(["point", "--set", "kbN=1.045475e12", "--set", "omega=1.95", "--set",
               "stop=settled", "--set", "shooting=true", "--set", "lyapunov=true", "-q",
               "-o", str(out)])
    assert rc == 0
    ds = xr.open_dataset(out)
    assert ds.attrs["stop_reason"] == "shooting"
    assert json.loads(ds.attrs["settings"])["shooting"] is True
    assert ds["floquet_multiplier_modulus"].values[0] < 1


def test_cli_rejects_bad_input_naming_the_field(tmp_path, capsys):
    rc = main(["point", "--set", "b=2", "-q", "-o", str(tmp_path / "x.nc")])
    assert rc == 2
    assert "b: must lie in [0, 1]" in capsys.readouterr().err
    assert not (tmp_path / "x.nc").exists()


def test_module_entry_point_help():
    out = subprocess.run([sys.executable, "-m", "cvbvs", "point", "--help"],
                         capture_output=True, text=True, check=True).stdout
    assert "--profile" in out and "kbN" in out and "NetCDF" in out


def test_cli_profile_show(capsys):
    assert main(["profile", "show", "literal"]) == 0
    out = capsys.readouterr().out
    assert "natural frequency" in out and "kbL" in out
