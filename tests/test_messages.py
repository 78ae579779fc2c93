"""Bad input and failed writes end in one line naming the field or the file, not a traceback.

Issue 16, "tracebacks where a message belongs", and the full disk of "work lost": several
cases of each kind -- YAML syntax, numbers YAML 1.1 reads as strings, Snakemake's nested
``--config`` strings, malformed ``--job``, output paths that cannot be written (checked
before integrating), a closed pipe, a full disk.
"""

import errno
import json
import subprocess
import sys
import time
from pathlib import Path

import pytest
import yaml

from cvbvs.model.profile import ProfileError, load_profile
from cvbvs.pipeline.config import ConfigError, check_config, coerce_numbers, load_config

ROOT = Path(__file__).resolve().parents[1]
TINY = ROOT / ".test" / "config" / "config.yaml"


def cli(*args, cwd, timeout=120, shell=None):
    env = {"PYTHONPATH": str(ROOT), "PATH": f"{Path(sys.executable).parent}:/usr/bin:/bin"}
    command = shell if shell else [sys.executable, "-m", "cvbvs", *args]
    return subprocess.run(command, cwd=cwd, capture_output=True, text=True, env=env,
                          timeout=timeout, shell=bool(shell))


# --- YAML syntax: the file, the line and the column ------------------------------------------

SYNTAX = {
    "unclosed-flow": ("studies:\n  kbN: {profile: literal\n", "line 3, column 1"),
    "bad-indent": ("settings:\n  transient_periods: 20\n sampled_periods: 24\n",
                   "line 3, column 2"),
    "tab-indent": ("settings:\n\ttransient_periods: 20\n", "line 2, column 1"),
    "unclosed-quote": ("kernel: \"aot\nstudies: {}\n", "line 3, column 1"),
}


@pytest.mark.parametrize("case", list(SYNTAX))
def test_a_yaml_syntax_error_names_the_line_and_column(tmp_path, case):
    text, where = SYNTAX[case]
    path = tmp_path / "c.yaml"
    path.write_text(text)
    with pytest.raises(ConfigError) as err:
        load_config([path])
    message = str(err.value)
    assert message.startswith(f"{path}: not valid YAML: {where}: "), message
    assert "\n" not in message


def test_a_profile_syntax_error_names_the_line_and_column(tmp_path):
    path = tmp_path / "p.yaml"
    path.write_text("name: x\nbeam: {L: 1,\n")
    with pytest.raises(ProfileError, match=r"p.yaml': not valid YAML: line 3, column 1"):
        load_profile(str(path))


def test_snakemake_names_the_line_of_a_syntax_error_in_the_config(tmp_path):
    from tiny_project import copy_project, run_snakemake

    work = copy_project(tmp_path, items=("Snakefile", "workflow", "cvbvs"), kernel=False)
    (work / "config" / "config.yaml").write_text("studies:\n  kbN: [\n")
    proc = run_snakemake(work, "-n", "-j1", check=False)
    assert proc.returncode != 0
    assert ("cvbvs: invalid configuration: config/config.yaml: not valid YAML: line 3, "
            "column 1") in proc.stderr, proc.stderr
    assert "Traceback" not in proc.stderr


@pytest.mark.parametrize("args, message", [
    (["missing.yaml"], "missing.yaml: no such file"),
    (["c.yaml"], "c.yaml: not valid YAML: line 2, column 1"),
])
def test_check_config_names_a_missing_or_broken_file(tmp_path, args, message):
    (tmp_path / "c.yaml").write_text("studies: [\n")
    proc = cli("check-config", *args, cwd=tmp_path)
    assert proc.returncode == 2 and message in proc.stderr, proc.stderr
    assert "Traceback" not in proc.stderr


# --- numbers: 1.4725e10 and Snakemake's nested strings ----------------------------------------

@pytest.mark.parametrize("text, value", [("1.4725e10", 1.4725e10), ("1e10", 1e10),
                                         ("2E+10", 2e10), ("5.3e-2", 5.3e-2),
                                         ("14725e6", 1.4725e10)])
def test_a_number_with_an_exponent_and_no_dot_is_a_number(tmp_path, text, value):
    config = yaml.safe_load(TINY.read_text())
    raw = TINY.read_text().replace("step: 1.4725e+10", f"step: {text}")
    assert raw != TINY.read_text()
    (tmp_path / "c.yaml").write_text(raw)
    loaded = load_config([tmp_path / "c.yaml"])
    assert loaded["studies"]["kbN"]["grid"]["step"] == value
    config["studies"]["kbN"]["grid"]["step"] = value
    assert check_config(loaded)["kbN"].values == check_config(config)["kbN"].values


