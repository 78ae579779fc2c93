"""Proof that the paper-facts refactor changed nothing: compare two results folders.

    python benchmarks/compare_paper_run.py BASELINE/results NEW/results

Compares, without sharing any cvbvs code:

- ``tables/*``: byte for byte;
- ``analysed/**/*.nc``: every variable's values and every attribute, bit for bit (NaN equal
  to NaN), except the wall-clock ``kernel_seconds`` attribute;
- ``book/src`` (the generated book sources): text identical, except the two intended changes
  of the one-spelling vocabulary, which are counted and reported -- the claims chapter's
  reasons spelled ``period\\_1`` (the claims' old underscore spelling, escaped) now read
  ``period-1``, and the hand-written ``claims.md`` names the new module paths;
- the claims' verdicts: the verdict of every claim in the old book's claims chapter against
  ``claims.json``.

Prints ``RESULT key=value ...`` and exits 1 on any other difference.
"""

from __future__ import annotations

import json
import re
import sys
from pathlib import Path

import numpy as np

#: Hand-written pages this change edits (module paths in the text).
EDITED_PAGES = {"claims.md"}
OLD_SPELLING = re.compile(r"period\\_(\d+)|quasi\\_periodic")


def respell(text: str) -> str:
    return OLD_SPELLING.sub(lambda m: f"period-{m[1]}" if m[1] else "quasi-periodic", text)


def compare_tables(old: Path, new: Path) -> list[str]:
    bad = []
    for f in sorted((old / "tables").iterdir()):
        g = new / "tables" / f.name
        if not g.is_file() or g.read_bytes() != f.read_bytes():
            bad.append(f"tables/{f.name}")
    return bad


def _same(a, b) -> bool:
    a, b = np.asarray(a), np.asarray(b)
    if a.shape != b.shape or a.dtype != b.dtype:
        return False
    if a.dtype.kind == "f":
        return bool(np.array_equal(a, b, equal_nan=True))
    return bool(np.array_equal(a, b))


def compare_analysed(old: Path, new: Path) -> tuple[int, list[str]]:
    import netCDF4

    bad, n = [], 0
    for f in sorted((old / "analysed").rglob("*.nc")):
        rel = f.relative_to(old)
        n += 1
        with netCDF4.Dataset(f) as a, netCDF4.Dataset(new / rel) as b:
            ga = {k: a.getncattr(k) for k in a.ncattrs() if k != "kernel_seconds"}
            gb = {k: b.getncattr(k) for k in b.ncattrs() if k != "kernel_seconds"}
            if set(ga) != set(gb) or any(not _same(ga[k], gb[k]) for k in ga):
                bad.append(f"{rel}: global attributes")
            if set(a.variables) != set(b.variables):
                bad.append(f"{rel}: variables")
                continue
            for v in a.variables:
                va, vb = a.variables[v], b.variables[v]
                va.set_auto_maskandscale(False)
                vb.set_auto_maskandscale(False)
                attrs_a = {k: va.getncattr(k) for k in va.ncattrs()}
                attrs_b = {k: vb.getncattr(k) for k in vb.ncattrs()}
                if set(attrs_a) != set(attrs_b) or any(not _same(attrs_a[k], attrs_b[k])
                                                      for k in attrs_a):
                    bad.append(f"{rel}: {v} attributes")
                if not _same(va[...], vb[...]):
                    bad.append(f"{rel}: {v} values")
    return n, bad


def compare_book(old: Path, new: Path) -> tuple[int, int, list[str]]:
    src_a, src_b = old / "book" / "src", new / "book" / "src"
    files_a = {p.relative_to(src_a) for p in src_a.rglob("*") if p.is_file()}
    files_b = {p.relative_to(src_b) for p in src_b.rglob("*") if p.is_file()}
    bad = [f"only in one book: {p}" for p in sorted(files_a ^ files_b)]
    respelled = 0
    for rel in sorted(files_a & files_b):
        a, b = (src_a / rel).read_bytes(), (src_b / rel).read_bytes()
        if a == b:
            continue
        if str(rel) in EDITED_PAGES:
            continue
        ta, tb = a.decode("utf-8"), b.decode("utf-8")
        if respell(ta) == tb:
            respelled += len(OLD_SPELLING.findall(ta))
            continue
        bad.append(f"book/src/{rel}")
    return len(files_a), respelled, bad


def compare_verdicts(old: Path, new: Path) -> tuple[int, list[str]]:
    """The old book's verdict badge of each claim against claims.json."""
    text = (old / "book" / "src" / "_generated" / "claims.md").read_text(encoding="utf-8")
    shown = dict((cid.replace("\\", ""), verdict) for verdict, cid in re.findall(
        r"\{bdg-\w+\}`([a-z ]+)` \*\*([^*]+)\*\*", text))
    judged = json.loads((new / "claims.json").read_text(encoding="utf-8"))["verdicts"]
    bad = [cid for cid, v in shown.items() if judged.get(cid, {}).get("verdict") != v]
    bad += [cid for cid in judged if cid not in shown]
    return len(shown), bad


def main(argv=None) -> int:
    old, new = (Path(a) for a in (argv or sys.argv[1:]))
    tables = compare_tables(old, new)
    n_nc, analysed = compare_analysed(old, new)
    n_book, respelled, book = compare_book(old, new)
    n_claims, verdicts = compare_verdicts(old, new)
    for what, bad in (("tables", tables), ("analysed", analysed), ("book", book),
                      ("verdicts", verdicts)):
        for b in bad:
            print(f"DIFFERS {what}: {b}")
    print(f"RESULT tables_differing={len(tables)} analysed_files={n_nc} "
          f"analysed_differing={len(analysed)} book_files={n_book} "
          f"book_differing={len(book)} respelled_labels={respelled} "
          f"edited_pages={','.join(sorted(EDITED_PAGES))} claims={n_claims} "
          f"verdicts_differing={len(verdicts)}")
    return 1 if tables or analysed or book or verdicts else 0


if __name__ == "__main__":
    sys.exit(main())
