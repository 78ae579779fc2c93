"""Pipeline overhead and parallel speed-up, measured on this machine in one run; and
(``--paper``) the paper's studies with runs that stop when the motion has settled against the
fixed-length reference, in the same invocation.

For each configuration (the tiny test config, and a larger one: one full-size study at one
omega) the pipeline runs from clean in a temporary copy of the project, once with -j1 and once
with -j2.  The kernel is compiled ahead of time first (a one-off, timed separately), so the
runs time only the per-value jobs and the gathering.

    per-job overhead = (wall time at -j1 - time inside the kernel) / simulation jobs
    speed-up         = wall(-j1) / wall(-j2)

"Time inside the kernel" is the sum of each value's kernel_seconds, recorded in its file.
Last line: ``RESULT overhead_s_per_job=<x> speedup_j2=<y>`` (from the larger config).

``--paper-values``: the same comparison value by value in-process (no pipeline), for the
settled runs with and without shooting (settings.shooting), in the same run: besides the keys
below, ``kernel_shooting_ms_per_value`` and ``kernel_no_shooting_ms_per_value`` (the headline
``kernel_ms_per_value`` and ``label_agreement`` are those of the config's own settings), and
``label_agreement_<other>`` / ``samples_agree_<other>`` of the other one.

``--workers``: the paper's whole run (``config/paper.yaml``'s studies, figures and book) with a
process per job (``workers: process``) and with warm workers (cvbvs/pipeline/workers.py), from
clean in the same invocation; every per-value file must be equal bit for bit (its wall-clock
times excepted) and every table byte for byte.  Last line: ``RESULT warm_s=<wall>
process_s=<wall> speedup_warm=<ratio> warm_cpu_s=<CPU> process_cpu_s=<CPU> cpu_ratio=<ratio>
warm_main_cpu_s=<CPU of Snakemake's main process> process_main_cpu_s=<...> values=<n>
values_identical=<n> tables=<n> tables_identical=<n>``.

``--selection``: the same, with Snakemake's own job selection (``job_selection: snakemake``)
and with ours (``priority``, cvbvs/pipeline/scheduling.py); ``RESULT priority_s=...
snakemake_s=... speedup_priority=...`` and the same other keys.

``--paper``: the paper's studies (config/config.yaml, ``only`` the four sweeps, convergence
and the examples) run from clean at -j2 in two scratch copies, ``stop: fixed`` then ``stop:
settled`` (the kernel compiled once, untimed), up to the analysed datasets and tables (figures,
claims and the book are left out: they do not depend on the stop).  Then value by value: the
motion label of the settled run must equal the fixed run's, and its Poincare samples lie
within 1e-9 of each coordinate's range or inside the fixed run's own period-to-period band
(cvbvs.solve.settle.record_deviation; the smallest coordinates wander by more than 1e-9 of
their range in the fixed run itself).  Then the rest of the settled run (figures, claims, the
book): ``paper_book_s``.  ``--paper --full`` also runs the whole default config from clean
(``full_s``, ``paper_book_ready_s``: when its paper's book, results/book-paper, appeared,
its disk and its no-op rerun; nan without ``--full``; with ``--workdir`` its project copy is
kept there as ``full/``).  Last line: ``RESULT paper_s=<settled wall> full_s=<whole
config> paper_book_ready_s=<...> disk_full_mb=<...> noop_full_s=<its no-op rerun>
paper_book_s=<...>
paper_fixed_s=<fixed wall> speedup_vs_fixed=<ratio> disk_mb=<settled results>
disk_fixed_mb=<fixed results> kernel_ms_per_value=<settled> kernel_fixed_ms_per_value=<fixed>
label_agreement=<fraction> max_poincare_dev=<max dev / range> max_dev_vs_own_band=<max dev /
the fixed run's band> max_dev_vs_half=<max dev / the largest range of the coordinate's half
of the state> samples_agree=<fraction of values within either bound>``.
"""

from __future__ import annotations

import argparse
import glob
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import yaml

ROOT = Path(__file__).resolve().parents[1]


def larger_config(n_values: int) -> dict:
    full = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    kbn = full["studies"]["kbN"]
    kbn = {**kbn, "omegas": [1.95], "grid": {**kbn["grid"], "last": kbn["grid"]["first"]
                                              + n_values - 1}}
    return {"kernel": "aot", "settings": full["settings"], "studies": {"kbN": kbn}}


