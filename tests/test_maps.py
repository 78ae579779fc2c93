"""Regime maps (cvbvs.analysis.regime_map, cvbvs.plots.regime_map) and continuation
diagrams, on synthetic study datasets whose motion types are known."""

import json

import numpy as np
import pytest

from test_plots_data import draw, synthetic_study

from cvbvs.analysis.regime_map import motion_counts, regime_map
from cvbvs.analysis.study import analyse_study
from cvbvs.plots.registry import make_figure
from cvbvs.plots.regime_map import cell_edges


def analysed(omega, motion, study_name="m", continuation=None):
    """A study whose value i is period-1 or period-2 (a subharmonic of amplitude B)."""
    n = len(motion)
    a = np.full((n, 4), 1e-3)
    b = np.array([[3e-4 if m == "period_2" else 0.0] * 4 for m in motion])
    ds = synthetic_study("fp", values=np.linspace(0.01, 0.05, n), amplitudes=(a, b),
                         study_name=study_name)
    # settled: |lambda| x 20 transient periods > 10 e-folds
    ds["lyapunov_per_period"] = ("fp", np.where(b[:, 0] > 0, -0.6, -0.9) + 0.01 * omega)
    ds.attrs["omega"] = omega  # the synthetic signals stay those of OMEGA: only labels matter
    if continuation:
        info = json.loads(ds.attrs["study"])
        ds.attrs["study"] = json.dumps({**info, "continuation": continuation})
    return ds.merge(analyse_study(ds), combine_attrs="override")


ROWS = {1.0: ["period_1"] * 6, 2.0: ["period_1"] * 3 + ["period_2"] * 3,
        4.0: ["period_2"] * 6}


@pytest.fixture(scope="module")
def rows():
    return [analysed(w, m) for w, m in ROWS.items()]


def test_map_stacks_rows_by_omega_and_keeps_the_labels(rows):
    m = regime_map(rows[::-1])  # any order in, sorted by omega out
    assert m.sizes == {"omega": 3, "fp": 6, "dof": 4}
    assert m["omega"].values.tolist() == [1.0, 2.0, 4.0]
    for i, row in enumerate(rows):
        np.testing.assert_array_equal(m["motion"].values[i], row["motion"].values)
        np.testing.assert_array_equal(m["lyapunov_per_period"].values[i],
                                      row["lyapunov_per_period"].values)
    assert json.loads(m.attrs["motion_counts"]) == motion_counts(m) == {"period_1": 9,
                                                                          "period_2": 9}


def test_map_refuses_rows_on_different_grids(rows):
    other = analysed(8.0, ["period_1"] * 5)
    with pytest.raises(ValueError, match="a map needs one grid"):
        regime_map(rows + [other])


def test_cell_edges_are_midpoints_linear_or_geometric():
    np.testing.assert_allclose(cell_edges(np.array([1.0, 2.0, 3.0])), [0.5, 1.5, 2.5, 3.5])
    np.testing.assert_allclose(cell_edges(np.array([1.0, 10.0, 100.0])),
                               [10 ** -0.5, 10 ** 0.5, 10 ** 1.5, 10 ** 2.5])


def test_map_figure_colours_every_cell_by_its_motion(rows):
    fig = make_figure("regime_map", regime_map(rows))
    draw(fig)
    motion_ax, lyap_ax = fig.axes[:2]
    mesh = motion_ax.collections[0]
    assert mesh.get_array().shape == (3, 6)
    legend = [t.get_text() for t in motion_ax.get_legend().get_texts()]
    assert legend == ["P1", "P2"]
    assert lyap_ax.get_yscale() == "log"  # omegas 1, 2, 4: a geometric grid


def test_continuation_figure_overlays_both_directions():
    up = analysed(1.95, ["period_1"] * 3 + ["period_2"] * 3, "c-up", "up")
    down = analysed(1.95, ["period_1"] * 4 + ["period_2"] * 2, "c-down", "down")
    fig = make_figure("continuation", [down, up])
    draw(fig)
    gids = {c.get_gid() for ax in fig.axes for c in ax.collections}
    assert {"sweep:up", "sweep:down"} <= gids
    with pytest.raises(ValueError, match="is not a continuation"):
        make_figure("continuation", [analysed(1.95, ["period_1"] * 6)])


