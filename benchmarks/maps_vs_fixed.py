"""Regime maps: do the labels of runs that stop once settled equal those of fixed-length runs?

    python benchmarks/maps_vs_fixed.py [--results DIR] [--every K] [--maps NAME ...]
                                       [--fixed-dir DIR] [--jobs N] [--report FILE]

The settled cells are a finished run's ``<results>/map-cells/<study>/omega<w>/<batch>.nc``
(``config/config.yaml``'s settings: ``stop: settled``).  For each batch of every K-th omega
row of the selected maps (the first row always), the same batch job is run with the
settings' ``stop`` set to ``"fixed"`` (the reference: the whole transient + sampled budget),
through the same command as the workflow's ``map_cells`` rule and with the results tree's
compiled kernel.  Those fixed cells go to ``--fixed-dir`` with a JSON beside each (its job,
study record and CPU seconds) and are reused while that job is unchanged, so comparing them
with another settled tree costs nothing.

A cell is compared by its ``motion`` and ``motion_period``.  A fixed cell is *resolved* when
it is not transient or undecided and its row is resolved in the book's sense
(:mod:`cvbvs.report.dynamics`): at most :data:`~cvbvs.report.dynamics.UNRESOLVED_ROW` of the
row's fixed cells are transient or undecided, and the slowest mode of the linearised system
decays by at least :data:`~cvbvs.report.dynamics.SETTLED_EFOLDS` e-folds over the transient
periods at its omega (:func:`~cvbvs.report.dynamics.unresolved_rows`; from the results
tree's book ``parameters.json``, ``--parameters``; without that file only the first test is
applied, and a warning says so).  Printed: a line per map; written: every differing cell as
a markdown table (``--report``).  Last line: ``RESULT cells=<n> rows=<n> label_agreement=<equal/all>
resolved_agreement=<equal/resolved> differ_resolved=<n> differ_unresolved=<n>
fixed_cpu_s=<CPU seconds of the fixed runs, recorded when they ran>``.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from cvbvs.analysis.regime_map import map_rows  # noqa: E402
from cvbvs.pipeline import paths  # noqa: E402
from cvbvs.report.dynamics import (SETTLED_EFOLDS, UNRESOLVED_CODES, UNRESOLVED_ROW,  # noqa: E402
                                   label_of, settling_efolds, unresolved_rows)

PERIODIC_MAX = 100  #: motion codes 1..99 are period-k (label_of)


@dataclass(frozen=True)
class Batch:
    study: str
    omega: float
    key: str
    job: str  #: the fixed-length job's JSON
    cells: str  #: the fixed-length study's record of its omega (``--cells``)
    settled_cells: str  #: the config's study record of its omega (the settled run's)

    @property
    def relative(self) -> Path:
        """Its cells file below a results folder (``map-cells/<study>/omega<w>/<key>.nc``)."""
        return Path(paths.map_cells_file(self.study, paths.format_number(self.omega),
                                         self.key)).relative_to(paths.RESULTS)


def map_studies(config_files=("config/config.yaml",)) -> dict:
    """The config's studies with ``map: true``, loaded and checked as the workflow does."""
    from cvbvs.pipeline.config import check_config, load_config

    studies = check_config(load_config([str(ROOT / f) for f in config_files]))
    return {name: s for name, s in studies.items() if s.map}


def fixed_batches(study, every: int) -> list[Batch]:
    """The batches of every ``every``-th omega row of ``study`` (the first included): the
    workflow's jobs of the same study with ``stop: fixed``."""
    from cvbvs.pipeline.studies import batch_job

    fixed = replace(study, settings={**study.settings, "stop": "fixed"})
    return [Batch(study.name, omega, key, batch_job(points).to_json(),
                  fixed.omega_record(omega), study.omega_record(omega))
            for omega in study.omegas[::every] for key, points in fixed.batches(omega).items()]


def _sidecar(path: Path) -> Path:
    return path.with_suffix(".json")


def _recorded(batch: Batch, out: Path) -> dict | None:
    """The record of a fixed run of exactly this job already in ``out``, or None."""
    try:
        rec = json.loads(_sidecar(out).read_text())
    except (OSError, ValueError):
        return None
    if out.is_file() and rec.get("job") == batch.job and rec.get("cells") == batch.cells:
        return rec
    return None


