"""Tables 2-5 of Zhou et al. (2016): main frequency components per range of a swept parameter.

* :func:`merge_ranges` turns per-value component labels (from
  :func:`cvbvs.analysis.spectrum.frequency_components`, via
  :func:`cvbvs.analysis.study.analyse_study`) into ranges of consecutive values sharing one
  label, in the paper's format
  ("2.945 <= kbN <= 20.615", then "20.615 < kbN <= 50.065", ...).
* :func:`write_csv`, :func:`to_markdown`: our rows.
* :func:`parse_paper_tables`: the paper's rows, from the transcription
  ``/work/shared/paper/tables.md`` (Tables 2-5: omega, range, components, confidence).
* :func:`comparison_markdown`: our rows beside the paper's, per omega.

Values are printed in the paper's units: the parameter divided by the table's scale (kbN in
1e10, mu and fp in 1e-2, dx as is).
"""

from __future__ import annotations

import csv
import re
from dataclasses import asdict, dataclass, field
from itertools import zip_longest
from pathlib import Path

import numpy as np

from ..paper.vocabulary import DISPLAY_SCALE, TABLE_STUDIES, TEXT_SYMBOLS

#: The transcription of the paper's Tables 1-5 (shared/paper/tables.md), shipped with the package
PAPER_TABLES = Path(__file__).resolve().parents[1] / "paper" / "paper_tables.md"

#: table number -> (study parameter, symbol in the paper, scale of the printed values)
TABLES: dict[int, tuple[str, str, float]] = {
    n: (p, TEXT_SYMBOLS[p], DISPLAY_SCALE[p]) for n, p in TABLE_STUDIES.items()}
PARAMETER_TABLE = {v[0]: k for k, v in TABLES.items()}


def _fmt(v: float) -> str:
    return f"{v:.6g}".replace("-", "−")


# --- our rows ---------------------------------------------------------------------------------


@dataclass
class Range:
    omega: float
    first: float  #: first swept value of the run (paper units)
    last: float  #: last swept value of the run (paper units)
    n_values: int
    components: str  #: the shared label
    motions: str  #: the motion labels met in the run, with counts ("period-1 x12, chaotic x3")
    range_text: str  #: paper format
    paper_rows: str = ""  #: indices of the paper's rows overlapping this range (comparison)

    def to_dict(self) -> dict:
        return asdict(self)


def merge_ranges(values, labels, *, omega: float = np.nan, symbol: str = "p",
                 scale: float = 1.0, motions=None) -> list[Range]:
    """Merge consecutive values with the same label into ranges.

    values: the swept values (sorted; any units, divided by ``scale`` for printing).
    labels: one component label (string) per value.
    motions: optional motion label per value, summarised per range.

    Range texts follow the paper: the first range "a <= p <= b" (its first and last values),
    each later one "b < p <= c" (from the previous range's last value to its own last value).
    """
    v = np.asarray(values, dtype=float) / scale
    labels = list(labels)
    if v.size != len(labels):
        raise ValueError("one label per value")
    motions = list(motions) if motions is not None else [""] * len(labels)
    out: list[Range] = []
    start = 0
    for i in range(1, len(labels) + 1):
        if i == len(labels) or labels[i] != labels[start]:
            run = motions[start:i]
            counts: dict[str, int] = {}
            for m in run:
                if m:
                    counts[m] = counts.get(m, 0) + 1
            summary = ", ".join(f"{m} x{c}" for m, c in counts.items())
            first, last = float(v[start]), float(v[i - 1])
            if not out:
                text = f"{_fmt(first)} ≤ {symbol} ≤ {_fmt(last)}"
            else:
                text = f"{_fmt(out[-1].last)} < {symbol} ≤ {_fmt(last)}"
            out.append(Range(float(omega), first, last, i - start, labels[start], summary, text))
            start = i
    return out


def study_ranges(analysis, parameter: str | None = None, omega: float | None = None
                 ) -> list[Range]:
    """Ranges of one analysed study dataset (from :func:`cvbvs.analysis.study.analyse_study`)."""
    parameter = parameter or analysis.attrs["parameter"]
    omega = float(analysis.attrs.get("omega", np.nan)) if omega is None else omega
    table = PARAMETER_TABLE.get(parameter)
    symbol, scale = (TABLES[table][1], TABLES[table][2]) if table else (parameter, 1.0)
    return merge_ranges(analysis[parameter].values, [str(s) for s in
                        analysis["main_components"].values], omega=omega, symbol=symbol,
                        scale=scale, motions=[str(s) for s in analysis["motion_label"].values])