def test_map_summary_finds_the_rich_band(rows):
    from cvbvs.report.dynamics import map_summary

    s = map_summary(regime_map(rows))
    # period-2 cells: row omega=2 (last three values) and the whole row omega=4
    assert s["n_rich"] == 9 and s["counts"] == {"period-1": 9, "period-2": 9}
    assert s["bands"] == [{"omega": (2.0, 4.0), "value": (0.01, 0.05), "cells": 9, "rows": 2}]
    assert s["n_rich_paper_omegas"] == 3  # omega = 2 lies in [1.07, 3.15]
    assert s["n_unresolved_rows"] == 0


def test_a_row_whose_transient_has_not_died_out_is_unresolved(rows):
    from cvbvs.report.dynamics import map_summary

    # the slowest linear mode decays at 0.01 per tau: over 20 transient periods of omega = 4
    # (31 tau) that is 0.3 e-folds; at omega = 1 and 2 the synthetic rows are left alone
    record = {"linearisation": [{"max_real": -0.01, "omegas": [
        {"omega": 4.0, "omega_tau": 4.0}]}]}
    s = map_summary(regime_map(rows), record)
    assert s["n_unresolved_rows"] == 1 and s["unresolved_omegas"] == (4.0, 4.0)
    assert s["n_rich"] == 3 and s["n_rich_in_unresolved_rows"] == 6


def test_hysteresis_is_where_the_sweeps_reach_different_attractors():
    from cvbvs.report.dynamics import hysteresis

    up = analysed(1.95, ["period_1"] * 3 + ["period_2"] * 3, "c-up", "up")
    down = analysed(1.95, ["period_1"] * 4 + ["period_2"] * 2, "c-down", "down")
    assert hysteresis(up, down).tolist() == [False, False, False, True, False, False]
    # the same labels but another branch: a shifted period-1 point at value 0
    shifted = down.copy(deep=True)
    shifted["poincare_displacement"][0] = shifted["poincare_displacement"][0] * 1.5
    assert hysteresis(up, shifted).tolist()[0] is True
    assert not hysteresis(up, up).any()


def test_maps_table_puts_each_map_on_one_row(rows):
    from cvbvs.report.dynamics import map_summary, maps_table_md

    s = map_summary(regime_map(rows))
    s["name"] = "m"
    line = maps_table_md([s]).splitlines()[2]
    assert line.startswith("| `m` |") and "| 3 of 3 | 9 |" in line and "fp 0.01 … 0.05" in line


def test_a_map_says_how_its_cells_stopped_and_how_long_they_ran(rows):
    """The cells' stop reasons and periods integrated reach the map and its chapter: counted
    by reason, against the fixed-length budget (transient + sampled periods)."""
    from cvbvs.pipeline.dataset import stop_reason_attributes
    from cvbvs.report.dynamics import map_md, map_summary
    from cvbvs.solve.simulate import STOP_REASONS

    budget = sum(json.loads(rows[0].attrs["settings"])[k]
                 for k in ("transient_periods", "sampled_periods"))
    reasons = {1.0: ["settled"] * 6, 2.0: ["shooting"] * 5 + ["budget"],
               4.0: ["budget"] * 4 + ["unbounded"] * 2}
    stopped = []
    for row in rows:
        names = reasons[row.attrs["omega"]]
        row = row.copy()
        row["stop_reason"] = ("fp", np.array([STOP_REASONS.index(r) for r in names], np.int8))
        stop_reason_attributes(row)
        row["periods_integrated"] = ("fp", np.array(
            [budget if r == "budget" else 30 for r in names], np.int32))
        stopped.append(row)
    m = regime_map(stopped)
    assert m["stop_reason"].dims == ("omega", "fp") and m["periods_integrated"].dtype == np.int32
    assert m["stop_reason"].attrs["flag_meanings"].split() == list(STOP_REASONS)
    s = map_summary(m)
    assert s["stops"] == {"settled": 6, "budget": 5, "shooting": 5, "unbounded": 2}
    assert s["budget_periods"] == budget
    assert s["mean_periods"] == pytest.approx((5 * budget + 13 * 30) / 18)
    text = map_md({**s, "name": "m"}, None)
    assert "on a settled cycle: 6 (33 %)" in text and "by shooting to a stable orbit: 5" in text
    assert f"fixed-length budget of {budget}" in text
    assert "stops" not in map_summary(regime_map(rows))  # a map from before: nothing said