def prepare(config: dict, where: Path, book: bool = False) -> Path:
    for item in ("Snakefile", "workflow", "cvbvs", "profiles") + (("book",) if book else ()):
        src = ROOT / item
        if src.is_dir():
            shutil.copytree(src, where / item, ignore=shutil.ignore_patterns("__pycache__"))
        else:
            shutil.copy2(src, where / item)
    (where / "config").mkdir()
    (where / "config" / "config.yaml").write_text(yaml.safe_dump(config))
    return where


def _snakemake_env(where: Path) -> dict:
    return {**os.environ, "PYTHONPATH": str(where),
            "PATH": f"{Path(sys.executable).parent}{os.pathsep}{os.environ.get('PATH', '')}"}


def _snakemake_command(where: Path, *args: str) -> list:
    return [sys.executable, "-m", "snakemake", "--directory", str(where), "-q", "rules", *args]


def snakemake(where: Path, *args: str) -> float:
    start = time.perf_counter()
    subprocess.run(_snakemake_command(where, *args), cwd=where, env=_snakemake_env(where),
                   check=True, capture_output=True)
    return time.perf_counter() - start


def kernel_target(where: Path) -> str:
    env = {**os.environ, "PYTHONPATH": str(where)}
    code = ("from importlib.machinery import EXTENSION_SUFFIXES; from cvbvs.solve import aot; "
            "print(f'results/kernels/{aot.module_name()}{EXTENSION_SUFFIXES[0]}')")
    return subprocess.run([sys.executable, "-c", code], env=env, capture_output=True,
                          text=True, check=True).stdout.strip()


def measure(name: str, config: dict) -> dict:
    out = {}
    with tempfile.TemporaryDirectory() as tmp:
        where = prepare(config, Path(tmp))
        out["compile_s"] = snakemake(where, "-j1", kernel_target(where))
        for jobs in (1, 2):
            # from clean, except the compiled kernel (a one-off, timed above): with a final
            # output still present Snakemake would not regenerate the intermediate files
            for stage in (where / "results").iterdir():
                if stage.name != "kernels":
                    shutil.rmtree(stage)
            out[f"wall_j{jobs}"] = snakemake(where, f"-j{jobs}")
        files = glob.glob(str(where / "results" / "sims" / "**" / "*.npz"), recursive=True)
        kernel = sum(json.loads(str(np.load(f)["meta"]))["kernel_seconds"] for f in files)
        out["jobs"] = len(files)
        out["kernel_s"] = kernel
        out["noop_s"] = snakemake(where, "-j2")
    out["overhead_s_per_job"] = (out["wall_j1"] - out["kernel_s"]) / out["jobs"]
    out["speedup_j2"] = out["wall_j1"] / out["wall_j2"]
    print(f"{name:8s} jobs={out['jobs']:4d}  compile={out['compile_s']:.1f} s  "
          f"-j1 {out['wall_j1']:.1f} s  -j2 {out['wall_j2']:.1f} s  "
          f"kernel {out['kernel_s']:.1f} s  overhead/job {out['overhead_s_per_job']:.3f} s  "
          f"speed-up {out['speedup_j2']:.2f}  no-op rerun {out['noop_s']:.1f} s", flush=True)
    return out


#: the paper's studies of config/config.yaml (config/paper.yaml's ``only``)
PAPER_ONLY = yaml.safe_load((ROOT / "config" / "paper.yaml").read_text())["only"]
#: rules downstream of the analysed datasets and tables, left out of the paper timing
NOT_TIMED = ["figure", "regime_map_figure", "continuation_figure", "claims", "parameters",
             "book"]


def paper_config(stop: str, trim: int | None = None) -> dict:
    """The paper's studies with ``stop``; ``trim``: only the first values of each grid (a
    smoke run; the example points stay whole: figures draw each of them by name)."""
    from cvbvs.paper.vocabulary import is_example

    full = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    if trim:
        for name, study in full["studies"].items():
            grid = study["grid"]
            if is_example(name):
                continue  # a few values each, every one drawn by name in a figure
            if "values" in grid:
                grid["values"] = grid["values"][:trim]
            elif "step" in grid:
                grid["last"] = min(grid["last"], grid["first"] + trim - 1)
            for spaced in (grid, study["omegas"]):  # a map's {from, to, num}
                if isinstance(spaced, dict) and "num" in spaced:
                    spaced["num"] = min(spaced["num"], trim)
    return {**full, "only": PAPER_ONLY, "settings": {**full["settings"], "stop": stop}}


