"""End to end: batched map studies, continuation pairs and the SLURM profile, on a tiny
config of their own (a temporary copy of the project, as in test_pipeline.py)."""

import math
import re

import numpy as np
import pytest
import xarray as xr
import yaml

from tiny_project import copy_project, run_snakemake

SETTINGS = {"transient_periods": 20, "sampled_periods": 24, "steps_per_period": 128,
            "dense_per_period": 16, "dense_periods": 12, "lyapunov": True}
MAP = {"profile": "diagnostic", "parameter": "fp",
       "grid": {"from": 1.0e-2, "to": 4.0e-2, "num": 4},
       "omegas": {"from": 1.0, "to": 4.0, "num": 3, "spacing": "log"}, "batch": 2, "map": True}
CONFIG = {
    "kernel": "aot", "settings": SETTINGS,
    "studies": {
        "map": MAP,
        "unbatched": {**MAP, "batch": 1, "map": False},  # the same points, a job per value
        "cont": {"profile": "diagnostic", "parameter": "kbN",
                 "grid": {"values": [9.0e11, 1.0e12, 1.1e12]}, "omegas": [1.95],
                 "continuation": "both"},
    },
}


def write_config(work, config):
    (work / "config" / "config.yaml").write_text(yaml.safe_dump(config, sort_keys=False))


def dry_run_counts(work, *args):
    proc = run_snakemake(work, "-n", *args)
    return {rule: int(n) for rule, n in re.findall(r"^(\w+)\s+(\d+)\s*$",
                                                    proc.stdout + proc.stderr, flags=re.M)
            if rule != "total"}, proc.stdout + proc.stderr


@pytest.fixture(scope="module")
def project(tmp_path_factory):
    work = copy_project(tmp_path_factory.mktemp("maps"))
    write_config(work, CONFIG)
    run_snakemake(work, "-j2", "-q", "rules")
    return work


@pytest.mark.pipeline
def test_every_netcdf_file_of_a_run_is_cf(project):
    """Gathered, analysed, map cells, map and continuation datasets: compliance-checker
    cf:1.8 finds no error and no warning (the point file: tests/test_cf.py)."""
    from cf_check import cf_problems

    results = project / "results"
    files = {kind: sorted((results / kind).rglob("*.nc"))
             for kind in ("datasets", "analysed", "map-cells", "maps")}
    assert all(files.values()), files
    assert any("cont-up" in str(p) for p in files["analysed"])  # a continuation dataset
    problems = {str(p.relative_to(results)): cf_problems(p)
                for kind in files.values() for p in kind}
    assert not any(problems.values()), {k: v for k, v in problems.items() if v}


@pytest.mark.pipeline
def test_batch_logs_count_values(project):
    """A batch job's log says how far it is, in values (progress that means something)."""
    log = sorted((project / "logs" / "map-cells" / "map").rglob("*.log"))[0]
    lines = [l for l in log.read_text().splitlines() if l.startswith("[")]
    assert [l.split("]")[0] for l in lines] == ["[1/2", "[2/2"], lines


@pytest.mark.pipeline
def test_a_map_stores_its_cells_only_and_stacks_its_rows(project):
    """Two batches per omega, each one job that keeps the cells' summaries: no per-value
    file, gathered or analysed dataset of the map is left."""
    assert len(list((project / "results" / "map-cells" / "map").glob("omega*/b*.nc"))) == 6
    assert not any((project / "results" / stage / "map").exists()
                   for stage in ("batches", "sims", "datasets", "analysed"))
    with xr.open_dataset(project / "results" / "maps" / "map.nc") as m:
        assert m.sizes["omega"] == 3 and m.sizes["fp"] == 4
        assert m["omega"].values.tolist() == [1.0, 2.0, 4.0]
        assert m["motion"].attrs["flag_meanings"]
        # each cell's run length and stop reason, as a per-value dataset keeps them
        assert m["periods_integrated"].dims == ("omega", "fp")
        assert (m["periods_integrated"] > 0).all()
        assert m["stop_reason"].attrs["flag_meanings"].split()[:2] == ["fixed", "settled"]
    assert (project / "results" / "figures" / "maps" / "map.png").stat().st_size > 10_000


@pytest.mark.pipeline
def test_map_cells_equal_the_per_value_jobs_gathered_and_analysed(project):
    """The map's cells, simulated, gathered and analysed in its batch jobs, equal what the
    same points give through a job per value, the gather job and the analyse job."""
    from cvbvs.analysis.regime_map import MAP_INPUTS, map_rows
    from cvbvs.analysis.study import open_analysed
    from cvbvs.pipeline.dataset import open_dataset

    cells = map_rows([open_dataset(p) for p in
                      sorted((project / "results" / "map-cells" / "map").rglob("*.nc"))])
    assert len(cells) == 3
    for row in cells:
        omega = f"{float(row.attrs['omega']):g}"
        plain = open_analysed(project / f"results/analysed/unbatched/omega{omega}.nc",
                              MAP_INPUTS)
        assert sorted(row.data_vars) == sorted(plain.data_vars)
        for name in plain.variables:
            np.testing.assert_array_equal(row[name].values, plain[name].values, err_msg=name)
            assert row[name].dtype == plain[name].dtype, name
            kept = row[name].attrs.get("ancillary_variables", "").split()
            assert set(kept) <= set(plain[name].attrs.get("ancillary_variables", "").split())
            assert all(v in row for v in kept), name  # CF 3.4: only variables the file has
            attrs = {k: v for k, v in plain[name].attrs.items() if k != "ancillary_variables"}
            assert sorted(row[name].attrs.keys() - {"ancillary_variables"}) == sorted(attrs)
            for key, value in attrs.items():
                np.testing.assert_array_equal(row[name].attrs[key], value, err_msg=name)


