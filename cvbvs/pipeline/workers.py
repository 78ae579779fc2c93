"""Warm worker processes for the workflow's many short jobs (commands and scripts).

A per-value job run as a process of its own spends ~0.85 s starting Python and importing
numpy and the package, against ~0.01-0.06 s simulating (measured on the 2-core reference
machine, ``python -X importtime -m cvbvs point --job ...``); a figure pays ~1.5 s for
matplotlib and xarray.  With the paper's 1 601 values and 50 figures that start-up was most
of ``make paper``.

Here a rule's ``run:`` block (executed in a thread of Snakemake's main process: the profile
sets ``force-use-threads``) hands its command line to a pool of worker processes that import
the package once.  Snakemake still sees one job per value, with its own log, priority, cache
check and rerun; only the process that runs the command is reused.  A task runs exactly the
command line the job would run in a shell (``python -m <module> <argv>``), so the two paths
give the same files; ``tests/test_workers.py`` compares them.

Isolation between tasks: each task gets its own environment variables, warning filters and
matplotlib settings (restored afterwards), its own log for stdout and stderr, and closes its
figures.  A task that raises writes its traceback to the log and fails the job; a worker
that dies (a segfault, the OOM killer) fails its job and the pool is rebuilt for the next.
"""

from __future__ import annotations

import atexit
import contextlib
import importlib
import multiprocessing
import os
import sys
import threading
import traceback
from concurrent.futures import ProcessPoolExecutor
from concurrent.futures.process import BrokenProcessPool
from typing import Mapping, Sequence

#: Thread counts of the linear-algebra libraries in a worker: one, as Snakemake sets them
#: for a one-thread shell job (its ``threads`` default).
SINGLE_THREADED = {name: "1" for name in (
    "OMP_NUM_THREADS", "GOTO_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS",
    "VECLIB_MAXIMUM_THREADS", "NUMEXPR_NUM_THREADS")}
#: Tasks before a worker is replaced by a fresh one (bounds what a long run could leak;
#: a replacement costs one start-up, ~1 s, per this many jobs).
TASKS_PER_WORKER = 500

_pool: ProcessPoolExecutor | None = None
_pool_size = 0
_lock = threading.Lock()


class TaskFailed(RuntimeError):
    """A job's command or script ended with a non-zero status, or its worker died (its log
    says why)."""


def _initialise() -> None:
    import matplotlib

    matplotlib.use("Agg")  # before any pyplot import, as `python -m cvbvs.plots` does


@contextlib.contextmanager
def _isolated(env: Mapping[str, str]):
    """Run one task with ``env`` set and the process-wide state it may change restored."""
    import warnings

    import matplotlib

    saved = {key: os.environ.get(key) for key in env}
    os.environ.update(env)
    try:
        with warnings.catch_warnings(), matplotlib.rc_context():
            yield
    finally:
        import matplotlib.pyplot as plt

        plt.close("all")
        for key, value in saved.items():
            if value is None:
                os.environ.pop(key, None)
            else:
                os.environ[key] = value


def _exit_status(stop: SystemExit) -> int:
    """The status a process ends with on ``stop`` (a message is printed, and means 1)."""
    if stop.code is None or isinstance(stop.code, int):
        return stop.code or 0
    print(stop.code, file=sys.stderr)
    return 1


def run_command(module: str, argv: Sequence[str], log: str | None = None,
                env: Mapping[str, str] | None = None) -> int:
    """``python -m module *argv`` in this process, stdout and stderr to ``log`` (rewritten,
    as a shell redirection does); the exit status."""
    stream = open(log, "w") if log else open(os.devnull, "w")
    with stream, contextlib.redirect_stdout(stream), contextlib.redirect_stderr(stream):
        try:
            with _isolated(env or {}):
                status = importlib.import_module(module).main(list(argv))
        except SystemExit as stop:  # argparse, or a command's own sys.exit
            status = _exit_status(stop)
        except BaseException:  # the job fails; its log keeps the traceback
            traceback.print_exc()
            status = 1
        sys.stdout.flush()
    return int(status or 0)