CSV_FIELDS = ["omega", "range_text", "first", "last", "n_values", "components", "motions",
              "paper_rows"]


def write_csv(rows: list[Range], path) -> Path:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "w", newline="", encoding="utf-8") as fh:
        w = csv.DictWriter(fh, fieldnames=CSV_FIELDS)
        w.writeheader()
        for r in rows:
            w.writerow({k: getattr(r, k) for k in CSV_FIELDS})
    return path


_UNESCAPED_PIPE = re.compile(r"(?<!\\)\|")
_RULE = {"l": ":---", "r": "---:", "c": ":---:"}


def _md_cell(s) -> str:
    """A cell as given, except that a literal pipe (which would split it) is escaped and a
    newline becomes a space."""
    return _UNESCAPED_PIPE.sub(r"\\|", str(s).replace("\n", " "))


def markdown_table(headers, rows, align: str | None = None) -> str:
    """The project's one Markdown (pipe) table writer -- the tables here and the book's
    fragments (through :func:`cvbvs.report.fmt.table`): cells as given, unpadded (the book's
    sources stay diffable), ``align`` one of l, r, c per column (default: left)."""
    align = align or "l" * len(headers)
    lines = ["| " + " | ".join(_md_cell(h) for h in headers) + " |",
             "| " + " | ".join(_RULE[a] for a in align) + " |"]
    lines += ["| " + " | ".join(_md_cell(x) for x in r) + " |" for r in rows]
    return "\n".join(lines) + "\n"


def to_markdown(rows: list[Range], title: str = "") -> str:
    head = f"### {title}\n\n" if title else ""
    return head + markdown_table(
        ["ω", "Range", "Main frequency components", "Motions (count)"],
        [[f"{r.omega:g}", r.range_text, r.components, r.motions] for r in rows])


# --- the paper's rows -------------------------------------------------------------------------


@dataclass
class PaperRow:
    table: int
    index: int
    omega: float
    range_text: str
    low: float  #: the real value: the printed bound times the table's scale
    high: float
    low_inclusive: bool
    high_inclusive: bool
    components: list = field(default_factory=list)  #: names as printed, e.g. ["f/3", "7f/5"]
    sic: list = field(default_factory=list)  #: the transcriber's [sic: ...] notes
    extras: list = field(default_factory=list)  #: "frequency demultiplication", "etc.", ...
    components_text: str = ""
    regime: str = ""  #: the transcriber's implied regime
    confidence: str = ""

    def contains(self, v: float) -> bool:
        lo = v >= self.low if self.low_inclusive else v > self.low
        hi = v <= self.high if self.high_inclusive else v < self.high
        return bool(lo and hi)

    def overlaps(self, a: float, b: float) -> bool:
        return bool(a <= self.high and b >= self.low)


_NUM = r"[−\-]?\d+(?:\.\d+)?"
_RANGE = re.compile(rf"^\s*({_NUM})\s*(≤|<)\s*(.+?)\s*(≤|<)\s*({_NUM})\s*$")
_EXTRAS = ("and frequency demultiplication", "and continuous frequency", "etc.", "etc", "…")


def _num(s: str) -> float:
    return float(s.replace("−", "-"))


def parse_range(text: str) -> tuple[float, float, bool, bool, str]:
    """"20.615 < kbN ≤ 50.065" -> (20.615, 50.065, False, True, "kbN")."""
    m = _RANGE.match(text)
    if not m:
        raise ValueError(f"not a range: {text!r}")
    return _num(m[1]), _num(m[5]), m[2] == "≤", m[4] == "≤", m[3]


def parse_components(text: str) -> tuple[list[str], list[str], list[str]]:
    """A printed list -> (components, sic notes, extras)."""
    sic = re.findall(r"\[sic:?\s*([^\]]*)\]", text)
    s = re.sub(r"\[sic[^\]]*\]", "", text).strip()
    extras = []
    for e in _EXTRAS:
        if e in s:
            extras.append(e.replace("and ", "").rstrip(".") if e.startswith("and") else "etc.")
            s = s.replace(e, "")
    names = []
    for item in s.split(","):
        item = item.strip().rstrip(".").strip()
        if not item:
            continue
        if not re.fullmatch(r"\d*f(?:/\d+)?", item):
            raise ValueError(f"cannot read component {item!r} in {text!r}")
        names.append(item)
    return names, [x.strip() for x in sic], sorted(set(extras), key=extras.index)


