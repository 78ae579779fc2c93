"""Where the time of a pipeline run goes (issue 12 part 5): the shares of the kernel, the
per-value jobs' start-up, Snakemake's main process, gathering and analysis, figures, claims
and the book -- and the disk each stage of the results tree takes.

    python benchmarks/where_time_goes.py                       # config/paper.yaml (make paper)
    python benchmarks/where_time_goes.py --configfile config/config.yaml   # the whole run

The project is copied to a temporary folder and run from clean at -j2 (the kernel compiled
first, untimed), with Snakemake's per-job lines on (``--quiet host``), so that its log has
the start and the end of every job (to the second: the rounding has no bias, and over
hundreds of jobs of a rule it averages out).  Job-seconds per rule are summed from those;
the kernel's seconds are the values' own ``kernel_seconds``; the per-value jobs' start-up is
their job-seconds less the kernel's; Snakemake's main process is its own CPU time
(``getrusage``: DAG, scheduling, bookkeeping).  Last line: ``RESULT wall_s=... kernel_s=...
startup_s=... main_cpu_s=... gather_analyse_s=... figures_s=... book_s=... disk_mb=...``.
"""

from __future__ import annotations

import argparse
import json
import re
import resource
import subprocess
import sys
import tempfile
import time
from contextlib import nullcontext
from datetime import datetime
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from pipeline import _snakemake_env, disk_mb, kernel_seconds, kernel_target  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
#: rule -> the row of the table it counts in
ROWS = {"simulate_value": "per-value jobs", "simulate_batch": "batch jobs",
        "map_cells": "map cells (batch jobs)", "gather_study": "gather and analyse",
        "analyse_study": "gather and analyse", "table": "tables", "regime_map": "maps",
        "figure": "figures", "regime_map_figure": "figures", "continuation_figure": "figures",
        "basin": "batch jobs", "basin_figure": "figures", "claims": "claims and parameters",
        "parameters": "claims and parameters", "paper_claims": "claims and parameters",
        "paper_parameters": "claims and parameters", "book": "book", "paper_book": "book"}
STAMP = re.compile(r"^\[(\w{3} \w{3} +\d+ \d\d:\d\d:\d\d \d{4})\]$")

# Snakemake in this process, so that its own CPU time is this process's (the jobs are its
# children); argv: the snakemake arguments.
RUNNER = """
import json, resource, runpy, sys, time
sys.argv = ["snakemake", *sys.argv[1:]]
start = time.perf_counter()
try:
    runpy.run_module("snakemake", run_name="__main__", alter_sys=True)
except SystemExit as end:
    code = end.code
self_, kids = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)
print("TIMES " + json.dumps({"wall": time.perf_counter() - start, "code": code,
      "main_cpu": self_.ru_utime + self_.ru_stime, "jobs_cpu": kids.ru_utime + kids.ru_stime}))
"""


def job_seconds(log: str) -> dict[str, float]:
    """Rule -> the sum of its jobs' durations, from a Snakemake log with per-job lines."""
    started, rule_of, total = {}, {}, {}
    stamp = rule = None
    for line in log.splitlines():
        line = line.strip()
        m = STAMP.match(line)
        if m:
            stamp = datetime.strptime(m.group(1), "%a %b %d %H:%M:%S %Y").timestamp()
            continue
        m = re.match(r"^(?:local)?rule (\w+):$", line)
        if m:
            rule = m.group(1)
            continue
        m = re.match(r"^jobid: (\d+)$", line)
        if m and rule is not None:
            started[m.group(1)], rule_of[m.group(1)] = stamp, rule
            rule = None
            continue
        m = re.match(r"^Finished jobid: (\d+)", line)
        if m and m.group(1) in started:
            name = rule_of[m.group(1)]
            total[name] = total.get(name, 0.0) + stamp - started[m.group(1)]
    return total


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--configfile", default="config/paper.yaml")
    ap.add_argument("--keep", metavar="DIR",
                    help="run in a new folder under DIR and keep it (else a temporary one)")
    args = ap.parse_args()
    keep = Path(tempfile.mkdtemp(dir=args.keep)) if args.keep else None
    with (nullcontext(str(keep)) if keep else tempfile.TemporaryDirectory()) as tmp:
        where = Path(tmp)
        for item in ("Snakefile", "workflow", "cvbvs", "profiles", "book", "config"):
            subprocess.run(["cp", "-r", str(ROOT / item), str(where / item)], check=True)
        subprocess.run(["find", str(where), "-name", "__pycache__", "-prune", "-exec", "rm",
                        "-rf", "{}", "+"], check=True)
        env = _snakemake_env(where)
        snake = [sys.executable, "-c", RUNNER, "--directory", str(where), "-j2",
                 "--configfile", args.configfile]
        subprocess.run(snake + [kernel_target(where)], cwd=where, env=env, check=True,
                       capture_output=True)
        proc = subprocess.run(snake + ["--quiet", "host"], cwd=where, env=env, text=True,
                              capture_output=True)
        times = json.loads(proc.stdout.split("TIMES ", 1)[1].splitlines()[0])
        if times["code"]:
            sys.exit(f"the run failed:\n{proc.stderr[-3000:]}")
        per_rule = job_seconds(proc.stderr)
        kernel, values = kernel_seconds(where / "results")
        disk = {p.name: disk_mb(p) for p in sorted((where / "results").iterdir()) if p.is_dir()}
        noop = time.perf_counter()
        subprocess.run([sys.executable, "-m", "snakemake", "--directory", str(where), "-j2",
                        "--configfile", args.configfile], cwd=where, env=env, check=True,
                       capture_output=True)
        noop = time.perf_counter() - noop
    rows: dict[str, float] = {}
    for rule, seconds in per_rule.items():
        rows[ROWS.get(rule, rule)] = rows.get(ROWS.get(rule, rule), 0.0) + seconds
    startup = rows.pop("per-value jobs", 0.0) - kernel
    table = {"kernel (per-value jobs)": kernel, "start-up of per-value jobs": startup, **rows}
    busy = sum(table.values())
    print(f"{args.configfile}: {values} values, wall {times['wall']:.1f} s at -j2; "
          f"{busy:.0f} job-seconds; Snakemake's main process {times['main_cpu']:.1f} s CPU; "
          f"no-op rerun {noop:.1f} s")
    print("| | job-seconds | share |\n|---|---|---|")
    for name, seconds in table.items():
        print(f"| {name} | {seconds:.1f} | {seconds / busy:.0%} |")
    print(f"| Snakemake's main process (CPU) | {times['main_cpu']:.1f} | "
          f"({times['main_cpu'] / busy:.0%} of the job-seconds) |")
    print("disk per stage: " + ", ".join(f"{k} {v:.1f} MB" for k, v in disk.items()))
    print(f"RESULT wall_s={times['wall']:.1f} kernel_s={kernel:.1f} startup_s={startup:.1f} "
          f"main_cpu_s={times['main_cpu']:.1f} "
          f"gather_analyse_s={rows.get('gather and analyse', 0.0):.1f} "
          f"figures_s={rows.get('figures', 0.0):.1f} book_s={rows.get('book', 0.0):.1f} "
          f"noop_s={noop:.1f} disk_mb={sum(disk.values()) - disk.get('kernels', 0.0):.1f}")


if __name__ == "__main__":
    main()
