"""Seconds of a regime map's cell job (``cvbvs batch --cells``), per row: the cells gathered
and analysed in memory (cvbvs.pipeline.mapcells.map_cells) against the files' way the job
took before (a per-value .npz each, the gathered dataset written and read back as NetCDF, its
analysis, the analysed file, open_analysed), in one process.

A row of config/config.yaml's map-literal-fp (100 values) and one of map-diag-fp (50) at one
omega each, with the config's settings.  The row is run once (timed: ``run_s``); each way then
stores those same runs' cells (timed, best of ``--repeats``), so that both cells files record
the same runs, and ``identical`` says they are the same bytes.  A way's seconds: ``run_s`` +
its own.  Run under ``taskset -c 1`` (one core).

    taskset -c 1 python benchmarks/map_cells.py [--omega-index I] [--repeats 3]

Last line (both rows): ``RESULT cells=<n> old_s=<s> new_s=<s> speedup=<x> identical=<bool>
store_ms_per_cell_old=<ms> store_ms_per_cell_new=<ms>`` (the latter: all but the run).
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
ROWS = ("map-literal-fp", "map-diag-fp")


def row(name: str, omega_index: int | None):
    """The batch job and the study record of one row (omega; default: the middle one) of the
    config's study, as the workflow's map_cells rule passes them."""
    from cvbvs.pipeline.config import check_config, load_config
    from cvbvs.pipeline.studies import batch_job

    config = load_config([str(ROOT / "config" / "config.yaml")])
    config["only"] = [name]
    study = check_config(config)[name]
    omega = study.omegas[len(study.omegas) // 2 if omega_index is None else omega_index]
    points = [p for batch in study.batches(omega).values() for p in batch]
    return batch_job(points), {**study.to_dict(), "omegas": [omega]}


def best(repeats: int, work) -> float:
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        work()
        times.append(time.perf_counter() - start)
    return min(times)


def measure(name: str, omega_index: int | None, repeats: int, tmp: Path) -> dict:
    from cvbvs.pipeline.mapcells import write_map_cells, write_map_cells_through_files
    from cvbvs.pipeline.pointfile import stored_point, write_point_npz

    job, study = row(name, omega_index)
    job.point_job(job.points[0][1]).updated(settings={  # the JIT kernel compiled, untimed
        "transient_periods": 0, "sampled_periods": 1, "dense_periods": None}).run()
    start = time.perf_counter()
    runs = list(job.run())
    run_s = time.perf_counter() - start
    old, new = tmp / f"{name}-files.nc", tmp / f"{name}-memory.nc"

    def through_files(folder: Path) -> list:
        folder.mkdir(parents=True, exist_ok=True)
        return [write_point_npz(r, folder / f"{key}.npz", job=pj.to_json())
                for key, pj, r in runs]

    old_s = best(repeats, lambda: write_map_cells_through_files(
        through_files, study["parameter"], study, old))
    new_s = best(repeats, lambda: write_map_cells(
        [stored_point(r, job=pj.to_json()) for _, pj, r in runs], study["parameter"], study,
        new))
    out = {"cells": len(runs), "run_s": run_s, "old_s": run_s + old_s, "new_s": run_s + new_s,
           "store_old_s": old_s, "store_new_s": new_s,
           "identical": old.read_bytes() == new.read_bytes(),
           "statuses": sorted({r.status for _, _, r in runs})}
    print(f"{name:16s} omega={study['omegas'][0]:.4g} cells={out['cells']} run_s={run_s:.2f} "
          f"store: files {old_s:.3f} s, memory {new_s:.3f} s ({1e3 * old_s / len(runs):.1f} -> "
          f"{1e3 * new_s / len(runs):.1f} ms/cell); job {out['old_s']:.2f} -> "
          f"{out['new_s']:.2f} s, x{out['old_s'] / out['new_s']:.2f}; "
          f"identical={out['identical']} {out['statuses']}", flush=True)
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--omega-index", type=int, default=None,
                        help="the row: index of the omega in each study's omegas (default: "
                             "the middle one)")
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        rows = [measure(name, args.omega_index, args.repeats, Path(tmp)) for name in ROWS]
    total = {k: sum(r[k] for r in rows) for k in ("cells", "old_s", "new_s", "store_old_s",
                                                   "store_new_s")}
    per_cell = {k: 1e3 * total[k] / total["cells"] for k in ("store_old_s", "store_new_s")}
    print(f"RESULT cells={total['cells']} old_s={total['old_s']:.2f} "
          f"new_s={total['new_s']:.2f} speedup={total['old_s'] / total['new_s']:.2f} "
          f"identical={all(r['identical'] for r in rows)} "
          f"store_ms_per_cell_old={per_cell['store_old_s']:.1f} "
          f"store_ms_per_cell_new={per_cell['store_new_s']:.1f}")


if __name__ == "__main__":
    main()
