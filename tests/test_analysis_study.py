"""Per-value analysis of a study dataset, on a Duffing "study" laid out like a CVBVS one."""

import json
from pathlib import Path

import numpy as np
import pytest

xr = pytest.importorskip("xarray")

from cvbvs.paper.vocabulary import MOTION_KINDS  # noqa: E402
from cvbvs.analysis.study import ANALYSIS_VARIABLES, analyse_file, analyse_study  # noqa: E402
from cvbvs.analysis.tables import merge_ranges  # noqa: E402

S, P_DENSE, N = 16, 120, 200
# Duffing x'' + 0.3x' - x + x^3 = gamma cos 1.2t (Jordan & Smith 2007, Ch. 13)
GAMMAS = [0.20, 0.28, 0.29, 0.50, 0.65, 9.99]  # the last one is marked unbounded below
EXPECTED = ["period-1", "period-2", "period-4", "chaotic", "period-2", "unbounded"]


def duffing_study(with_lyapunov: bool):
    """A dataset with the variables, dims and attributes of cvbvs.pipeline.gather.study_dataset."""
    from systems import duffing, forced_run

    pd, pv, dd, dv, growth = [], [], [], [], []
    for g in GAMMAS[:-1]:
        run = forced_run(duffing(0.3, -1.0, 1.0, g, 1.2, 192), [1.0, 0.0],
                         transient_periods=300, sampled_periods=N, dense_periods=P_DENSE,
                         dense_per_period=S, lyapunov_periods=N if with_lyapunov else 0)
        pd.append(run.poincare[:, :1])
        pv.append(run.poincare[:, 1:])
        dd.append(run.dense[:, :1])
        dv.append(run.dense[:, 1:])
        if with_lyapunov:
            # per-period log growth, as the CVBVS kernel reports it
            growth.append(np.diff(np.r_[0.0, run.lyapunov.running * run.lyapunov.times]))
    for arrs, n in ((pd, N), (pv, N), (dd, S * P_DENSE), (dv, S * P_DENSE)):
        arrs.append(np.full((n, 1), np.nan))  # an unbounded value: NaN after the stop
    data = {
        "poincare_displacement": (("gamma", "period", "dof"), np.stack(pd)),
        "poincare_velocity": (("gamma", "period", "dof"), np.stack(pv)),
        "displacement": (("gamma", "sample", "dof"), np.stack(dd)),
        "velocity": (("gamma", "sample", "dof"), np.stack(dv)),
        "status": ("gamma", np.array([0] * (len(GAMMAS) - 1) + [1], dtype=np.int8)),
    }
    if with_lyapunov:
        growth.append(np.full(N, np.nan))
        g = np.stack(growth)
        data["lyapunov_log_growth"] = (("gamma", "period"), g)
        data["lyapunov_per_period"] = ("gamma", g.mean(axis=1))
    return xr.Dataset(data, coords={"gamma": ("gamma", GAMMAS, {"long_name": "forcing",
                                                                "units": "1"}),
                                    "dof": ("dof", ["x"]), "period": np.arange(N),
                                    "sample": np.arange(S * P_DENSE)},
                      attrs={"parameter": "gamma", "omega": 1.2, "settings": json.dumps(
                          {"dense_per_period": S, "dense_periods": P_DENSE})})


@pytest.fixture(scope="module")
def study():
    return duffing_study(with_lyapunov=True)


def test_motions_components_and_attributes(study, tmp_path):
    a = analyse_study(study, component_dof="x")
    assert list(a["motion_label"].values) == EXPECTED
    assert list(a["motion"].values) == [1, 2, 4, 101, 2, 103]
    assert list(a["motion_period"].values) == [1, 2, 4, 0, 2, 0]
    # the codes name themselves in the form cvbvs.plots reads (flag_values / flag_meanings)
    meaning = dict(zip(a["motion"].attrs["flag_values"].tolist(),
                       a["motion"].attrs["flag_meanings"].split()))
    assert [meaning[c] for c in a["motion"].values] == [
        "period_1", "period_2", "period_4", "chaotic", "period_2", "unbounded"]
    kinds = [MOTION_KINDS[k] for k in a["motion_kind"].values]
    assert kinds == ["periodic"] * 3 + ["chaotic", "periodic", "unbounded"]
    comps = list(a["main_components"].values)
    assert comps[0] == "f, 2f, 3f" and comps[1].startswith("f/2, f, 3f/2")
    assert comps[3].endswith("continuous frequency") and comps[5] == "unbounded"
    assert a["spectrum_broadband"].values.tolist() == [0, 0, 0, 1, 0, -1]
    # the Lyapunov diagnostics come from lyapunov_log_growth
    assert a["lyapunov_converged"].values[-1] == -1
    assert np.all(np.isfinite(a["lyapunov_drift"].values[:-1]))
    assert "lyapunov_per_period" not in a  # already in the study dataset
    assert a.attrs["analysis_lyapunov_source"] == "lyapunov_per_period"
    for name in a.data_vars:
        assert a[name].attrs["long_name"] == ANALYSIS_VARIABLES[name][0]
        assert "units" in a[name].attrs
    assert a["motion_kind"].attrs["flag_meanings"].split() == [k.replace("-", "_")
                                                                for k in MOTION_KINDS]
    # merges into the study dataset and survives a NetCDF round trip
    merged = study.merge(a)
    path = tmp_path / "analysed.nc"
    merged.to_netcdf(path, engine="netcdf4")
    back = xr.open_dataset(path)
    assert list(back["motion_label"].values) == EXPECTED
    assert back["motion"].attrs["flag_meanings"] == a["motion"].attrs["flag_meanings"]
    assert back["main_components"].values[1] == comps[1]
    back.close()
    # and the table rows follow
    rows = merge_ranges(a["gamma"].values, comps, omega=1.2, symbol="γ")
    assert len(rows) == 6 and rows[0].range_text == "0.2 ≤ γ ≤ 0.2"


def test_without_lyapunov_and_with_an_explicit_one():
    plain = duffing_study(with_lyapunov=False)
    a = analyse_study(plain, component_dof="x")
    assert list(a["motion_label"].values) == EXPECTED
    assert "lyapunov_drift" not in a and a.attrs["analysis_lyapunov_source"] == "none"
    lam = np.array([-0.8, -0.8, -0.2, 0.5, -0.8, np.nan])
    b = analyse_study(plain, component_dof="x", lyapunov=lam)
    assert list(b["motion_label"].values) == EXPECTED
    np.testing.assert_array_equal(b["lyapunov_per_period"].values, lam)


EXAMPLE = Path(__file__).resolve().parents[1] / ".test/results/datasets/fp/omega1.15.nc"


@pytest.mark.skipif(not EXAMPLE.exists(), reason="no tiny-run dataset")
def test_a_cvbvs_study_file():
    a = analyse_file(EXAMPLE)
    assert a.attrs["parameter"] == "fp" and a.sizes["fp"] >= 1
    assert set(a["motion_label"].values) <= {"undecided", "transient", "quasi-periodic", "chaotic",
                                       "unbounded"} | {f"period-{k}" for k in range(1, 13)}
    assert json.loads(a.attrs["analysis_classification_dofs"])[:2] == ["y1", "y2"]
