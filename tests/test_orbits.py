"""Continuation of periodic orbits as a pipeline kind (config ``continuation``,
cvbvs.pipeline.orbits): its checks, its NetCDF layout, and the ω sweeps it overlays.

The layout tests write small hand-made branches (test data, in the shape of
cvbvs.continuation.Branch); the end-to-end tests (test_pipeline_orbits.py) run the core.
"""

import copy
import math
import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).parent))

from cvbvs.continuation import BifurcationPoint, Branch
from cvbvs.pipeline.config import ConfigError, check_config
from cvbvs.pipeline.orbits import (Continuation, OrbitJob, load_continuations, point_kind,
                                   read_orbits, sweep_rows, write_orbits)

FIXED = {"kbN": 1.045475e12, "mu": 5.3e-2, "fp": 3.1e-2, "b": 0.25, "x0": 0.5}
CONFIG = {
    "studies": {
        "wsweep": {"profile": "literal", "parameter": "omega",
                   "grid": {"from": 1.0, "to": 3.0, "num": 5}, "fixed": FIXED,
                   "continuation": "both"},
        "kbN": {"profile": "literal", "parameter": "kbN",
                "grid": {"step": 1.4725e10, "first": 2, "last": 4}, "omegas": [1.58, 1.95],
                "fixed": {k: v for k, v in FIXED.items() if k != "kbN"}},
    },
    "continuation": {
        "fr": {"profile": "literal", "parameter": "omega", "start": 1.0, "stop": 3.0,
               "fixed": FIXED, "sweep": "wsweep", "settings": {"max_points": 50}},
        "kb": {"profile": "literal", "parameter": "kbN", "start": 2.945e10, "stop": 5.89e10,
               "fixed": {**{k: v for k, v in FIXED.items() if k != "kbN"}, "omega": 1.95},
               "sweep": "kbN"},
    },
}


def checked(change=None):
    config = copy.deepcopy(CONFIG)
    if change:
        change(config)
    studies = check_config(config)
    return config, studies


def test_entries_load_with_the_schema_defaults():
    config, studies = checked()
    orbits = {c.name: c for c in load_continuations(config, studies)}
    assert orbits["fr"].job.periods == 1 and orbits["fr"].job.fixed == FIXED
    assert sweep_rows(orbits["fr"], studies) == [("wsweep-up", 1.0), ("wsweep-down", 1.0)]
    assert sweep_rows(orbits["kb"], studies) == [("kbN", 1.95)]
    assert OrbitJob.from_json(orbits["kb"].job.to_json()) == orbits["kb"].job


def _set(path, value):
    def change(config):
        *head, last = path
        node = config
        for key in head:
            node = node[key]
        if value is KeyError:
            del node[last]
        else:
            node[last] = value
    return change


@pytest.mark.parametrize("path, value, message", [
    (("continuation", "fr", "settings", "dss"), 0.1,
     "continuation.fr.settings.dss: unknown"),
    (("continuation", "fr", "settings", "ds"), -1.0, "continuation.fr.settings.ds: expected"),
    (("continuation", "fr", "settings", "ds"), 0.5, "continuation.fr.settings.ds: must lie in"),
    (("continuation", "fr", "periods"), 0, "continuation.fr.periods: expected an integer"),
    (("continuation", "fr", "parameter"), "n_modes", "continuation.fr.parameter: must be one"),
    (("continuation", "fr", "stop"), 1.0, "continuation.fr.stop: must differ from start"),
    (("continuation", "fr", "start"), KeyError, "continuation.fr.start: missing"),
    (("continuation", "fr", "profile"), "no-such-profile", "continuation.fr.profile:"),
    (("continuation", "fr", "sweep"), "nothing", "continuation.fr.sweep: unknown study"),
    (("continuation", "fr", "sweep"), "kbN", "continuation.fr.sweep: study 'kbN' sweeps kbN"),
    (("continuation", "kb", "fixed", "omega"), KeyError, "continuation.kb.fixed.omega: missing"),
    (("continuation", "kb", "fixed", "omega"), 2.5,
     "continuation.kb.sweep: study 'kbN' has no omega 2.5"),
    (("continuation", "kb", "fixed", "kbN"), 1e12, "continuation.kb.fixed.kbN: the continued"),
    (("continuation", "kb", "fixed", "mu"), -1.0, "continuation.kb.fixed.mu: expected"),
    (("continuation", "kb", "stop"), math.inf, "continuation.kb.stop: expected a finite"),
    (("continuation", "kb", "settings"), {"steps_per_period": 16, "dense_per_period": 16, "method": "rk4"},
     "continuation.kb.settings.steps_per_period: at omega=1.95"),
    (("continuation", "kb", "seeds"), "attractors", "continuation.kb.seeds: must be one"),
    (("continuation", "fr", "seeds"), "sweep", "continuation.fr.seeds: study 'wsweep' is an "
                                                "up/down pair"),
    (("continuation", "kb", "settings"), {"max_unstable": -1},
     "continuation.kb.settings.max_unstable: expected"),
    (("studies", "wsweep", "omegas"), [1.95], "studies.wsweep.omegas: an omega sweep has none"),
    (("studies", "kbN", "omegas"), KeyError, "studies.kbN.omegas: missing"),
])
def test_a_bad_entry_is_one_line_naming_its_field(path, value, message):
    with pytest.raises(ConfigError) as err:
        checked(_set(path, value))
    text = str(err.value)
    assert text.startswith(message), text
    assert "\n" not in text


