"""Command line: ``cvbvs point`` simulates one parameter point, ``cvbvs batch`` a sweep job of
several; ``cvbvs profile`` inspects a profile.

Examples::

    cvbvs point -o point.nc                                   # literal profile, defaults
    cvbvs point --profile diagnostic --set kbN=5e11 --set omega=1.95 -o chaos.nc
    cvbvs profile show literal          # Table 1, the dimensionless values, natural frequencies
    cvbvs profile fields                # every profile field and option, with its meaning
"""

from __future__ import annotations

import argparse
import sys
import time

EPILOG = """\
parameter overrides (--set KEY=VALUE, dimensionless, repeatable):
  kbN     cubic foundation stiffness kb2 L^6/(EI)       (paper: 2.945e10 .. 2.0615e12)
  kbL     linear foundation stiffness kb1 L^4/(EI)      (Table 1: 71 984)
  mu      mass ratio m2/(rho A L)                       (paper: 1.6e-2 .. 9.0e-2)
  fp      excitation amplitude Fp/(rho A L^2 Omega^2)   (paper: 0.5e-2 .. 5.7e-2)
  f0      mean excitation F0/(rho A L^2 Omega^2)
  omega   excitation frequency (unit: the profile's option omega_unit)
  b, x0   vehicle and exciter positions in [0, 1];  dx = b - x0 (option dx_moves)
  n_modes number of Galerkin modes
"""


def _parse_value(text: str):
    if text in ("true", "false"):  # as YAML writes them (--set lyapunov=true)
        return text == "true"
    for cast in (int, float):
        try:
            return cast(text)
        except ValueError:
            pass
    return text


def _parse_sets(items: list[str]) -> dict:
    out = {}
    for item in items:
        key, sep, value = item.partition("=")
        if not sep or not key:
            raise SystemExit(f"cvbvs: --set expects KEY=VALUE, got {item!r}")
        out[key.strip()] = _parse_value(value.strip())
    return out


def _progress_printer(enabled: bool):
    """A ``\\r`` progress bar on stderr -- only on a terminal (in a log it is noise)."""
    if not enabled or not sys.stderr.isatty():
        return None
    start = time.perf_counter()

    def show(fraction: float) -> None:
        elapsed = time.perf_counter() - start
        bar = "#" * int(30 * fraction)
        sys.stderr.write(f"\r  [{bar:<30s}] {100 * fraction:5.1f}%  {elapsed:6.1f} s")
        if fraction >= 1.0:
            sys.stderr.write("\n")
        sys.stderr.flush()

    return show


class UsageError(ValueError):
    """A command-line argument that cannot work (checked before any integration)."""


def _writable(path, directory: bool = False) -> None:
    """Refuse an output path that cannot be written, before the simulation runs: a
    directory where a file is wanted (or the reverse), or a place without write access."""
    import os
    from pathlib import Path

    path = Path(path)
    if path.exists():
        if directory and not path.is_dir():
            raise UsageError(f"-o {path}: exists and is not a directory")
        if not directory and path.is_dir():
            raise UsageError(f"-o {path}: is a directory (give a file name, e.g. "
                             f"{path / 'point.nc'})")
        if not os.access(path, os.W_OK):
            raise UsageError(f"-o {path}: not writable (permission denied)")
        parent = path if directory else path.parent  # (a file is replaced by a rename)
    else:
        parent = path.parent
    while not parent.exists():  # missing folders are made; the first existing one must do
        parent = parent.parent
    if not parent.is_dir():
        raise UsageError(f"-o {path}: {parent} is not a directory")
    import tempfile

    try:  # the real test (os.access says yes to root on a read-only file system)
        with tempfile.TemporaryFile(dir=parent):
            pass
    except OSError as err:
        raise UsageError(f"-o {path}: cannot create files in {parent} "
                         f"({os.strerror(err.errno) if err.errno else err})") from None


def _warm_up(job) -> float:
    """Seconds to compile (or load from numba's cache) the JIT kernel, by running one period
    of ``job``, so that the kernel time reported for the run itself excludes it.  The
    ahead-of-time kernel of the pipeline needs none (0)."""
    from .solve.integrate import kernel

    if kernel()[1] != "jit":
        return 0.0
    start = time.perf_counter()
    job.updated(settings={"transient_periods": 0, "sampled_periods": 1,
                          "dense_periods": None}).run()
    return time.perf_counter() - start