def _get_pool(processes: int) -> ProcessPoolExecutor:
    global _pool, _pool_size
    with _lock:
        if _pool is None or _pool_size != processes:
            if _pool is not None:
                _pool.shutdown(wait=False, cancel_futures=True)
            # A spawned worker imports numpy before any task runs (while unpickling Snakemake's
            # main module), so the thread counts go in the environment it inherits; this
            # process's own libraries are loaded already, and Snakemake sets them per job.
            os.environ.update(SINGLE_THREADED)
            # spawn, not fork: the main process runs threads, and a forked lock may be held
            _pool = ProcessPoolExecutor(max_workers=processes, initializer=_initialise,
                                        mp_context=multiprocessing.get_context("spawn"),
                                        max_tasks_per_child=TASKS_PER_WORKER)
            _pool_size = processes
        return _pool


def _discard_pool(pool: ProcessPoolExecutor) -> None:
    global _pool
    with _lock:
        if _pool is pool:
            _pool = None
    pool.shutdown(wait=False, cancel_futures=True)


@atexit.register
def _shutdown() -> None:
    if _pool is not None:
        _pool.shutdown(wait=True, cancel_futures=True)


def run_script(path: str, snakemake) -> int:
    """A workflow script (a rule's ``script:``) run here with ``snakemake``, the object
    Snakemake would inject (its ``input``, ``output``, ``params``, ``log``, ``wildcards``);
    the exit status.  The script writes its own log (cvbvs.pipeline.output.script_log); a
    traceback goes to stderr, as from the script's own process."""
    import runpy

    try:
        with _isolated({}):
            runpy.run_path(path, init_globals={"snakemake": snakemake}, run_name="__main__")
    except SystemExit as stop:
        return _exit_status(stop)
    except BaseException:
        traceback.print_exc()
        return 1
    return 0


def _script_main(argv: Sequence[str]) -> int:
    """``python -m cvbvs.pipeline.workers SCRIPT PICKLE``: :func:`run_script` in a process of
    its own (``workers: process``), the object read from a pickle file."""
    import pickle

    with open(argv[1], "rb") as stream:
        return run_script(argv[0], pickle.load(stream))


def run_process(module: str, argv: Sequence[str], log: str | None = None,
                env: Mapping[str, str] | None = None) -> int:
    """``python -m module *argv`` as a process of its own (what a shell rule runs), stdout
    and stderr to ``log`` (without one: this process's); the exit status."""
    import subprocess

    with open(log, "w") if log else contextlib.nullcontext() as stream:
        return subprocess.run([sys.executable, "-m", module, *argv], stdout=stream,
                              stderr=subprocess.STDOUT if log else None,
                              env={**os.environ, **SINGLE_THREADED, **(env or {})}).returncode


def _in_worker(processes: int, what: str, log: str | None, task, *args) -> int:
    pool = _get_pool(processes)
    try:
        return pool.submit(task, *args).result()
    except BrokenProcessPool:
        _discard_pool(pool)
        raise TaskFailed(f"{what}: its worker process died "
                         f"(see {log or 'the output above'})") from None


def _check(status: int, what: str, log: str | None) -> None:
    if status:
        raise TaskFailed(f"{what} exited with status {status}" + (f"; see {log}" if log else ""))


def run(module: str, argv: Sequence[str], log: str | None = None,
        env: Mapping[str, str] | None = None, processes: int = 0,
        own_process: bool = False) -> None:
    """Run ``python -m module *argv`` for a job: in a warm worker when ``processes`` > 0
    (the pool's size: the workflow's cores), in a process of its own with ``own_process``,
    else in this process; raises :class:`TaskFailed` on a non-zero exit status."""
    what = f"python -m {module}"
    if own_process:
        status = run_process(module, argv, log, env)
    elif processes <= 0:
        status = run_command(module, argv, log, env)
    else:
        status = _in_worker(processes, what, log, run_command, module, list(argv), log,
                            dict(env or {}))
    _check(status, what, log)


def run_workflow_script(path: str, snakemake, log: str | None = None, processes: int = 0,
                        own_process: bool = False) -> None:
    """Run a rule's script with ``snakemake`` (see :func:`run_script`) where :func:`run`
    would run a command."""
    what = f"the script {os.path.basename(path)}"
    if own_process:  # the script writes its own log; its traceback goes to stderr
        import pickle
        import tempfile

        with tempfile.NamedTemporaryFile(suffix=".pickle") as stream:
            pickle.dump(snakemake, stream)
            stream.flush()
            status = run_process(__name__, [path, stream.name])
    elif processes <= 0:
        status = run_script(path, snakemake)
    else:
        status = _in_worker(processes, what, log, run_script, path, snakemake)
    _check(status, what, log)


if __name__ == "__main__":
    sys.exit(_script_main(sys.argv[1:]))
