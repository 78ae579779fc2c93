"""The adaptive Lyapunov run in the CVBVS kernel and what the point file and study dataset
record of it.  The record (Poincare samples, dense record, final state) must be exactly that of
the plain run: only the tangent's series goes on."""

import json

import numpy as np
import pytest

from cvbvs.analysis.lyapunov import batch_means
from cvbvs.pipeline.dataset import point_dataset
from cvbvs.pipeline.gather import study_dataset
from cvbvs.pipeline.pointfile import read_point_npz, write_point_npz
from cvbvs.model.profile import ProfileError
from cvbvs.solve.simulate import RunSettings, simulate

# the chaotic point of the diagnostic profile (issue 13), short runs
CHAOTIC = dict(kbN=1.03075e12, fp=0.03167, omega=1.95, b=0.25, x0=0.5)
SHORT = dict(transient_periods=300, sampled_periods=40, steps_per_period=256,
             dense_per_period=16, dense_periods=12, lyapunov=True)


@pytest.fixture(scope="module")
def runs():
    plain = simulate("diagnostic", **SHORT, **CHAOTIC)
    adaptive = simulate("diagnostic", **SHORT, **CHAOTIC, lyapunov_rtol=0.05,
                        lyapunov_max_periods=400)
    return plain, adaptive


def test_the_record_is_the_plain_runs(runs):
    plain, adaptive = runs
    for name in ("poincare", "dense", "final_state", "poincare_time", "dense_time"):
        np.testing.assert_array_equal(getattr(plain, name), getattr(adaptive, name))
    np.testing.assert_array_equal(plain.log_growth, adaptive.log_growth[:40])
    assert plain.log_growth.size == 40
    assert 40 < adaptive.log_growth.size <= 400 and np.isfinite(adaptive.log_growth).all()


def test_a_progress_bar_changes_nothing(runs):
    # chunked kernel calls used to overwrite the log growth at each chunk's first step with 0
    chunked = simulate("diagnostic", **SHORT, **CHAOTIC, lyapunov_rtol=0.05,
                       lyapunov_max_periods=400, progress=lambda f: None)
    np.testing.assert_array_equal(chunked.log_growth, runs[1].log_growth)


def test_point_file_and_study_dataset_record_the_interval(runs, tmp_path):
    _, adaptive = runs
    other = simulate("diagnostic", **SHORT, **{**CHAOTIC, "kbN": 1.1e12},
                     lyapunov_max_periods=400)
    paths = [write_point_npz(r, tmp_path / f"{i}.npz") for i, r in enumerate([adaptive, other])]
    _, meta = read_point_npz(paths[0])
    iv = batch_means(adaptive.log_growth)
    rec = meta["lyapunov"]
    assert rec["periods"] == adaptive.log_growth.size
    assert rec["estimate"] == pytest.approx(adaptive.lyapunov_per_period)
    assert (rec["ci_low"], rec["ci_high"]) == pytest.approx((iv.low, iv.high))
    assert rec["tolerance_met"] == adaptive.lyapunov_tolerance_met

    study = {"name": "t", "settings": adaptive.settings.to_dict()}
    ds = study_dataset(paths, "kbN", study)
    np.testing.assert_array_equal(ds["lyapunov_periods"].values,
                                  [adaptive.log_growth.size, other.log_growth.size])
    assert ds["lyapunov_ci_low"].values[0] == pytest.approx(iv.low)
    assert ds["lyapunov_ci_high"].attrs["confidence_level"] == 0.95
    assert ds["lyapunov_per_period"].attrs["ancillary_variables"].split()[1] == \
        "lyapunov_ci_low"
    assert set(ds["lyapunov_tolerance_met"].values) <= {0, 1}
    n = ds["lyapunov_periods"].values[1]
    assert np.isfinite(ds["lyapunov_log_growth"].values[1, :n]).all()
    assert np.isnan(ds["lyapunov_log_growth"].values[1, n:]).all()  # padding
    for name in ("lyapunov_ci_low", "lyapunov_stderr", "lyapunov_periods"):
        assert ds[name].attrs["units"] == "1" and ds[name].attrs["long_name"]
    point = point_dataset(adaptive)
    assert float(point["lyapunov_ci_high"]) == pytest.approx(iv.high)
    json.dumps(meta)


@pytest.mark.parametrize("field,value,message", [
    ("lyapunov_rtol", -0.1, "must be a number >= 0"),
    ("lyapunov_atol", "small", "must be a number >= 0"),
    ("lyapunov_max_periods", 10, "must be an integer >= sampled_periods=200"),
    ("lyapunov_max_periods", 1.5e3, "must be an integer >= sampled_periods=200"),
])
def test_bad_lyapunov_settings(field, value, message):
    with pytest.raises(ProfileError, match=f"settings.{field}: {message}"):
        RunSettings(**{field: value})
    with pytest.raises(ProfileError, match="lyapunov_atol: must be > 0 when lyapunov_rtol"):
        RunSettings(lyapunov_rtol=0, lyapunov_atol=0)
