"""benchmarks/floors.py: which kernel time counts as the whole run's floor (values, map cells
and several-start runs that ran their whole budget) -- on hand-made result files, no
simulation."""

import json
import sys
from pathlib import Path

import numpy as np
import xarray as xr

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks"))

import floors  # noqa: E402
from cvbvs.pipeline.dataset import stop_reason_attributes  # noqa: E402
from cvbvs.solve.simulate import STOP_REASONS  # noqa: E402

SETTINGS = {"transient_periods": 100, "sampled_periods": 20}


def point(path: Path, seconds: float, reason: str, starts=None) -> None:
    meta = {"kernel_seconds": seconds, "stop_reason": reason, "settings": SETTINGS}
    if starts is not None:
        meta["starts"] = starts
    path.parent.mkdir(parents=True, exist_ok=True)
    np.savez(path, poincare=np.zeros((1, 4)), meta=np.array(json.dumps(meta)))


def test_only_full_budget_runs_count(tmp_path):
    results = tmp_path / "results"
    point(results / "sims" / "s" / "omega1" / "1.npz", 2.0, "budget")
    point(results / "sims" / "s" / "omega1" / "2.npz", 0.5, "shooting")
    # several starts: all at the budget (120 periods) count; one stopping early does not
    point(results / "sims" / "m" / "omega1" / "1.npz", 1.0, "budget",
          {"periods": [120, 120], "kernel_seconds": 3.0})
    point(results / "sims" / "m" / "omega1" / "2.npz", 1.5, "budget",
          {"periods": [120, 40], "kernel_seconds": 4.0})
    point(results / "batches" / "c" / "omega1" / "b0000" / "1.npz", 0.25, "settled")
    cells = xr.Dataset(
        {"stop_reason": ("fp", np.array([STOP_REASONS.index(r) for r in
                                         ("budget", "shooting", "budget")], dtype=np.int8))},
        coords={"fp": [0.1, 0.2, 0.3]}, attrs={"kernel_seconds": [7.0, 0.125, 8.0]})
    stop_reason_attributes(cells)
    where = results / "map-cells" / "map" / "omega1"
    where.mkdir(parents=True)
    cells.to_netcdf(where / "b0000.nc")

    records = list(floors.value_kernels(results))
    assert len(records) == 10  # 5 values, 2 several-start runs, 3 cells
    assert sum(s for s, _ in records) == 2.0 + 0.5 + 1.0 + 3.0 + 1.5 + 4.0 + 0.25 + 15.125
    assert sum(s for s, budget in records if budget) == 2.0 + 1.0 + 3.0 + 1.5 + 7.0 + 8.0
