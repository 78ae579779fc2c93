"""Throughput of a regime map on this machine: per-value jobs against one batch job per
omega row, both through Snakemake at -j2, measured in the same run.

A map of n_omega x n_values literal-profile values (the settings of config/config.yaml's
maps) runs from clean in a temporary copy of the project twice: with ``batch: 1`` (a job per
value, as the paper's studies run) and with ``batch: n_values`` (a job per row).  Both stop at
the analysed datasets and the map (``results/maps/<study>.nc``).  Printed: wall time, values
per second, kernel seconds per value, and the time a 10^4-value map would take at that rate.

Last line: ``RESULT values_per_s_batched=<x> batch_speedup=<y> minutes_per_1e4=<z>``.
"""

from __future__ import annotations

import argparse
import glob
import json
import shutil
import tempfile
from pathlib import Path

import numpy as np
import yaml

from pipeline import ROOT, kernel_target, prepare, snakemake


def map_config(n_omega: int, n_values: int, batch: int) -> dict:
    full = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    study = dict(full["studies"]["map-literal-fp"])
    study["grid"] = {**study["grid"], "num": n_values}
    study["omegas"] = {**study["omegas"], "num": n_omega}
    study["batch"] = batch
    return {"kernel": "aot", "settings": full["settings"], "studies": {"map": study}}


def measure(name: str, config: dict, jobs: int) -> dict:
    with tempfile.TemporaryDirectory() as tmp:
        where = prepare(config, Path(tmp))
        snakemake(where, "-j1", kernel_target(where))  # a one-off, not timed
        wall = snakemake(where, f"-j{jobs}", "results/maps/map.nc")
        files = glob.glob(str(where / "results" / "**" / "*.npz"), recursive=True)
        kernel = sum(json.loads(str(np.load(f)["meta"]))["kernel_seconds"] for f in files)
    out = {"wall_s": wall, "values": len(files), "kernel_s": kernel,
           "values_per_s": len(files) / wall}
    print(f"{name:10s} values={out['values']:5d}  wall {wall:7.1f} s  "
          f"{out['values_per_s']:6.2f} values/s  kernel {1e3 * kernel / len(files):.1f} ms/value  "
          f"-> 10^4 values in {1e4 / out['values_per_s'] / 60:.1f} min", flush=True)
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--omegas", type=int, default=10)
    parser.add_argument("--values", type=int, default=40)
    parser.add_argument("-j", "--jobs", type=int, default=2)
    args = parser.parse_args()
    per_value = measure("per-value", map_config(args.omegas, args.values, 1), args.jobs)
    batched = measure("batched", map_config(args.omegas, args.values, args.values), args.jobs)
    ratio = batched["values_per_s"] / per_value["values_per_s"]
    print(f"RESULT values_per_s_batched={batched['values_per_s']:.2f} batch_speedup={ratio:.2f} "
          f"minutes_per_1e4={1e4 / batched['values_per_s'] / 60:.1f}")


if __name__ == "__main__":
    main()
