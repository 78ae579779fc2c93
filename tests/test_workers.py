"""Warm workers (cvbvs/pipeline/workers.py) run a job's command line exactly as its own
process would: the same files, a failure that fails the job with its log kept, and no state
carried from one task to the next."""

import json
import subprocess
import sys

import numpy as np
import pytest

from cvbvs.pipeline import workers

JOB = json.dumps({"profile": "literal", "overrides": {"omega": 1.95, "kbN": 5.5955e11},
                  "settings": {"transient_periods": 20, "sampled_periods": 30}})


def _load(path):
    data = np.load(path)
    meta = json.loads(str(data["meta"]))
    for key in ("kernel_seconds",):  # wall-clock times, the only thing allowed to differ
        meta.pop(key)
    return {k: data[k] for k in data.files if k != "meta"}, meta


@pytest.fixture(scope="module")
def pool():
    yield 2
    workers._shutdown()
    workers._pool = None


def test_a_value_in_a_worker_equals_its_own_process(tmp_path, pool):
    own, warm = tmp_path / "own.npz", tmp_path / "warm.npz"
    subprocess.run([sys.executable, "-m", "cvbvs", "point", "--job", JOB, "-q", "-o", str(own)],
                   check=True)
    runs = [dict(processes=pool)] * 2 + [dict(own_process=True)]  # twice in the same worker:
    for how in runs:                                              # no state carried over
        workers.run("cvbvs.cli", ["point", "--job", JOB, "-q", "-o", str(warm)],
                    log=str(tmp_path / "log"), **how)
        arrays, meta = _load(warm)
        ref_arrays, ref_meta = _load(own)
        assert meta == ref_meta
        assert arrays.keys() == ref_arrays.keys()
        for key in arrays:
            assert np.array_equal(arrays[key], ref_arrays[key], equal_nan=True), key


def test_a_failing_command_fails_the_job_and_keeps_its_message(tmp_path, pool):
    log = tmp_path / "log"
    with pytest.raises(workers.TaskFailed, match="status 2"):
        workers.run("cvbvs.cli", ["point", "--job", "{not json", "-o", str(tmp_path / "x.npz")],
                    log=str(log), processes=pool)
    assert "--job: not valid JSON" in log.read_text()
    assert not (tmp_path / "x.npz").exists()


def test_an_exception_is_logged_with_its_traceback(tmp_path, pool):
    log = tmp_path / "log"
    with pytest.raises(workers.TaskFailed, match="status 1"):
        workers.run("cvbvs.plots.__main__", ["figure", "four_panel", str(tmp_path / "f"),
                                             str(tmp_path / "missing.nc")],
                    log=str(log), processes=pool)
    assert "Traceback" in log.read_text()


def test_a_dead_worker_fails_its_job_and_the_next_job_runs(tmp_path, pool):
    with pytest.raises(workers.TaskFailed, match="died"):
        workers.run("crash_task", [], log=str(tmp_path / "log"), processes=pool)
    workers.run("cvbvs.cli", ["point", "--job", JOB, "-q", "-o", str(tmp_path / "after.npz")],
                log=str(tmp_path / "log2"), processes=pool)
    assert (tmp_path / "after.npz").is_file()


def test_environment_is_the_tasks_own_and_restored(tmp_path):
    # in this process (processes=0), so that the environment can be read back here
    log = tmp_path / "log"
    workers.run("crash_task", ["--print-env", "CVBVS_WORKER_PROBE"], log=str(log),
                env={"CVBVS_WORKER_PROBE": "set"})
    assert log.read_text().strip() == "set"
    import os

    assert "CVBVS_WORKER_PROBE" not in os.environ


SCRIPT = '''
from pathlib import Path
if snakemake.params.fail:  # noqa: F821 (injected, as by Snakemake's script:)
    raise SystemExit(3)
Path(snakemake.output[0]).write_text(  # noqa: F821
    Path(snakemake.input.data).read_text() + snakemake.params.suffix)  # noqa: F821
'''


@pytest.mark.parametrize("how", ["pool", "own_process", "here"])
def test_a_workflow_script_gets_its_injected_object_wherever_it_runs(tmp_path, pool, how):
    from types import SimpleNamespace

    script = tmp_path / "script.py"
    script.write_text(SCRIPT)
    (tmp_path / "in.txt").write_text("data")
    where = {"pool": dict(processes=pool), "own_process": dict(own_process=True),
             "here": {}}[how]
    for fail in (False, True):
        injected = SimpleNamespace(input=SimpleNamespace(data=str(tmp_path / "in.txt")),
                                   output=[str(tmp_path / f"out-{fail}.txt")],
                                   params=SimpleNamespace(suffix="+", fail=fail), log=[],
                                   wildcards=SimpleNamespace())
        if fail:
            with pytest.raises(workers.TaskFailed, match="status 3"):
                workers.run_workflow_script(str(script), injected, **where)
        else:
            workers.run_workflow_script(str(script), injected, **where)
    assert (tmp_path / "out-False.txt").read_text() == "data+"
    assert not (tmp_path / "out-True.txt").exists()