def disk_mb(results: Path) -> float:
    files = [p for p in results.rglob("*") if p.is_file() and "kernels" not in p.parts]
    return sum(p.stat().st_size for p in files) / 1e6


def kernel_seconds(results: Path) -> tuple[float, int]:
    files = list((results / "sims").rglob("*.npz"))
    return sum(json.loads(str(np.load(f)["meta"]))["kernel_seconds"] for f in files), len(files)


def compare_paper(fixed: Path, settled: Path) -> dict:
    """Value by value: labels (analysed datasets) and Poincare samples (gathered datasets)."""
    import xarray as xr

    from cvbvs.solve.settle import record_deviation

    n = same = within = 0
    worst_range = worst_own = worst_half = 0.0
    stops: dict[str, int] = {}
    outside: list[str] = []
    for a_fixed in sorted((fixed / "analysed").rglob("*.nc")):
        rel = a_fixed.relative_to(fixed / "analysed")
        with xr.open_dataset(a_fixed) as af, xr.open_dataset(settled / "analysed" / rel) as as_, \
                xr.open_dataset(fixed / "datasets" / rel) as df, \
                xr.open_dataset(settled / "datasets" / rel) as ds:
            param = df.attrs["parameter"]
            meanings = ds["stop_reason"].attrs["flag_meanings"].split()
            for i in range(df.sizes[param]):
                n += 1
                same += int(str(af["motion_label"].values[i]) == str(as_["motion_label"].values[i]))
                stop = meanings[int(ds["stop_reason"].values[i])]
                stops[stop] = stops.get(stop, 0) + 1
                pick = {param: i}
                keep = np.isfinite(df["q_static"].isel(pick).values)  # this value's modes
                pf = np.concatenate([df["poincare_displacement"].isel(pick).values[:, keep],
                                     df["poincare_velocity"].isel(pick).values[:, keep]], axis=1)
                ps = np.concatenate([ds["poincare_displacement"].isel(pick).values[:, keep],
                                     ds["poincare_velocity"].isel(pick).values[:, keep]], axis=1)
                dense = np.concatenate([df["displacement"].isel(pick).values[:, keep],
                                        df["velocity"].isel(pick).values[:, keep]], axis=1)
                if not (np.isfinite(pf).all() and np.isfinite(ps).all()):
                    within += int(np.array_equal(pf, ps, equal_nan=True))
                    continue
                k = max(1, int(ds["settled_cycle_period"].values[i]))
                dev = record_deviation(pf, ps, dense, k)
                worst_range = max(worst_range, float(dev["range"].max()))
                worst_own = max(worst_own, float(dev["own"].max()))
                worst_half = max(worst_half, float(dev["half"].max()))
                agree = bool(np.all((dev["range"] <= 1e-9) | (dev["own"] <= 1.0)))
                within += int(agree)
                if not agree:  # named, with its worst coordinate's deviations
                    j = int(np.argmax(np.minimum(dev["range"] / 1e-9, dev["own"])))
                    outside.append(f"{rel} {param}={df[param].values[i]:.10g} coordinate {j}: "
                                   f"{dev['range'][j]:.2e} of range, {dev['own'][j]:.2f} of "
                                   f"the fixed run's band, {dev['half'][j]:.2e} of its half")
    for line in outside:
        print(f"  samples outside both bounds: {line}")
    return {"values": n, "label_agreement": same / n, "samples_agree": within / n,
            "max_poincare_dev": worst_range, "max_dev_vs_own_band": worst_own,
            "max_dev_vs_half": worst_half, "stops": stops}


#: the runs of --paper-values: name -> the settings they override (settled with and
#: without shooting, so that its kernel time is measured in the same run)
RUN_MODES = {"fixed": {"stop": "fixed", "shooting": False},
             "settled": {"stop": "settled", "shooting": False},
             "shooting": {"stop": "settled", "shooting": True}}


