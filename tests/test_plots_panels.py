"""Four-panel figures: waveform, spectrum, phase diagram and Poincare map of one value show
that value's records."""

import numpy as np
import pytest
from matplotlib.colors import to_rgba
from test_plots_data import SPP, flat, synthetic_study

from cvbvs.plots import four_panel, value_index
from cvbvs.plots import style as st


def by_gid(ax, gid):
    items = [a for a in list(ax.lines) + list(ax.collections) if a.get_gid() == gid]
    assert len(items) == 1, (gid, [a.get_gid() for a in ax.lines])
    return items[0]


def test_value_selection():
    ds = synthetic_study()
    assert value_index(ds, value=ds["kbN"].values[3]) == 3
    assert value_index(ds, index=-1) == 5
    with pytest.raises(ValueError, match="not among"):
        value_index(ds, value=1.0)
    with pytest.raises(IndexError):
        value_index(ds, index=6)


def test_eight_panels_show_the_value_records():
    ds = synthetic_study()
    i, periods = 3, 4
    fig = four_panel(ds, value=ds["kbN"].values[i], periods=periods)
    assert len(fig.axes) == 8
    rows = np.array(fig.axes).reshape(2, 4)
    for r, dof in enumerate(("y2", "yb1")):
        a, b, c, d = rows[r]
        q = ds["displacement"].isel(kbN=i).sel(dof=dof).values
        v = ds["velocity"].isel(kbN=i).sel(dof=dof).values
        tau = ds["dense_time"].isel(kbN=i).values
        wave = by_gid(a, "waveform").get_xydata()
        np.testing.assert_array_equal(wave[:, 0], tau[-periods * SPP:])
        np.testing.assert_array_equal(wave[:, 1], q[-periods * SPP:])
        f, amp = by_gid(b, "spectrum").get_xydata().T
        assert f[np.argmax(amp)] == 1.0
        assert f[-1] == 4.0
        assert f[0] == 1 / 12  # bin 0 (the removed mean) is not drawn
        np.testing.assert_array_equal(by_gid(c, "phase").get_xydata(), np.c_[q, v])
        pts = by_gid(d, "poincare").get_offsets()
        np.testing.assert_array_equal(pts[:, 0],
                                      ds["poincare_displacement"].isel(kbN=i).sel(dof=dof))
        np.testing.assert_array_equal(pts[:, 1],
                                      ds["poincare_velocity"].isel(kbN=i).sel(dof=dof))
        assert np.unique(np.round(pts[:, 0], 18)).size == 2  # period 2: two points
        q_symbol, v_symbol = st.symbol("displacement", dof), st.symbol("velocity", dof)
        assert flat(a.get_ylabel()).startswith(q_symbol)  # "$y_2$ ($10^{-6}$)"
        assert flat(c.get_xlabel()).startswith(q_symbol)
        assert flat(c.get_ylabel()).startswith(v_symbol)
        assert a.get_xlabel() == r"$\tau$"
        # Poincare instants inside the waveform window are drawn on it
        samples = by_gid(a, "waveform_samples").get_xydata()
        assert np.allclose(np.interp(samples[:, 0], wave[:, 0], wave[:, 1]), samples[:, 1],
                           rtol=1e-9)
    titles = [ax.get_title(loc="left") for ax in rows[0]]
    assert titles == ["(a1) waveform", "(b1) frequency spectrum", "(c1) phase diagram",
                      "(d1) Poincaré map"]
    assert fig._suptitle.get_text().startswith("$k_{bN}$ = 7.3625$\\times10^{10}$, ")


def test_linear_spectrum_and_motion_in_title():
    motion = ["period_1", "period_1", "period_2", "period_2", "chaotic", "quasi_periodic"]
    ds = synthetic_study(motion=motion, chaotic=[4])
    fig = four_panel(ds, index=4, spectrum_scale="linear", dofs=("yb2",))
    assert len(fig.axes) == 4
    assert fig._suptitle.get_text().endswith(": chaos")
    pts = by_gid(fig.axes[3], "poincare")
    np.testing.assert_allclose(pts.get_facecolors()[0], to_rgba(st.motion_colour("chaotic")))
    assert fig.axes[1].get_yscale() == "linear"


def test_unbounded_value_is_drawn_and_flagged():
    ds = synthetic_study(status=[0, 0, 0, 1, 0, 0])
    fig = four_panel(ds, index=3)
    assert "(unbounded)" in fig._suptitle.get_text()
    pts = by_gid(fig.axes[3], "poincare").get_offsets()
    assert len(pts) == np.isfinite(ds["poincare_displacement"].isel(kbN=3).sel(dof="y2")).sum()
