"""The driver: figure kinds, make_figure from NetCDF paths, the paper's figure names and
their input files, and the command line."""

import re

import pytest
from test_plots_data import synthetic_study

from cvbvs.pipeline.dataset import write_netcdf
from cvbvs.plots import FIGURES, PAPER_FIGURES, make_figure, paper_figure, paper_inputs
from cvbvs.plots.__main__ import main


@pytest.fixture(scope="module")
def root(tmp_path_factory):
    """A results/datasets tree of synthetic studies: kbN at 1.58 and 3.15 and the example
    values of Figs 6-8."""
    root = tmp_path_factory.mktemp("datasets")
    for w in (1.58, 3.15):
        ds = synthetic_study()
        ds.attrs["omega"] = w
        write_netcdf(ds, root / "kbN" / f"omega{w:g}.nc")
    ex = synthetic_study(values=[1.767e11, 5.5955e11, 1.03075e12, 1.767e12],
                         amplitudes=None, study_name="examples-kbN")
    write_netcdf(ex, root / "examples-kbN" / "omega1.95.nc")
    write_netcdf(synthetic_study("n_modes", values=[1, 2, 3, 4]),
                 root / "convergence" / "omega1.95.nc")
    return root


def test_every_kind_is_callable():
    assert set(FIGURES) == {"bifurcation", "bifurcation_omegas", "spectrum_3d",
                            "spectrum_3d_omegas", "spectrum_map", "spectrum_map_omegas",
                            "four_panel", "convergence", "envelope", "regime_map",
                            "continuation", "basin", "orbits"}
    assert all(callable(f) and arity in ("one", "many", "folder")
               for f, arity in FIGURES.values())


def test_paper_figures_cover_the_paper():
    numbers = {int(m.group(1)) for name in PAPER_FIGURES
               if (m := re.fullmatch(r"fig(\d\d)[a-z_]*", name))}
    assert numbers == {3} | set(range(5, 25))
    for name, spec in PAPER_FIGURES.items():
        assert spec["kind"] in FIGURES, name
        assert spec["inputs"], name
    assert PAPER_FIGURES["fig09a"]["inputs"] == [("kbN", 1.58), ("kbN", 3.15)]
    assert PAPER_FIGURES["fig22"]["options"] == {"value": -0.117}
    assert str(paper_inputs("fig24b", "R")[1]) == "R/dx/omega2.98.nc"
    assert str(paper_inputs("fig03")[0]) == "results/analysed/convergence/omega1.95.nc"


def test_make_figure_from_paths_and_save(root, tmp_path):
    fig = make_figure("bifurcation", root / "kbN" / "omega1.58.nc", out_stem=tmp_path / "b")
    assert len(fig.axes) == 2
    assert (tmp_path / "b.png").stat().st_size > 1000
    assert (tmp_path / "b.svg").stat().st_size > 1000
    fig = make_figure("bifurcation_omegas", [root / "kbN" / "omega1.58.nc",
                                             root / "kbN" / "omega3.15.nc"])
    assert len(fig.axes) == 2
    with pytest.raises(ValueError, match="one dataset"):
        make_figure("envelope", root / "kbN" / "omega1.58.nc", root / "kbN" / "omega3.15.nc")
    with pytest.raises(KeyError, match="unknown figure kind"):
        make_figure("nope", synthetic_study())


def test_paper_figure(root, tmp_path):
    fig = paper_figure("fig07", root, tmp_path / "fig07", formats=("png",))
    assert len(fig.axes) == 8 and (tmp_path / "fig07.png").exists()
    assert "103.075" in fig._suptitle.get_text()
    fig = paper_figure("fig09b_map", root)
    assert len(fig.axes) == 4
    fig = paper_figure("fig03", root)  # three responses, two convergence measures
    assert len([ax for ax in fig.axes if ax.get_visible()]) == 5


def test_command_line(root, tmp_path, capsys):
    assert main(["list"]) == 0
    assert "fig05a" in capsys.readouterr().out
    assert main(["paper", "fig06", str(tmp_path / "p6"), "--root", str(root),
                 "--formats", "png"]) == 0
    assert (tmp_path / "p6.png").exists()
    assert main(["figure", "four_panel", str(tmp_path / "fp"),
                 str(root / "examples-kbN" / "omega1.95.nc"), "--set", "index=2",
                 "--set", 'dofs=["yb2"]', "--formats", "svg"]) == 0
    assert (tmp_path / "fp.svg").exists() and not (tmp_path / "fp.png").exists()
