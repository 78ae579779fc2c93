"""A kernel edit against the kernel it replaces, as the pipeline runs it: two ahead-of-time
builds on the same values, in one invocation.

    (cd OLD_CHECKOUT && python -m cvbvs.solve.aot OLD_DIR)   # e.g. a git worktree of REV
    python -m cvbvs.solve.aot NEW_DIR
    python benchmarks/kernel_ab.py OLD_DIR NEW_DIR [--every 8]

(1) Every path of the kernel with both builds: the literal (n = 2 and 12), light-beam and
    diagnostic profiles, ETDRK4 and RK4; the state with one tangent renormalised every period
    over three chained calls whose bounds fall off the period grid, with Poincare and dense
    records whose starts do too; the state with the whole tangent matrix (the monodromy of
    shooting).  Every array the kernels write must be the same bits (the starts are 20
    periods from rest: the diagnostic profile is chaotic there, which magnifies any change
    of a last bit).
(2) Rows of every regime map of config/config.yaml (every ``--every``-th omega of each; the
    maps are most of the whole config's job-seconds), each row run with both builds inside
    one task, the order alternating from row to row, two tasks at a time, one per core, as
    ``snakemake -j2`` runs them (this machine's load hits both builds alike).  Every value's
    record (Poincare samples, dense record, final state, log growth, Floquet multipliers,
    periods integrated, stop reason) must be the same bits; the kernel seconds (the runs'
    ``wall_time``) and each row's seconds are summed per build.

Last line: ``RESULT identical_paths=<a>/<b> rows=<n> values=<m> values_identical=<k>
kernel_old_s=<s> kernel_new_s=<s> kernel_ratio=<new/old> row_ratio=<new/old>``.
"""

from __future__ import annotations

import argparse
import glob
import importlib.util
import os
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np

from _common import kernel_swapped

ROOT = Path(__file__).resolve().parents[1]
CASES = (("literal", {"omega": 1.95}), ("literal", {"omega": 1.95, "n_modes": 12}),
         ("light-beam", {"omega": 3.0}), ("diagnostic", {}))
PERIODS = 30
#: what a value's record is compared on
RECORD = ("poincare", "dense", "final_state", "log_growth", "floquet_multipliers",
          "periods_integrated", "stop_reason", "status")


def load_build(directory: str):
    """The extension module of an ahead-of-time build in ``directory``."""
    paths = [p for p in glob.glob(os.path.join(directory, "_cvbvs_kernels_*"))
             if not p.endswith(".cpu")]
    if len(paths) != 1:
        raise SystemExit(f"{directory}: expected one kernel build, found {paths}")
    name = os.path.basename(paths[0]).split(".")[0]
    spec = importlib.util.spec_from_file_location(name, paths[0])
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def using(module) -> kernel_swapped:
    """Inside it, :mod:`cvbvs.solve.integrate` calls the kernels of the build ``module``."""
    return kernel_swapped(module.integrate_steps, "aot", module.integrate_variational)


