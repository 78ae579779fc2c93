"""Batches and continuation (cvbvs.solve.sweep, `cvbvs batch`, study batches): a batch gives the
numbers separate jobs give; a continuation starts each value exactly where the last ended."""

import json

import numpy as np
import pytest

from cvbvs import simulate
from cvbvs.cli import main
from cvbvs.model.dimensionless import coefficients
from cvbvs.model.system import assemble
from cvbvs.pipeline.pointfile import read_point_npz
from cvbvs.model.profile import ProfileError, load_profile
from cvbvs.pipeline.config import ConfigError, check_config
from cvbvs.solve.simulate import RunSettings, run
from cvbvs.pipeline.studies import batch_job, load_studies
from cvbvs.solve.sweep import sweep

SETTINGS = dict(transient_periods=15, sampled_periods=12, steps_per_period=128,
                dense_per_period=16, dense_periods=6, lyapunov=True)
POINTS = [{"kbN": 9.0e11, "omega": 1.95}, {"kbN": 1.0e12, "omega": 1.95},
          {"kbN": 1.1e12, "omega": 1.95}]


def same(a, b):
    for name in ("poincare", "dense", "log_growth", "final_state"):
        np.testing.assert_array_equal(getattr(a, name), getattr(b, name), err_msg=name)


def test_a_batch_without_continuation_equals_separate_runs():
    for fresh, batched in zip((simulate("diagnostic", **p, **SETTINGS) for p in POINTS),
                              sweep("diagnostic", POINTS, **SETTINGS)):
        same(fresh, batched)
        assert batched.continued_from is None


def test_continuation_starts_from_the_previous_final_state():
    chain = list(sweep("diagnostic", POINTS, continuation=True, **SETTINGS))
    profile, settings = load_profile("diagnostic"), RunSettings(**SETTINGS)
    for before, after, ov in zip(chain, chain[1:], POINTS[1:]):
        expected = run(assemble(coefficients(profile, **ov)), settings, profile=profile,
                       overrides=ov, z0=before.final_state)
        same(after, expected)
        assert after.continued_from == before.overrides
    assert chain[0].continued_from is None
    # and it matters: the second value's start differs from the static start
    fresh = simulate("diagnostic", **POINTS[1], **SETTINGS)
    assert not np.array_equal(fresh.poincare, chain[1].poincare)


def test_continuation_restarts_after_an_unbounded_value():
    # Eq. 4's sign of the inertia term makes the linearisation unstable (Re lambda ~ +11):
    # every value blows up, so none may start from its predecessor's (non-finite) state.
    profile = load_profile("literal").replace(options={"interaction_sign": "eq4"})
    chain = list(sweep(profile, POINTS[:2], continuation=True, **SETTINGS))
    assert [r.status for r in chain] == ["unbounded", "unbounded"]
    assert chain[1].continued_from is None


def test_cli_batch_writes_what_cli_point_writes(tmp_path):
    config = {"settings": SETTINGS, "studies": {"s": {
        "profile": "diagnostic", "parameter": "kbN", "grid": {"values": [9e11, 1e12]},
        "omegas": [1.95], "batch": 2}}}
    study = load_studies(config)["s"]
    points = study.batches(1.95)["b0000"]
    assert main(["batch", "--job", batch_job(points).to_json(), "-q", "-o",
                 str(tmp_path / "b")]) == 0
    for p in points:
        assert main(["point", "--job", p.job().to_json(), "-q", "-o", str(tmp_path / "one.npz")]) == 0
        one, meta_one = read_point_npz(tmp_path / "one.npz")
        batch, meta_batch = read_point_npz(tmp_path / "b" / f"{p.key}.npz")
        for name in one:
            np.testing.assert_array_equal(one[name], batch[name], err_msg=name)
        assert json.loads(meta_batch["spec"]) == json.loads(p.job().to_json())
        assert meta_batch["continued_from"] is None


def study(**extra):
    spec = {"profile": "literal", "parameter": "kbN",
            "grid": {"step": 1e10, "first": 1, "last": 5}, "omegas": [1.95, 3.15], **extra}
    return {"settings": {"transient_periods": 5}, "studies": {"s": spec}}


def test_batches_group_consecutive_values_per_omega():
    s = load_studies(study(batch=2))["s"]
    batches = s.batches(1.95)
    assert list(batches) == ["b0000", "b0001", "b0002"]
    assert [[p.value for p in b] for b in batches.values()] == [[1e10, 2e10], [3e10, 4e10],
                                                               [5e10]]
    assert all(p.omega == 1.95 for b in batches.values() for p in b)
    assert load_studies(study())["s"].batches(1.95) == {}


def test_continuation_both_makes_an_up_and_a_down_study_of_one_batch_each():
    studies = load_studies(study(continuation="both", batch=2))
    assert sorted(studies) == ["s-down", "s-up"]
    up, down = studies["s-up"], studies["s-down"]
    assert [p.value for p in up.batches(1.95)["b0000"]] == [1e10, 2e10, 3e10, 4e10, 5e10]
    assert [p.value for p in down.batches(1.95)["b0000"]] == [5e10, 4e10, 3e10, 2e10, 1e10]
    assert json.loads(batch_job(down.batches(1.95)["b0000"]).to_json())["continuation"] is True
    assert up.values == down.values  # datasets keep increasing coordinates


def test_spaced_grids_of_values_and_omegas():
    s = load_studies(study(grid={"from": 1e9, "to": 1e12, "num": 4, "spacing": "log"},
                           omegas={"from": 1.0, "to": 2.0, "num": 3}))["s"]
    assert s.values == (1e9, 1e10, 1e11, 1e12)
    assert s.omegas == (1.0, 1.5, 2.0)


@pytest.mark.parametrize("extra, field", [
    (dict(batch=0), "studies.s.batch"),
    (dict(continuation="sideways"), "studies.s.continuation: must be one of"),
    (dict(map="yes"), "studies.s.map"),
    (dict(grid={"from": 1.0, "to": 0.5, "num": 3}), "studies.s.grid.to"),
    (dict(grid={"from": 0.0, "to": 1.0, "num": 3, "spacing": "log"}), "studies.s.grid.from"),
    (dict(grid={"from": 1.0, "to": 2.0, "num": 1}), "studies.s.grid.num"),
    (dict(omegas={"from": 1.0, "to": 2.0, "num": 3, "spacing": "cubic"}),
     "studies.s.omegas.spacing"),
])
def test_batch_and_grid_errors_name_the_field(extra, field):
    with pytest.raises(ConfigError) as err:
        check_config(study(**extra))
    assert str(err.value).startswith(field), str(err.value)


def test_continuation_of_the_mode_count_is_refused():
    config = study(continuation="up")
    config["studies"]["s"].update(parameter="n_modes", grid={"values": [1, 2]})
    with pytest.raises(ConfigError, match="studies.s.continuation: n_modes"):
        load_studies(config)


def test_continuation_names_may_not_clash():
    config = study(continuation="both")
    config["studies"]["s-up"] = dict(config["studies"]["s"], continuation=None)
    del config["studies"]["s-up"]["continuation"]
    with pytest.raises(ConfigError, match="makes a study 's-up'"):
        load_studies(config)