def cmd_point(args) -> int:
    from .pipeline.jobs import PointJob
    from .solve.simulate import split_arguments

    _writable(args.output)
    job = PointJob.from_json(args.job) if args.job else PointJob(profile=args.profile)
    flags = {
        "transient_periods": args.transient, "sampled_periods": args.sampled,
        "steps_per_period": args.steps_per_period, "dense_per_period": args.dense_per_period,
        "method": args.method,
    }
    overrides, settings = split_arguments(_parse_sets(args.set))  # --set wins
    job = job.updated(overrides, {**settings,
                                  **{k: v for k, v in flags.items() if v is not None}})
    compile_seconds = _warm_up(job)
    result = job.run(progress=_progress_printer(not args.quiet))
    if str(args.output).endswith(".npz"):
        # the light per-value format of a sweep: numpy only, no xarray/netCDF4 import
        from .pipeline.pointfile import write_point_npz

        path = write_point_npz(result, args.output, job=args.job or "",
                               found=_several_starts(result, job.starts))
    else:
        from .pipeline.dataset import point_dataset, write_netcdf

        path = write_netcdf(point_dataset(result), args.output, step="cvbvs point")
    if not args.quiet:
        p = result.poincare[:, 1]
        print(f"status {result.status}; {result.steps} steps in {result.wall_time:.2f} s "
              f"(numba compilation before it: {compile_seconds:.2f} s); "
              f"y2 Poincare samples in [{p.min():.4e}, {p.max():.4e}]; wrote {path}")
    # An unbounded trajectory is a result, not a failure: it is recorded in the file.
    return 0


def _several_starts(result, starts: dict, arrived=None):
    """The multi-start record of a point whose job asks for several starts (else None); an
    unbounded run from rest is one outcome among the starts', not a reason to skip them."""
    if not starts:
        return None
    from .pipeline.multistart import run_starts

    return run_starts(result, starts, arrived)


def cmd_batch(args) -> int:
    """A batch of points (a sweep job): one light .npz per point in the output directory;
    a line per point on stderr (the job's log: progress counted in values, not jobs).
    ``--cells STUDY``: a regime map's cells instead, to one NetCDF file, gathered and
    analysed in memory, no per-value file written (:mod:`cvbvs.pipeline.mapcells`)."""
    import json
    from pathlib import Path

    from .pipeline.jobs import BatchJob
    from .pipeline.pointfile import stored_point, write_point_npz

    _writable(args.output, directory=not args.cells)
    job = BatchJob.from_json(args.job)

    def run_batch(keep) -> list:
        """``keep(key, point's job, result, found)`` of each point, in run order."""
        start, n, kept = time.perf_counter(), len(job.points), []
        arrived = None  # the state a continuation brings to the next point
        for i, (key, point_job, result) in enumerate(job.run(), 1):
            found = _several_starts(result, job.starts,
                                    arrived if result.continued_from is not None else None)
            kept.append(keep(key, point_job, result, found))
            arrived = result.final_state
            if not args.quiet:
                print(f"[{i}/{n}] {key}: {result.status} (kernel {result.wall_time:.2f} s, "
                      f"{time.perf_counter() - start:.1f} s so far)", file=sys.stderr,
                      flush=True)
        return kept

    if not args.cells:
        out = Path(args.output)
        out.mkdir(parents=True, exist_ok=True)
        run_batch(lambda key, point_job, result, found: write_point_npz(
            result, out / f"{key}.npz", job=point_job.to_json(), found=found))
        return 0
    from .pipeline.mapcells import write_map_cells

    study = json.loads(args.cells)
    # each point's record as its file would give it back, without the file
    records = run_batch(lambda key, point_job, result, found: stored_point(
        result, job=point_job.to_json(), found=found))
    write_map_cells(records, study["parameter"], study, args.output)
    return 0


