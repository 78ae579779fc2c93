"""A newcomer's first hour (issue 16): the Python floor the project states is the one it
needs, the environment files hold no path that breaks elsewhere, `make paper` runs the
paper's studies, the command line and the pipeline agree on defaults, and progress output
means something.
"""

import re
import shutil
import subprocess
import sys
import tomllib
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[1]
PY310 = Path("/root/.pyenv/versions/3.10.13/bin/python")


def pins(text: str) -> list[str]:
    return [line.strip() for line in text.splitlines()
            if line.strip() and not line.strip().startswith("#")]


# --- the Python floor -----------------------------------------------------------------------

def test_the_stated_floor_is_the_one_the_pins_need():
    floor = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["requires-python"]
    assert floor == ">=3.11"
    assert "PYTHON_FLOOR = 3.11" in (ROOT / "Makefile").read_text()
    assert "Python ≥ 3.11" in (ROOT / "README.md").read_text()
    assert "≥ 3.10" not in (ROOT / "README.md").read_text()
    assert sys.version_info >= (3, 11)  # the suite itself runs at or above the floor


@pytest.mark.skipif(not PY310.exists(), reason="no Python 3.10 on this machine")
def test_make_env_below_the_floor_fails_at_once_with_a_clear_message(tmp_path):
    for name in ("Makefile", "requirements.txt", "pyproject.toml"):
        shutil.copy(ROOT / name, tmp_path / name)
    proc = subprocess.run(["make", "env", f"PYTHON={PY310}"], cwd=tmp_path,
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode != 0
    assert "cvbvs needs Python >= 3.11" in proc.stderr and "Python 3.10.13" in proc.stderr
    assert not (tmp_path / ".venv").exists()  # nothing half-installed


def test_make_env_shows_progress():
    recipe = (ROOT / "Makefile").read_text()
    assert "pip install" in recipe and "--quiet" not in recipe and " -q " not in recipe


# --- environment files --------------------------------------------------------------------

def test_the_rules_conda_env_has_no_relative_path_and_the_pinned_list():
    """Snakemake copies the env file to .snakemake/conda/ before creating it, so a relative
    path in it resolves against the working directory (and breaks under --directory).
    (conda is not installed here: the environment itself is not built by this test.)"""
    env = yaml.safe_load((ROOT / "workflow" / "envs" / "cvbvs.yaml").read_text())
    pip = next(d["pip"] for d in env["dependencies"] if isinstance(d, dict))
    assert not [p for p in pip if p.startswith("-") or "/" in p or p.startswith(".")]
    expected = pins((ROOT / "requirements.txt").read_text())
    assert pip == expected, "paste this list into workflow/envs/cvbvs.yaml:\n" + "\n".join(
        f"      - {p}" for p in expected)
    assert "python=3.11" in env["dependencies"]


def test_the_rules_run_the_workflows_own_package():
    """With --use-conda the env does not install cvbvs: the jobs import it from the
    workflow's folder through PYTHONPATH, whatever the working directory."""
    common = (ROOT / "workflow" / "rules" / "common.smk").read_text()
    assert 'os.environ["PYTHONPATH"]' in common and "os.path.abspath(workflow.basedir)" in common


# --- make paper, and what each target costs ---------------------------------------------------

def test_the_paper_config_selects_exactly_the_papers_studies():
    from cvbvs.pipeline.config import check_config, load_config

    from cvbvs.pipeline.basins import load_basins

    config = load_config([ROOT / "config" / "config.yaml", ROOT / "config" / "paper.yaml"])
    studies = check_config(config)
    assert sorted(studies) == sorted(["kbN", "mu", "fp", "dx", "convergence", "examples-kbN",
                                      "examples-mu", "examples-fp", "examples-dx"])
    # the default config's basin belongs to a study `only` leaves out: it goes too, no error
    assert config["basins"] and load_basins(config, studies) == []
    assert "--configfile config/paper.yaml" in (ROOT / "Makefile").read_text()


def test_the_readme_states_time_and_disk_of_each_target():
    readme = (ROOT / "README.md").read_text()
    table = readme.split("| target |")[1].split("\n\n")[0]
    for target in ("make paper", "make reproduce", "make test", "make env"):
        row = next(line for line in table.splitlines() if f"`{target}`" in line)
        assert re.search(r"\d+\s*(s|min)", row), row  # a measured time
    assert re.search(r"\d+\s*(MB|GB)", table)


# --- one home for the default run settings ---------------------------------------------------

def test_the_pipeline_config_and_the_command_line_agree_on_defaults():
    from cvbvs.cli import build_parser
    from cvbvs.solve.simulate import RunSettings

    defaults = RunSettings()
    config = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())["settings"]
    for key in ("transient_periods", "sampled_periods", "steps_per_period",
                "dense_per_period"):
        assert config[key] == getattr(defaults, key), key
    point = build_parser()._subparsers._group_actions[0].choices["point"]
    helps = {a.dest: a.help for a in point._actions}
    assert f"(default {defaults.transient_periods})" in helps["transient"]
    assert f"(default {defaults.dense_per_period})" in helps["dense_per_period"]


def test_the_reported_kernel_time_excludes_numba_compilation(tmp_path):
    """4 periods of 512 steps run in milliseconds once compiled; numba's compilation (or
    loading its cache) takes seconds and is reported apart."""
    proc = subprocess.run([sys.executable, "-m", "cvbvs", "point", "--transient", "2",
                           "--sampled", "2", "-o", "p.nc"], cwd=tmp_path, capture_output=True,
                          text=True, env={"PYTHONPATH": str(ROOT), "PATH": "/usr/bin:/bin"},
                          timeout=300)
    assert proc.returncode == 0, proc.stderr
    kernel, compiled = map(float, re.search(
        r"steps in ([\d.]+) s \(numba compilation before it: ([\d.]+) s\)", proc.stdout).groups())
    assert kernel < 0.5 and compiled > kernel, proc.stdout


# --- progress that means something ----------------------------------------------------------

@pytest.mark.parametrize("tty", [False, True])
def test_the_progress_bar_is_drawn_only_on_a_terminal(monkeypatch, tty):
    from cvbvs import cli

    monkeypatch.setattr(sys.stderr, "isatty", lambda: tty)
    assert (cli._progress_printer(True) is not None) == tty
    assert cli._progress_printer(False) is None


def test_a_piped_point_run_writes_no_carriage_returns(tmp_path):
    proc = subprocess.run([sys.executable, "-m", "cvbvs", "point", "--transient", "2",
                           "--sampled", "2", "-o", "p.nc"], cwd=tmp_path, capture_output=True,
                          text=True, env={"PYTHONPATH": str(ROOT), "PATH": "/usr/bin:/bin"},
                          timeout=300)
    assert proc.returncode == 0 and "\r" not in proc.stderr + proc.stdout


def test_the_profile_keeps_the_dry_run_short():
    profile = yaml.safe_load((ROOT / "profiles" / "default" / "config.yaml").read_text())
    assert profile["quiet"] == ["rules"]


@pytest.mark.pipeline
def test_a_dry_run_prints_counts_not_jobs(tmp_path):
    from tiny_project import copy_project, run_snakemake

    work = copy_project(tmp_path)
    proc = run_snakemake(work, "-n", "-j1")
    text = proc.stdout + proc.stderr
    assert "simulate_value" in text and "wildcards:" not in text and "params:" not in text
    assert max(map(len, text.splitlines())) < 300
