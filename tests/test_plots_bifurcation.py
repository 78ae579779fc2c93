"""Bifurcation diagrams: the plotted dots are the dataset's Poincare samples, labels come from
the attributes, motion types get their colours, unbounded values are marked."""

import numpy as np
import pytest
from matplotlib.colors import to_rgba
from test_plots_data import draw, flat, period2_points, synthetic_study

from cvbvs.plots import bifurcation, bifurcation_omegas, poincare_points
from cvbvs.plots import style as st

MOTIONS = ["period_1", "period_1", "period_2", "period_2", "chaotic", "unbounded"]


def data_axes(fig):
    return [ax for ax in fig.axes if ax.collections]


def test_axes_labels_and_offsets_without_motion():
    ds = synthetic_study()
    fig = bifurcation(ds)
    axes = data_axes(fig)
    assert len(fig.axes) == 2 and len(axes) == 2
    for ax, dof in zip(axes, ("y2", "yb1")):
        ylabel = flat(ax.get_ylabel())
        assert ylabel == f"{st.symbol('poincare_displacement', dof)} ($10^{{-6}}$)"
        # the scale as a journal prints it, not 0.000004-style ticks nor a "[x10^-6]" unit
        got = ax.collections[0].get_offsets()
        want = ds["poincare_displacement"].sel(dof=dof).values  # (kbN, period)
        x = np.repeat(ds["kbN"].values, want.shape[1])
        np.testing.assert_array_equal(got[:, 0], x)
        np.testing.assert_array_equal(got[:, 1], want.ravel())
    assert flat(axes[-1].get_xlabel()) == "$k_{bN}$ ($10^{10}$)"
    assert r"10^{10}" in axes[-1].get_xlabel()


def test_period2_points_are_known():
    ds = synthetic_study()
    x, y, idx = poincare_points(ds, "yb1")
    for i in range(ds.sizes["kbN"]):
        got = np.unique(np.round(y[idx == i], 18))
        np.testing.assert_allclose(got, period2_points(ds, i, "yb1"), rtol=1e-12)
        assert got.size == (1 if i < 2 else 2)
        assert np.all(x[idx == i] == ds["kbN"].values[i])


def test_colours_per_motion_type_and_legend():
    ds = synthetic_study(motion=MOTIONS, chaotic=[4], status=[0, 0, 0, 0, 0, 1])
    fig = bifurcation(ds)
    ax = data_axes(fig)[0]
    by_gid = {c.get_gid(): c for c in ax.collections}
    assert set(by_gid) == {"motion:period_1", "motion:period_2", "motion:chaotic",
                           "motion:unbounded"}
    for gid, coll in by_gid.items():
        meaning = gid.split(":", 1)[1]
        np.testing.assert_allclose(coll.get_facecolors()[0], to_rgba(st.motion_colour(meaning)))
        xs = np.unique(coll.get_offsets()[:, 0])
        expect = ds["kbN"].values[[i for i, m in enumerate(MOTIONS) if m == meaning]]
        np.testing.assert_array_equal(xs, expect)
    legend = fig.legends[0]
    texts = [t.get_text() for t in legend.get_texts()]
    assert texts == ["P1", "P2", "chaos", "unbounded"]
    # every finite sample is drawn exactly once
    total = sum(len(c.get_offsets()) for c in ax.collections)
    assert total == np.isfinite(ds["poincare_displacement"].sel(dof="y2").values).sum()


def test_unbounded_values_marked():
    ds = synthetic_study(status=[0, 1, 0, 0, 0, 0])
    fig = bifurcation(ds)
    for ax in fig.axes:
        marks = [ln for ln in ax.lines if ln.get_gid() == "unbounded"]
        assert len(marks) == 1
        np.testing.assert_array_equal(marks[0].get_xdata(), ds["kbN"].values[[1]])
    assert [t.get_text() for t in fig.legends[0].get_texts()] == ["unbounded"]


