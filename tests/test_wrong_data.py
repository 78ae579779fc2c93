"""Input that used to run something other than what it labels is refused, naming the fields.

Four rules, several cases each (issue 16, "wrong data without an error"):

* the geometry keys b, x0 and dx never silently override one another;
* a key given twice in a config or a profile is an error with its lines;
* a study's name is a safe folder name (cvbvs.pipeline.paths.STUDY_NAME), checked at load;
* a per-value file is gathered only if it is the point its name and study say;
* the step-stability check and the 16-steps floor guard every entry point, not only the
  pipeline's config.
"""

import json
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from cvbvs.model.profile import ProfileError, load_profile
from cvbvs.pipeline.config import ConfigError, check_config, load_config

ROOT = Path(__file__).resolve().parents[1]
TINY = ROOT / ".test" / "config" / "config.yaml"


def tiny_config():
    return yaml.safe_load(TINY.read_text())


def study(**spec):
    base = {"profile": "literal", "parameter": "kbN", "grid": {"values": [2.945e10]},
            "omegas": [1.95], "fixed": {"mu": 5.3e-2, "fp": 3.1e-2}}
    base.update(spec)
    return {"settings": {"steps_per_period": 512}, "studies": {"s": base}}


# --- geometry: b, x0 and dx -----------------------------------------------------------------

OVER_DETERMINED = {
    # (study, the fields the message must name)
    "sweep-b-fixed-dx": (dict(parameter="b", grid={"values": [0.2, 0.3, 0.4]},
                              fixed={"dx": 0.1}), ["studies.s.grid", "studies.s.fixed.dx"]),
    "fixed-b-and-dx": (dict(fixed={"b": 0.25, "dx": 0.1}),
                       ["studies.s.fixed.b", "studies.s.fixed.dx"]),
    "sweep-dx-fixed-b": (dict(parameter="dx", grid={"values": [-0.1, 0.0]},
                              fixed={"b": 0.3}), ["studies.s.fixed.b", "studies.s.grid"]),
    "exciter-moves-sweep-dx-fixed-x0": (
        dict(parameter="dx", grid={"values": [-0.1, 0.0]}, fixed={"x0": 0.5},
             options={"dx_moves": "exciter"}), ["studies.s.fixed.x0", "studies.s.grid"]),
    "both-move-fixed-dx-sweep-x0": (
        dict(parameter="x0", grid={"values": [0.3, 0.4]}, fixed={"dx": 0.1},
             options={"dx_moves": "both"}), ["studies.s.grid", "studies.s.fixed.dx"]),
}


@pytest.mark.parametrize("case", list(OVER_DETERMINED))
def test_over_determined_geometry_is_refused_naming_the_fields(case):
    spec, fields = OVER_DETERMINED[case]
    with pytest.raises(ConfigError) as err:
        check_config(study(**spec))
    message = str(err.value)
    assert "over-determine the geometry" in message, message
    for f in fields:
        assert f in message, message


@pytest.mark.parametrize("spec", [
    dict(parameter="dx", grid={"values": [-0.1, 0.0]}, fixed={"x0": 0.5}),  # moves b
    dict(parameter="dx", grid={"values": [-0.1, 0.0]}, fixed={"b": 0.5},
         options={"dx_moves": "exciter"}),
    dict(parameter="b", grid={"values": [0.2, 0.3]}, fixed={"x0": 0.5}),
])
def test_geometry_that_determines_each_position_once_loads(spec):
    (s,) = check_config(study(**spec)).values()
    b_x0 = []
    for p in s.points():
        from cvbvs.model.dimensionless import coefficients

        c = coefficients(load_profile("literal").replace(options=s.options), **p.overrides)
        b_x0.append((c.b, c.x0))
    assert len(set(b_x0)) == len(b_x0)  # every value is a different geometry


@pytest.mark.parametrize("overrides", [dict(b=0.3, dx=0.1), dict(b=0.3, x0=0.5, dx=0.0)])
def test_simulate_refuses_over_determined_geometry(overrides):
    from cvbvs import simulate

    with pytest.raises(ProfileError, match="over-determine the geometry"):
        simulate("literal", transient_periods=0, sampled_periods=1, **overrides)