def test_a_profile_number_with_an_exponent_and_no_dot_is_a_number(tmp_path):
    text = yaml.safe_dump(load_profile("literal").to_dict(), sort_keys=False)
    path = tmp_path / "p.yaml"
    path.write_text(text.replace("  E:", "  E: 3e10\n  Eold:", 1).replace("  Eold:", "  #"))
    assert load_profile(str(path)).beam["E"] == 3e10


@pytest.mark.parametrize("given, expected", [
    ({"settings": {"steps_per_period": "512"}}, {"settings": {"steps_per_period": 512}}),
    ({"settings": {"bound": "2"}}, {"settings": {"bound": 2}}),
    ({"settings": {"initial_state": ["0", "1e-3"]}},
     {"settings": {"initial_state": [0, 1e-3]}}),
    ({"studies": {"s": {"fixed": {"mu": "5.3e-2"}, "omegas": ["1.95"],
                        "grid": {"step": "1.4725e10", "first": "2", "last": "4"}}}},
     {"studies": {"s": {"fixed": {"mu": 5.3e-2}, "omegas": [1.95],
                        "grid": {"step": 1.4725e10, "first": 2, "last": 4}}}}),
    ({"studies": {"s": {"description": "12", "profile": "7"}}},  # strings stay strings
     {"studies": {"s": {"description": "12", "profile": "7"}}}),
])
def test_numeric_strings_become_numbers_where_the_schema_wants_one(given, expected):
    assert coerce_numbers(json.loads(json.dumps(given))) == expected


@pytest.mark.parametrize("settings, message", [
    ({"steps_per_period": "many"}, "settings.steps_per_period: expected an integer >= 16, "
                                   "got 'many'"),
    ({"steps_per_period": "512.5"}, "settings.steps_per_period: expected an integer >= 16, "
                                    "got '512.5'"),
])
def test_a_string_that_is_no_number_of_the_kind_is_refused_naming_the_field(settings, message):
    config = yaml.safe_load(TINY.read_text())
    with pytest.raises(ConfigError, match=message):
        check_config(coerce_numbers({**config, "settings": settings}))


def test_snakemake_accepts_a_nested_config_number(tmp_path):
    from tiny_project import copy_project, run_snakemake

    work = copy_project(tmp_path, items=("Snakefile", "workflow", "cvbvs"), kernel=False)
    proc = run_snakemake(work, "-n", "-j1", "--config",
                         "settings={steps_per_period: 256, dense_per_period: 16}", check=False)
    assert proc.returncode == 0, proc.stderr
    # and the value is used: a too-coarse step is now refused by the stability check
    proc = run_snakemake(work, "-n", "-j1", "--config",
                         "settings={steps_per_period: 32, method: rk4}", check=False)
    assert proc.returncode != 0
    assert "32 steps per period is unstable for rk4" in proc.stderr, proc.stderr


# --- malformed --job ---------------------------------------------------------------------------

@pytest.mark.parametrize("command, job, message", [
    ("point", "{bad", "--job: not valid JSON (line 1, column 2"),
    ("point", "[1, 2]", "--job: expected a JSON object, got list"),
    ("point", '{"overrides": {}}', "--job.profile: missing"),
    ("point", '{"profile": "literal", "overrides": [1]}', "--job.overrides: expected a JSON"),
    ("point", '{"profile": "literal", "settings": {"speed": 1}}',
     "settings.speed: unknown run setting"),
    ("point", '{"profile": "literal", "overrides": {"colour": 1}}', "'colour': neither"),
    ("batch", '{"profile": "literal"}', "--job.points: missing"),
    ("batch", '{"profile": "literal", "points": []}', "--job.points: expected a non-empty"),
    ("batch", '{"profile": "literal", "points": [{"key": "a"}]}', "--job.points[0]: expected"),
])
def test_a_malformed_job_is_one_line(tmp_path, command, job, message):
    proc = cli(command, "--job", job, "-o", "out.npz" if command == "point" else "out",
               cwd=tmp_path)
    assert proc.returncode == 2, proc.stderr
    assert f"cvbvs {command}: " in proc.stderr and message in proc.stderr, proc.stderr
    assert "Traceback" not in proc.stderr and len(proc.stderr.strip().splitlines()) == 1


# --- outputs that cannot be written: refused before integrating ------------------------------

LONG = json.dumps({"profile": "literal", "settings": {"transient_periods": 10 ** 8}})


