"""Several starts per value on the CVBVS (cvbvs.pipeline.multistart): the diagnostic profile at
kbN = 1.55e12, omega = 1.95, where period-1 and period-2 attractors coexist (issue 13), from
the job to the point file, the gathered study dataset and a basin slice."""

import json

import numpy as np
import pytest

from cvbvs.pipeline.jobs import PointJob

OVERRIDES = {"kbN": 1.55e12, "omega": 1.95, "fp": 3.1e-2, "b": 0.25, "x0": 0.5}
SETTINGS = {"transient_periods": 300, "sampled_periods": 100, "steps_per_period": 512,
            "dense_per_period": 16, "dense_periods": 16, "lyapunov": True}
STARTS = {"random": 3, "seed": 1, "continuation": True, "robustness": True}


@pytest.fixture(scope="module")
def point(tmp_path_factory):
    from cvbvs.cli import main

    path = tmp_path_factory.mktemp("sims") / "1.55e12.npz"
    job = PointJob("diagnostic", OVERRIDES, SETTINGS, starts=STARTS)
    assert main(["point", "--job", job.to_json(), "-q", "-o", str(path)]) == 0
    return path, job


def test_point_file_records_every_attractor(point):
    from cvbvs.pipeline.pointfile import read_point_npz

    path, job = point
    arrays, meta = read_point_npz(path)
    atts = meta["attractors"]
    assert json.loads(meta["spec"])["starts"] == STARTS
    assert meta["starts"]["names"] == ["rest", "random-1", "random-2", "random-3"]
    assert sum(a["share"] for a in atts) == pytest.approx(1.0)
    labels = {a["label"] for a in atts}
    assert {"period-1", "period-2"} <= labels  # the coexistence the issue reports
    # the first attractor is the one from rest: the same trajectory as the point's own run
    # (chunks of whole periods), so the same motion
    from cvbvs.analysis.classify import classify

    assert atts[0]["starts"][0] == "rest"
    assert atts[0]["label"] == classify(arrays["poincare"]).motion
    for a in atts:
        assert a["lyapunov_ci_low"] <= a["lyapunov_per_period"] <= a["lyapunov_ci_high"]
        assert a["robust"] in (True, False)


def test_gathered_dataset_has_an_attractor_dimension(point, tmp_path):
    from cvbvs.pipeline.dataset import open_dataset, write_netcdf
    from cvbvs.pipeline.gather import study_dataset

    path, job = point
    ds = study_dataset([path], "kbN", {"name": "t", "settings": SETTINGS})
    assert ds.sizes["attractor"] >= 2
    assert float(ds["attractor_share"].sum()) == pytest.approx(1.0)
    assert ds["attractor_motion"].attrs["flag_meanings"].startswith("period_1")
    assert ds["attractor_poincare_displacement"].dims == ("kbN", "attractor",
                                                           "attractor_period", "dof")
    out = write_netcdf(ds, tmp_path / "study.nc")
    back = open_dataset(out)
    assert int(back["n_attractors"][0]) == ds.sizes["attractor"]
    for name in ds.data_vars:
        assert "units" in ds[name].attrs, name


def test_basin_slice_of_the_issue_point(tmp_path):
    from cvbvs.pipeline.basins import Basin, compute_basin
    from cvbvs.plots.registry import make_figure

    job = PointJob("diagnostic", OVERRIDES, SETTINGS, starts=STARTS)
    basin = Basin("t", 1.55e12, 1.95, ("y2", "dy2"), 4, 3.0, 200, job.to_json())
    ds = compute_basin(Basin.from_json(basin.to_json()))
    reached = ds["basin"].values
    assert reached.shape == (4, 4) and (reached >= 0).all()
    assert ds["attractor_basin_share"].sum() == pytest.approx(1.0)
    assert len(np.unique(reached)) >= 2  # the slice is not one colour
    make_figure("basin", ds, out_stem=tmp_path / "basin")
    assert (tmp_path / "basin.png").stat().st_size > 0


def test_bifurcation_figure_shows_other_attractors_and_robustness(point):
    from cvbvs.analysis.study import analyse_study
    from cvbvs.pipeline.gather import study_dataset
    from cvbvs.plots.registry import make_figure

    path, job = point
    ds = study_dataset([path], "kbN", {"name": "t", "settings": SETTINGS})
    ds = ds.merge(analyse_study(ds), combine_attrs="override")
    fig = make_figure("bifurcation", ds)
    gids = {a.get_gid() for ax in fig.axes for a in ax.get_children()}
    assert "attractor:other" in gids
    assert ("not-robust" in gids) == bool((ds["attractor_robust"] == 0).any())


def test_book_fragment_lists_the_coexisting_attractors(point, tmp_path):
    from cvbvs.analysis.study import analyse_study
    from cvbvs.pipeline.dataset import write_netcdf
    from cvbvs.pipeline.gather import study_dataset
    from cvbvs.report.multistability import multistability_md

    path, job = point
    ds = study_dataset([path], "kbN", {"name": "t", "settings": SETTINGS})
    ds = ds.merge(analyse_study(ds), combine_attrs="override")
    write_netcdf(ds, tmp_path / "analysed" / "t" / "omega1.95.nc")
    text = multistability_md(tmp_path, {"t": {"starts": STARTS, "omegas": [1.95]},
                                        "other": {"omegas": [1.95]}})
    n = int(ds["n_attractors"][0])
    assert "**t**, ω = 1.95" in text and "1 of 1 values multistable" in text
    assert "**other**" not in text
    row = next(line for line in text.splitlines() if line.startswith("| 1.55e+12"))
    assert row.count("λ =") == n
