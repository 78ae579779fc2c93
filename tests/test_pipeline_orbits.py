"""End to end: a continuation of periodic orbits and the omega sweep it overlays, through
Snakemake on a tiny config of their own (a temporary copy of the project, as in
test_pipeline.py): CF-clean files, and a change of one entry reruns only it."""

import pytest
import yaml

from tiny_project import copy_project, dry_run_counts, run_snakemake, write_config

FIXED = {"kbN": 1.045475e12, "mu": 5.3e-2, "fp": 3.1e-2, "b": 0.25, "x0": 0.5}
SETTINGS = {"transient_periods": 20, "sampled_periods": 24, "steps_per_period": 128,
            "dense_per_period": 16, "dense_periods": 12, "lyapunov": False}
ORBIT_SETTINGS = {"steps_per_period": 128, "dense_per_period": 16, "max_points": 12,
                  "transient_periods": 20}
CONFIG = {
    "kernel": "aot", "settings": SETTINGS,
    "studies": {
        # the brute-force frequency response: omega swept up and down, state continued
        "wsweep": {"profile": "literal", "parameter": "omega",
                   "grid": {"values": [1.8, 1.95, 2.1]}, "fixed": FIXED,
                   "continuation": "both"},
    },
    "continuation": {
        "fr": {"profile": "literal", "parameter": "omega", "start": 1.8, "stop": 2.1,
               "fixed": FIXED, "sweep": "wsweep", "settings": dict(ORBIT_SETTINGS)},
        "kb": {"profile": "literal", "parameter": "kbN", "start": 1.0e12, "stop": 1.1e12,
               "fixed": {**{k: v for k, v in FIXED.items() if k != "kbN"}, "omega": 1.95},
               "settings": dict(ORBIT_SETTINGS)},  # not one object: YAML would alias it
    },
}


@pytest.fixture(scope="module")
def project(tmp_path_factory):
    work = copy_project(tmp_path_factory.mktemp("orbits"))
    write_config(work, CONFIG)
    run_snakemake(work, "-j2", "-q", "rules")
    return work


@pytest.mark.pipeline
def test_the_omega_sweeps_continue_the_state(project):
    from cvbvs.analysis.study import open_analysed

    for direction, first in (("up", 1.8), ("down", 2.1)):
        ds = open_analysed(project / f"results/analysed/wsweep-{direction}/omega1.8.nc")
        assert list(ds["omega"].values) == [1.8, 1.95, 2.1]
        # every value but the first of the run order started from the one before it
        started = ds["continued_from"].values
        fresh = [w for w, c in zip(ds["omega"].values, started) if c != c]
        assert fresh == [first], (direction, started)


@pytest.mark.pipeline
def test_every_file_is_cf(project):
    from cf_check import cf_problems

    files = sorted((project / "results/orbits").rglob("*.nc")) + sorted(
        (project / "results/analysed").glob("wsweep-*/*.nc"))
    assert {f.parent.name for f in files} >= {"fr", "kb", "wsweep-up", "wsweep-down"}
    assert any(f.name == "points.nc" for f in files)
    for f in files:
        assert cf_problems(f) == [], f
    for name in ("fr", "kb"):
        assert (project / f"results/figures/orbits/{name}.png").stat().st_size > 0


@pytest.mark.pipeline
def test_a_change_of_one_entry_reruns_only_it(project):
    assert dry_run_counts(project) == {}
    config = yaml.safe_load((project / "config/config.yaml").read_text())
    config["continuation"]["kb"]["settings"]["max_points"] = 10
    write_config(project, config)
    counts = dry_run_counts(project)
    assert counts.pop("continue_orbits") == 1 and counts.pop("orbits_figure") == 1
    assert set(counts) <= {"all"}, counts  # no simulation, no other continuation
    config["continuation"]["kb"]["description"] = "words only"
    write_config(project, config)
    assert dry_run_counts(project).get("continue_orbits") == 1  # still the max_points edit
    write_config(project, CONFIG)
    # an edit of the continuation core reruns both continuations and no simulation
    core = project / "cvbvs/continuation/branch.py"
    core.write_text(core.read_text() + "\n# an edit\n")
    counts = dry_run_counts(project)
    assert counts.get("continue_orbits") == 2 and "simulate_batch" not in counts, counts