@pytest.mark.parametrize("output, message", [
    (".", "is a directory"),
    ("afile/x.nc", "afile is not a directory"),
    ("/proc/cvbvs-test.nc", "cannot create files in /proc"),
])
def test_an_unwritable_point_output_is_refused_before_integrating(tmp_path, output, message):
    (tmp_path / "afile").write_text("")
    start = time.perf_counter()
    proc = cli("point", "--job", LONG, "-o", output, cwd=tmp_path, timeout=60)
    assert proc.returncode == 2 and message in proc.stderr, proc.stderr
    assert "Traceback" not in proc.stderr
    assert time.perf_counter() - start < 30  # 10^8 periods were not integrated first


@pytest.mark.parametrize("output, message", [("afile", "exists and is not a directory"),
                                             ("/proc/cvbvs-test", "cannot create files")])
def test_an_unwritable_batch_output_is_refused(tmp_path, output, message):
    (tmp_path / "afile").write_text("")
    job = json.dumps({"profile": "literal", "settings": {"transient_periods": 10 ** 8},
                      "points": [{"key": "a", "overrides": {}}]})
    proc = cli("batch", "--job", job, "-o", output, cwd=tmp_path, timeout=60)
    assert proc.returncode == 2 and message in proc.stderr, proc.stderr


@pytest.mark.skipif(__import__("os").geteuid() == 0, reason="root may write anywhere")
def test_a_read_only_folder_is_refused(tmp_path):
    ro = tmp_path / "ro"
    ro.mkdir(mode=0o555)
    proc = cli("point", "--job", LONG, "-o", "ro/x.nc", cwd=tmp_path, timeout=60)
    assert proc.returncode == 2 and "cannot create files in ro" in proc.stderr


# --- a closed pipe -----------------------------------------------------------------------------

@pytest.mark.parametrize("args", ["profile fields", "profile show literal", "profile list"])
def test_a_closed_pipe_ends_quietly(tmp_path, args):
    proc = cli(cwd=tmp_path, shell=f"{sys.executable} -m cvbvs {args} | head -n 1")
    assert proc.stdout.count("\n") == 1
    assert "Traceback" not in proc.stderr and "BrokenPipe" not in proc.stderr, proc.stderr


# --- a full disk -------------------------------------------------------------------------------

def _enospc(*args, **kwargs):
    raise OSError(errno.ENOSPC, "No space left on device")


def test_a_full_disk_is_named_for_a_netcdf_file(tmp_path, monkeypatch):
    import xarray as xr

    from cvbvs.pipeline.dataset import write_netcdf
    from cvbvs.pipeline.output import OutputError

    monkeypatch.setattr(xr.Dataset, "to_netcdf", _enospc)
    target = tmp_path / "d" / "omega1.95.nc"
    with pytest.raises(OutputError, match=f"{target}: no space left on device"):
        write_netcdf(xr.Dataset({"a": ("x", [1.0])}), target)
    assert list(target.parent.iterdir()) == []  # no partial file, no temporary left


def test_a_hdf_error_on_a_nearly_full_disk_is_called_a_full_disk(tmp_path, monkeypatch):
    import shutil
    from collections import namedtuple

    from cvbvs.pipeline import output

    usage = namedtuple("usage", "total used free")
    monkeypatch.setattr(shutil, "disk_usage", lambda p: usage(100, 100, 0))

    def hdf_error(tmp):
        raise RuntimeError("NetCDF: HDF error")

    with pytest.raises(output.OutputError, match="x.nc: no space left on device; 0 bytes"):
        output.atomic_write(tmp_path / "x.nc", hdf_error)


def test_a_full_disk_is_named_for_a_per_value_file(tmp_path, monkeypatch):
    import numpy as np

    from cvbvs import simulate
    from cvbvs.pipeline.output import OutputError
    from cvbvs.pipeline.pointfile import write_point_npz

    result = simulate("literal", transient_periods=0, sampled_periods=1)
    monkeypatch.setattr(np, "savez_compressed", _enospc)  # per-value files are compressed
    with pytest.raises(OutputError, match="v.npz: no space left on device"):
        write_point_npz(result, tmp_path / "v.npz")
    assert list(tmp_path.iterdir()) == []


def test_a_script_names_the_full_disk_on_the_terminal(tmp_path, capfd):
    from cvbvs.pipeline.output import OutputError, script_log

    with pytest.raises(SystemExit) as stop:
        with script_log(tmp_path / "job.log"):
            raise OutputError("results/x.nc: no space left on device")
    assert stop.value.code == 1
    assert "cvbvs: results/x.nc: no space left on device" in capfd.readouterr().err
    assert "no space left on device" in (tmp_path / "job.log").read_text()