def _study_omega(args) -> dict:
    """Every value of one study at one omega, fixed, settled and settled with shooting in
    turn (interleaved, so that the load falls on all alike), gathered and analysed as the
    pipeline does into ``where``/<mode>/datasets|analysed/<study>/omega<w>.nc; returns the
    kernel seconds."""
    from cvbvs.analysis.study import analyse_study
    from cvbvs.pipeline.dataset import write_netcdf
    from cvbvs.pipeline.gather import study_dataset
    from cvbvs.pipeline.pointfile import write_point_npz

    study, omega, where = args
    files: dict[str, list] = {mode: [] for mode in RUN_MODES}
    kernel = {mode: 0.0 for mode in RUN_MODES}
    for point in study.points(omega):
        for stop in files:
            result = point.job().updated(settings=RUN_MODES[stop]).run()
            kernel[stop] += result.wall_time
            path = where / stop / "sims" / study.name / point.omega_key / f"{point.key}.npz"
            files[stop].append(write_point_npz(result, path))
    for stop, paths in files.items():
        spec = {**study.to_dict(), "omegas": [omega],  # one dataset per omega, as the rule's
                "settings": {**study.settings, **RUN_MODES[stop]}}
        ds = study_dataset(paths, study.parameter, spec)
        name = f"omega{paths_key(omega)}.nc"
        write_netcdf(ds, where / stop / "datasets" / study.name / name)
        write_netcdf(analyse_study(ds), where / stop / "analysed" / study.name / name)
    return {"kernel": kernel, "values": len(files["fixed"])}


def _warm_kernels() -> None:
    """Compile (or load from numba's cache) every kernel a mode calls, before any is timed:
    a value's kernel seconds would otherwise include the first call's compilation (the
    pipeline's jobs load the ahead-of-time build instead)."""
    from cvbvs.solve.simulate import simulate

    for mode in RUN_MODES.values():
        simulate("literal", kbN=1.045475e12, omega=1.95, transient_periods=12,
                 sampled_periods=4, lyapunov=True, **mode)


def paths_key(omega: float) -> str:
    from cvbvs.pipeline.paths import format_number

    return format_number(omega)


def compare_paper_values(trim: int | None = None, names: list | None = None) -> None:
    """Every value of the paper's studies (or of the studies ``names``: e.g. the maps, whose
    values start from rest each), fixed and settled, in this process and one more (no
    pipeline): labels, samples and kernel time."""
    from concurrent.futures import ProcessPoolExecutor

    from cvbvs.pipeline.studies import load_studies

    config = paper_config("fixed", trim)
    if names:
        config["only"] = list(names)
    studies = load_studies(config)
    with tempfile.TemporaryDirectory() as tmp:
        where = Path(tmp)
        chosen = names or PAPER_ONLY
        work = [(s, w, where) for name, s in studies.items() if name in chosen
                for w in s.omegas if not s.continuation]
        start = time.perf_counter()
        with ProcessPoolExecutor(2, initializer=_warm_kernels) as pool:
            done = list(pool.map(_study_omega, work))
        wall = time.perf_counter() - start
        cmps = {mode: compare_paper(where / "fixed", where / mode)
                for mode in ("settled", "shooting")}
        disk = {stop: {stage: disk_mb(where / stop / stage) for stage in
                       ("sims", "datasets", "analysed")} for stop in RUN_MODES}
    n = sum(d["values"] for d in done)
    k = {stop: sum(d["kernel"][stop] for d in done) for stop in RUN_MODES}
    # the headline keys are the config's own settings (with or without shooting)
    default = "shooting" if config["settings"].get("shooting") else "settled"
    cmp = cmps[default]
    for mode, c in cmps.items():
        print(f"{mode}: compared {c['values']} values in {wall:.0f} s; stops: {c['stops']}")
    for stop, stages in disk.items():
        print(f"disk {stop}: " + ", ".join(f"{k} {v:.1f} MB" for k, v in stages.items()))
    other = cmps["settled" if default == "shooting" else "shooting"]
    suffix = "no_shooting" if default == "shooting" else "shooting"
    print(f"RESULT values={n} disk_mb={sum(disk[default].values()):.1f} "
          f"disk_fixed_mb={sum(disk['fixed'].values()):.1f} kernel_ms_per_value={1e3 * k[default] / n:.1f} "
          f"kernel_fixed_ms_per_value={1e3 * k['fixed'] / n:.1f} "
          f"kernel_shooting_ms_per_value={1e3 * k['shooting'] / n:.1f} "
          f"kernel_no_shooting_ms_per_value={1e3 * k['settled'] / n:.1f} "
          f"kernel_speedup={k['fixed'] / k[default]:.2f} "
          f"label_agreement={cmp['label_agreement']:.4f} "
          f"max_poincare_dev={cmp['max_poincare_dev']:.2e} "
          f"max_dev_vs_own_band={cmp['max_dev_vs_own_band']:.2f} "
          f"max_dev_vs_half={cmp['max_dev_vs_half']:.2e} "
          f"samples_agree={cmp['samples_agree']:.4f} "
          f"label_agreement_{suffix}={other['label_agreement']:.4f} "
          f"samples_agree_{suffix}={other['samples_agree']:.4f}")


