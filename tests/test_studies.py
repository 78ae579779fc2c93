"""Study configs -> points: grids, keys, and errors that name the config field."""

import json

import pytest

from cvbvs.model.profile import ProfileError
from cvbvs.pipeline.config import ConfigError, check_config
from cvbvs.pipeline.studies import format_number, load_studies

BASE = {
    "settings": {"transient_periods": 10, "sampled_periods": 10},
    "studies": {
        "kbN": {"profile": "literal", "parameter": "kbN",
                "grid": {"step": 1.4725e10, "first": 2, "last": 140},
                "omegas": [1.58, 1.95], "fixed": {"mu": 0.053, "b": 0.25}},
        "dx": {"profile": "literal", "parameter": "dx",
               "grid": {"step": 1 / 120, "first": -60, "last": 60}, "omegas": [1.95],
               "fixed": {"x0": 0.5}, "settings": {"sampled_periods": 50}},
    },
}


def test_grid_points_and_keys():
    studies = load_studies(BASE)
    kbn = studies["kbN"].points()
    assert len(kbn) == 2 * 139
    assert kbn[0].value == 2 * 1.4725e10 and kbn[-1].value == pytest.approx(206.15e10)
    assert kbn[0].overrides == {"mu": 0.053, "b": 0.25, "omega": 1.58, "kbN": 2.945e10}
    assert kbn[0].key == "2.945e+10" and kbn[0].omega_key == "1.58"
    dx = studies["dx"].points()
    assert len(dx) == 121 and dx[60].value == 0.0
    assert dx[0].settings == {"transient_periods": 10, "sampled_periods": 50}
    spec = json.loads(dx[0].job().to_json())
    assert spec == {"profile": "literal", "overrides": dx[0].overrides,
                    "settings": dx[0].settings}
    assert len({p.key for p in dx}) == 121


def test_study_options_reach_the_job():
    config = json.loads(json.dumps(BASE))
    config["studies"]["kbN"]["options"] = {"cubic_projection": "eq7_printed"}
    point = load_studies(config)["kbN"].points()[0]
    assert json.loads(point.job().to_json())["options"] == {"cubic_projection": "eq7_printed"}
    assert "options" not in json.loads(load_studies(BASE)["kbN"].points()[0].job().to_json())


def test_cli_job_applies_study_options(tmp_path):
    import numpy as np
    import yaml

    from cvbvs.cli import main
    from cvbvs.pipeline.pointfile import read_point_npz

    job = {"profile": "literal", "options": {"cubic_projection": "eq7_printed"},
           "overrides": {"omega": 1.95}, "settings": {"transient_periods": 2,
                                                       "sampled_periods": 2,
                                                       "steps_per_period": 64,
                                                       "dense_per_period": 8}}
    assert main(["point", "--job", json.dumps(job), "-q", "-o", str(tmp_path / "p.npz")]) == 0
    arrays, meta = read_point_npz(tmp_path / "p.npz")
    assert yaml.safe_load(meta["profile"])["options"]["cubic_projection"] == "eq7_printed"
    assert meta["coefficients"]["cubic_projection"] == "eq7_printed"
    assert np.isfinite(arrays["poincare"]).all()


def test_format_number_is_exact_enough_and_file_safe():
    assert format_number(3) == "3"
    assert format_number(0.1 + 0.2) == "0.3"
    assert "/" not in format_number(-1e-300)


@pytest.mark.parametrize(
    "change, message",
    [
        (lambda c: c["studies"]["kbN"].update(parameter="speed"), "studies.kbN.parameter"),
        (lambda c: c["studies"]["kbN"].pop("omegas"), "studies.kbN.omegas: missing"),
        (lambda c: c["studies"]["kbN"].update(omegas=[1.95, -1]), "studies.kbN.omegas[1]"),
        (lambda c: c["studies"]["kbN"]["fixed"].update(kbN=1.0), "studies.kbN.fixed.kbN"),
        (lambda c: c["studies"]["kbN"]["fixed"].update(b=1.5), "studies.kbN.fixed.b"),
        (lambda c: c["studies"]["kbN"].update(profile="nope"), "studies.kbN.profile"),
        (lambda c: c["studies"]["kbN"]["grid"].update(last=1), "studies.kbN.grid.last"),
        (lambda c: c["studies"]["kbN"]["grid"].update(values=[1]), "studies.kbN.grid"),
        (lambda c: c["studies"]["dx"]["grid"].update(first=-200), "studies.dx.grid: b"),
        (lambda c: c["studies"]["dx"]["settings"].update(method="euler"),
         "studies.dx.settings.method"),
        (lambda c: c["studies"]["dx"]["settings"].update(speed=1), "studies.dx.settings.speed"),
        (lambda c: c["studies"]["dx"].update(colour=1), "studies.dx.colour"),
        (lambda c: c["studies"]["dx"].update(options={"gravity": "up"}),
         "studies.dx.options.gravity: must be one of"),
        (lambda c: c["studies"]["dx"].update(options={"colour": "red"}),
         "studies.dx.options.colour: unknown option"),
    ],
)
def test_errors_name_the_field(change, message):
    config = json.loads(json.dumps(BASE))
    change(config)
    with pytest.raises(ConfigError) as err:
        check_config(config)
    assert str(err.value).startswith(message), str(err.value)