def test_no_legend_and_dark_dots_without_motion():
    fig = bifurcation(synthetic_study())
    assert not fig.legends
    np.testing.assert_allclose(fig.axes[0].collections[0].get_facecolors()[0],
                               to_rgba(st.DOT_COLOUR))


def test_period1_branch_has_distinct_tick_labels_and_labels_do_not_overlap():
    # every value period 1 with the same samples: a tiny y range must not print ten
    # identical tick labels, and the two long y labels must not run into each other
    a = np.zeros((3, 4)) + 1e-6
    ds = synthetic_study(values=np.array([2, 3, 4]) * 1.4725e10, amplitudes=(a, 0 * a))
    fig = draw(bifurcation(ds))
    for ax in fig.axes:
        labels = [t.get_text() for t in ax.get_yticklabels() if t.get_text()]
        assert len(labels) == len(set(labels)) >= 2
    r = fig.canvas.get_renderer()
    b0 = fig.axes[0].yaxis.label.get_window_extent(r)
    b1 = fig.axes[1].yaxis.label.get_window_extent(r)
    assert not b0.overlaps(b1)


def test_multi_omega_figure():
    ds1, ds2 = synthetic_study(), synthetic_study()
    ds2.attrs["omega"] = 3.15
    fig = bifurcation_omegas([ds1, ds2], dofs=("y2", "yb1"))
    axes = data_axes(fig)
    assert len(axes) == 4
    titles = [ax.get_title(loc="left") for ax in axes]
    assert "1.95" in titles[0] and "3.15" in titles[2]
    np.testing.assert_array_equal(axes[3].collections[0].get_offsets()[:, 1],
                                  ds2["poincare_displacement"].sel(dof="yb1").values.ravel())
    fig = bifurcation_omegas([ds1, ds2])
    assert len(data_axes(fig)) == 2


def test_optional_lyapunov_panel():
    from cvbvs.pipeline.dataset import STUDY_VARIABLES

    ds = synthetic_study()
    assert len(bifurcation(ds, lyapunov=True).axes) == 2  # no such variable: no panel
    lam = np.array([-0.2, -0.1, 0.3, 0.5, -0.4, 0.1])
    ds["lyapunov_per_period"] = ("kbN", lam)
    ds["lyapunov_per_period"].attrs.update(
        long_name=STUDY_VARIABLES["lyapunov_per_period"][0], units="1")
    fig = bifurcation(ds, lyapunov=True)
    assert len(fig.axes) == 3
    line = [ln for ln in fig.axes[2].lines if ln.get_gid() == "lyapunov"][0]
    np.testing.assert_array_equal(line.get_ydata(), lam)
    assert flat(fig.axes[2].get_ylabel()) == "largest Lyapunov exponent per forcing period"


def test_lyapunov_panel_shows_the_interval():
    from cvbvs.pipeline.dataset import STUDY_VARIABLES

    ds = synthetic_study()
    lam = np.array([-0.2, -0.1, 0.3, 0.5, -0.4, 0.1])
    half = np.array([0.01, 0.02, 0.4, 0.05, 0.01, 0.02])  # the third interval reaches 0
    for name, values in (("lyapunov_per_period", lam), ("lyapunov_ci_low", lam - half),
                         ("lyapunov_ci_high", lam + half)):
        ds[name] = ("kbN", values)
        ds[name].attrs.update(long_name=STUDY_VARIABLES[name][0], units="1")
    ax = bifurcation(ds, lyapunov=True).axes[2]
    band = [c for c in ax.collections if c.get_gid() == "lyapunov_interval"][0]
    vertices = band.get_paths()[0].vertices
    assert vertices[:, 1].min() == pytest.approx((lam - half).min())
    assert vertices[:, 1].max() == pytest.approx((lam + half).max())
    # chaos colour only where the interval excludes zero: 0.5 and 0.1, not 0.3
    marked = [ln for ln in ax.lines if ln.get_gid() != "lyapunov" and ln.get_marker() == "o"]
    np.testing.assert_array_equal(marked[0].get_ydata(), [0.5, 0.1])