def run_fixed(batch: Batch, out: Path, kernels: Path) -> dict:
    """Run the fixed-length batch as the workflow's map_cells rule does, unless a run of the
    same job is in ``out`` already; returns its record (with ``cpu_s`` and ``reused``)."""
    rec = _recorded(batch, out)
    if rec is not None:
        return {**rec, "reused": True}
    out.parent.mkdir(parents=True, exist_ok=True)
    env = {**os.environ, "PYTHONPATH": os.pathsep.join(
        [str(ROOT)] + [p for p in [os.environ.get("PYTHONPATH")] if p]),
        "CVBVS_AOT_DIR": str(kernels)}
    cmd = [sys.executable, "-m", "cvbvs.cli", "batch", "--job", batch.job, "--cells",
           batch.cells, "-o", str(out)]
    start = time.perf_counter()
    with open(out.with_suffix(".log"), "w") as log:
        proc = subprocess.Popen(cmd, env=env, stdout=log, stderr=subprocess.STDOUT)
        # wait4: this child's own CPU time (threads of --jobs run several children at once)
        _, status, usage = os.wait4(proc.pid, 0)
        proc.returncode = os.waitstatus_to_exitcode(status)
    if proc.returncode:
        raise RuntimeError(f"{batch.study} omega {batch.omega} {batch.key}: the fixed run "
                           f"failed ({proc.returncode}); see {out.with_suffix('.log')}")
    rec = {"job": batch.job, "cells": batch.cells, "cpu_s": usage.ru_utime + usage.ru_stime,
           "wall_s": time.perf_counter() - start}
    _sidecar(out).write_text(json.dumps(rec))
    return {**rec, "reused": False}


def _label(motion: int, period: int) -> str:
    """The label, with the period a non-periodic cell carries (a transient's candidate k)."""
    name = label_of(int(motion))
    return name if 0 < motion < PERIODIC_MAX or not period else f"{name} (k={int(period)})"


def compare_row(study: str, fixed, settled, efolds: float = np.inf) -> dict:
    """One row (omega) of a map: the fixed and the settled cells (datasets over the study's
    parameter with ``motion``, ``motion_period``, ``lyapunov_per_period``); ``efolds``: the
    slowest linear mode's decay over the row's transient (below SETTLED_EFOLDS the row is
    unresolved).  Returns the counts and the differing cells."""
    parameter = fixed.attrs["parameter"]
    values = np.asarray(fixed[parameter].values)
    if not np.array_equal(values, np.asarray(settled[parameter].values)):
        raise ValueError(f"{study} omega {fixed.attrs['omega']}: the fixed and settled cells "
                         f"are not at the same {parameter} values")
    fm, fk = (np.asarray(fixed[v].values).astype(int) for v in ("motion", "motion_period"))
    sm, sk = (np.asarray(settled[v].values).astype(int) for v in ("motion", "motion_period"))
    unresolved = np.isin(fm, list(UNRESOLVED_CODES))
    row_resolved = not unresolved_rows(fm, [efolds])[0]
    resolved = ~unresolved & row_resolved
    equal = (fm == sm) & (fk == sk)
    fl, sl = (np.asarray(d["lyapunov_per_period"].values, dtype=float)
              for d in (fixed, settled))
    differing = [{"map": study, "omega": float(fixed.attrs["omega"]),
                  "parameter": parameter, "value": float(values[i]),
                  "fixed": _label(fm[i], fk[i]), "settled": _label(sm[i], sk[i]),
                  "resolved": bool(resolved[i]), "fixed_lambda": float(fl[i]),
                  "settled_lambda": float(sl[i])} for i in np.flatnonzero(~equal)]
    return {"cells": int(values.size), "equal": int(equal.sum()),
            "resolved": int(resolved.sum()), "equal_resolved": int((equal & resolved).sum()),
            "row_resolved": row_resolved, "row_settles": bool(efolds >= SETTLED_EFOLDS),
            "differing": differing}


def total(rows: list[dict]) -> dict:
    """The counts of several compared rows added up."""
    diff = [c for r in rows for c in r["differing"]]
    out = {k: sum(r[k] for r in rows) for k in ("cells", "equal", "resolved",
                                                  "equal_resolved")}
    return {**out, "rows": len(rows), "differing": diff,
            "rows_unresolved": sum(not r["row_resolved"] for r in rows),
            "rows_unsettled": sum(not r["row_settles"] for r in rows),
            "differ_resolved": sum(c["resolved"] for c in diff),
            "differ_unresolved": sum(not c["resolved"] for c in diff)}


