"""How close the whole default config is to what its design allows: two lower bounds, measured
on this machine in one run, beside the project's own times.

    python benchmarks/floors.py --project DIR [--cores 2] [--repeats 3]

``DIR`` is a project copy in which the whole default config has run to the end (e.g. the
``full/`` kept by ``benchmarks/pipeline.py --paper --full --workdir W``).

**The no-op floor.**  A no-op rerun of the whole config costs Snakemake's start-up plus its
per-job work on the DAG (finding each input's producer, checking every output's time and
metadata).  The floor is a workflow with the same number of jobs and nothing else: one rule,
one input per job, no parameters or input functions, run as a no-op in a scratch directory.
Timed beside it: ``snakemake --version`` (Snakemake's own imports, plugins included) and the
project's own no-op (``snakemake -j<cores>`` in ``DIR``).  Every time is the minimum of
``--repeats`` runs.

**The kernel floor of the whole run.**  Motion that is chaotic, quasi-periodic or undecided
keeps its full budget by design (issue 12: a value stops early only on an attracting cycle),
so the kernel time of the values that stopped by ``budget`` cannot be cut without changing
results; on ``--cores`` cores the whole run takes at least that time divided by the cores.
Read from ``DIR``'s results: the ``kernel_seconds`` and ``stop_reason`` of every per-value
file (``results/sims``, ``results/batches``) and of every map cell (``results/map-cells``);
a value's several starts (``meta["starts"]``: their seconds, periods per start) count as
budget time when every start ran its whole budget (none met a known attractor earlier).
Basin slices and periodic-orbit continuations are left out, so the floor is low.

Last line: ``RESULT noop_s=<project no-op> noop_floor_s=<same job count, trivial rules>
snakemake_import_s=<snakemake --version> jobs=<n> budget_kernel_s=<kernel s of full-budget
values> kernel_s=<kernel s of all values> budget_floor_s=<budget_kernel_s / cores>
records=<values, cells and several-start runs> budget_records=<n>``.
"""

from __future__ import annotations

import argparse
import glob
import json
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import xarray as xr

SNAKEMAKE = [sys.executable, "-m", "snakemake"]

FLOOR_SNAKEFILE = """\
N = int(config["jobs"])
rule all:
    input: expand("out/{i}.txt", i=range(N))
rule one:
    input: "source.txt"
    output: "out/{i}.txt"
    shell: "touch {output}"
"""


def timed(command: list[str], where: Path, repeats: int) -> float:
    """The minimum wall time of ``repeats`` runs of ``command`` in ``where`` (each must
    succeed)."""
    best = float("inf")
    for _ in range(repeats):
        start = time.perf_counter()
        subprocess.run(command, cwd=where, check=True, capture_output=True)
        best = min(best, time.perf_counter() - start)
    return best


def job_count(project: Path) -> int:
    """The jobs of the whole config (a forced dry run's job stats)."""
    done = subprocess.run(SNAKEMAKE + ["-n", "--forceall", "-j2"], cwd=project, check=True,
                          capture_output=True, text=True)
    found = re.search(r"^total\s+(\d+)$", done.stdout + done.stderr, re.M)
    if not found:
        raise SystemExit(f"{project}: no job stats in the dry run's output")
    return int(found.group(1))


def noop_floor(jobs: int, cores: int, repeats: int) -> tuple[float, float]:
    """(the no-op of a trivial workflow with ``jobs`` jobs, all outputs present; ``snakemake
    --version`` in the same scratch directory, where no workflow profile applies)."""
    with tempfile.TemporaryDirectory() as tmp:
        where = Path(tmp)
        (where / "Snakefile").write_text(FLOOR_SNAKEFILE)
        (where / "source.txt").write_text("")
        (where / "out").mkdir()
        for i in range(jobs - 1):  # the jobs but `all`
            (where / "out" / f"{i}.txt").write_text("")
        command = SNAKEMAKE + [f"-j{cores}", "--scheduler", "greedy", "--config",
                               f"jobs={jobs - 1}"]
        subprocess.run(command, cwd=where, check=True, capture_output=True)  # the .snakemake
        return (timed(command, where, repeats),
                timed(SNAKEMAKE + ["--version"], where, repeats))


def value_kernels(results: Path):
    """(kernel seconds, stopped by its budget) of every value and map cell of a run."""
    for file in sorted(glob.glob(str(results / "sims" / "**" / "*.npz"), recursive=True)
                       + glob.glob(str(results / "batches" / "**" / "*.npz"), recursive=True)):
        with np.load(file, allow_pickle=False) as data:
            meta = json.loads(str(data["meta"]))
        yield float(np.sum(meta.get("kernel_seconds") or 0.0)), meta.get("stop_reason") == "budget"
        starts = meta.get("starts")
        if starts:  # several starts: each runs until it meets a known attractor, or its budget
            settings = meta["settings"]
            budget = settings["transient_periods"] + settings["sampled_periods"]
            yield float(starts["kernel_seconds"]), all(p >= budget for p in starts["periods"])
    for file in sorted(glob.glob(str(results / "map-cells" / "*" / "*" / "*.nc"))):
        with xr.open_dataset(file) as cells:
            reasons = cells["stop_reason"]
            meanings = reasons.attrs["flag_meanings"].split()
            budget = reasons.attrs["flag_values"][meanings.index("budget")]
            for seconds, reason in zip(np.atleast_1d(cells.attrs["kernel_seconds"]),
                                       reasons.values):
                yield float(seconds), bool(reason == budget)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--project", required=True, type=Path)
    parser.add_argument("--cores", type=int, default=2)
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()
    if args.cores < 1 or args.repeats < 1:
        parser.error("--cores and --repeats must be >= 1")
    project = args.project.resolve()
    if not (project / "results" / "book").is_dir():
        raise SystemExit(f"{project}: no finished run of the whole config (results/book)")

    kernels = list(value_kernels(project / "results"))
    kernel_s = sum(s for s, _ in kernels)
    budget_s = sum(s for s, budget in kernels if budget)
    budget_n = sum(b for _, b in kernels)
    print(f"values, map cells and several-start runs: {len(kernels)}, kernel {kernel_s:.1f} "
          f"s; of them {budget_n} ran their budget: {budget_s:.1f} s, so at least "
          f"{budget_s / args.cores:.1f} s of wall time on {args.cores} cores", flush=True)

    jobs = job_count(project)
    floor_s, import_s = noop_floor(jobs, args.cores, args.repeats)
    noop_s = timed(SNAKEMAKE + [f"-j{args.cores}"], project, args.repeats)
    print(f"no-op: the project {noop_s:.2f} s; {jobs} trivial jobs {floor_s:.2f} s; "
          f"snakemake --version {import_s:.2f} s", flush=True)
    print(f"RESULT noop_s={noop_s:.2f} noop_floor_s={floor_s:.2f} "
          f"snakemake_import_s={import_s:.2f} jobs={jobs} budget_kernel_s={budget_s:.1f} "
          f"kernel_s={kernel_s:.1f} budget_floor_s={budget_s / args.cores:.1f} "
          f"records={len(kernels)} budget_records={budget_n}")


if __name__ == "__main__":
    main()
