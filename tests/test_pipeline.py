"""End to end: the Snakemake pipeline on the tiny config (.test/config), in a temporary copy.

The project (Snakefile, workflow/, cvbvs/) is copied so that the tests can edit the core and
the config without touching the checkout; jobs import the copied package via PYTHONPATH.
"""

import json
import os
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import xarray as xr
import yaml

from tiny_project import copy_project, run_snakemake


def dry_run_counts(workdir: Path) -> dict[str, int]:
    """Jobs a dry run would execute, per rule (empty when there is nothing to do)."""
    proc = run_snakemake(workdir, "-n", "-q", "rules")
    text = proc.stdout + proc.stderr
    counts = {}
    for rule, count in re.findall(r"^(\w+)\s+(\d+)\s*$", text, flags=re.M):
        if rule != "total":
            counts[rule] = int(count)
    return counts


def edit_config(workdir: Path, change) -> None:
    path = workdir / "config" / "config.yaml"
    config = yaml.safe_load(path.read_text())
    change(config)
    path.write_text(yaml.safe_dump(config, sort_keys=False))


@pytest.fixture(scope="module")
def project(tmp_path_factory) -> Path:
    work = copy_project(tmp_path_factory.mktemp("pipeline"))
    run_snakemake(work, "-j2", "-q", "rules")
    return work


@pytest.mark.pipeline
def test_jobs_import_the_copied_package(project):
    out = subprocess.run([sys.executable, "-c", "import cvbvs; print(cvbvs.__file__)"],
                         env={**os.environ, "PYTHONPATH": str(project)}, cwd="/",
                         capture_output=True, text=True, check=True).stdout
    assert out.strip().startswith(str(project))


@pytest.mark.pipeline
def test_datasets_values_coordinates_and_attributes(project):
    config = yaml.safe_load((project / "config" / "config.yaml").read_text())
    ds = xr.open_dataset(project / "results/datasets/kbN/omega1.95.nc")
    np.testing.assert_allclose(ds.kbN.values, np.arange(2, 5) * 1.4725e10, rtol=1e-15)
    assert ds.kbN.attrs["units"] == "1" and "kbN" in ds.kbN.attrs["long_name"]
    for name in ds.variables:
        assert ds[name].attrs.get("long_name") and "units" in ds[name].attrs, name
    assert (ds.status.values == 0).all()
    assert ds.sizes["period"] == config["settings"]["sampled_periods"]
    assert ds.sizes["sample"] == config["settings"]["dense_periods"] * 16
    study = json.loads(ds.attrs["study"])
    assert study["fixed"] == config["studies"]["kbN"]["fixed"]
    assert yaml.safe_load(ds.attrs["profile"])["name"] == "literal"
    assert json.loads(ds.attrs["versions"])["numpy"] == np.__version__
    assert ds.attrs["git_commit"]
    # the gathered values are those a direct simulation gives
    from cvbvs.solve.simulate import simulate

    direct = simulate("literal", **config["studies"]["kbN"]["fixed"], omega=1.95,
                      kbN=3 * 1.4725e10, **config["settings"])
    np.testing.assert_allclose(ds.poincare_displacement.sel(kbN=3 * 1.4725e10).values,
                               direct.poincare[:, :4], rtol=1e-11, atol=0)
    # every study and omega of the config has its dataset; dx coordinate is monotonic
    for name, spec in config["studies"].items():
        for w in spec["omegas"]:
            assert (project / f"results/datasets/{name}/omega{w}.nc").is_file()
    dx = xr.open_dataset(project / "results/datasets/dx/omega1.95.nc").dx.values
    assert np.all(np.diff(dx) > 0) and dx[0] == pytest.approx(-0.5)
    conv = xr.open_dataset(project / "results/datasets/convergence/omega1.95.nc")
    assert list(conv.n_modes.values) == [1, 2, 3]
    assert np.isnan(conv.displacement.sel(n_modes=1, dof="yb2")).all()


@pytest.mark.pipeline
def test_second_run_does_nothing(project):
    assert dry_run_counts(project) == {}


@pytest.mark.pipeline
@pytest.mark.parametrize("how", ["copied", "moved"])
def test_a_copied_or_moved_project_reuses_its_results(project, tmp_path, how):
    """No input or parameter of a rule holds a path that changes with the checkout: a
    finished project copied (or moved) elsewhere -- to a cluster -- has nothing to do."""
    import shutil

    copy = tmp_path / "elsewhere" / "project"
    shutil.copytree(project, copy, symlinks=True)  # copy2: the modification times stay
    if how == "moved":  # and the original is gone
        moved = tmp_path / "moved"
        copy.rename(moved)
        copy = moved
    assert dry_run_counts(copy) == {}