def full_config(trim: int | None = None) -> dict:
    """The default config, all of it (``trim``: the first values of each grid)."""
    config = paper_config("settled", trim)
    del config["only"]
    return config


def measure_full(trim: int | None = None, workdir: str | None = None) -> dict:
    """The whole default config from clean at -j2, the book included (the compiled kernel
    excepted): its wall time, when the paper's book appeared, and the disk it used.
    ``workdir``: the run's project copy is kept there as ``full/`` (its results tree for a
    look, e.g. benchmarks/maps_vs_fixed.py --results)."""
    with tempfile.TemporaryDirectory(dir=workdir) as tmp:
        where = prepare(full_config(trim), Path(tmp), book=True)
        snakemake(where, "-j2", kernel_target(where))
        paper_book = where / "results" / "book-paper" / "_build" / "html" / "index.html"
        start = time.perf_counter()
        # Snakemake's messages to a file: a pipe nobody reads while polling fills up and
        # stops the run (it did, at 430 values)
        with open(where / "snakemake.log", "w") as log:
            proc = subprocess.Popen(_snakemake_command(where, "-j2"), cwd=where,
                                    env=_snakemake_env(where), stdout=subprocess.DEVNULL,
                                    stderr=log, text=True)
            book_s = float("nan")
            while proc.poll() is None:
                if book_s != book_s and paper_book.is_file():
                    book_s = time.perf_counter() - start
                time.sleep(0.5)
        full_s = time.perf_counter() - start
        if proc.returncode:
            tail = (where / "snakemake.log").read_text()[-2000:]
            raise RuntimeError(f"the full run failed: {tail}")
        out = {"full_s": full_s, "paper_book_ready_s": book_s,
               "disk_full_mb": disk_mb(where / "results"),
               "noop_full_s": snakemake(where, "-j2")}
        if workdir:
            shutil.move(where, Path(workdir) / "full")
    print(f"full     {full_s:.1f} s, the paper's book after {book_s:.1f} s, "
          f"{out['disk_full_mb']:.0f} MB, no-op rerun {out['noop_full_s']:.1f} s", flush=True)
    return out