def parse_paper_tables(path=PAPER_TABLES) -> dict[int, list[PaperRow]]:
    """Rows of Tables 2-5 from the Markdown transcription (one Markdown table per section)."""
    text = Path(path).read_text(encoding="utf-8")
    out: dict[int, list[PaperRow]] = {}
    table = None
    for line in text.splitlines():
        h = re.match(r"^##\s+Table\s+(\d+)", line)
        if h:
            table = int(h[1])
            continue
        if table not in TABLES or not re.match(r"^\|\s*\d+\s*\|", line):
            continue
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        index, omega, rng, comps = int(cells[0]), float(cells[1]), cells[2], cells[3]
        regime = cells[4] if len(cells) > 4 else ""
        conf = re.sub(r"[*]", "", cells[-1]).split()[0] if len(cells) > 5 else ""
        lo, hi, loi, hii, _ = parse_range(rng)
        scale = TABLES[table][2]
        names, sic, extras = parse_components(comps)
        out.setdefault(table, []).append(PaperRow(
            table=table, index=index, omega=omega, range_text=rng, low=lo * scale,
            high=hi * scale, low_inclusive=loi, high_inclusive=hii, components=names, sic=sic,
            extras=extras, components_text=comps, regime=regime, confidence=conf))
    return out


# --- side by side -----------------------------------------------------------------------------


def annotate_overlaps(rows: list[Range], paper: list[PaperRow], scale: float) -> None:
    """Fill ``paper_rows`` of each of our rows with the paper rows (same omega) it overlaps."""
    for r in rows:
        hits = [p.index for p in paper if abs(p.omega - r.omega) < 1e-9
                and p.overlaps(r.first * scale, r.last * scale)]
        r.paper_rows = ", ".join(f"#{i}" for i in hits)


def comparison_markdown(rows: list[Range], paper: list[PaperRow], table: int) -> str:
    """Our rows beside the paper's, one block per omega (rows paired in order)."""
    _, symbol, scale = TABLES[table]
    annotate_overlaps(rows, paper, scale)
    omegas = sorted({r.omega for r in rows} | {p.omega for p in paper})
    table_rows = []
    for om in omegas:
        ours = [r for r in rows if abs(r.omega - om) < 1e-9]
        theirs = [p for p in paper if abs(p.omega - om) < 1e-9]
        for a, b in zip_longest(ours, theirs):
            left = [a.range_text, a.components, a.motions, a.paper_rows] if a else [""] * 4
            right = ([b.index, b.range_text, b.components_text, b.confidence] if b
                     else [""] * 4)
            table_rows.append([f"{om:g}", *left, *right])
    return f"### Table {table}: ours beside the paper's\n\n" + markdown_table(
        ["ω", "Our range", "Our components", "Our motions", "Paper rows overlapped",
         "Paper #", "Paper range", "Paper components", "Conf."], table_rows)


def write_table(analyses, table: int, outdir, *, paper_path=PAPER_TABLES,
                stem: str | None = None) -> dict[str, Path]:
    """Our Table ``table`` (2-5) from the analysed study datasets of its omegas.

    Writes ``<stem>.csv``, ``<stem>.md`` (ours) and ``<stem>-comparison.md`` (beside the
    paper's rows, when the transcription exists); returns their paths.
    """
    parameter, symbol, scale = TABLES[table]
    rows: list[Range] = []
    for a in sorted(analyses, key=lambda a: float(a.attrs.get("omega", np.nan))):
        if a.attrs.get("parameter", parameter) != parameter:
            raise ValueError(f"Table {table} is a {parameter} study, got "
                             f"{a.attrs.get('parameter')}")
        rows += study_ranges(a, parameter)
    outdir = Path(outdir)
    outdir.mkdir(parents=True, exist_ok=True)
    stem = stem or f"table{table}"
    paper = parse_paper_tables(paper_path).get(table, []) if Path(paper_path).exists() else []
    annotate_overlaps(rows, paper, scale)
    out = {"csv": write_csv(rows, outdir / f"{stem}.csv")}
    md = outdir / f"{stem}.md"
    md.write_text(to_markdown(rows, f"Table {table}: main frequency components ({symbol})"),
                  encoding="utf-8")
    out["markdown"] = md
    if paper:
        cmp = outdir / f"{stem}-comparison.md"
        cmp.write_text(comparison_markdown(rows, paper, table), encoding="utf-8")
        out["comparison"] = cmp
    return out