def _fraction(n: int, of: int) -> str:
    return f"{n / of:.6f}" if of else "nan"


def report_markdown(per_map: dict[str, dict], header: str) -> str:
    lines = ["# Regime maps: settled against fixed-length labels", "", header, "",
             "| map | rows | unresolved rows (by linear decay) | cells | equal | "
             "resolved cells | differing, resolved | differing, unresolved |",
             "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"]
    for name, t in per_map.items():
        lines.append(f"| {name} | {t['rows']} | {t['rows_unresolved']} "
                     f"({t['rows_unsettled']}) | {t['cells']} | "
                     f"{t['equal']} | {t['resolved']} | {t['differ_resolved']} | "
                     f"{t['differ_unresolved']} |")
    diff = [c for t in per_map.values() for c in t["differing"]]
    lines += ["", f"## The {len(diff)} differing cells", ""]
    if diff:
        lines += ["| map | ω | value | fixed | settled | resolved (fixed) | λ fixed | "
                  "λ settled |", "| --- | ---: | ---: | --- | --- | --- | ---: | ---: |"]
        lines += [f"| {c['map']} | {c['omega']:.7g} | {c['parameter']} = {c['value']:.7g} | "
                  f"{c['fixed']} | {c['settled']} | {'yes' if c['resolved'] else 'no'} | "
                  f"{c['fixed_lambda']:.4g} | {c['settled_lambda']:.4g} |" for c in diff]
    return "\n".join(lines) + "\n"


