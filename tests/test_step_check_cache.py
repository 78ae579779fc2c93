"""The step checks of the config gate, kept between Snakemake starts
(cvbvs.pipeline.studies.step_check_cache): a kept answer is the answer, a refused step is
still refused, and answers of other code are not used."""

import copy
import json
from pathlib import Path

import pytest
import yaml

from cvbvs.pipeline import studies
from cvbvs.pipeline.config import ConfigError, check_config

TINY = yaml.safe_load((Path(__file__).resolve().parents[1] / ".test" / "config" /
                       "config.yaml").read_text())


def _unstable():
    config = copy.deepcopy(TINY)
    config["settings"]["method"] = "rk4"  # 128 steps per period: unstable for rk4
    return config


@pytest.fixture
def fresh(monkeypatch):
    """No answer in memory; every computed answer counted."""
    monkeypatch.setattr(studies, "_STEP_CHECKS", {})
    calls = []
    plain = studies.steps_problem

    def counted(*args):
        calls.append(args)
        return plain(*args)

    monkeypatch.setattr(studies, "steps_problem", counted)
    return calls


def test_kept_answers_are_used_and_refuse_the_same_step(fresh, tmp_path, monkeypatch):
    cache = tmp_path / "checks.json"
    with pytest.raises(ConfigError) as plain:
        with studies.step_check_cache(cache):
            check_config(_unstable())
    with studies.step_check_cache(cache):
        check_config(copy.deepcopy(TINY))
    computed = len(fresh)
    assert computed and len(json.loads(cache.read_text())["checks"]) == computed

    monkeypatch.setattr(studies, "_STEP_CHECKS", {})  # a new Snakemake start
    with studies.step_check_cache(cache):
        check_config(copy.deepcopy(TINY))
        with pytest.raises(ConfigError) as kept:
            check_config(_unstable())
    assert len(fresh) == computed  # nothing computed again
    assert str(kept.value) == str(plain.value)
    assert "128 steps per period is unstable for rk4" in str(kept.value)


def test_answers_of_other_code_are_not_used(fresh, tmp_path, monkeypatch):
    cache = tmp_path / "checks.json"
    with pytest.raises(ConfigError) as plain:
        with studies.step_check_cache(cache):
            check_config(_unstable())  # (its answers are kept too)
    stored = json.loads(cache.read_text())
    assert any(stored["checks"].values())  # the refusal
    # the same keys, answered "stable" by some other version of the code
    cache.write_text(json.dumps({"fingerprint": "other code",
                                 "checks": {k: None for k in stored["checks"]}}))
    monkeypatch.setattr(studies, "_STEP_CHECKS", {})
    with pytest.raises(ConfigError) as again:
        with studies.step_check_cache(cache):
            check_config(_unstable())
    assert str(again.value) == str(plain.value)  # the first point, checked afresh
    cache.write_text("not json")  # unreadable: counts as empty
    monkeypatch.setattr(studies, "_STEP_CHECKS", {})
    with studies.step_check_cache(cache):
        check_config(copy.deepcopy(TINY))
    assert json.loads(cache.read_text())["fingerprint"] == stored["fingerprint"]