def measure_paper(workdir: str | None = None, trim: int | None = None,
                  full: bool = False) -> None:
    if workdir:
        Path(workdir).mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(dir=workdir) as tmp:
        runs = {}
        for stop in ("fixed", "settled"):
            where = Path(tmp) / stop
            where.mkdir()
            prepare(paper_config(stop, trim), where, book=True)
            runs[stop] = where
        kernel = kernel_target(runs["fixed"])
        compile_s = snakemake(runs["fixed"], "-j2", kernel)
        shutil.copytree(runs["fixed"] / "results", runs["settled"] / "results")
        out = {"compile_s": compile_s}
        for stop, where in runs.items():
            out[f"{stop}_s"] = snakemake(where, "-j2", "--omit-from", *NOT_TIMED)
            out[f"{stop}_mb"] = disk_mb(where / "results")
            k, jobs = kernel_seconds(where / "results")
            out[f"{stop}_kernel_ms"] = 1e3 * k / jobs
            print(f"{stop:8s} {out[f'{stop}_s']:.1f} s  {out[f'{stop}_mb']:.0f} MB  kernel "
                  f"{out[f'{stop}_kernel_ms']:.1f} ms per value ({jobs} values)", flush=True)
        # the rest of the paper's run (figures, claims, the book), on the settled tree
        out["paper_book_s"] = snakemake(runs["settled"], "-j2")
        trees = {stop: where / "results" for stop, where in runs.items()}
        if workdir:  # keep the two results trees for a look
            for stop in runs:
                trees[stop] = Path(shutil.move(trees[stop], Path(workdir) / f"results-{stop}"))
        cmp = compare_paper(trees["fixed"], trees["settled"])
    print(f"compared {cmp['values']} values; stops of the settled run: {cmp['stops']}")
    nan = float("nan")
    whole = measure_full(trim, workdir) if full else {
        "full_s": nan, "paper_book_ready_s": nan, "disk_full_mb": nan, "noop_full_s": nan}
    print(f"RESULT paper_s={out['settled_s']:.1f} full_s={whole['full_s']:.1f} "
          f"paper_book_ready_s={whole['paper_book_ready_s']:.1f} "
          f"disk_full_mb={whole['disk_full_mb']:.0f} noop_full_s={whole['noop_full_s']:.1f} "
          f"paper_book_s={out['paper_book_s']:.1f} paper_fixed_s={out['fixed_s']:.1f} "
          f"speedup_vs_fixed={out['fixed_s'] / out['settled_s']:.2f} "
          f"disk_mb={out['settled_mb']:.0f} disk_fixed_mb={out['fixed_mb']:.0f} "
          f"kernel_ms_per_value={out['settled_kernel_ms']:.1f} "
          f"kernel_fixed_ms_per_value={out['fixed_kernel_ms']:.1f} "
          f"label_agreement={cmp['label_agreement']:.4f} "
          f"max_poincare_dev={cmp['max_poincare_dev']:.2e} "
          f"max_dev_vs_own_band={cmp['max_dev_vs_own_band']:.2f} "
          f"max_dev_vs_half={cmp['max_dev_vs_half']:.2e} "
          f"samples_agree={cmp['samples_agree']:.4f}")


def children_cpu() -> float:
    """CPU seconds of this process's finished children (a load-independent measure beside
    the wall time on a shared machine)."""
    import resource

    use = resource.getrusage(resource.RUSAGE_CHILDREN)
    return use.ru_utime + use.ru_stime


def same_values(a: Path, b: Path) -> tuple[int, int]:
    """(values, values equal): every per-value file's arrays bit for bit, and its metadata but
    for the wall-clock times."""
    def load(path):
        data = np.load(path)
        meta = json.loads(str(data["meta"]))
        meta.pop("kernel_seconds", None)
        if isinstance(meta.get("starts"), dict):
            meta["starts"].pop("kernel_seconds", None)
        return {k: data[k] for k in data.files if k != "meta"}, meta

    n = same = 0
    for f in sorted((a / "sims").rglob("*.npz")):
        n += 1
        (xa, ma), (xb, mb) = load(f), load(b / f.relative_to(a))
        same += int(ma == mb and xa.keys() == xb.keys()
                    and all(np.array_equal(xa[k], xb[k], equal_nan=True) for k in xa))
    return n, same


def snakemake_main_cpu(where: Path, *args: str) -> tuple[float, float]:
    """(wall, CPU of Snakemake's main process alone) of a run: its /proc/<pid>/stat, read
    twice a second until it ends (the last reading is at most 0.5 s old)."""
    start = time.perf_counter()
    proc = subprocess.Popen(_snakemake_command(where, *args), cwd=where,
                            env=_snakemake_env(where), stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL)  # -q rules: a few lines only
    tick, cpu = os.sysconf("SC_CLK_TCK"), 0.0
    while proc.poll() is None:
        try:
            fields = Path(f"/proc/{proc.pid}/stat").read_text().rsplit(")", 1)[1].split()
            cpu = (int(fields[11]) + int(fields[12])) / tick  # utime + stime
        except (OSError, IndexError, ValueError):
            pass
        time.sleep(0.5)
    if proc.returncode:
        raise RuntimeError(f"snakemake {' '.join(args)} in {where} failed")
    return time.perf_counter() - start, cpu


