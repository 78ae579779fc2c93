"""Compare two results trees: is a refactoring behaviour-preserving?

    python benchmarks/compare_results.py RESULTS_A RESULTS_B

Every analysed dataset (``analysed/**/*.nc`` and ``maps/*.nc``) present in either tree: all
data variables and coordinates exactly (same dtype, shape and values, NaN equal to NaN), and
their attributes and the global attributes except :data:`VOLATILE_ATTRS`, which differ
between identical runs (wall time, the software's provenance).  Every table (``tables/*``)
byte for byte.  A file in one tree only is a difference.

Last line: ``RESULT identical_files=N differing=M``; the differences are listed above it.

An encoding change (issue 16's CF fixes) changes the files but must change no value:

    python benchmarks/compare_results.py A B --decoded --renamed time=sample

compares the decoded values (int64 -> int32 and a string coordinate stored as characters are
then the same values; the dtypes that changed are listed, not counted as differences),
after renaming A's dimensions and variables as stated, and skips the ``history`` attribute
that B adds.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

#: global attributes that differ between identical runs: wall time and provenance
VOLATILE_ATTRS = ("kernel_seconds", "versions", "git_commit")


def _same_array(a, b) -> bool:
    a, b = np.asarray(a), np.asarray(b)
    if a.dtype != b.dtype or a.shape != b.shape:
        return False
    if a.dtype.kind in "fc":
        return bool(np.array_equal(a, b, equal_nan=True))
    return bool(np.array_equal(a, b))


def _same_attrs(a: dict, b: dict, skip=()) -> list[str]:
    out = []
    for key in sorted(set(a) | set(b)):
        if key in skip:
            continue
        if key not in a or key not in b:
            out.append(f"attribute {key!r} in one file only")
        elif not isinstance(a[key], str) or not isinstance(b[key], str):
            if not _same_array(a[key], b[key]):  # numbers and arrays: NaN equals NaN
                out.append(f"attribute {key!r} differs")
        elif a[key] != b[key]:
            out.append(f"attribute {key!r} differs: {str(a[key])[:80]!r} vs {str(b[key])[:80]!r}")
    return out


#: what an encoding change may change in a variable's attributes (xarray moves these)
ENCODING_ATTRS = ("_FillValue", "_Encoding", "dtype")
NOTES: list[str] = []  #: dtype changes seen with --decoded (reported, not differences)


def _same_values(name: str, a, b) -> bool:
    """Decoded values equal, whatever the storage dtype (int64 vs int32, str vs chars)."""
    a, b = np.asarray(a), np.asarray(b)
    if a.dtype != b.dtype:
        NOTES.append(f"{name}: {a.dtype} -> {b.dtype}")
        if a.dtype.kind in "iu" and b.dtype.kind in "iu":
            return a.shape == b.shape and bool(np.array_equal(a, b))
        if a.dtype.kind in "OUS" and b.dtype.kind in "OUS":
            return a.shape == b.shape and [str(x) for x in a.ravel()] == \
                [str(x) for x in b.ravel()]
        return False
    return _same_array(a, b)


def compare_datasets(path_a: Path, path_b: Path, decoded: bool = False,
                     renamed: dict | None = None) -> list[str]:
    import xarray as xr

    with xr.open_dataset(path_a, decode_cf=decoded) as a, \
            xr.open_dataset(path_b, decode_cf=decoded) as b:
        if renamed:
            a = a.rename({k: v for k, v in renamed.items() if k in a.variables or k in a.dims})
        skip = VOLATILE_ATTRS + (("history",) if decoded else ())
        problems = _same_attrs(a.attrs, b.attrs, skip)
        for name in sorted(set(a.variables) | set(b.variables)):
            if name not in a.variables or name not in b.variables:
                problems.append(f"variable {name!r} in one file only")
                continue
            va, vb = a[name], b[name]
            if va.dims != vb.dims:
                problems.append(f"{name}: dims {va.dims} vs {vb.dims}")
            elif not (_same_values(name, va.values, vb.values) if decoded
                      else _same_array(va.values, vb.values)):
                problems.append(f"{name}: values differ")
            problems += [f"{name}: {p}" for p in _same_attrs(
                va.attrs, vb.attrs, ENCODING_ATTRS if decoded else ())]
    return problems


def files(root: Path) -> dict[str, Path]:
    found = {}
    for pattern in ("analysed/**/*.nc", "maps/*.nc", "tables/*"):
        for p in root.glob(pattern):
            if p.is_file():
                found[str(p.relative_to(root))] = p
    return found


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("a", type=Path)
    ap.add_argument("b", type=Path)
    ap.add_argument("--decoded", action="store_true",
                    help="compare decoded values: an encoding change (dtype, storage) is no "
                         "difference")
    ap.add_argument("--renamed", action="append", default=[], metavar="OLD=NEW",
                    help="a dimension or variable of A called NEW in B")
    args = ap.parse_args(argv)
    renamed = dict(item.split("=", 1) for item in args.renamed)
    fa, fb = files(args.a), files(args.b)
    identical, differing = 0, 0
    for rel in sorted(set(fa) | set(fb)):
        if rel not in fa or rel not in fb:
            problems = [f"only in {args.a if rel in fa else args.b}"]
        elif rel.endswith(".nc"):
            problems = compare_datasets(fa[rel], fb[rel], args.decoded, renamed)
        else:
            problems = [] if fa[rel].read_bytes() == fb[rel].read_bytes() else ["bytes differ"]
        if problems:
            differing += 1
            print(f"DIFFERS {rel}:")
            for p in problems:
                print(f"    {p}")
        else:
            identical += 1
    for note in sorted(set(NOTES)):
        print(f"dtype changed (same values): {note}")
    print(f"RESULT identical_files={identical} differing={differing}")
    return 1 if differing or not identical else 0


if __name__ == "__main__":
    sys.exit(main())