def downstream(project: Path, datasets: int, tables: int) -> dict[str, int]:
    """Jobs downstream of the gathering: analysis, tables, every figure, the final target."""
    figures = len(list((project / "results" / "figures").glob("*.png")))
    return {"analyse_study": datasets, "table": tables, "figure": figures, "all": 1}


def figures_of(project: Path, study: str) -> int:
    """Figures that read a dataset of ``study`` (from the registry, as the rules do)."""
    from cvbvs.plots.registry import PAPER_FIGURES

    made = {p.stem for p in (project / "results" / "figures").glob("*.png")}
    return sum(1 for name in made if any(s == study for s, _ in PAPER_FIGURES[name]["inputs"]))


@pytest.mark.pipeline
def test_editing_one_study_reruns_exactly_its_jobs(project):
    edit_config(project, lambda c: c["studies"]["kbN"]["fixed"].update(fp=2.9e-2))
    expected = {"simulate_value": 3, "gather_study": 1, "analyse_study": 1, "table": 1,
                "figure": figures_of(project, "kbN"), "all": 1}
    assert dry_run_counts(project) == expected
    run_snakemake(project, "-j2", "-q", "rules")
    # extending the sweep reuses the values already computed
    edit_config(project, lambda c: c["studies"]["kbN"]["grid"].update(last=5))
    assert dry_run_counts(project) == {**expected, "simulate_value": 1}
    run_snakemake(project, "-j2", "-q", "rules")
    assert dry_run_counts(project) == {}


def edited(path: Path):
    """Context: append a comment to a source file (a real content change), then restore it,
    its time stamp too (the session's compiled kernel, copied in, has no checksums recorded
    that would tell Snakemake a restored kernels.py is unchanged)."""
    import contextlib
    import os

    @contextlib.contextmanager
    def change():
        original, stamp = path.read_text(), path.stat()
        path.write_text(original + "\n# an edit\n")
        try:
            yield
        finally:
            path.write_text(original)
            os.utime(path, ns=(stamp.st_atime_ns, stamp.st_mtime_ns))

    return change()


@pytest.mark.pipeline
def test_each_stage_reruns_from_the_code_it_depends_on(project):
    n_sims = len(list((project / "results" / "sims").rglob("*.npz")))
    after_gather = downstream(project, datasets=5, tables=3)
    # the tiny config's basin slice: from the simulation code and the multi-start code on
    basin = {"basin": 1, "basin_figure": 1}
    # the study with several starts (fp, two omegas): its points run the classifier too
    multi = len(list((project / "results" / "sims" / "fp").rglob("*.npz")))
    pkg = project / "cvbvs"
    with edited(pkg / "model" / "system.py"):  # the physics: everything from the simulations on
        assert dry_run_counts(project) == {"core_fingerprint": 1, "simulate_value": n_sims,
                                           "gather_study": 5, **after_gather, **basin}
    with edited(pkg / "solve" / "kernels.py"):  # the integrator: recompiled, then everything
        assert dry_run_counts(project) == {"compile_kernel": 1, "core_fingerprint": 1,
                                           "simulate_value": n_sims, "gather_study": 5,
                                           **after_gather, **basin}
    with edited(pkg / "pipeline" / "dataset.py"):  # the dataset layout: from the gathering on
        assert dry_run_counts(project) == {"gather_study": 5, **after_gather}
    with edited(pkg / "analysis" / "classify.py"):  # analysis: analysis, tables, figures ...
        # ... and the points with several starts, whose attractors the classifier tells apart
        assert dry_run_counts(project) == {"simulate_value": multi, "gather_study": 2,
                                           **after_gather, **basin}
    with edited(pkg / "plots" / "bifurcation.py"):  # a plotting module: only figures
        assert dry_run_counts(project) == {"figure": after_gather["figure"], "all": 1,
                                           "basin_figure": 1}
    assert dry_run_counts(project) == {}


# The bad-config cases that were here (b = 1.5, an unknown profile, a grid that moves b
# outside [0, 1], an unknown study key, dense_per_period not dividing steps_per_period) are in
# tests/test_bad_input.py with the rest.
