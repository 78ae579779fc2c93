"""Convergence (Fig. 3): responses for n = 1, 2, 3 in the paper's line styles and the measure
against n."""

import numpy as np
import pytest
from test_plots_data import synthetic_study

from cvbvs.plots import convergence, convergence_measure


def test_measure_by_hand():
    ds = synthetic_study("n_modes", values=[1, 2, 3, 4])
    n, m = convergence_measure(ds, "displacement", "yb1")
    ref = ds["displacement"].isel(n_modes=3).sel(dof="yb1").values
    for i in range(3):
        r = ds["displacement"].isel(n_modes=i).sel(dof="yb1").values
        assert m[i] == np.max(np.abs(r - ref)) / (ref.max() - ref.min())
    assert np.isnan(m[3])
    n, m = convergence_measure(ds, "yb_exciter", None, measure="range")
    ref = ds["yb_exciter"].isel(n_modes=3).values
    r = ds["yb_exciter"].isel(n_modes=0).values
    np.testing.assert_allclose(m[0], abs(np.ptp(r) - np.ptp(ref)) / np.ptp(ref))


def test_figure_lines_and_measure_panel():
    ds = synthetic_study("n_modes", values=[1, 2, 3, 4, 5])
    fig = convergence(ds, periods=2)
    assert len([ax for ax in fig.axes if ax.get_visible()]) == 5
    a = fig.axes[0]
    lines = {ln.get_gid(): ln for ln in a.lines}
    assert set(lines) == {"n=1", "n=2", "n=3"}
    assert lines["n=1"].get_linestyle() == "--"
    assert lines["n=2"].get_marker() == "o" and lines["n=2"].get_linestyle() == "None"
    assert lines["n=3"].get_linestyle() == "-"
    y = ds["displacement"].isel(n_modes=1).sel(dof="y2").values[-2 * 16:]
    np.testing.assert_array_equal(lines["n=2"].get_ydata(), y)
    assert a.get_ylabel().startswith("$y_2$")
    c = fig.axes[2]
    assert c.get_ylabel().startswith(r"$y_b(b,\tau)$")
    d = fig.axes[3]
    assert d.get_yscale() == "log"
    measures = {ln.get_gid(): ln for ln in d.lines}
    assert set(measures) == {"measure:y2", "measure:yb1", "measure:yb_vehicle",
                             "measure:yb_exciter"}
    n, m = convergence_measure(ds, "yb_vehicle", None)
    ok = np.isfinite(m) & (m > 0)
    np.testing.assert_array_equal(measures["measure:yb_vehicle"].get_xdata(), n[ok])
    np.testing.assert_array_equal(measures["measure:yb_vehicle"].get_ydata(), m[ok])
    assert list(d.get_xticks()) == [1, 2, 3, 4, 5]
    assert [t.get_text() for t in fig.legends[0].get_texts()] == ["n = 1", "n = 2", "n = 3"]


def test_limit_panel_against_a_known_power_law():
    # ranges that follow a_inf + C n^-3 exactly: the panel's fit recovers p and the limit
    from cvbvs.plots.convergence import limit_error

    n_values = [1, 2, 3, 5, 9, 17, 33]
    ds = synthetic_study("n_modes", values=n_values)
    base = ds["yb_midspan"].isel(n_modes=0).values.copy()
    base = base / np.ptp(base)
    for i, n in enumerate(n_values):
        ds["yb_midspan"][i] = base * (2.0 + 0.5 * n ** -3.0)
    n, err, ex = limit_error(ds, "yb_midspan", None)
    assert ex.rate == pytest.approx(3.0, abs=1e-4)
    assert ex.limit == pytest.approx(2.0, rel=1e-8)
    np.testing.assert_allclose(err, 0.25 * np.asarray(n_values, float) ** -3.0, rtol=1e-5)
    fig = convergence(ds, periods=2)
    e = fig.axes[4]
    lines = {ln.get_gid(): ln for ln in e.lines}
    assert "limit:yb_midspan" in lines and "fit:yb_midspan" in lines
    assert e.get_xscale() == "log" and e.get_yscale() == "log"