def compare_modes(key: str, modes: tuple[str, str], trim: int | None = None) -> None:
    """The paper's whole run (figures and book included, the compiled kernel excepted) with
    the config's ``key`` set to each of ``modes`` (the baseline first), from clean in two
    scratch copies; then the two trees compared value by value and the tables byte for
    byte.  Last line: ``RESULT <mode>_s=<wall> ... speedup_<new>=<ratio> <mode>_cpu_s=<all
    processes> ... cpu_ratio=<ratio> <mode>_main_cpu_s=<Snakemake's main process> ...
    values=<n> values_identical=<n> tables=<n> tables_identical=<n>``."""
    base, new = modes
    with tempfile.TemporaryDirectory() as tmp:
        runs = {}
        for mode in modes:
            where = Path(tmp) / mode
            where.mkdir()
            prepare({**paper_config("settled", trim), key: mode}, where, book=True)
            runs[mode] = where
        compile_s = snakemake(runs[base], "-j2", kernel_target(runs[base]))
        shutil.copytree(runs[base] / "results", runs[new] / "results")
        out, cpu, main_cpu = {}, {}, {}
        for mode, where in runs.items():
            before = children_cpu()
            out[mode], main_cpu[mode] = snakemake_main_cpu(where, "-j2")
            cpu[mode] = children_cpu() - before  # Snakemake and every process it waited for
            print(f"{key}={mode:9s} {out[mode]:.1f} s, CPU {cpu[mode]:.1f} s, of it "
                  f"Snakemake's main process {main_cpu[mode]:.1f} s (the kernel compiled "
                  f"before: {compile_s:.1f} s)", flush=True)
        n, same = same_values(runs[base] / "results", runs[new] / "results")
        tables = sorted((runs[base] / "results" / "tables").glob("*"))
        tables_same = sum((runs[new] / "results" / "tables" / t.name).read_bytes()
                          == t.read_bytes() for t in tables)
    print(f"RESULT {new}_s={out[new]:.1f} {base}_s={out[base]:.1f} "
          f"speedup_{new}={out[base] / out[new]:.2f} {new}_cpu_s={cpu[new]:.1f} "
          f"{base}_cpu_s={cpu[base]:.1f} cpu_ratio={cpu[base] / cpu[new]:.2f} "
          f"{new}_main_cpu_s={main_cpu[new]:.1f} {base}_main_cpu_s={main_cpu[base]:.1f} "
          f"values={n} values_identical={same} "
          f"tables={len(tables)} tables_identical={tables_same}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--values", type=int, default=139,
                        help="values of the larger config (default: the full kbN grid, 139)")
    parser.add_argument("--quick", action="store_true", help="a smoke run (20 values)")
    parser.add_argument("--paper", action="store_true",
                        help="the paper's studies, settled against fixed-length runs")
    parser.add_argument("--workdir", help="--paper: keep the results trees here")
    parser.add_argument("--trim", type=int, help="--paper: the first N values of each grid")
    parser.add_argument("--full", action="store_true",
                        help="the whole default config from clean (full_s, when its paper's "
                             "book appeared, its disk and no-op rerun); with --paper after the "
                             "paper's runs, in one RESULT line")
    parser.add_argument("--paper-values", action="store_true",
                        help="every value of the paper's studies, settled against fixed, "
                             "simulated in-process (no pipeline): labels, samples, kernel")
    parser.add_argument("--studies", nargs="+",
                        help="--paper-values: these studies instead (e.g. the maps)")
    parser.add_argument("--workers", action="store_true",
                        help="the paper's run with warm workers against a process per job")
    parser.add_argument("--selection", action="store_true",
                        help="the paper's run with job_selection: priority against "
                             "Snakemake's own")
    args = parser.parse_args()
    if args.workers:
        compare_modes("workers", ("process", "warm"), args.trim)
        return
    if args.selection:
        compare_modes("job_selection", ("snakemake", "priority"), args.trim)
        return
    if args.paper_values:
        compare_paper_values(args.trim, args.studies)
        return
    if args.paper:
        measure_paper(args.workdir, args.trim, args.full)
        return
    if args.full:  # the whole config alone
        whole = measure_full(args.trim, args.workdir)
        print(f"RESULT full_s={whole['full_s']:.1f} "
              f"paper_book_ready_s={whole['paper_book_ready_s']:.1f} "
              f"disk_full_mb={whole['disk_full_mb']:.0f} noop_full_s={whole['noop_full_s']:.1f}")
        return
    tiny = yaml.safe_load((ROOT / ".test" / "config" / "config.yaml").read_text())
    measure("tiny", tiny)
    big = measure("larger", larger_config(20 if args.quick else args.values))
    print(f"RESULT overhead_s_per_job={big['overhead_s_per_job']:.3f} "
          f"speedup_j2={big['speedup_j2']:.2f}")


if __name__ == "__main__":
    main()