@pytest.mark.pipeline
def test_continuation_pair_runs_up_and_down_and_is_drawn(project):
    with xr.open_dataset(project / "results/datasets/cont-up/omega1.95.nc") as up, \
            xr.open_dataset(project / "results/datasets/cont-down/omega1.95.nc") as down:
        assert up["kbN"].values.tolist() == down["kbN"].values.tolist() == [9e11, 1e12, 1.1e12]
        # up: value i continued from value i-1; down: from value i+1; the first is fresh
        np.testing.assert_array_equal(up["continued_from"].values, [np.nan, 9e11, 1e12])
        np.testing.assert_array_equal(down["continued_from"].values, [1e12, 1.1e12, np.nan])
        assert not np.array_equal(up["poincare_displacement"].values[1],
                                  down["poincare_displacement"].values[1])
    assert (project / "results/figures/continuation/cont.png").is_file()


@pytest.mark.pipeline
def test_a_new_omega_row_runs_only_its_batch(project):
    config = yaml.safe_load((project / "config" / "config.yaml").read_text())
    config["studies"]["map"]["omegas"] = {"values": [1.0, 2.0, 3.0, 4.0]}
    write_config(project, config)
    try:
        counts, _ = dry_run_counts(project, "-q", "rules")
        assert counts == {"map_cells": 2, "regime_map": 1, "regime_map_figure": 1, "all": 1}
    finally:
        write_config(project, CONFIG)


@pytest.mark.pipeline
def test_slurm_profile_groups_jobs_in_a_dry_run(tmp_path):
    """The SLURM profile (profiles/slurm) on a config of many per-value jobs: a dry run
    plans one SLURM job per 50 of them (group "values") and per 8 batches."""
    work = copy_project(tmp_path, kernel=False)
    config = {"kernel": "aot", "settings": SETTINGS, "studies": {
        "many": {"profile": "literal", "parameter": "kbN",
                 "grid": {"step": 1.4725e10, "first": 2, "last": 121}, "omegas": [1.95]},
        "rows": {**MAP, "omegas": {"from": 1.0, "to": 4.0, "num": 10}}}}
    write_config(work, config)
    # (--quiet host: show the per-job blocks, which name the groups, that the default
    # profile's quiet: [rules] leaves out)
    counts, text = dry_run_counts(work, "--profile", str(work / "profiles" / "slurm"),
                                  "--quiet", "host")
    assert counts["simulate_value"] == 120 and counts["map_cells"] == 20
    groups = re.findall(r"Group job (\w+)", text)
    assert groups.count("values") == math.ceil(120 / 50)
    assert groups.count("batches") == math.ceil(20 / 8)
    assert not (work / "results").exists()


@pytest.mark.pipeline
def test_the_papers_book_waits_on_the_papers_studies_only(tmp_path):
    """Results first (issue 12): the paper's book (results/book-paper) needs the paper's
    studies, their tables, figures and verdicts, and nothing of an extension or a map; the
    paper's values and results outrank every other job."""
    work = copy_project(tmp_path, items=("Snakefile", "workflow", "cvbvs", "profiles", "book"))
    paper = {"profile": "literal", "parameter": "kbN",
             "grid": {"step": 1.4725e10, "first": 2, "last": 4}, "omegas": [1.95],
             "fixed": {"mu": 5.3e-2, "fp": 3.1e-2, "b": 0.25, "x0": 0.5}}
    write_config(work, {**CONFIG, "studies": {"kbN": paper, **CONFIG["studies"]}})
    counts, _ = dry_run_counts(work, "-q", "rules")
    assert counts["paper_book"] == 1 and counts["book"] == 1
    counts, _ = dry_run_counts(work, "results/book-paper/_build/html/index.html", "-q", "rules")
    assert counts["simulate_value"] == 3  # kbN's three values, not `unbatched`'s twelve
    assert not {"map_cells", "simulate_batch", "regime_map", "book"} & set(counts), counts
    assert {"paper_claims", "paper_parameters", "table", "figure"} <= set(counts), counts
    # priorities: the paper's values above every other simulation, its results above all
    _, text = dry_run_counts(work, "--quiet", "progress", "--verbose")
    priority = {}
    for block in re.split(r"^\[.*\]$", text, flags=re.M):  # a block per job, after its time
        rule = re.search(r"^(?:local)?rule (\w+):$", block, flags=re.M)
        if rule:
            study = re.search(r"wildcards: .*?study=([^,\n]+)", block)
            value = re.search(r"priority: (\d+)", block)  # (a priority of 0 is not shown)
            priority.setdefault((rule.group(1), study.group(1) if study else ""), set()).add(
                int(value.group(1)) if value else 0)
    assert len(priority[("simulate_value", "kbN")]) == 1  # one priority per rule and study
    paper_values, = priority[("simulate_value", "kbN")]
    other_values, = priority[("simulate_value", "unbatched")]
    cells, = priority[("map_cells", "map")]
    paper_results, = priority[("gather_study", "kbN")] | priority[("paper_book", "")]
    other_results, = priority[("gather_study", "unbatched")]
    assert paper_results > paper_values > other_values > cells
    assert paper_results > other_results > other_values