def test_seeds_name_the_sweep_s_analysed_dataset_and_need_a_plain_sweep():
    def seeded(**more):
        return lambda c: c["continuation"]["kb"].update(seeds="sweep", **more)

    config, studies = checked(seeded())
    kb = {c.name: c for c in load_continuations(config, studies)}["kb"]
    assert kb.job.seeds == "results/analysed/kbN/omega1.95.nc"
    assert OrbitJob.from_json(kb.job.to_json()) == kb.job
    for change, message in ((seeded(periods=2), "continuation.kb.periods: seeds take"),
                            (seeded(settings={"poincare_phase": 0.5}),
                             "continuation.kb.settings.poincare_phase: the seeds are"),
                            (lambda c: (seeded()(c), c["continuation"]["kb"].pop("sweep")),
                             "continuation.kb.seeds: 'sweep' seeds from the study")):
        with pytest.raises(ConfigError) as err:
            checked(change)  # the schema's gate checks the continuations too
        assert str(err.value).startswith(message) and "\n" not in str(err.value)


def test_only_selects_continuations_by_name():
    config, studies = checked(lambda c: c.update(only=["kb", "kbN"]))
    assert [c.name for c in load_continuations(config, studies)] == ["kb"]
    with pytest.raises(ConfigError, match=r"^only\[0\]: unknown study 'nothing'"):
        checked(lambda c: c.update(only=["nothing"]))


# --- the NetCDF layout, on hand-made branches ------------------------------------------------

DIM = 8  # n = 2 modes: y1, y2, yb1, yb2 and their velocities


def _branch(periods, n, kinds, rng):
    values = np.linspace(1.0, 3.0, n)
    multipliers = rng.normal(size=(n, DIM)) + 1j * rng.normal(size=(n, DIM))
    points = [BifurcationPoint(kind=k, parameter=float(values[2 * i + 1]),
                               state=rng.normal(size=DIM), multipliers=multipliers[2 * i + 1],
                               amplitude=rng.random(3), index=2 * i + 1, test_value=1e-10)
              for i, k in enumerate(kinds)]
    return Branch(parameter="omega", values=values, states=rng.normal(size=(n, DIM)),
                  periods=periods, multipliers=multipliers, stable=rng.random(n) < 0.5,
                  amplitude=rng.random((n, 3)), amplitude_names=("y1", "y2", "midspan"),
                  arclength=np.cumsum(rng.random(n)), points=points, stop_reason="bound",
                  newton_iterations=rng.integers(1, 5, n), residual=rng.random(n) * 1e-12)


@pytest.fixture
def written(tmp_path):
    rng = np.random.default_rng(3)
    c = Continuation("fr", OrbitJob("literal", "omega", 1.0, 3.0, fixed=FIXED,
                                    options={"gravity": "full"}))
    branches = [(_branch(1, 9, ["fold", "period-doubling", "neimark-sacker"], rng), None),
                (_branch(2, 5, [], rng), (0, 1))]
    files = write_orbits(c, branches, tmp_path / "fr")
    return branches, files


