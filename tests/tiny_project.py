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


_KERNELS: list[Path] = []


def compiled_kernels() -> Path:
    """A folder with this checkout's ahead-of-time kernel, built once per test session: each
    copy of the project would otherwise compile it in its first run (60-90 s of CPU)."""
    if not _KERNELS:
        import atexit
        import tempfile

        folder = Path(tempfile.mkdtemp(prefix="cvbvs-test-kernels-"))
        atexit.register(shutil.rmtree, folder, True)
        subprocess.run([sys.executable, "-m", "cvbvs.solve.aot", str(folder)], check=True,
                       env={**os.environ, "PYTHONPATH": str(ROOT)}, capture_output=True)
        _KERNELS.append(folder)
    return _KERNELS[0]


def copy_project(dest: Path, items=("Snakefile", "workflow", "cvbvs", "profiles"),
                 kernel: bool = True) -> Path:
    """Copy the project to ``dest``, with the tiny config and (``kernel``, when the package is
    copied) the compiled kernel in results/kernels: a kernel edit still recompiles, its name
    carrying the hash of the kernel source."""
    for item in items:
        src = ROOT / item
        if src.is_dir():
            shutil.copytree(src, dest / item, ignore=shutil.ignore_patterns("__pycache__"))
        elif src.exists():
            shutil.copy2(src, dest / item)
    shutil.copytree(ROOT / ".test" / "config", dest / "config")
    if kernel and "cvbvs" in items:
        shutil.copytree(compiled_kernels(), dest / "results" / "kernels", dirs_exist_ok=True)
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
