"""A temporary copy of the project on the tiny config (.test/config), and Snakemake runs in it.

Shared by the end-to-end tests: the copy lets them edit the core and the config without
touching the checkout; jobs import the copied package through PYTHONPATH.
"""

import os
import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def copy_project(dest: Path, items=("Snakefile", "workflow", "cvbvs", "profiles")) -> Path:
    for item in items:
        src = ROOT / item
        if src.is_dir():
            shutil.copytree(src, dest / item, ignore=shutil.ignore_patterns("__pycache__"))
        elif src.exists():
            shutil.copy2(src, dest / item)
    shutil.copytree(ROOT / ".test" / "config", dest / "config")
    return dest


def snakemake_env(workdir: Path) -> dict[str, str]:
    """Jobs import the copied package; their `python` is this interpreter (its bin first)."""
    env = {**os.environ, "PYTHONPATH": str(workdir),
           "PATH": os.pathsep.join([str(Path(sys.executable).parent), os.environ["PATH"]])}
    env.pop("CVBVS_AOT_DIR", None)
    return env


def snakemake_command(workdir: Path, *args: str) -> list[str]:
    return [sys.executable, "-m", "snakemake", "--directory", str(workdir), *args]


def run_snakemake(workdir: Path, *args: str, check: bool = True) -> subprocess.CompletedProcess:
    proc = subprocess.run(snakemake_command(workdir, *args), cwd=workdir,
                          env=snakemake_env(workdir), capture_output=True, text=True,
                          timeout=1800)
    if check and proc.returncode != 0:
        raise AssertionError(f"snakemake {args} failed:\n{proc.stdout}\n{proc.stderr}")
    return proc


def write_config(workdir: Path, config: dict) -> None:
    """Replace the copy's config/config.yaml by ``config``."""
    import yaml

    (workdir / "config" / "config.yaml").write_text(yaml.safe_dump(config, sort_keys=False))


def dry_run_counts(workdir: Path) -> dict[str, int]:
    """Jobs a dry run would execute, per rule (empty when there is nothing to do)."""
    import re

    proc = run_snakemake(workdir, "-n", "-q", "rules")
    return {rule: int(n) for rule, n in re.findall(r"^(\w+)\s+(\d+)\s*$",
                                                    proc.stdout + proc.stderr, flags=re.M)
            if rule != "total"}
