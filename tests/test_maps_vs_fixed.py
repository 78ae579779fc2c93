"""benchmarks/maps_vs_fixed.py: the cell-by-cell comparison, which cells count as resolved,
and the fixed-length jobs it runs -- on hand-made cells, no simulation."""

import json
import sys
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks"))

import maps_vs_fixed as mvf  # noqa: E402
from cvbvs.analysis.classify import MOTION_CODES  # noqa: E402
from cvbvs.pipeline.jobs import BatchJob  # noqa: E402
from cvbvs.pipeline.studies import Study, batch_job  # noqa: E402

P1, TRANSIENT = 1, MOTION_CODES["transient"]  # period-k: code k
QP, CHAOTIC = MOTION_CODES["quasi-periodic"], MOTION_CODES["chaotic"]


def cells(motion, period=None, omega=1.5, values=None, lam=-1.0):
    n = len(motion)
    values = np.linspace(0.1, 1.0, n) if values is None else values
    period = [m if 0 < m < 100 else 0 for m in motion] if period is None else period
    return xr.Dataset({"motion": ("fp", np.array(motion, dtype=np.int16)),
                       "motion_period": ("fp", np.array(period, dtype=np.int16)),
                       "lyapunov_per_period": ("fp", np.full(n, lam))},
                      coords={"fp": values}, attrs={"parameter": "fp", "omega": omega})


def test_equal_rows_have_no_difference():
    row = mvf.compare_row("m", cells([P1] * 9 + [2]), cells([P1] * 9 + [2]))
    assert (row["cells"], row["equal"], row["resolved"], row["differing"]) == (10, 10, 10, [])


def test_a_resolved_and_an_unresolved_difference():
    fixed = cells([P1] * 8 + [TRANSIENT, QP], period=[1] * 8 + [2, 0])
    settled = cells([P1] * 7 + [2, 2, CHAOTIC], lam=0.2)
    row = mvf.compare_row("m", fixed, settled)
    assert row["row_resolved"]  # 1 of 10 transient: at most UNRESOLVED_ROW
    got = {(c["fixed"], c["settled"], c["resolved"]) for c in row["differing"]}
    assert got == {("period-1", "period-2", True), ("transient (k=2)", "period-2", False),
                   ("quasi-periodic", "chaotic", True)}
    assert row["resolved"] == 9 and row["equal_resolved"] == 7
    assert all(c["settled_lambda"] == 0.2 and c["fixed_lambda"] == -1.0
               for c in row["differing"])


def test_a_row_with_too_many_unresolved_cells_resolves_none():
    fixed = cells([TRANSIENT, TRANSIENT] + [P1] * 8)
    settled = cells([P1, P1, 3] + [P1] * 7)
    row = mvf.compare_row("m", fixed, settled)
    assert not row["row_resolved"] and row["resolved"] == 0
    assert [c["resolved"] for c in row["differing"]] == [False] * 3


def test_a_row_whose_transient_cannot_have_died_out_resolves_none():
    """The book's second test: the slowest linear mode decays by fewer than SETTLED_EFOLDS
    e-folds over the transient (omega 1.5 here: 0.5 per unit tau x 20 periods of 2 pi / 1.5)."""
    fixed, settled = cells([QP] + [P1] * 9), cells([P1] * 10)
    record = {"linearisation": [{"max_real": -0.05, "omegas": [{"omega": 1.5,
                                                                 "omega_tau": 1.5}]}]}
    fixed.attrs["settings"] = json.dumps({"transient_periods": 20})
    efolds = mvf.row_efolds(record, fixed)
    assert efolds == pytest.approx(0.05 * 20 * 2 * np.pi / 1.5)  # 4.19 < 10
    row = mvf.compare_row("m", fixed, settled, efolds)
    assert not row["row_resolved"] and not row["row_settles"] and row["resolved"] == 0
    fixed.attrs["settings"] = json.dumps({"transient_periods": 100})  # 20.9 e-folds
    row = mvf.compare_row("m", fixed, settled, mvf.row_efolds(record, fixed))
    assert row["row_resolved"] and row["resolved"] == 10 and row["equal_resolved"] == 9
    assert mvf.row_efolds(None, fixed) == np.inf  # no record: the test is not applied
    assert mvf.total([row])["rows_unsettled"] == 0


def test_the_period_alone_can_differ():
    row = mvf.compare_row("m", cells([TRANSIENT] + [P1] * 9, period=[2] + [1] * 9),
                          cells([TRANSIENT] + [P1] * 9, period=[3] + [1] * 9))
    assert [(c["fixed"], c["settled"]) for c in row["differing"]] == [
        ("transient (k=2)", "transient (k=3)")]


def test_cells_at_other_values_are_refused():
    with pytest.raises(ValueError, match="same fp values"):
        mvf.compare_row("m", cells([P1] * 3), cells([P1] * 3, values=np.array([1.0, 2, 3])))


def test_total_adds_rows():
    a = mvf.compare_row("m", cells([P1] * 10), cells([2] + [P1] * 9))
    b = mvf.compare_row("m", cells([TRANSIENT] * 2 + [P1] * 8), cells([P1] * 10, omega=2.0))
    t = mvf.total([a, b])
    assert (t["rows"], t["cells"], t["equal"], t["resolved"], t["equal_resolved"]) == (
        2, 20, 17, 10, 9)
    assert (t["differ_resolved"], t["differ_unresolved"], t["rows_unresolved"]) == (1, 2, 1)
    assert "| m | 1.5 | fp = 0.1 | period-1 | period-2 | yes |" in mvf.report_markdown(
        {"m": t}, "")


def test_fixed_batches_are_the_workflows_jobs_with_stop_fixed(tmp_path):
    settings = {"stop": "settled", "shooting": True, "transient_periods": 200}
    study = Study(name="m", profile="literal", parameter="fp", values=(0.1, 0.2, 0.3),
                  omegas=(1.0, 2.0, 3.0, 4.0), fixed={"mu": 0.05}, settings=settings,
                  batch=2, map=True)
    batches = mvf.fixed_batches(study, 3)
    assert [(b.omega, b.key) for b in batches] == [(1.0, "b0000"), (1.0, "b0001"),
                                                   (4.0, "b0000"), (4.0, "b0001")]
    for b in batches:
        workflow = batch_job(study.batches(b.omega)[b.key])
        fixed = BatchJob.from_json(b.job)
        assert fixed.settings == {**workflow.settings, "stop": "fixed"}
        assert fixed.points == workflow.points and fixed.profile == workflow.profile
        assert json.loads(b.cells)["settings"]["stop"] == "fixed"
        assert json.loads(b.cells)["omegas"] == [b.omega]
        assert b.settled_cells == study.omega_record(b.omega)
    assert str(batches[1].relative) == "map-cells/m/omega1/b0001.nc"
    # a fixed run is reused only for the same job
    out = tmp_path / "b.nc"
    out.write_text("")
    out.with_suffix(".json").write_text(json.dumps({"job": batches[0].job,
                                                    "cells": batches[0].cells, "cpu_s": 1}))
    assert mvf._recorded(batches[0], out)["cpu_s"] == 1
    assert mvf._recorded(batches[1], out) is None