# --- duplicate keys -------------------------------------------------------------------------

DUPLICATED = {
    "two-studies": ("studies:\n  kbN: {profile: literal}\n  fp: {profile: literal}\n"
                    "  kbN: {profile: diagnostic}\n", "line 4", "duplicate key 'kbN'"),
    "top-level": ("kernel: aot\nstudies: {}\nkernel: jit\n", "line 3", "duplicate key 'kernel'"),
    "in-a-flow-mapping": ("settings: {steps_per_period: 512, steps_per_period: 256}\n",
                          "line 1", "duplicate key 'steps_per_period'"),
}


@pytest.mark.parametrize("case", list(DUPLICATED))
def test_duplicate_keys_in_a_config_are_an_error_with_the_line(tmp_path, case):
    text, line, what = DUPLICATED[case]
    path = tmp_path / "config.yaml"
    path.write_text(text)
    with pytest.raises(ConfigError) as err:
        load_config([path])
    message = str(err.value)
    assert str(path) in message and line in message and what in message, message


def test_duplicate_keys_in_a_profile_are_an_error_with_the_line(tmp_path):
    text = yaml.safe_dump(load_profile("literal").to_dict(), sort_keys=False)
    text = text.replace("  L:", "  E: 1.0\n  L:", 1)  # beam.E given twice
    path = tmp_path / "p.yaml"
    path.write_text(text)
    with pytest.raises(ProfileError, match=r"duplicate key 'E' \(first given on line \d+\)"):
        load_profile(str(path))


def test_a_duplicated_study_stops_snakemake_before_any_job(tmp_path):
    from tiny_project import copy_project, run_snakemake

    work = copy_project(tmp_path, items=("Snakefile", "workflow", "cvbvs"), kernel=False)
    extra = tmp_path / "more.yaml"
    extra.write_text("studies:\n  kbN: {profile: literal}\n  kbN: {profile: diagnostic}\n")
    proc = run_snakemake(work, "-n", "-j1", "--configfile", str(extra), check=False)
    assert proc.returncode != 0
    assert "cvbvs: invalid configuration: " in proc.stderr
    assert "line 3, column 3: duplicate key 'kbN' (first given on line 2)" in proc.stderr
    assert not (work / "results").exists()


# --- study names ----------------------------------------------------------------------------

@pytest.mark.parametrize("name", ["..", ".", "a/b", "../x", "two words", "", ".hidden",
                                  "-rf", "a..b", "semi;colon", "$(x)", "x" * 101, 12])
def test_unsafe_study_names_are_refused_at_load(name):
    config = study()
    config["studies"] = {name: config["studies"]["s"]}
    with pytest.raises(ConfigError, match="not a valid study name"):
        check_config(config)


@pytest.mark.parametrize("name", ["kbN", "map-literal-kbL", "fp_2", "v1.2", "a+b", "7"])
def test_safe_study_names_load(name):
    config = study()
    config["studies"] = {name: config["studies"]["s"]}
    assert list(check_config(config)) == [name]


# --- a per-value file must be its point ----------------------------------------------------

SETTINGS = {"transient_periods": 0, "sampled_periods": 2, "steps_per_period": 512,
            "dense_per_period": 16, "dense_periods": 1}


@pytest.fixture(scope="module")
def sims(tmp_path_factory):
    """Three per-value files of a kbN study, written as its jobs write them."""
    from cvbvs.pipeline.pointfile import write_point_npz
    from cvbvs.pipeline.studies import load_study

    s = load_study("s", {"profile": "literal", "parameter": "kbN",
                         "grid": {"values": [2.945e10, 4.4175e10, 5.89e10]},
                         "omegas": [1.95], "fixed": {"mu": 5.3e-2}}, SETTINGS)
    folder = tmp_path_factory.mktemp("sims")
    for p in s.points():
        write_point_npz(p.job().run(), folder / f"{p.key}.npz", job=p.job().to_json())
    spec = {**s.to_dict(), "omegas": [1.95]}
    return folder, spec, [folder / f"{p.key}.npz" for p in s.points()]


def test_the_files_of_their_points_gather(sims):
    from cvbvs.pipeline.gather import study_dataset

    _, spec, files = sims
    ds = study_dataset(files, "kbN", spec)
    assert list(ds["kbN"].values) == [2.945e10, 4.4175e10, 5.89e10]


