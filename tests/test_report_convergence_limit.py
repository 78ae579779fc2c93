"""The book's truncation fragments (cvbvs.report.convergence_limit) on datasets with known
answers: an exact power law, and two kbN sweeps that differ at one value."""

from types import SimpleNamespace

import numpy as np
import pytest
import xarray as xr
from test_plots_data import synthetic_study

from cvbvs.report import convergence_limit as cl


def _power_law_study():
    n_values = [1, 2, 3, 5, 9, 17, 33]
    ds = synthetic_study("n_modes", values=n_values)
    base = ds["yb_midspan"].isel(n_modes=0).values.copy()
    base = base - base.mean()
    base = base / np.ptp(base)
    for i, n in enumerate(n_values):
        # range a(n) = 2 (1 - 0.5 n^-3): within 1 % from n = 4 on, so first at n = 5
        ds["yb_midspan"][i] = base * 2.0 * (1 - 0.5 * n ** -3.0)
    return ds


def test_limit_rows_recover_the_power_law_and_the_first_converged_n():
    rows = {r["variable"]: r for r in cl.limit_rows(_power_law_study())}
    mid = rows["yb_midspan"]
    assert mid["ex"].rate == pytest.approx(3.0, abs=1e-4)
    assert mid["ex"].limit == pytest.approx(2.0, rel=1e-8)
    assert mid["err_n2"] == pytest.approx(0.5 / 8, rel=1e-5)
    assert mid["converged"] == 5


def test_limit_md_states_the_numbers():
    study = SimpleNamespace(name="convergence", parameter="n_modes",
                            datasets={1.95: _power_law_study()})
    md = cl.limit_md(SimpleNamespace(studies={"convergence": study}))
    row = next(line for line in md.splitlines() if line.startswith("| yb at midspan"))
    assert "| 3 |" in row.replace(" 3.0 ", " 3 ")  # the rate
    assert "yb at midspan is within 1 % of its limit from n = 5 on" in md


def _sweep(values, labels, components, scale):
    k = np.asarray(values, float)
    t = np.linspace(0, 1, 50)
    shape = np.sin(2 * np.pi * t)
    dofs = ["y1", "y2"]
    ds = xr.Dataset(
        {"motion_label": ("kbN", labels), "main_components": ("kbN", components),
         "yb_midspan": (("kbN", "sample"), scale * np.outer(np.ones(k.size), shape)),
         "displacement_max": (("kbN", "dof"), scale * np.ones((k.size, 2))),
         "displacement_min": (("kbN", "dof"), -scale * np.ones((k.size, 2)))},
        coords={"kbN": k, "dof": dofs, "sample": t})
    return ds


def test_converged_variant_counts_the_changed_verdicts():
    base = _sweep([1.0, 2.0, 3.0, 4.0], ["period-1"] * 4, ["f"] * 4, 1.0)
    var = _sweep([1.0, 3.0], ["period-1", "period-2"], ["f", "f, f/2"], 2.0)
    data = SimpleNamespace(studies={
        "kbN": SimpleNamespace(parameter="kbN", datasets={1.95: base}, record={}),
        "kbN-converged": SimpleNamespace(parameter="kbN", datasets={1.95: var},
                                         record={"fixed": {"n_modes": 25}})})
    md = cl.converged_variant_md(data)
    assert "on the 2 kbN values both studies ran, n = 25" in md
    assert "the motion label changes at 1 value and" in md
    assert "(what Table 2's rows are made of) at 1 value." in md
    assert "| 3 | period-1 | period-2 |" in md
    assert "y2 2 to 2" in md and "yb at midspan 2 to 2" in md