def check_settled(results: Path, batches: list[Batch], warn_missing: bool = False) -> None:
    """Stop unless the settled cells are there and made by this config's jobs; with
    ``warn_missing``, missing files only warn (the fixed runs need not wait for a settled
    run to finish)."""
    missing = [results / b.relative for b in batches if not (results / b.relative).is_file()]
    if missing:
        msg = (f"{len(missing)} settled cells files missing, e.g. {missing[0]}: is the run at "
               f"{results} finished?")
        if not warn_missing:
            sys.exit(msg)
        print(f"warning: {msg} (the fixed runs go on; the comparison needs them)",
              file=sys.stderr)
    for b in batches:
        if (results / b.relative).is_file():
            with open_cells(results / b.relative) as ds:
                if json.loads(ds.attrs["study"]) != json.loads(b.settled_cells):
                    sys.exit(f"{results / b.relative}: made for another study record than "
                             f"config/config.yaml's {b.study}")


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--results", type=Path, default=ROOT / paths.RESULTS,
                        help="results folder of a finished settled run (default ROOT/results)")
    parser.add_argument("--every", type=int, default=1,
                        help="every K-th omega row of each map, the first included (default 1)")
    parser.add_argument("--maps", nargs="+", help="map studies (default: all)")
    parser.add_argument("--fixed-dir", type=Path,
                        help="where fixed cells are written and reused (default "
                             "<results>/benchmarks/maps-fixed)")
    parser.add_argument("--jobs", type=int, default=1, help="processes (default 1)")
    parser.add_argument("--parameters", type=Path,
                        help="the book's parameters.json, for the rows' linear decay (default "
                             "<results>/book/parameters.json)")
    parser.add_argument("--report", type=Path,
                        help="markdown file (default <results>/benchmarks/maps-vs-fixed.md)")
    args = parser.parse_args(argv)
    if args.every < 1 or args.jobs < 1:
        parser.error("--every and --jobs must be >= 1")
    results = args.results.resolve()
    fixed_dir = (args.fixed_dir or results / "benchmarks" / "maps-fixed").resolve()
    report = args.report or results / "benchmarks" / "maps-vs-fixed.md"
    kernels = results / Path(paths.KERNEL_DIR).relative_to(paths.RESULTS)
    records = study_records(args.parameters
                            or results / Path(paths.BOOK_PARAMETERS).relative_to(paths.RESULTS))

    from cvbvs.solve import aot

    if not any(kernels.glob(f"{aot.module_name()}.*")):
        print(f"warning: no compiled kernel {aot.module_name()} in {kernels}: the fixed runs "
              f"compile with numba", file=sys.stderr)
    studies = map_studies()
    names = args.maps or sorted(studies)
    unknown = [n for n in names if n not in studies]
    if unknown:
        parser.error(f"not map studies of the config: {unknown} (maps: {sorted(studies)})")
    batches = [b for n in names for b in fixed_batches(studies[n], args.every)]
    check_settled(results, batches, warn_missing=True)
    print(f"{len(batches)} batches of {len(names)} maps (every {args.every}. row), "
          f"fixed cells in {fixed_dir}", flush=True)

    start, done = time.perf_counter(), [0]

    def one(b: Batch) -> dict:
        rec = run_fixed(b, fixed_dir / b.relative, kernels)
        done[0] += 1
        if not rec["reused"]:
            print(f"[{done[0]}/{len(batches)}] {b.study} omega {b.omega:.7g} {b.key}: "
                  f"{rec['cpu_s']:.1f} CPU s", flush=True)
        return rec

    with ThreadPoolExecutor(args.jobs) as pool:
        runs = list(pool.map(one, batches))
    wall = time.perf_counter() - start

    check_settled(results, batches)
    per_map, all_rows = {}, []
    for name in names:
        mine = [b for b in batches if b.study == name]
        fixed = map_rows([load_cells(fixed_dir / b.relative) for b in mine])
        settled = {float(r.attrs["omega"]): r
                   for r in map_rows([load_cells(results / b.relative) for b in mine])}
        rows = [compare_row(name, f, settled[float(f.attrs["omega"])],
                            row_efolds(records.get(name), f)) for f in fixed]
        all_rows += rows
        t = per_map[name] = total(rows)
        print(f"{name}: rows={t['rows']} (unresolved in the fixed run: {t['rows_unresolved']}, "
              f"{t['rows_unsettled']} of them by their linear decay) "
              f"cells={t['cells']} equal={t['equal']} differ_resolved={t['differ_resolved']} "
              f"differ_unresolved={t['differ_unresolved']}", flush=True)
    t = total(all_rows)
    cpu = sum(r["cpu_s"] for r in runs)
    ran = sum(not r["reused"] for r in runs)
    header = (f"Settled cells: `{results}`; fixed cells: `{fixed_dir}` ({ran} of "
              f"{len(runs)} batches run now, {wall:.0f} s wall; the fixed runs' CPU "
              f"{cpu:.0f} s).  Every {args.every}. omega row of {', '.join(names)}.  Resolved: "
              f"the fixed cell is not transient or undecided, at most {UNRESOLVED_ROW:.0%} "
              f"of its row is, and the row's slowest linear mode decays by at least "
              f"{SETTLED_EFOLDS:g} e-folds over its transient"
              + ("" if records else " (not applied: no parameters.json)") + ".")
    report.parent.mkdir(parents=True, exist_ok=True)
    report.write_text(report_markdown(per_map, header))
    print(f"report: {report}; {ran} of {len(runs)} fixed batches run now in {wall:.1f} s")
    print(f"RESULT cells={t['cells']} rows={t['rows']} "
          f"label_agreement={_fraction(t['equal'], t['cells'])} "
          f"resolved_agreement={_fraction(t['equal_resolved'], t['resolved'])} "
          f"differ_resolved={t['differ_resolved']} differ_unresolved={t['differ_unresolved']} "
          f"fixed_cpu_s={cpu:.1f}")
    return 0


def study_records(path: Path) -> dict:
    """The studies' records of the book's parameters.json (their linearisation), or {} with a
    warning when the file is not there."""
    try:
        return json.loads(Path(path).read_text())["studies"]
    except (OSError, ValueError, KeyError) as err:
        print(f"warning: no study records in {path} ({err}): a row's linear decay over its "
              f"transient is not tested", file=sys.stderr)
        return {}


def row_efolds(record: dict | None, cells) -> float:
    """The e-folds by which the slowest linear mode decays over the transient of the row
    ``cells`` (inf without a record of its omega: the test is not applied)."""
    transient = float(json.loads(cells.attrs["settings"])["transient_periods"])
    return settling_efolds(record or {}, transient).get(float(cells.attrs["omega"]), np.inf)


def open_cells(path: Path):
    import xarray as xr

    return xr.open_dataset(path)


def load_cells(path: Path):
    with open_cells(path) as ds:
        return ds.load()


if __name__ == "__main__":
    sys.exit(main())
