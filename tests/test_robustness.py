"""Robustness end to end: divergence, crashes, determinism and corrupt files.

One small config (two studies, 8 values) runs in temporary project copies:

* ``dx`` uses Eq. 4's sign of the interaction force (option ``interaction_sign: eq4``), whose
  linearisation is unstable once the vehicle is away from the support: with x0 = 0.5 the
  values dx = -0.5 .. -0.4 (b = 0 .. 0.1) stay bounded and dx = -0.35, -0.3 blow up.  Those
  must be stored as ``unbounded``, and the study must still complete (table, figures).
* an uninterrupted ``-j1`` run is the reference; a ``-j2`` run and a run killed three times
  (SIGKILL of Snakemake and its jobs) and resumed must give data-identical datasets.
* a truncated and a garbage per-value file are named, with a command that regenerates them.
"""

import os
import signal
import subprocess
import time
from pathlib import Path

import numpy as np
import pytest
import xarray as xr
import yaml

from tiny_project import copy_project, run_snakemake, snakemake_command, snakemake_env

pytestmark = pytest.mark.pipeline

CONFIG = {
    "kernel": "aot",
    "settings": {"transient_periods": 20, "sampled_periods": 24, "steps_per_period": 128,
                 "dense_per_period": 16, "dense_periods": 12, "lyapunov": True},
    "studies": {
        "kbN": {"profile": "literal", "parameter": "kbN",
                "grid": {"step": 1.4725e10, "first": 2, "last": 4}, "omegas": [1.95],
                "fixed": {"mu": 5.3e-2, "fp": 3.1e-2, "b": 0.25, "x0": 0.5}},
        "dx": {"description": "Eq. 4's sign: diverges once the vehicle leaves the support",
               "profile": "literal", "options": {"interaction_sign": "eq4"},
               "parameter": "dx", "grid": {"step": 0.05, "first": -10, "last": -6},
               "omegas": [1.95],
               "fixed": {"kbN": 1.045475e12, "mu": 5.3e-2, "fp": 3.1e-2, "x0": 0.5}},
    },
}
DIVERGING = [False, False, False, True, True]  # dx = -0.5, -0.45, -0.4, -0.35, -0.3


def make_project(dest: Path) -> Path:
    work = copy_project(dest)
    (work / "config" / "config.yaml").write_text(yaml.safe_dump(CONFIG, sort_keys=False))
    return work


def netcdf_files(work: Path) -> list[str]:
    results = work / "results"
    return sorted(str(p.relative_to(results)) for sub in ("datasets", "analysed")
                  for p in (results / sub).rglob("*.nc"))


def assert_same_data(work: Path, reference: Path) -> None:
    """Every data variable and coordinate of every dataset equals the reference's exactly.

    Attributes are not compared: they carry the git commit and each value's kernel wall time
    (``kernel_seconds``, an attribute for this reason)."""
    files = netcdf_files(reference)
    assert files and netcdf_files(work) == files
    for name in files:
        with xr.open_dataset(reference / "results" / name) as ref, \
                xr.open_dataset(work / "results" / name) as got:
            assert sorted(got.data_vars) == sorted(ref.data_vars), name
            assert sorted(got.coords) == sorted(ref.coords), name
            for var in [*ref.data_vars, *ref.coords]:
                a, b = ref[var].values, got[var].values
                assert a.dtype == b.dtype and a.shape == b.shape, (name, var)
                same = (np.array_equal(a, b, equal_nan=True) if a.dtype.kind in "fc"
                        else np.array_equal(a, b))
                assert same, f"{name}: {var} differs from the reference run"


@pytest.fixture(scope="module")
def reference(tmp_path_factory) -> Path:
    work = make_project(tmp_path_factory.mktemp("reference"))
    run_snakemake(work, "-j1", "-q", "rules")
    return work


def test_diverging_values_are_stored_and_shown_as_unbounded(reference):
    ds = xr.open_dataset(reference / "results/datasets/dx/omega1.95.nc")
    np.testing.assert_allclose(ds.dx.values, np.arange(-10, -5) * 0.05)
    assert list(ds.status.values) == [int(d) for d in DIVERGING]
    stopped = ds.stopped_at_period.values
    assert np.isnan(stopped[~np.array(DIVERGING)]).all()
    assert (stopped[np.array(DIVERGING)] < CONFIG["settings"]["transient_periods"]).all()
    analysed = xr.open_dataset(reference / "results/analysed/dx/omega1.95.nc")
    labels = [str(v) for v in analysed.motion_label.values]
    assert [label == "unbounded" for label in labels] == DIVERGING, labels
    # the bifurcation figure marks them (a cross per unbounded value, gid "unbounded")
    assert (reference / "results/figures/fig20a.png").stat().st_size > 0
    assert 'id="unbounded"' in (reference / "results/figures/fig20a.svg").read_text()
    # Table 5 (built from study dx) has a range whose components are "unbounded"
    rows = (reference / "results/tables/table5.md").read_text().splitlines()
    last = [r for r in rows if r.startswith("| 1.95")][-1]
    assert "| unbounded |" in last and "unbounded x2" in last, rows
    # the other study is untouched
    kbn = xr.open_dataset(reference / "results/datasets/kbN/omega1.95.nc")
    assert (kbn.status.values == 0).all()