def test_every_file_is_cf(written):
    from cf_check import cf_problems

    _, files = written
    assert [f.name for f in files] == ["branch00.nc", "branch01.nc", "points.nc"]
    for f in files:
        assert cf_problems(f) == [], f


def test_a_points_table_without_points_is_cf(tmp_path):
    from cf_check import cf_problems

    c = Continuation("none", OrbitJob("literal", "omega", 1.0, 3.0, fixed=FIXED))
    files = write_orbits(c, [(_branch(1, 4, [], np.random.default_rng(1)), None)], tmp_path)
    assert cf_problems(files[-1]) == []
    _, points = read_orbits(tmp_path)
    assert points.sizes["point"] == 0


def test_the_files_keep_every_value_and_the_provenance(written):
    import json

    branches, files = written
    datasets, points = read_orbits(files[0].parent)
    for ds, (b, origin) in zip(datasets, branches):
        np.testing.assert_array_equal(ds["omega"].values, b.values)
        m = DIM // 2
        np.testing.assert_array_equal(ds["displacement"].values, b.states[:, :m])
        np.testing.assert_array_equal(ds["velocity"].values, b.states[:, m:])
        z = ds["multiplier_modulus"].values * np.exp(1j * ds["multiplier_argument"].values)
        np.testing.assert_allclose(z, b.multipliers, rtol=1e-14, atol=1e-15)
        np.testing.assert_array_equal(ds["stable"].values.astype(bool), b.stable)
        np.testing.assert_array_equal(ds["amplitude"].values, b.amplitude)
        assert list(ds["amplitude_name"].values) == ["y1", "y2", "midspan"]
        assert json.loads(ds.attrs["origin"]) == (list(origin) if origin else None)
        assert ds.attrs["periods"] == b.periods
        assert "gravity: full" in ds.attrs["profile"]  # the ambiguity options as run
        assert json.loads(ds.attrs["overrides"]) == FIXED
    located = branches[0][0].points
    assert [point_kind(points, i) for i in range(points.sizes["point"])] == \
        [p.kind for p in located]
    np.testing.assert_array_equal(points["omega"].values, [p.parameter for p in located])
    np.testing.assert_array_equal(points["branch"].values, [0, 0, 0])


def test_the_figure_draws_from_the_files(written, tmp_path):
    import matplotlib

    matplotlib.use("Agg")
    from cvbvs.plots.registry import make_figure

    _, files = written
    fig = make_figure("orbits", str(files[0].parent), out_stem=tmp_path / "fig")
    assert (tmp_path / "fig.png").stat().st_size > 0 and (tmp_path / "fig.svg").exists()
    top = fig.axes[0]
    dashed = [line for line in top.get_lines() if line.get_linestyle() == "--"]
    solid = [line for line in top.get_lines() if line.get_linestyle() == "-"]
    assert dashed and solid  # unstable and stable runs of the random branches
    assert "amplitude of $y_2$" in top.get_ylabel()