def cmd_check(args) -> int:
    """Validate pipeline config files as the workflow will, without Snakemake."""
    from .pipeline.config import check_config, load_config

    files = args.configfile or ["config/config.yaml"]
    studies = check_config(load_config(files))
    n = sum(len(s.values) * len(s.omegas) for s in studies.values())
    print(f"{', '.join(map(str, files))}: valid; {len(studies)} studies, {n} values")
    return 0


def cmd_basin(args) -> int:
    """A basin-of-attraction slice (cvbvs.pipeline.basins) to a NetCDF file."""
    from .pipeline.basins import Basin, compute_basin
    from .pipeline.dataset import write_netcdf

    ds = compute_basin(Basin.from_json(args.job))
    write_netcdf(ds, args.output)
    return 0


def cmd_continue(args) -> int:
    """A continuation of periodic orbits (cvbvs.pipeline.orbits): its branch files and its
    bifurcation points into a folder."""
    from .pipeline.orbits import Continuation, OrbitJob, write_orbits

    _writable(args.output, directory=True)
    c = Continuation(args.name, OrbitJob.from_json(args.job))
    start = time.perf_counter()
    branches = c.job.run()
    write_orbits(c, branches, args.output)
    if not args.quiet:
        for i, (b, origin) in enumerate(branches):
            print(f"branch {i}: {len(b)} period-{b.periods} orbits, {len(b.points)} points, "
                  f"stopped: {b.stop_reason}" + (f", from point {origin}" if origin else ""),
                  file=sys.stderr)
        print(f"{time.perf_counter() - start:.1f} s; wrote {args.output}", file=sys.stderr)
    return 0


def cmd_profile(args) -> int:
    from .model.dimensionless import report
    from .model.system import assemble, linearise
    from .model.dimensionless import coefficients
    from .model.profile import builtin_profiles, describe_fields, load_profile

    if args.action == "list":
        print("\n".join(builtin_profiles()))
        return 0
    if args.action == "fields":
        print(describe_fields())
        return 0
    profile = load_profile(args.name)
    kwargs = _parse_sets(args.set)
    values = report(profile, **kwargs)
    lin = linearise(assemble(coefficients(profile, **kwargs)))
    print(profile.to_yaml())
    print("# dimensionless values implied")
    for key, value in values.items():
        print(f"{key:18s} {value:.6g}")
    print("# linearised about the static equilibrium (tau units)")
    for w, z, lam in zip(lin.frequencies, lin.damping_ratios, lin.eigenvalues):
        print(f"natural frequency {w:12.6g}   damped {abs(lam.imag):12.6g}   "
              f"damping ratio {z:.4g}")
    print(f"stable: {lin.stable}")
    return 0


