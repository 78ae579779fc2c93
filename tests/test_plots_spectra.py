"""Spectra: frequency / f of bin j is j/P, the peaks of the synthetic period-2 signal sit at
f and f/2 with their amplitudes, in the 3-D waterfall and in the heat map."""

import json

import numpy as np
from matplotlib.colors import to_rgba
from test_plots_data import PERIODS, SPP, default_amplitudes, flat, synthetic_study

from cvbvs.plots import amplitude_spectrum, spectra, spectrum_3d, spectrum_map
from cvbvs.plots import spectrum_3d_omegas, spectrum_map_omegas
from cvbvs.plots import style as st
from cvbvs.plots.spectra import dense_per_period, pool_max


def test_amplitude_spectrum_peaks_and_amplitudes():
    ds = synthetic_study()
    a, b = default_amplitudes(6, 4)
    d = 3  # yb2
    f, amp = amplitude_spectrum(ds, 4, "yb2")
    np.testing.assert_allclose(f[:PERIODS + 1], np.arange(PERIODS + 1) / PERIODS)
    assert f[-1] == SPP / 2  # Nyquist, in units of f
    assert f[np.argmax(amp)] == 1.0
    np.testing.assert_allclose(amp[PERIODS], a[4, d], rtol=1e-10)
    np.testing.assert_allclose(amp[PERIODS // 2], b[4, d], rtol=1e-10)
    others = np.delete(amp, [PERIODS, PERIODS // 2])
    assert others.max() < 1e-12 * a[4, d]


def test_hann_window_keeps_the_peak():
    ds = synthetic_study()
    f, amp = amplitude_spectrum(ds, 0, "y2", window="hann")
    assert f[np.argmax(amp)] == 1.0


def test_dense_per_period_without_settings():
    ds = synthetic_study(with_settings=False)
    assert "settings" not in ds.attrs
    assert json.loads(ds.attrs["study"])["settings"] == {}
    assert dense_per_period(ds) == SPP


def test_unbounded_value_gives_nan_spectrum():
    ds = synthetic_study(status=[0, 0, 1, 0, 0, 0])
    x, f, amp = spectra(ds, "y2")
    assert np.isnan(amp[2]).all() and np.isfinite(amp[[0, 1, 3]]).all()
    assert f[-1] <= 4.0


def test_pool_max_keeps_peaks():
    f = np.arange(97) / 24
    amp = np.zeros((2, 97))
    amp[0, 24] = 1.0
    amp[1, 12] = 2.0
    edges, pooled = pool_max(f, amp, 20)
    assert pooled.shape[1] <= 20 and edges.size == pooled.shape[1] + 1
    row = np.searchsorted(edges, 1.0) - 1
    assert pooled[0].argmax() == row and pooled[0].max() == 1.0
    assert edges[np.argmax(pooled[1])] <= 0.5 < edges[np.argmax(pooled[1]) + 1]


def test_spectrum_map_axes_labels_and_peak():
    ds = synthetic_study()
    fig = spectrum_map(ds)
    data = [ax for ax in fig.axes if ax.get_label() != "<colorbar>"]
    assert len(fig.axes) == 4 and len(data) == 2  # two maps, two colour bars
    for ax, dof in zip(data, ("y2", "yb1")):
        mesh = ax.collections[0]
        assert mesh.get_gid() == "spectrum_map"
        coords = mesh.get_coordinates()  # (rows + 1, cols + 1, 2)
        rows = coords[:, 0, 1]
        c = np.ma.getdata(mesh.get_array()).reshape(rows.size - 1, -1)
        xs = 0.5 * (coords[0, 1:, 0] + coords[0, :-1, 0])
        np.testing.assert_allclose(xs, ds["kbN"].values)
        for j in range(c.shape[1]):
            k = np.nanargmax(c[:, j])
            assert rows[k] <= 1.0 < rows[k + 1]  # the peak row holds frequency f
        assert ax.get_ylabel() == "frequency / f"
        assert ax.get_title(loc="left").endswith(dof)
    assert flat(data[-1].get_xlabel()) == "$k_{bN}$ ($10^{10}$)"


def test_spectrum_3d_lines_are_the_spectra():
    ds = synthetic_study(motion=["period_1", "period_1", "period_2", "period_2", "chaotic",
                                 "quasi_periodic"])
    fig = spectrum_3d(ds)
    assert len(fig.axes) == 2 and all(ax.name == "3d" for ax in fig.axes)
    ax = fig.axes[1]
    lines = [ln for ln in ax.lines if (ln.get_gid() or "").startswith("value:")]
    assert len(lines) == ds.sizes["kbN"]
    for ln in lines:
        i = int(ln.get_gid().split(":")[1])
        fx, py, az = ln.get_data_3d()
        f, amp = amplitude_spectrum(ds, i, "yb1")
        keep = f <= 4.0
        np.testing.assert_allclose(fx, f[keep])
        np.testing.assert_allclose(az, amp[keep])
        assert np.all(py == ds["kbN"].values[i])
        assert fx[np.argmax(az)] == 1.0
        meaning = st.motion_of(ds)[1][int(ds["motion"].values[i])]
        assert to_rgba(ln.get_color()) == to_rgba(st.motion_colour(meaning))
    assert ax.get_xlabel() == "frequency / f"
    assert "kbN" in ax.get_ylabel() and r"10^{10}" in ax.get_ylabel()


def test_spectrum_3d_subsamples_many_values():
    ds = synthetic_study(values=np.arange(2, 30) * 1.4725e10,
                         amplitudes=(np.full((28, 4), 1e-6), np.zeros((28, 4))))
    fig = spectrum_3d(ds, dofs=("y2",), max_lines=10)
    assert len(fig.axes[0].lines) == 10


def test_omega_variants():
    ds1, ds2 = synthetic_study(), synthetic_study()
    ds2.attrs["omega"] = 3.15
    fig = spectrum_map_omegas([ds1, ds2], dof="yb1")
    maps = [ax for ax in fig.axes if ax.get_label() != "<colorbar>"]
    assert len(maps) == 2
    assert "1.95" in maps[0].get_title(loc="left") and "3.15" in maps[1].get_title(loc="left")
    fig = spectrum_3d_omegas([ds1, ds2])
    assert len(fig.axes) == 2


def test_spectrum_map_leaves_grid_gaps_blank():
    values = np.array([2, 3, 4, 7, 8]) * 1.4725e10  # 5 and 6 missing (a partial run)
    a = np.full((5, 4), 1e-6)
    ds = synthetic_study(values=values, amplitudes=(a, 0 * a))
    fig = spectrum_map(ds, dofs=("y2",))
    mesh = fig.axes[0].collections[0]
    owner = mesh.cvbvs_columns
    assert owner.tolist() == [0, 1, 2, -1, 3, 4]
    c = mesh.get_array().reshape(-1, owner.size)
    assert np.ma.getmaskarray(c)[:, 3].all()
    edges = mesh.get_coordinates()[0, :, 0]
    step = 1.4725e10
    np.testing.assert_allclose(edges[3:5], [4.5 * step, 6.5 * step], rtol=0.02)


def test_spectrum_3d_legend_with_motion():
    motion = ["period_1", "period_1", "period_2", "period_2", "chaotic", "quasi_periodic"]
    fig = spectrum_3d(synthetic_study(motion=motion))
    assert [t.get_text() for t in fig.legends[0].get_texts()] == ["P1", "P2", "QP", "chaos"]
    assert not spectrum_3d(synthetic_study()).legends