def test_label_changes_are_bracketed_or_given_the_reason_why_not():
    import xarray as xr

    from cvbvs.report.orbits import (bracket_counts, bracket_rows, classify_changes,
                                     label_changes)

    labels = ["period-1", "period-1", "period-2", "period-2", "chaotic", "quasi-periodic",
              "period-3", "period-1"]
    ds = xr.Dataset({"motion_label": ("kbN", labels)},
                    coords={"kbN": ("kbN", np.arange(1.0, 9.0))})
    changes = label_changes(ds, "kbN")
    assert [(c["lower"], c["upper"], c["from"], c["to"]) for c in changes] == [
        (2.0, 3.0, "period-1", "period-2"), (4.0, 5.0, "period-2", "chaotic"),
        (5.0, 6.0, "chaotic", "quasi-periodic"), (6.0, 7.0, "quasi-periodic", "period-3"),
        (7.0, 8.0, "period-3", "period-1")]

    def branch(periods, values, stable):
        return xr.Dataset({"kbN": ("step", values), "stable": ("step", np.int8(stable))},
                          attrs={"periods": periods})

    # a period-1 orbit stable from 6.5 to 8 (so at 7, where period-3 is seen: coexisting);
    # the period-2 branch loses stability at 3.8, before the change at [4, 5]
    branches = [branch(1, [1.0, 2.5], [1, 0]), branch(2, [2.5, 3.5, 3.9], [1, 1, 0]),
                branch(1, [6.5, 7.5, 8.0], [1, 1, 1])]
    located = [{"kind": "period-doubling", "value": 2.5, "periods": 1},
               {"kind": "period-doubling", "value": 3.8, "periods": 2}]
    # the several starts at 6 found the period-3 orbit seen at 7 too
    starts = {6.0: ["quasi-periodic", "period-3"], 7.0: ["period-3"]}
    classified = classify_changes(changes, branches, located, "kbN", starts)
    assert [r["verdict"] for r in classified] == [
        "bracketed", "to non-periodic", "non-periodic", "multistable starts", "coexisting"]
    assert classified[4]["across"] == [2]
    assert bracket_counts(classified) == {"changes": 5, "bracketed": 1,
                                          "bracketed by the changing periods": 1,
                                          "non-periodic": 1,
                                          "coexisting": 1, "to non-periodic": 1,
                                          "multistable starts": 1, "periodic": 0,
                                          "coexisting, the starts found both": 0}
    rows = bracket_rows(classified, 1.0)
    assert "period-doubling (period 1) at 2.5" in rows[0][3]
    # 3.8 is 0.2 grid steps below the bracket [4, 5]
    assert "period-doubling (period 2) at 3.8, 0.2 grid steps outside" in rows[1][3]
    assert rows[3][2] == r"quasi-periodic, period-3 \| period-3"
    assert rows[4][4].endswith("(branch 2); the starts did not find both")


def test_a_start_without_an_orbit_is_a_recorded_result(tmp_path):
    """Newton cannot meet newton_tol = 1e-300 in one iteration: the job writes a points
    table with no point, its status and reason, and no branch file; the chapter and the
    figure say so."""
    import json

    import matplotlib

    matplotlib.use("Agg")
    from cf_check import cf_problems
    from cvbvs.cli import main
    from cvbvs.plots.registry import make_figure
    from cvbvs.report.orbits import orbits_md

    config = copy.deepcopy(CONFIG)
    config["continuation"] = {"stuck": {
        **CONFIG["continuation"]["kb"],
        "settings": {"transient_periods": 0, "max_newton": 1, "newton_tol": 1e-300,
                     "steps_per_period": 128, "dense_per_period": 16}}}
    (c,) = load_continuations(config, check_config(config))
    folder = tmp_path / "orbits" / "stuck"
    assert main(["continue", "--name", c.name, "--job", c.job.to_json(), "-o", str(folder),
                 "-q"]) == 0
    assert sorted(p.name for p in folder.iterdir()) == ["points.nc"]
    assert cf_problems(folder / "points.nc") == []
    branches, points = read_orbits(folder)
    assert branches == [] and points.sizes["point"] == 0
    assert points.attrs["status"] == "no-orbit"
    assert "no period-1 orbit converged at kbN = 29450000000.0" in points.attrs["stop_reason"]
    assert json.loads(points.attrs["job"]) == json.loads(c.job.to_json())
    text = orbits_md(tmp_path, {}, {}, {}, [folder])
    assert "No orbit found at the start: continuation: no period-1 orbit converged" in text
    fig = make_figure("orbits", str(folder), out_stem=tmp_path / "fig")
    assert any("no orbit found at the start" in t.get_text() for t in fig.axes[0].texts)


def test_the_chapter_reads_only_the_continuations_it_is_handed(written, tmp_path):
    """A stale folder of a removed entry beside the configured one stays out."""
    import shutil

    from cvbvs.report.orbits import orbits_md

    _, files = written
    folder = files[0].parent
    stale = folder.parent / "removed-entry"
    shutil.copytree(folder, stale)
    text = orbits_md(tmp_path, {}, {}, {}, [folder])
    assert "## `fr`" in text and "removed-entry" not in text
    assert "No continuation of periodic orbits" in orbits_md(tmp_path, {}, {}, {}, [])