def build_parser() -> argparse.ArgumentParser:
    from .solve.simulate import RunSettings

    parser = argparse.ArgumentParser(
        prog="cvbvs",
        description="Coupled vehicle-bridge vibration system (Zhou et al. 2016): simulate "
                    "one parameter point, or inspect a parameter profile.",
        formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)

    point = sub.add_parser(
        "point", help="simulate one parameter point and write a NetCDF file",
        description="Integrate one parameter point: discard the transient, then record one "
                    "Poincare sample per forcing period and a dense record, and write them "
                    "with the full provenance to a NetCDF file.",
        epilog=EPILOG, formatter_class=argparse.RawDescriptionHelpFormatter)
    point.add_argument("--profile", default="literal",
                       help="built-in profile name (see 'cvbvs profile list') or a YAML file "
                            "(default: literal)")
    point.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                       help="override a dimensionless parameter (see below)")
    defaults = RunSettings()  # the one home of the defaults (the pipeline's config agrees)
    point.add_argument("--transient", type=int, help="forcing periods discarded (default "
                       f"{defaults.transient_periods})")
    point.add_argument("--sampled", type=int, help="forcing periods sampled (default "
                       f"{defaults.sampled_periods})")
    point.add_argument("--steps-per-period", type=int, help="integration steps per period "
                       f"(default {defaults.steps_per_period})")
    point.add_argument("--dense-per-period", type=int, help="dense samples per period "
                       f"(default {defaults.dense_per_period})")
    point.add_argument("--method", choices=("etdrk4", "rk4"), help="integrator (default "
                       f"{defaults.method})")
    point.add_argument("--job", metavar="JSON",
                       help='the whole point as JSON: {"profile": ..., "overrides": {...}, '
                            '"settings": {...}} (what a sweep job passes; --set wins)')
    point.add_argument("-o", "--output", required=True,
                       help="file to write: NetCDF (.nc), or the light per-value format of "
                            "a sweep (.npz)")
    point.add_argument("-q", "--quiet", action="store_true", help="no progress bar or summary")
    point.set_defaults(func=cmd_point)

    batch = sub.add_parser(
        "batch", help="simulate a batch of points (a sweep job) into a directory of .npz",
        description="Integrate several points in one process, in the given order; with "
                    '"continuation": true each starts from the previous final state.')
    batch.add_argument("--job", metavar="JSON", required=True,
                       help='{"profile": ..., "options": {...}, "settings": {...}, '
                            '"continuation": false, "points": [{"key": ..., "overrides": '
                            '{...}}, ...]}')
    batch.add_argument("-o", "--output", required=True, help="directory for <key>.npz files")
    batch.add_argument("--cells", metavar="STUDY",
                       help="a regime map's cells: gather and analyse the batch and write what "
                            "the map reads of each value to the NetCDF file -o; STUDY: the "
                            "study's record (JSON, with its parameter and this omega)")
    batch.add_argument("-q", "--quiet", action="store_true", help="no per-point progress line on stderr")
    batch.set_defaults(func=cmd_batch)

    check = sub.add_parser("check-config", help="validate pipeline config files (as the "
                           "workflow reads them) without running anything")
    check.add_argument("configfile", nargs="*", help="config files, later ones win "
                       "(default: config/config.yaml)")
    check.set_defaults(func=cmd_check)

    basin = sub.add_parser(
        "basin", help="a basin-of-attraction slice at one point into a NetCDF file",
        description="Run a point's several starts, then a grid of starts over two state "
                    "coordinates, each classified by the attractor it reaches.")
    basin.add_argument("--job", metavar="JSON", required=True,
                       help="the slice as JSON (cvbvs.pipeline.basins.Basin.to_json)")
    basin.add_argument("-o", "--output", required=True, help="the NetCDF file to write")
    basin.set_defaults(func=cmd_basin)

    cont = sub.add_parser(
        "continue", help="continue periodic orbits: a NetCDF per branch and its points",
        description="Trace branches of periodic orbits with their Floquet multipliers and "
                    "locate their bifurcation points (cvbvs.continuation).")
    cont.add_argument("--name", required=True, help="the continuation's name (provenance)")
    cont.add_argument("--job", metavar="JSON", required=True,
                      help="the run as JSON (cvbvs.pipeline.orbits.OrbitJob.to_json)")
    cont.add_argument("-o", "--output", required=True, help="the folder to write")
    cont.add_argument("-q", "--quiet", action="store_true")
    cont.set_defaults(func=cmd_continue)

    prof = sub.add_parser("profile", help="list, show or describe parameter profiles")
    prof.add_argument("action", choices=("list", "show", "fields"))
    prof.add_argument("name", nargs="?", default="literal", help="profile for 'show'")
    prof.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                      help="override a dimensionless parameter before showing")
    prof.set_defaults(func=cmd_profile)
    return parser


def main(argv: list[str] | None = None) -> int:
    """Run a command; a bad input or an output that cannot be written ends in one line
    ``cvbvs <command>: <what is wrong>`` and exit status 2, not a traceback."""
    import os

    from .model.profile import ProfileError
    from .model.yamlfile import YamlFileError
    from .pipeline.config import ConfigError
    from .pipeline.output import OutputError  # (not .dataset: 12 ms of every job's start-up)
    from .pipeline.jobs import JobError

    args = build_parser().parse_args(argv)
    try:
        return args.func(args)
    except (ProfileError, JobError, ConfigError, YamlFileError, UsageError) as err:
        print(f"cvbvs {args.command}: {err}", file=sys.stderr)
        return 2
    except OutputError as err:
        print(f"cvbvs {args.command}: {err}", file=sys.stderr)
        return 1
    except BrokenPipeError:  # `cvbvs profile fields | head`: the reader has had enough
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())  # no second error when Python flushes stdout
        return 0


if __name__ == "__main__":
    sys.exit(main())