@pytest.fixture(scope="module")
def two_jobs(tmp_path_factory) -> Path:
    work = make_project(tmp_path_factory.mktemp("two_jobs"))
    run_snakemake(work, "-j2", "-q", "rules")
    return work


def test_two_jobs_give_the_same_data_as_one(reference, two_jobs):
    assert_same_data(two_jobs, reference)


def count(work: Path, pattern: str) -> int:
    return len(list((work / "results").glob(pattern)))


def run_until_killed(work: Path, condition, timeout: float = 300.0) -> float:
    """Start `snakemake -j2`, SIGKILL it and all its jobs once ``condition()`` holds.

    Returns the seconds it ran.  Fails if the run ends before the condition is met (then
    the kill would test nothing)."""
    start = time.monotonic()
    proc = subprocess.Popen(snakemake_command(work, "-j2", "-q", "rules"), cwd=work,
                            env=snakemake_env(work), stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL, start_new_session=True)
    try:
        while not condition():
            assert proc.poll() is None, "the run finished before the moment to kill it"
            assert time.monotonic() - start < timeout, "the moment to kill never came"
            time.sleep(0.02)
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)  # the session's leader: pgid == pid
        proc.wait()
    return time.monotonic() - start


def test_killed_three_times_then_resumed_gives_the_same_data(reference, tmp_path):
    work = make_project(tmp_path)
    moments = {
        "simulating": lambda: count(work, "sims/**/*.npz") >= 2,
        "gathering": lambda: count(work, "datasets/**/*.nc") >= 1,
        "figures": lambda: count(work, "figures/*.png") >= 2,
    }
    ran = {}
    for moment, condition in moments.items():
        if moment != "simulating":
            # the documented recovery (README): a crash leaves Snakemake's lock behind
            run_snakemake(work, "--unlock", "-q")
        ran[moment] = run_until_killed(work, condition)
        assert (work / ".snakemake" / "locks").is_dir()
        # no partial file under a final name: every NetCDF there is complete
        for name in netcdf_files(work):
            xr.open_dataset(work / "results" / name).close()
    run_snakemake(work, "--unlock", "-q")
    run_snakemake(work, "-j2", "-q", "rules")
    assert_same_data(work, reference)
    print(f"killed after {ran} seconds")


def test_a_partial_netcdf_never_sits_under_the_final_name(tmp_path):
    """Kill a writer in the middle of write_netcdf: the target does not exist (only the
    temporary file does); a truncated file at a dataset path is refused, naming the file."""
    from cvbvs.pipeline.dataset import DatasetFileError, open_dataset

    target = tmp_path / "omega1.95.nc"
    script = (
        "import numpy as np, xarray as xr, sys\n"
        "from cvbvs.pipeline.dataset import write_netcdf\n"
        "ds = xr.Dataset({'x': (('a', 'b'), np.random.default_rng(0).random((3000, 3000)))})\n"
        "ds['x'].encoding.update(zlib=True, complevel=9)\n"
        "write_netcdf(ds, sys.argv[1])\n"
    )
    env = {**os.environ, "PYTHONPATH": str(Path(__file__).resolve().parents[1])}
    proc = subprocess.Popen([os.sys.executable, "-c", script, str(target)], env=env)
    deadline = time.monotonic() + 120
    while not list(tmp_path.glob(".omega1.95.nc.*.tmp")):
        assert proc.poll() is None and time.monotonic() < deadline
        time.sleep(0.005)
    time.sleep(0.2)  # well inside the (compressed, ~70 MB) write
    proc.kill()
    proc.wait()
    assert not target.exists()
    # a truncated file at the final name (as a non-atomic writer would leave) is refused
    good = tmp_path / "good.nc"
    xr.Dataset({"x": ("a", np.arange(1000.0))}).to_netcdf(good)
    data = good.read_bytes()
    target.write_bytes(data[: len(data) // 2])
    with pytest.raises(DatasetFileError) as err:
        open_dataset(target)
    assert str(target) in str(err.value) and "snakemake -j2" in str(err.value)


def test_corrupt_per_value_files_are_named_with_the_command_that_regenerates_them(
        reference, two_jobs):
    work = two_jobs  # the last test to use it: it is left complete again
    sims = sorted((work / "results/sims/kbN/omega1.95").glob("*.npz"))
    truncated, garbage = sims[0], sims[2]
    truncated.write_bytes(truncated.read_bytes()[:500])
    garbage.write_bytes(b"not an npz file" * 10)
    proc = run_snakemake(work, "-j2", "--forcerun", "results/datasets/kbN/omega1.95.nc",
                         check=False)  # gather again
    assert proc.returncode != 0
    rel = [str(p.relative_to(work)) for p in (truncated, garbage)]
    dataset = "results/datasets/kbN/omega1.95.nc"
    command = f"rm -rf {rel[0]} {rel[1]} && snakemake -j2 --forcerun {dataset}"
    for text in (proc.stderr, (work / "logs/gather/kbN/omega1.95.log").read_text()):
        assert rel[0] in text and rel[1] in text, text
        assert "truncated or corrupt" in text and command in text, text
    # the printed command works (run in the project directory, through this interpreter)
    for path in rel:
        (work / path).unlink()
    run_snakemake(work, "-j2", "-q", "rules", "--forcerun", dataset)
    assert_same_data(work, reference)
    dry = run_snakemake(work, "-n")
    assert "Nothing to be done" in dry.stdout + dry.stderr
