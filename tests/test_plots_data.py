"""Synthetic study datasets in the layout of cvbvs.pipeline.gather.study_dataset, with signals whose
Poincare points, spectra and envelopes are known exactly; and checks of the builder itself.

Value i of a study carries, for every coordinate d,

    q_d(tau) = OFFSET[d] + A[i, d] cos(omega tau) + B[i, d] cos(omega tau / 2 + PHI)

so that the stroboscopic samples (tau_k = tau0 + 2 pi k / omega, tau0 a whole number of
periods) alternate between OFFSET + A + B cos(PHI) and OFFSET + A - B cos(PHI) when B != 0
(period 2) and sit at OFFSET + A + B cos PHI otherwise; the spectrum has amplitude A at
frequency f and B at f / 2.  Other signals can be given per value and coordinate.
"""

from __future__ import annotations

import json
import warnings

import matplotlib

matplotlib.use("Agg")

import numpy as np  # noqa: E402
import pytest  # noqa: E402
import xarray as xr  # noqa: E402

from cvbvs.pipeline.dataset import PARAMETERS, STUDY_VARIABLES, VARIABLES, dof_names

OMEGA = 1.95
SPP = 16  # dense samples per period
PERIODS = 12  # dense periods (even: f/2 falls on a bin)
N_POINCARE = 24
PHI = 0.3
PERIOD_TAU = 2 * np.pi / OMEGA
TAU0 = 40 * PERIOD_TAU  # the dense record starts after 40 periods
MOTION_MEANINGS = "period_1 period_2 period_3 quasi_periodic chaotic unbounded undecided"

DEFAULT_PARAMETER_VALUES = {
    "kbN": np.arange(2, 8) * 1.4725e10, "mu": np.linspace(0.016, 0.09, 6),
    "fp": np.linspace(0.005, 0.057, 6), "dx": np.linspace(-0.5, 0.0, 6),
    "n_modes": np.array([1, 2, 3]),
}


def default_amplitudes(n_values: int, n_dof: int):
    """A (value, dof) and B (value, dof): values 0, 1 period 1, the others period 2."""
    a = np.zeros((n_values, n_dof))
    b = np.zeros((n_values, n_dof))
    for i in range(n_values):
        for d in range(n_dof):
            a[i, d] = 1e-6 * (1 + 0.1 * i) * (1 + 0.5 * d)
            b[i, d] = 0.0 if i < 2 else 0.3e-6 * (1 + 0.2 * d)
    return a, b


def offsets(n_dof: int) -> np.ndarray:
    return 5e-6 * (1 + np.arange(n_dof)) / n_dof


def signal(tau, offset, a, b):
    q = offset + a * np.cos(OMEGA * tau) + b * np.cos(OMEGA * tau / 2 + PHI)
    v = -a * OMEGA * np.sin(OMEGA * tau) - b * OMEGA / 2 * np.sin(OMEGA * tau / 2 + PHI)
    return q, v