def path_outputs(start, stepper, spp):
    """Every array the kernels write, for one start and one stepper (``spp`` steps a period)."""
    from cvbvs.solve.integrate import Record, Tangent, advance, advance_variational
    from cvbvs.solve.shooting import PeriodMap

    pm = PeriodMap(start.system)
    dim = pm.dim
    z = start.final_state.copy()
    tangent = Tangent(np.ones(dim) / np.sqrt(dim), 5 * spp, spp, np.zeros(PERIODS + 2))
    record = Record(3 * spp + 7, spp, np.zeros((PERIODS, dim)), 5, spp // 16,
                    np.zeros((PERIODS * 16, dim)))
    info = np.zeros(2, dtype=np.int64)
    bounds = (0, 4 * spp + 3, 12 * spp, (PERIODS + 1) * spp + 5)
    for lo, hi in zip(bounds[:-1], bounds[1:]):
        advance(z, lo, hi, stepper, pm.tau0, pm.system.omega_tau, pm.arrays, record, tangent,
                pm.bound, info)
    z2 = start.final_state.copy()
    monodromy = np.eye(dim)
    record2 = Record(0, spp, np.zeros((3, dim)), 0, spp // 16, np.zeros((48, dim)))
    advance_variational(z2, 0, 3 * spp, stepper, pm.tau0, pm.system.omega_tau, pm.arrays,
                        record2, monodromy, pm.bound, info)
    return [z, tangent.vector, tangent.log_growth, record.poincare, record.dense, z2,
            monodromy, record2.poincare, record2.dense]


def compare_paths(old, new) -> tuple[int, int]:
    from cvbvs.solve.integrate import Stepper
    from cvbvs.solve.shooting import PeriodMap
    from cvbvs.solve.simulate import simulate

    same = total = 0
    for profile, overrides in CASES:
        start = simulate(profile, transient_periods=20, sampled_periods=1, **overrides)
        for method, factor in (("etdrk4", 1), ("rk4", 4)):  # RK4's stable step on literal
            spp = PeriodMap(start.system).steps_per_period * factor
            stepper = Stepper.build(start.system, start.system.period / spp, method)
            with using(old):
                a = path_outputs(start, stepper, spp)
            with using(new):
                b = path_outputs(start, stepper, spp)
            equal = [np.array_equal(x, y) for x, y in zip(a, b)]
            same, total = same + sum(equal), total + len(equal)
            print(f"paths {profile:>10} {str(overrides):32} {method:6}: "
                  f"{sum(equal)}/{len(equal)} arrays identical", flush=True)
    return same, total


def map_rows(every: int) -> list[tuple[str, int]]:
    from cvbvs.pipeline.config import check_config, load_config

    config = load_config([str(ROOT / "config" / "config.yaml")])
    studies = check_config(config)
    return [(name, i) for name, study in studies.items() if study.map
            for i in range(0, len(study.omegas), every)]


def run_row(task) -> dict:
    """One map row with both builds (``first`` runs first); its records and seconds."""
    old_dir, new_dir, name, index, first = task
    sys.path.insert(0, str(ROOT / "benchmarks"))
    from map_cells import row

    builds = {"old": load_build(old_dir), "new": load_build(new_dir)}
    job, _ = row(name, index)
    out = {"name": name, "index": index}
    for label in (first, "new" if first == "old" else "old"):
        with using(builds[label]):
            start = time.perf_counter()
            runs = [r for _, _, r in job.run()]
            out[f"{label}_s"] = time.perf_counter() - start
        out[f"{label}_kernel_s"] = sum(r.wall_time for r in runs)
        out[label] = [[getattr(r, key) for key in RECORD] for r in runs]
    out["values"] = len(out["old"])
    out["identical"] = sum(
        all(np.array_equal(np.asarray(a), np.asarray(b)) for a, b in zip(x, y))
        for x, y in zip(out.pop("old"), out.pop("new")))
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("old", help="directory of the reference build")
    ap.add_argument("new", help="directory of the build under test")
    ap.add_argument("--every", type=int, default=8, help="every n-th omega of each map")
    ap.add_argument("--workers", type=int, default=2)
    args = ap.parse_args(argv)
    old, new = load_build(args.old), load_build(args.new)
    if old.__name__ == new.__name__:
        raise SystemExit("both builds are of the same kernel source")
    same, total = compare_paths(old, new)
    tasks = [(args.old, args.new, name, i, "old" if k % 2 == 0 else "new")
             for k, (name, i) in enumerate(map_rows(args.every))]
    rows = []
    with ProcessPoolExecutor(args.workers) as pool:
        for r in pool.map(run_row, tasks):
            rows.append(r)
            print(f"row {r['name']:24s} omega #{r['index']:3d}: {r['values']:3d} values, "
                  f"{r['identical']:3d} identical; kernel {r['old_kernel_s']:7.2f} -> "
                  f"{r['new_kernel_s']:7.2f} s, row {r['old_s']:7.2f} -> {r['new_s']:7.2f} s",
                  flush=True)
    tot = {k: sum(r[k] for r in rows) for k in ("values", "identical", "old_kernel_s",
                                                  "new_kernel_s", "old_s", "new_s")}
    print(f"RESULT identical_paths={same}/{total} rows={len(rows)} values={tot['values']} "
          f"values_identical={tot['identical']} kernel_old_s={tot['old_kernel_s']:.1f} "
          f"kernel_new_s={tot['new_kernel_s']:.1f} "
          f"kernel_ratio={tot['new_kernel_s'] / tot['old_kernel_s']:.3f} "
          f"row_ratio={tot['new_s'] / tot['old_s']:.3f}")
    return 0 if same == total and tot["identical"] == tot["values"] else 1


if __name__ == "__main__":
    sys.exit(main())
