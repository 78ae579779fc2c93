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
        # a plain sweep (fresh starts) for the seeded continuation
        "kbs": {"profile": "literal", "parameter": "kbN",
                "grid": {"values": [1.0e12, 1.05e12, 1.1e12]}, "omegas": [1.95],
                "fixed": {k: v for k, v in FIXED.items() if k != "kbN"}},
    },
    "continuation": {
        "fr": {"profile": "literal", "parameter": "omega", "start": 1.8, "stop": 2.1,
               "fixed": FIXED, "sweep": "wsweep", "settings": dict(ORBIT_SETTINGS)},
        "kb": {"profile": "literal", "parameter": "kbN", "start": 1.0e12, "stop": 1.1e12,
               "fixed": {**{k: v for k, v in FIXED.items() if k != "kbN"}, "omega": 1.95},
               "settings": dict(ORBIT_SETTINGS)},  # not one object: YAML would alias it
        "kbseed": {"profile": "literal", "parameter": "kbN", "start": 1.0e12, "stop": 1.1e12,
                   "fixed": {**{k: v for k, v in FIXED.items() if k != "kbN"}, "omega": 1.95},
                   "sweep": "kbs", "seeds": "sweep",
                   "settings": {**ORBIT_SETTINGS, "max_unstable": 2}},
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
def test_a_seeded_continuation_starts_from_the_sweep_s_attractors(project):
    """seeds: sweep -- the job reads the sweep's analysed dataset (an input of its rule)
    and traces the branch through its settled states both ways from the middle value."""
    import json

    from cvbvs.analysis.study import open_analysed
    from cvbvs.pipeline.orbits import read_orbits

    ds = open_analysed(project / "results/analysed/kbs/omega1.95.nc", ("motion_label",))
    labels = [str(v) for v in ds["motion_label"].values]
    branches, points = read_orbits(project / "results/orbits/kbseed")
    assert points.attrs["status"] == "ok"
    assert labels == ["period-1"] * 3  # one run of period-1: one seed, at its middle value
    seeded = [b for b in branches if json.loads(b.attrs["seed"])]
    assert [json.loads(b.attrs["seed"])["value"] for b in seeded] == [1.05e12] * 2
    assert [float(b["kbN"].values[0]) for b in seeded] == [1.05e12] * 2
    # one half towards each end of [start, stop]
    assert sorted(float(b["kbN"].values[-1]) > 1.05e12 for b in seeded) == [False, True]


@pytest.mark.pipeline
def test_every_file_is_cf(project):
    from cf_check import cf_problems

    files = sorted((project / "results/orbits").rglob("*.nc")) + sorted(
        (project / "results/analysed").glob("wsweep-*/*.nc"))
    assert {f.parent.name for f in files} >= {"fr", "kb", "kbseed", "wsweep-up", "wsweep-down"}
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
    # an edit of the continuation core reruns every continuation and no simulation
    core = project / "cvbvs/continuation/branch.py"
    core.write_text(core.read_text() + "\n# an edit\n")
    counts = dry_run_counts(project)
    assert counts.get("continue_orbits") == len(CONFIG["continuation"]), counts
    assert not {"simulate_batch", "simulate_value"} & set(counts), counts