def synthetic_study(parameter: str = "kbN", values=None, n_modes: int = 2, amplitudes=None,
                    motion: list[str] | None = None, status=None, chaotic=(),
                    padded: bool | None = None, positions=(0.25, 0.5), study_name=None,
                    profile_options=None, omega: float = OMEGA,
                    with_settings: bool = True, offset: bool = True) -> xr.Dataset:
    """A study dataset in the pipeline's layout.

    ``amplitudes``: (A, B) arrays (value, dof); ``motion``: one meaning per value (adds the
    ``motion`` flag variable); ``status``: 0/1 per value (1: the record is NaN from its
    middle on, as an unbounded stop); ``chaotic``: value indices whose Poincare samples are
    replaced by scattered points; ``offset=False`` drops the constant (static) part;
    ``padded``: the convergence layout (value i has
    ``values[i]`` modes, higher modes NaN) -- default for parameter n_modes."""
    if omega != OMEGA:
        raise ValueError("the synthetic signals are built for OMEGA")
    values = np.asarray(DEFAULT_PARAMETER_VALUES[parameter] if values is None else values)
    padded = parameter == "n_modes" if padded is None else padded
    n_max = int(values.max()) if padded else n_modes
    dofs = dof_names(n_max)
    nv, nd = values.size, len(dofs)
    a, b = default_amplitudes(nv, nd) if amplitudes is None else amplitudes
    off = offsets(nd) if offset else np.zeros(nd)
    tau_dense = TAU0 + np.arange(PERIODS * SPP) * PERIOD_TAU / SPP
    tau_p = np.arange(N_POINCARE) * PERIOD_TAU + 30 * PERIOD_TAU  # overlaps the dense record
    q = np.empty((nv, tau_dense.size, nd))
    v = np.empty_like(q)
    pq = np.empty((nv, N_POINCARE, nd))
    pv = np.empty_like(pq)
    rng = np.random.default_rng(1)
    for i in range(nv):
        for d in range(nd):
            q[i, :, d], v[i, :, d] = signal(tau_dense, off[d], a[i, d], b[i, d])
            pq[i, :, d], pv[i, :, d] = signal(tau_p, off[d], a[i, d], b[i, d])
        if i in chaotic:
            pq[i] = off[None, :] + 1e-6 * rng.standard_normal((N_POINCARE, nd))
            pv[i] = 1e-6 * rng.standard_normal((N_POINCARE, nd))
    n_of = [int(values[i]) if padded else n_modes for i in range(nv)]
    for i, n in enumerate(n_of):
        for arr in (q, v, pq, pv):
            arr[i, :, 2 + n:] = np.nan
    st = np.zeros(nv, dtype=np.int8) if status is None else np.asarray(status, dtype=np.int8)
    for i in np.flatnonzero(st):
        for arr in (q, v):
            arr[i, arr.shape[1] // 2:, :] = np.nan
        for arr in (pq, pv):
            arr[i, N_POINCARE // 2:, :] = np.nan
    b_pos, x0_pos = positions

    def modal_sum(x):
        out = np.empty((nv, tau_dense.size))
        for i, n in enumerate(n_of):
            out[i] = q[i, :, 2:2 + n] @ np.sin(np.pi * x * np.arange(1, n + 1))
        return out

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # padded modes: all-NaN columns
        q_min, q_max = np.nanmin(q, axis=1), np.nanmax(q, axis=1)
    data = {
        "poincare_displacement": ((parameter, "period", "dof"), pq),
        "poincare_velocity": ((parameter, "period", "dof"), pv),
        "displacement": ((parameter, "sample", "dof"), q),
        "velocity": ((parameter, "sample", "dof"), v),
        "yb_midspan": ((parameter, "sample"), modal_sum(0.5)),
        "yb_vehicle": ((parameter, "sample"), modal_sum(b_pos)),
        "yb_exciter": ((parameter, "sample"), modal_sum(x0_pos)),
        "q_static": ((parameter, "dof"), np.where(np.isnan(q[:, 0, :]), np.nan,
                                                   np.broadcast_to(off, (nv, nd)))),
        "status": (parameter, st),
        "omega_tau": (parameter, np.full(nv, omega)),
        "displacement_min": ((parameter, "dof"), q_min),
        "displacement_max": ((parameter, "dof"), q_max),
    }
    ds = xr.Dataset(
        data,
        coords={
            parameter: (parameter, values),
            "dof": ("dof", dofs),
            "period": ("period", np.arange(N_POINCARE)),
            "sample": ("sample", np.arange(tau_dense.size)),
            "poincare_time": ((parameter, "period"), np.broadcast_to(tau_p, (nv, N_POINCARE))),
            "dense_time": ((parameter, "sample"), np.broadcast_to(tau_dense, (nv, tau_dense.size))),
        },
    )
    for name in ds.variables:
        if name in VARIABLES:
            ds[name].attrs.update(long_name=VARIABLES[name][0], units=VARIABLES[name][1])
        elif name in STUDY_VARIABLES:
            ds[name].attrs.update(long_name=STUDY_VARIABLES[name][0],
                                  units=STUDY_VARIABLES[name][1])
    ds[parameter].attrs.update(long_name=PARAMETERS[parameter][0], units=PARAMETERS[parameter][1])
    ds["dense_time"].attrs.update(long_name=VARIABLES["sample"][0], units=VARIABLES["sample"][1])
    ds["status"].attrs.update(flag_values=np.array([0, 1], dtype=np.int8),
                              flag_meanings="ok unbounded")
    if motion is not None:
        meanings = MOTION_MEANINGS.split()
        ds["motion"] = (parameter, np.array([meanings.index(m) for m in motion], dtype=np.int8))
        ds["motion"].attrs.update(long_name="type of motion", units="1",
                                  flag_values=np.arange(len(meanings), dtype=np.int8),
                                  flag_meanings=MOTION_MEANINGS)
    settings = {"transient_periods": 20, "sampled_periods": N_POINCARE,
                "steps_per_period": 128, "dense_per_period": SPP, "dense_periods": PERIODS}
    fixed = {"b": b_pos, "x0": x0_pos}
    if parameter == "dx":
        fixed = {"x0": x0_pos}
    options = {"dx_moves": "vehicle", **(profile_options or {})}
    profile_yaml = "name: synthetic\noptions:\n" + "".join(
        f"  {k}: {val}\n" for k, val in options.items())
    ds.attrs.update({
        "title": f"synthetic study {parameter}",
        "study": json.dumps({"name": study_name or parameter, "parameter": parameter,
                             "values": values.tolist(), "omegas": [omega], "fixed": fixed,
                             "settings": settings if with_settings else {}}),
        "parameter": parameter,
        "omega": omega,
        "profile": profile_yaml,
        "coefficients_first_value": json.dumps({"n_modes": n_of[0], "b": b_pos, "x0": x0_pos}),
        "git_commit": "synthetic",
    })
    if with_settings:
        ds.attrs["settings"] = json.dumps({**settings, "method": "synthetic"})
    return ds


def draw(fig):
    """Lay out and render ``fig`` (Agg, in memory), so text positions and tick labels exist."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    FigureCanvasAgg(fig).draw()
    return fig


def flat(text: str) -> str:
    """Whitespace (line breaks of wrapped labels) collapsed to single spaces."""
    return " ".join(str(text).split())


def period2_points(ds, index: int, dof: str) -> np.ndarray:
    """The two (or one) distinct Poincare values of a value built by :func:`synthetic_study`
    with the default amplitudes."""
    d = [str(x) for x in ds["dof"].values].index(dof)
    a, b = default_amplitudes(ds.sizes[ds.attrs["parameter"]], ds.sizes["dof"])
    off = offsets(ds.sizes["dof"])
    # tau_k = (k + 30) periods: cos(omega tau/2 + PHI) = cos(pi (k + 30) + PHI)
    return np.unique(np.round([off[d] + a[index, d] + b[index, d] * np.cos(PHI),
                               off[d] + a[index, d] - b[index, d] * np.cos(PHI)], 18))


# --- the builder itself ----------------------------------------------------------------------

def test_builder_layout_matches_the_pipeline():
    ds = synthetic_study()
    assert ds["poincare_displacement"].dims == ("kbN", "period", "dof")
    assert ds["displacement"].dims == ("kbN", "sample", "dof")
    assert ds["dense_time"].dims == ("kbN", "sample")
    assert ds["yb_vehicle"].dims == ("kbN", "sample")
    assert json.loads(ds.attrs["settings"])["dense_per_period"] == SPP
    assert ds["kbN"].attrs["long_name"] == PARAMETERS["kbN"][0]


def test_builder_period2_points():
    ds = synthetic_study()
    got = np.unique(np.round(ds["poincare_displacement"].isel(kbN=3).sel(dof="y2").values, 18))
    np.testing.assert_allclose(got, period2_points(ds, 3, "y2"), rtol=1e-12)
    assert got.size == 2
    got1 = np.unique(np.round(ds["poincare_displacement"].isel(kbN=0).sel(dof="y2").values, 18))
    assert got1.size == 1


def test_builder_convergence_padding():
    ds = synthetic_study("n_modes")
    assert list(ds["dof"].values) == ["y1", "y2", "yb1", "yb2", "yb3"]
    assert np.isnan(ds["displacement"].isel(n_modes=0).sel(dof="yb2")).all()
    assert np.isfinite(ds["displacement"].isel(n_modes=2).sel(dof="yb3")).all()


@pytest.mark.parametrize("parameter", ["mu", "fp", "dx"])
def test_builder_other_parameters(parameter):
    ds = synthetic_study(parameter)
    assert ds.attrs["parameter"] == parameter
    assert ds[parameter].size == 6