def _tampered(tmp_path, sims, how):
    folder, spec, files = sims
    work = tmp_path / "sims"
    shutil.copytree(folder, work)
    files = [work / f.name for f in files]
    spec = how(work, files, json.loads(json.dumps(spec)))
    return files, spec


def _copy_over(work, files, spec):  # another value's file under this value's name
    shutil.copy(files[0], files[1])
    return spec


def _other_fixed(work, files, spec):  # the study's fixed values changed since the run
    spec["fixed"]["mu"] = 6.0e-2
    return spec


def _other_omega(work, files, spec):
    spec["omegas"] = [1.58]
    return spec


def _other_profile(work, files, spec):
    spec["profile"] = "diagnostic"
    return spec


@pytest.mark.parametrize("how, why", [
    (_copy_over, "holds kbN=29450000000.0, but its name says kbN=4.4175e+10"),
    (_other_fixed, "the study gives"),
    (_other_omega, "the study gives"),
    (_other_profile, "was run with profile 'literal', the study gives 'diagnostic'"),
])
def test_a_file_that_is_not_its_point_is_named_with_the_command(tmp_path, sims, how, why):
    from cvbvs.pipeline.gather import study_dataset
    from cvbvs.pipeline.pointfile import PointFileError

    files, spec = _tampered(tmp_path, sims, how)
    with pytest.raises(PointFileError) as err:
        study_dataset(files, "kbN", spec)
    message = str(err.value)
    assert why in message, message
    assert "snakemake -j2" in message and str(files[1]) in message, message


# --- the stability check and the floor at every entry point ---------------------------------

UNSTABLE = dict(profile="literal", kbN=2.945e10, omega=1.95, method="rk4", steps_per_period=128)


@pytest.mark.parametrize("settings, why", [
    (dict(method="rk4", steps_per_period=128), "unstable for rk4"),
    (dict(method="rk4", steps_per_period=256), "unstable for rk4"),
    (dict(steps_per_period=8, dense_per_period=8), "must be >= 16"),
    (dict(steps_per_period=15, dense_per_period=5), "must be >= 16"),
])
def test_simulate_refuses_an_unusable_step(settings, why):
    from cvbvs import simulate

    with pytest.raises(ProfileError, match=f"settings.steps_per_period: .*{why}"):
        simulate("literal", kbN=2.945e10, omega=1.95, transient_periods=0, sampled_periods=1,
                 **settings)


def _cli(*args, cwd):
    return subprocess.run([sys.executable, "-m", "cvbvs", *args], cwd=cwd, capture_output=True,
                          text=True, env={"PYTHONPATH": str(ROOT), "PATH": "/usr/bin:/bin"})


@pytest.mark.parametrize("args, why", [
    (["--method", "rk4", "--steps-per-period", "128"], "unstable for rk4"),
    (["--steps-per-period", "8", "--dense-per-period", "8"], "must be >= 16"),
])
def test_cvbvs_point_refuses_an_unusable_step_before_writing(tmp_path, args, why):
    proc = _cli("point", "--set", "kbN=2.945e10", "--set", "omega=1.95", "--transient", "0",
                "--sampled", "1", *args, "-o", "out.nc", cwd=tmp_path)
    assert proc.returncode == 2, proc.stderr
    assert why in proc.stderr and "Traceback" not in proc.stderr, proc.stderr
    assert not (tmp_path / "out.nc").exists()


def test_cvbvs_batch_refuses_an_unusable_step(tmp_path):
    job = {"profile": "literal", "settings": {"method": "rk4", "steps_per_period": 128,
                                              "transient_periods": 0, "sampled_periods": 1},
           "points": [{"key": "a", "overrides": {"kbN": 2.945e10, "omega": 1.95}}]}
    proc = _cli("batch", "--job", json.dumps(job), "-o", "out", cwd=tmp_path)
    assert proc.returncode == 2, proc.stderr
    assert "unstable for rk4" in proc.stderr and "Traceback" not in proc.stderr, proc.stderr
    assert not list((tmp_path / "out").glob("*.npz")) if (tmp_path / "out").exists() else True
