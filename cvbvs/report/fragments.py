"""results/ -> Markdown fragments of the replicated paper.  No simulation, no plotting.

:class:`BookData` gathers what the pipeline wrote (``results/book/parameters.json``, the
analysed datasets of the configured studies, the tables, the figures) and evaluates the
paper's claims on it; each ``*_md`` function below returns one fragment (Markdown with every
number filled in) and :func:`substitutions` the numbers the hand-written chapters quote.
Everything adapts to the studies present: a fragment about a study, figure or table that
does not exist says so instead of referring to it.

Studies are grouped by their swept parameter (one chapter each).  In a group, the
*primary* study is the one named like the parameter (``kbN``) or else the first that is not
an ``examples-`` study; the paper's claims are judged on the primary studies.  Other
non-example studies of the same parameter are *variants* (another profile, say): their
motion counts and verdicts are shown beside the primary's.
"""

from __future__ import annotations

import json
import math
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Mapping

import numpy as np

from ..claims import (AGREE_FRACTION, COORDINATES, DISAGREE_FRACTION, DISPLAY_SCALE, SECTIONS,
                      SWEEP_RANGES, VERDICTS, evaluate_all, load_claims)
from ..dataset import format_number
from ..profile import OPTIONS
from .fmt import esc, label_text, num, pct, power, scaled, slug, table

#: The paper's parameter studies and their section, table and symbol.
PAPER_STUDIES = {
    "kbN": {"section": "3.2", "table": 2, "symbol": "kbN", "title": "Nonlinear support stiffness"},
    "mu": {"section": "3.3", "table": 3, "symbol": "μ", "title": "Mass ratio"},
    "fp": {"section": "3.4", "table": 4, "symbol": "fp", "title": "Excitation amplitude"},
    "dx": {"section": "3.5", "table": 5, "symbol": "Δx", "title": "Relative position"},
}
CONVERGENCE_PARAMETER = "n_modes"
SYMBOLS = {"kbN": "kbN", "kbL": "kbL", "mu": "μ", "fp": "fp", "f0": "f0", "b": "b",
           "x0": "x0", "dx": "Δx", "n_modes": "n", "omega": "ω"}
#: Display order of the motion labels in count tables.
LABEL_ORDER = ([f"period-{k}" for k in range(1, 13)]
               + ["quasi-periodic", "chaotic", "transient", "undecided", "unbounded"])
VERDICT_MARK = {"agrees": "{bdg-success}`agrees`", "partly": "{bdg-warning}`partly`",
                "disagrees": "{bdg-danger}`disagrees`",
                "not testable": "{bdg-muted}`not testable`"}
SECTION_TITLES = {"abstract": "Abstract", "3.1": "Section 3.1: convergence",
                  "3.2": "Section 3.2: kbN", "3.3": "Section 3.3: μ",
                  "3.4": "Section 3.4: fp", "3.5": "Section 3.5: Δx", "4": "Conclusions"}
#: Variables the fragments read; the big Poincare and dense records are not loaded.
KEEP_VARIABLES = ("motion", "motion_label", "motion_kind", "lyapunov_per_period",
                  "lyapunov_converged", "lyapunov_ci_low", "lyapunov_ci_high",
                  "lyapunov_tolerance_met", "main_components", "status", "displacement_max",
                  "displacement_min", "yb_midspan", "yb_vehicle", "yb_exciter", "omega_tau",
                  "classification_reason")


def scale_of(parameter: str) -> float:
    return DISPLAY_SCALE.get(parameter, 1.0)


def unit_note(parameter: str) -> str:
    s = scale_of(parameter)
    return "" if s == 1.0 else f" (×{power(s)})"


def nb(text: str) -> str:
    """Non-breaking hyphens: a motion label stays on one line in a table."""
    return str(text).replace("-", "\u2011")


def paper_range(parameter: str, lo: float, hi: float) -> str:
    """A swept range in the paper's display unit: '[2.945, 206.15] × 10¹⁰'."""
    sc = scale_of(parameter)
    inner = f"[{scaled(lo, sc, 6)}, {scaled(hi, sc, 6)}]"
    return inner if sc == 1.0 else f"{inner} × {power(sc)}"


def sort_labels(labels) -> list[str]:
    rank = {k: i for i, k in enumerate(LABEL_ORDER)}
    return sorted(set(labels), key=lambda s: (rank.get(s, len(rank)), s))


def load_analysed(path: Path, extra: tuple = ()):
    import xarray as xr

    with xr.open_dataset(path) as ds:
        keep = [v for v in KEEP_VARIABLES + tuple(extra) if v in ds.variables]
        out = ds[keep].load()
    out.attrs = dict(ds.attrs)
    return out


# --------------------------------------------------------------------------- the data
@dataclass
class StudyData:
    name: str
    record: dict  #: parameters.json's entry
    datasets: dict = field(default_factory=dict)  #: omega -> analysed dataset

    @property
    def parameter(self) -> str:
        return self.record["parameter"]

    @property
    def is_example(self) -> bool:
        return self.name.startswith("examples-")

    @property
    def profile(self) -> str:
        return self.record["profile_name"]

    def omegas(self) -> list[float]:
        return [w for w in self.record["omegas"] if w in self.datasets]


class BookData:
    """Everything the book reports, read from a results folder."""

    def __init__(self, results: str | Path, parameters: str | Path | None = None):
        self.results = Path(results)
        ppath = Path(parameters) if parameters else self.results / "book" / "parameters.json"
        self.params = json.loads(ppath.read_text(encoding="utf-8"))
        self.studies: dict[str, StudyData] = {}
        self.missing: list[str] = []
        #: regime maps (name -> results/maps/<name>.nc) and continuation sweeps (name ->
        #: omega -> analysed dataset): the chapter "Where the dynamics live", not the
        #: paper's chapters or claims
        self.maps: dict[str, Path] = {}
        self.continuations: dict[str, dict[float, Any]] = {}
        for name, rec in self.params["studies"].items():
            if rec.get("map"):
                path = self.results / "maps" / f"{name}.nc"
                if path.is_file():
                    self.maps[name] = path
                else:
                    self.missing.append(str(path))
                continue
            if rec.get("continuation"):
                for w in rec["omegas"]:
                    path = self.results / "analysed" / name / f"omega{format_number(w)}.nc"
                    if path.is_file():
                        self.continuations.setdefault(name, {})[w] = load_analysed(
                            path, extra=("poincare_displacement",))
                    else:
                        self.missing.append(str(path))
                continue
            sd = StudyData(name, rec)
            for w in rec["omegas"]:
                path = self.results / "analysed" / name / f"omega{format_number(w)}.nc"
                if path.is_file():
                    sd.datasets[w] = load_analysed(path)
                else:
                    self.missing.append(str(path))
            if sd.datasets:
                self.studies[name] = sd
        self.figures = self._figures()
        self.claims = load_claims()
        self.claims_by_id = {c["id"]: c for c in self.claims}
        self.verdicts = {r["id"]: r for r in evaluate_all(self.primary_datasets(), self.claims)}
        self.variant_verdicts = {}
        for v in self.variants():
            if v.parameter not in COORDINATES.values():
                continue
            datasets = [ds for s in self.primaries().values() if s.parameter != v.parameter
                        and s.parameter in COORDINATES.values()
                        for ds in s.datasets.values()] + list(v.datasets.values())
            self.variant_verdicts[v.name] = {r["id"]: r for r in evaluate_all(datasets,
                                                                              self.claims)}

    # --- grouping
    def groups(self) -> dict[str, list[StudyData]]:
        """Swept parameter -> its studies, in config order."""
        out: dict[str, list[StudyData]] = {}
        for s in self.studies.values():
            out.setdefault(s.parameter, []).append(s)
        return out

    def primaries(self) -> dict[str, StudyData]:
        out = {}
        for parameter, studies in self.groups().items():
            named = [s for s in studies if s.name == parameter]
            rest = [s for s in studies if not s.is_example]
            if named or rest:
                out[parameter] = (named or rest)[0]
        return out

    def variants(self) -> list[StudyData]:
        prim = {s.name for s in self.primaries().values()}
        return [s for s in self.studies.values() if not s.is_example and s.name not in prim]

    def primary_datasets(self) -> list:
        """The datasets the claims are judged on (parameters the paper's claims use)."""
        return [ds for p, s in self.primaries().items() if p in COORDINATES.values()
                for ds in s.datasets.values()]

    def chapter_of_study(self, name: str) -> str | None:
        s = self.studies.get(name)
        if s is None:
            return None
        return "convergence" if s.parameter == CONVERGENCE_PARAMETER else s.parameter

    # --- figures
    def _figures(self) -> list[str]:
        """Figures whose every input is a configured, analysed study and whose PNG exists."""
        try:
            from ..plots.registry import PAPER_FIGURES
        except ImportError:
            return []
        names = []
        for name, spec in PAPER_FIGURES.items():
            ok = all(s in self.studies and float(w) in self.studies[s].datasets
                     for s, w in spec["inputs"])
            if ok and (self.results / "figures" / f"{name}.png").is_file():
                names.append(name)
        return names

    def figure_specs(self) -> dict[str, dict]:
        from ..plots.registry import PAPER_FIGURES

        return {n: PAPER_FIGURES[n] for n in self.figures}

    def figures_of_chapter(self, chapter: str) -> list[str]:
        specs = self.figure_specs()
        return [n for n in self.figures
                if self.chapter_of_study(specs[n]["inputs"][0][0]) == chapter]

    def chapters(self) -> list[str]:
        """Chapter keys present, in the paper's order: 'convergence', kbN, mu, fp, dx, then
        any other swept parameter in config order."""
        keys = []
        for parameter in self.groups():
            key = "convergence" if parameter == CONVERGENCE_PARAMETER else parameter
            if key not in keys:
                keys.append(key)
        order = ["convergence", *PAPER_STUDIES]
        return sorted(keys, key=lambda k: (order.index(k) if k in order else len(order),
                                           keys.index(k)))

    def table_files(self, parameter: str) -> dict[str, Path]:
        info = PAPER_STUDIES.get(parameter)
        if not info or parameter not in self.primaries():
            return {}
        n = info["table"]
        out = {}
        for kind, fname in (("ours", f"table{n}.md"), ("comparison", f"table{n}-comparison.md")):
            p = self.results / "tables" / fname
            if p.is_file():
                out[kind] = p
        return out

    def profile(self, name: str) -> dict:
        return self.params["profiles"][name]

    def reference_study(self) -> dict | None:
        ref = self.params.get("reference")
        return self.params["studies"].get(ref["study"]) if ref else None


# --------------------------------------------------------------------------- helpers
def motion_labels(ds) -> list[str]:
    return [str(s) for s in np.atleast_1d(ds["motion_label"].values)]


def motion_counts(ds) -> Counter:
    return Counter(motion_labels(ds))


def counts_text(counts: Mapping[str, int]) -> str:
    return ", ".join(f"{k} ×{counts[k]}" for k in sort_labels(counts)) or "none"


def coordinate_values(ds, parameter: str) -> np.ndarray:
    return np.asarray(ds[parameter].values, dtype=float)


def range_text(parameter: str, first: float, last: float, n: int) -> str:
    s = scale_of(parameter)
    if n == 1:
        return f"{scaled(first, s)}{unit_note(parameter)}"
    return f"{scaled(first, s)} … {scaled(last, s)}{unit_note(parameter)}, {n} values"


def fixed_text(fixed: Mapping[str, Any]) -> str:
    if not fixed:
        return "profile values"
    return ", ".join(f"{SYMBOLS.get(k, k)} = {num(v)}" for k, v in fixed.items())


def study_row(s: StudyData) -> list[str]:
    r = s.record
    return [f"`{s.name}`", f"`{s.profile}`", SYMBOLS.get(s.parameter, s.parameter),
            range_text(s.parameter, r["first"], r["last"], r["n_values"]),
            ", ".join(num(w) for w in s.omegas()), fixed_text(r["fixed"])]


def study_table(studies: list[StudyData]) -> str:
    return table(["study", "profile", "swept", "grid", "ω", "fixed"],
                 [study_row(s) for s in studies])


def lyapunov_stats(ds) -> dict[str, float]:
    if "lyapunov_per_period" not in ds:
        return {}
    lam = np.asarray(ds["lyapunov_per_period"].values, dtype=float)
    fin = lam[np.isfinite(lam)]
    if fin.size == 0:
        return {}
    conv = (np.asarray(ds["lyapunov_converged"].values) == 1).sum() \
        if "lyapunov_converged" in ds else None
    met = (np.asarray(ds["lyapunov_tolerance_met"].values) == 1).sum() \
        if "lyapunov_tolerance_met" in ds else None
    return {"min": float(fin.min()), "median": float(np.median(fin)), "max": float(fin.max()),
            "positive": int((fin > 0).sum()), "n": int(fin.size),
            "converged": None if conv is None else int(conv),
            "tolerance_met": None if met is None else int(met)}


def amplitude(ds, var: str) -> np.ndarray:
    """Peak-to-peak displacement per swept value: a dof or a time series (yb_exciter ...)."""
    if var in ds.data_vars:
        v = ds[var]
        other = list(v.dims[1:])  # the first dimension is the swept parameter
        return np.asarray((v.max(dim=other) - v.min(dim=other)).values, dtype=float)
    return np.asarray((ds["displacement_max"].sel(dof=var)
                       - ds["displacement_min"].sel(dof=var)).values, dtype=float)


def figure_md(name: str, caption: str, prefix: str = "Ours") -> str:
    return (f"```{{figure}} /figures/{name}.png\n:name: fig-{slug(name)}\n:width: 100%\n"
            f":alt: {esc(caption)}\n\n{prefix}: {esc(caption)} (`{name}`)\n```\n")


def figure_ref(name: str) -> str:
    return f"{{numref}}`fig-{slug(name)}`"


def claim_ref(cid: str) -> str:
    """A link to the claim in the claims chapter (non-breaking hyphens keep the id whole)."""
    return f"{{ref}}`{cid.replace('-', chr(0x2011))} <claim-{slug(cid)}>`"


def strip_heading(text: str) -> str:
    lines = [ln for ln in text.splitlines() if not ln.lstrip().startswith("#")]
    return "\n".join(lines).strip() + "\n"


def claim_target(c: Mapping[str, Any]) -> str:
    """What a claim asserts, in a few words: 'chaotic for 5.89 < kbN < 17.67 (×10¹⁰)'."""
    motion = c.get("motion")
    if isinstance(motion, list):
        what = " / ".join(label_text(m) for m in motion)
    else:
        what = label_text(motion) if motion else ""
    study = c["study"]
    if c["kind"] in ("interval", "point") and study in SWEEP_RANGES:
        s = scale_of(study)
        sym = SYMBOLS.get(study, study)
        lo, hi = scaled(c["lower"], s), scaled(c["upper"], s)
        if c["kind"] == "point":
            where = f"{sym} = {lo}"
        else:
            b = c.get("bounds")
            end = c.get("open_end")
            left = "<" if b == "open" or (b == "half-open" and end == "lower") else "≤"
            right = "<" if b == "open" or (b == "half-open" and end == "upper") else "≤"
            where = f"{lo} {left} {sym} {right} {hi}"
        return f"{what} at {where}{unit_note(study)}"
    return what or c["kind"]


def _detail_value(v: Any) -> str:
    if isinstance(v, float):
        return num(v)
    if isinstance(v, list):
        return ", ".join(label_text(x) if isinstance(x, str) else num(x) for x in v[:8]) \
            + (" …" if len(v) > 8 else "") if v else "none"
    if isinstance(v, str):
        return label_text(v)
    return num(v) if isinstance(v, (int, float)) else str(v)


def result_text(r: Mapping[str, Any]) -> str:
    """Our result for one claim, in words."""
    if r["kind"] in ("interval", "point"):
        if not r.get("n_values"):
            return "no grid value to compare"
        counts = Counter(label_text(s) for s in r.get("labels", []))
        text = counts_text(counts)
        if r["kind"] == "point" and r.get("nearest") is not None:
            return f"nearest grid value {num(r['nearest'], 6)}: {text}"
        extra = ""
        if r.get("excluded"):
            extra = f"; {len(r['excluded'])} named exception(s) left out"
        return f"{text} over {r['n_values']} grid value(s){extra}"
    parts = []
    for key, d in (r.get("details") or {}).items():
        if isinstance(d, Mapping):
            kv = ", ".join(f"{k.replace('_', ' ')} = {_detail_value(v)}" for k, v in d.items()
                           if k != "verdict")
            parts.append(f"{key}: {kv}" + (f" ({d['verdict']})" if "verdict" in d else ""))
        else:
            parts.append(f"{key}: {_detail_value(d)}")
    return "; ".join(parts) if parts else "–"


def _stop(text: str) -> str:
    """A sentence with exactly one final full stop."""
    text = str(text).strip()
    return text if text.endswith((".", "?", "!")) else text + "."


def why_text(c: Mapping[str, Any], r: Mapping[str, Any]) -> str:
    bits = [str(r.get("reason") or "")]
    if c["kind"] in ("trend", "general") and c.get("how") and r["verdict"] != "not testable":
        bits.insert(0, f"test: {c['how']}")
    return "; ".join(b for b in bits if b)


# --------------------------------------------------------------------------- parameters
SI_ORDER = ("beam", "vehicle", "load", "geometry")


def unit_text(unit: str) -> str:
    """SI units as printed: N/m^2 -> N/m², N s/m -> N·s/m, 1 -> – (dimensionless)."""
    if unit == "1":
        return "–"
    return (unit.replace("^2", "²").replace("^3", "³").replace("^4", "⁴")
            .replace(" s", "·s"))


def distinct_profiles(data: BookData, key) -> list[str]:
    """Profile labels, the first of each group with equal ``key(record)``."""
    seen, out = [], []
    for name, rec in data.params["profiles"].items():
        k = json.dumps(key(rec), sort_keys=True)
        if k not in seen:
            seen.append(k)
            out.append(name)
    return out


def table1_md(data: BookData) -> str:
    """Table 1 (SI) of the literal profile, with the other profiles' values where they differ."""
    names = distinct_profiles(data, lambda r: r["table1"])
    ref = data.profile(names[0])
    others = names[1:]
    rows = []
    for section in SI_ORDER:
        for key, item in ref["table1"][section].items():
            row = [section, f"`{key}`", esc(item["meaning"]), num(item["value"]),
                   esc(unit_text(item["unit"]))]
            for o in others:
                v = data.profile(o)["table1"][section][key]["value"]
                row.append("same" if v == item["value"] else f"**{num(v)}**")
            rows.append(row)
    headers = ["group", "field", "meaning", f"`{names[0]}`", "unit"] + [f"`{o}`" for o in others]
    return table(headers, rows, "lllrl" + "r" * len(others))


DIMENSIONLESS_ROWS = [
    ("Omega_rad_s", "Ω = √(EI/ρA)/L²", "time scale, rad/s"),
    ("kbL", "kb1 L⁴/(EI)", "linear foundation"),
    ("kbN", "kb2 L⁶/(EI)", "cubic foundation (Eq. 8)"),
    ("mu", "m2/(ρAL)", "mass ratio μ (Eq. 8)"),
    ("mu1", "m1/(ρAL)", "unsprung mass ratio"),
    ("fp", "Fp/(ρAL²Ω²)", "excitation amplitude (Eq. 8)"),
    ("f0", "F0/(ρAL²Ω²)", "mean excitation"),
    ("omega_of_omega0", "2π ω0/Ω", "ω of Table 1's exciter frequency ω0 (Eq. 5)"),
    ("cb", "cb/(ρAΩ)", "foundation damping"),
    ("g", "g/(LΩ²)", "gravity"),
    ("weight_on_beam", "(μ1 + μ) g", "vehicle weight on the beam"),
    ("kt1", "kt1/(ρALΩ²)", "tire stiffness"), ("ks1", "ks1/(ρALΩ²)", "suspension stiffness"),
    ("ct1", "ct1/(ρALΩ)", "tire damping"), ("cs1", "cs1/(ρALΩ)", "suspension damping"),
    ("kt2", "kt2 L/(ρAΩ²)", "cubic tire stiffness"),
    ("ks2", "ks2 L/(ρAΩ²)", "cubic suspension stiffness"),
    ("ct2", "ct2 LΩ/(ρA)", "cubic tire damping"),
    ("cs2", "cs2 LΩ/(ρA)", "cubic suspension damping"),
    ("force_scale_N", "F* = ρAL²Ω²", "force scale, N"),
    ("mass_scale_kg", "ρAL", "mass scale, kg"),
]


def dimensionless_md(data: BookData) -> str:
    """Every dimensionless value Table 1 implies, per profile (and the profile's overrides)."""
    names = distinct_profiles(data, lambda r: [r["implied"], r["effective"]])
    headers = ["quantity", "definition", "meaning"]
    for n in names:
        headers += [f"`{n}`: Table 1 implies", f"`{n}`: profile sets"]
    rows = []
    for key, definition, meaning in DIMENSIONLESS_ROWS:
        row = [f"`{key}`", definition, meaning]
        for n in names:
            p = data.profile(n)
            imp, eff = p["implied"].get(key), p["effective"].get(key)
            row += [num(imp), "" if eff == imp else f"**{num(eff)}**"]
        rows.append(row)
    return table(headers, rows, "lll" + "rr" * len(names))


def _sweep_values(data: BookData, parameter: str) -> tuple[float, float] | None:
    vals = [v for s in data.studies.values() if s.parameter == parameter and not s.is_example
            for v in (s.record["first"], s.record["last"])]
    return (min(vals), max(vals)) if vals else None


def _all_omegas(data: BookData) -> list[float]:
    return sorted({w for s in data.studies.values() for w in s.omegas()})


def mismatch_md(data: BookData) -> str:
    """Table 1's implied kbN, mu, omega against the ranges the paper sweeps."""
    lit = data.profile(list(data.params["profiles"])[0])["implied"]
    paper = data.params["paper"]
    rng = paper["sweep_ranges"]
    pw = sorted({w for ws in paper["omegas"].values() for w in ws})
    rows = []
    spec = [("kbN", "kbN", lit["kbN"], rng["kbN"]), ("mu", "μ", lit["mu"], rng["mu"]),
            ("fp", "fp", lit["fp"], rng["fp"]),
            ("omega", "ω", lit["omega_of_omega0"], [pw[0], pw[-1]] if pw else None)]
    for key, sym, implied, swept in spec:
        if swept is None:
            continue
        lo, hi = swept
        if implied > 0:
            factor = f"{num(lo / implied, 3)} … {num(hi / implied, 3)}"
        else:
            factor = "Table 1 gives none"
        ours = (_sweep_values(data, key) if key != "omega"
                else ((min(_all_omegas(data)), max(_all_omegas(data)))
                      if _all_omegas(data) else None))
        ours_text = f"{num(ours[0], 5)} … {num(ours[1], 5)}" if ours else "not swept here"
        swept_text = (paper_range(key, lo, hi) if key in SWEEP_RANGES
                      else f"{num(lo, 5)} … {num(hi, 5)}")
        if ours and key in SWEEP_RANGES:
            ours_text = paper_range(key, ours[0], ours[1])
        rows.append([sym, num(implied, 5), swept_text, factor, ours_text])
    return table(["quantity", "Table 1 implies", "the paper sweeps",
                  "paper ÷ Table 1", "our configured studies"], rows, "lrrrr")


def _freq_table(point: Mapping[str, Any]) -> str:
    rows = []
    for k, (f, d, z, re_) in enumerate(zip(point["frequencies"], point["damped"],
                                           point["damping_ratios"], point["real_parts"]), 1):
        kind = "oscillatory" if d > 0 else "overdamped (real)"
        rows.append([str(k), num(f), num(d), num(z, 3), num(re_), kind])
    return table(["k", "|λ| (τ units)", "Im λ", "ζ = −Re λ/|λ|", "Re λ", "mode"], rows,
                 "rrrrrl")


def frequencies_md(data: BookData) -> str:
    """Natural frequencies per study at the middle of its sweep, and their range over it."""
    out = []
    for name, rec in data.params["studies"].items():
        if name not in data.studies:
            continue
        lin = rec["linearisation"]
        mid = lin[len(lin) // 2]
        p = rec["parameter"]
        sym = SYMBOLS.get(p, p)
        out.append(f"**Study `{name}`** (profile `{rec['profile_name']}`; "
                   f"{fixed_text(rec['fixed'])}), at {sym} = "
                   f"{num(mid['value'], 5)}: "
                   + ("linearly stable." if mid["stable"] else
                      f"**unstable**, largest Re λ = {num(mid['max_real'])}.") + "\n")
        out.append(_freq_table(mid))
        if len(lin) > 1 and p != CONVERGENCE_PARAMETER:
            lows = [pt["frequencies"][0] for pt in lin]
            highs = [pt["frequencies"][-1] for pt in lin]
            out.append(f"Over the sweep ({sym} = {num(lin[0]['value'], 5)} … "
                       f"{num(lin[-1]['value'], 5)}) the lowest |λ| runs from "
                       f"{num(min(lows))} to {num(max(lows))} and the highest from "
                       f"{num(min(highs))} to {num(max(highs))}"
                       + ("" if all(pt["stable"] for pt in lin) else
                          "; some sampled values are **unstable**") + ".\n")
        elif p == CONVERGENCE_PARAMETER:
            out.append("With more modes the list grows: "
                       + "; ".join(f"n = {pt['value']}: {len(pt['frequencies'])} eigenvalues, "
                                   f"lowest {num(pt['frequencies'][0])}, highest "
                                   f"{num(pt['frequencies'][-1])}" for pt in lin) + ".\n")
    return "\n".join(out)


def omega_positions_md(data: BookData) -> str:
    """Each omega of each study against the natural frequencies at the sweep's middle."""
    rows = []
    for name, rec in data.params["studies"].items():
        if name not in data.studies:
            continue
        lin = rec["linearisation"]
        mid = lin[len(lin) // 2]
        f = mid["frequencies"]
        osc = [x for x, d in zip(f, mid["damped"]) if d > 0]
        for w in mid["omegas"]:
            lo_osc = min(osc) if osc else math.nan
            all_ratios = [pt_w["ratios"][0] for pt in lin for pt_w in pt["omegas"]
                          if pt_w["omega"] == w["omega"]]
            rows.append([f"`{name}`", num(w["omega"]), num(w["omega_tau"]), num(f[0]),
                         num(w["ratios"][0], 3),
                         num(w["omega_tau"] / lo_osc, 3) if osc else "–",
                         f"{num(min(all_ratios), 3)} … {num(max(all_ratios), 3)}",
                         w["position"]])
    return table(["study", "ω", "ω in τ units", "lowest |λ|", "ω / lowest |λ|",
                  "ω / lowest oscillatory |λ|", "ω / lowest |λ| over the sweep",
                  "ω sits"], rows, "lrrrrrrl")


def options_md(data: BookData) -> str:
    """Every option: allowed values, default, the value each profile used here takes, why."""
    rows = []
    for o in data.params["options"]:
        by_value: dict[str, list[str]] = {}
        for name, rec in data.params["studies"].items():
            value = data.profile(rec["profile_name"])["options"][o["name"]]
            by_value.setdefault(value, []).append(name)
        used = [f"`{v}` ({', '.join(names)})" if len(by_value) > 1 else f"`{v}` (all studies)"
                for v, names in by_value.items()]
        rows.append([f"`{o['name']}`", ", ".join(f"`{a}`" for a in o["allowed"]),
                     f"`{o['default']}`", "; ".join(used), esc(o["why"])])
    return table(["option", "values", "default", "used here", "why the default"], rows)


def _effect_text(base: Mapping[str, Any], alt: Mapping[str, Any]) -> str:
    if "error" in alt:
        return f"not computable: {esc(alt['error'])}"
    bits = []
    if alt["stable"] != base["stable"]:
        bits.append("linearly **unstable**, largest Re λ = " + num(alt["max_real"])
                    if not alt["stable"] else "stable")
    fb, fa = np.asarray(base["frequencies"]), np.asarray(alt["frequencies"])
    if fa.size != fb.size:
        bits.append(f"{fa.size} eigenvalues instead of {fb.size}; lowest |λ| {num(fa[0])} "
                    f"(was {num(fb[0])})")
    else:
        rel = np.max(np.abs(fa - fb) / np.maximum(np.abs(fb), 1e-300)) if fb.size else 0.0
        if rel > 1e-6:
            k = int(np.argmax(np.abs(fa - fb) / np.maximum(np.abs(fb), 1e-300)))
            bits.append(f"natural frequencies change by up to {num(100 * rel, 3)} % "
                        f"(mode {k + 1}: {num(fb[k])} → {num(fa[k])})")
    if not math.isclose(alt["omega_tau"], base["omega_tau"], rel_tol=1e-12):
        bits.append(f"ω in τ units {num(base['omega_tau'])} → {num(alt['omega_tau'])}")
    if not math.isclose(alt["b"], base["b"]) or not math.isclose(alt["x0"], base["x0"]):
        bits.append(f"positions b, x0 = {num(alt['b'])}, {num(alt['x0'])}")
    for dof in ("y2", "yb1"):
        qa, qb = alt["q_static"].get(dof), base["q_static"].get(dof)
        if qa is not None and qb is not None and not math.isclose(qa, qb, rel_tol=1e-6,
                                                                    abs_tol=1e-15):
            bits.append(f"static {dof} {num(qb)} → {num(qa)}")
    return "; ".join(bits) if bits else "no change at the reference point"


def option_effects_md(data: BookData) -> str:
    """For each option, what each other value does to the linearisation at the reference."""
    ref = data.params.get("reference")
    eff = data.params.get("option_effects") or {}
    if not ref or not eff:
        return "No swept study is configured, so no reference point.\n"
    rows = []
    for option, entry in eff.items():
        cur = entry["current"]
        base = entry["values"][cur]
        for value, alt in entry["values"].items():
            if value == cur:
                continue
            rows.append([f"`{option}`", f"`{cur}` → `{value}`", _effect_text(base, alt)])
    ov = ", ".join(f"{SYMBOLS.get(k, k)} = {num(v, 5)}" for k, v in ref["overrides"].items())
    label = data.params["studies"][ref["study"]]["profile_name"]
    head = (f"Reference point: profile `{label}` (the first swept study, `{ref['study']}`, at "
            f"its middle value), {ov}.\n\n")
    return head + table(["option", "change", "effect on the linearisation"], rows)


# --------------------------------------------------------------------------- convergence
CONVERGENCE_VARIABLES = (("y2", "y2 (sprung mass)"), ("yb1", "yb1 (first modal coordinate)"),
                         ("yb_midspan", "yb at midspan"), ("yb_vehicle", "yb under the vehicle"),
                         ("yb_exciter", "yb under the exciter"))


def convergence_md(data: BookData) -> str:
    conv = [s for s in data.studies.values() if s.parameter == CONVERGENCE_PARAMETER]
    if not conv:
        return "No convergence study is configured.\n"
    out = []
    for s in conv:
        for w, ds in s.datasets.items():
            n = np.asarray(ds[CONVERGENCE_PARAMETER].values).astype(int)
            amps = {}
            for var, _label in CONVERGENCE_VARIABLES:
                try:
                    amps[var] = amplitude(ds, var)
                except (KeyError, ValueError):
                    continue
            out.append(f"**Study `{s.name}`**, profile `{s.profile}`, ω = {num(w)}, "
                       f"{fixed_text(s.record['fixed'])}. Peak-to-peak displacement / L over "
                       f"the dense steady-state record:\n")
            headers = ["n"] + [lab for v, lab in CONVERGENCE_VARIABLES if v in amps] \
                + ["motion"]
            labels = motion_labels(ds)
            rows = [[str(k)] + [num(amps[v][i]) for v, _ in CONVERGENCE_VARIABLES if v in amps]
                    + [nb(labels[i])] for i, k in enumerate(n)]
            out.append(table(headers, rows, "r" * (len(headers) - 1) + "l"))
            nmax = int(n.max())
            rel_rows = []
            for v, lab in CONVERGENCE_VARIABLES:
                if v not in amps:
                    continue
                a = dict(zip(n.tolist(), amps[v].tolist()))
                row = [lab]
                for k in (1, 2, 3):
                    row.append(_rel(a.get(k), a.get(nmax)) if k in a else "–")
                rel_rows.append(row)
            out.append(f"\nRelative difference from the largest n computed (n = {nmax}), "
                       "|a(n) − a(n_max)| / a(n_max):\n")
            out.append(table(["variable", "n = 1", "n = 2", "n = 3"], rel_rows, "lrrr"))
    return "\n".join(out)


def _rel(a, b) -> str:
    if a is None or b is None or not np.isfinite(a) or not np.isfinite(b) or b == 0:
        return "–"
    return pct(abs(a - b), abs(b)) if abs(a - b) / abs(b) >= 0.005 else \
        f"{num(100 * abs(a - b) / abs(b), 2)} %"


def convergence_numbers(data: BookData) -> dict[str, Any]:
    conv = [s for s in data.studies.values() if s.parameter == CONVERGENCE_PARAMETER]
    if not conv:
        return {}
    ds = next(iter(conv[0].datasets.values()))
    n = np.asarray(ds[CONVERGENCE_PARAMETER].values).astype(int)
    out = {"n_max": int(n.max()), "n_list": ", ".join(str(k) for k in n)}
    for v in ("y2", "yb1", "yb_exciter", "yb_midspan"):
        try:
            a = dict(zip(n.tolist(), amplitude(ds, v).tolist()))
        except (KeyError, ValueError):
            continue
        if 2 in a:
            out[f"{v}_n2_vs_max"] = _rel(a[2], a[int(n.max())])
    return out


# --------------------------------------------------------------------------- studies
def motion_table_md(studies: list[StudyData]) -> str:
    labels = sort_labels(l for s in studies for ds in s.datasets.values()
                         for l in motion_labels(ds))
    rows = []
    for s in studies:
        for w, ds in s.datasets.items():
            c = motion_counts(ds)
            total = sum(c.values())
            rows.append([f"`{s.name}`", num(w), str(total)]
                        + [str(c.get(l, 0)) if c.get(l) else "" for l in labels])
    return table(["study", "ω", "values"] + [nb(l) for l in labels], rows,
                 "lrr" + "r" * len(labels))


def motion_sentences(studies: list[StudyData]) -> str:
    out = []
    for s in studies:
        for w, ds in s.datasets.items():
            c = motion_counts(ds)
            total = sum(c.values())
            top, k = c.most_common(1)[0]
            decided = total - sum(c.get(x, 0) for x in ("undecided", "transient"))
            line = (f"- `{s.name}` at ω = {num(w)}: {counts_text(c)} "
                    f"({total} values; {decided} decided). The most frequent label is {top} "
                    f"({pct(k, total)}).")
            out.append(line)
    return "\n".join(out) + "\n"


def lyapunov_md(studies: list[StudyData]) -> str:
    rows = []
    for s in studies:
        for w, ds in s.datasets.items():
            st = lyapunov_stats(ds)
            if not st:
                rows.append([f"`{s.name}`", num(w), "–", "–", "–", "–", "–"])
                continue
            conv, met = ("–" if st[k] is None else f"{st[k]} of {st['n']}"
                         for k in ("converged", "tolerance_met"))
            rows.append([f"`{s.name}`", num(w), num(st["min"], 3), num(st["median"], 3),
                         num(st["max"], 3), f"{st['positive']} of {st['n']}", conv, met])
    return table(["study", "ω", "min λ₁", "median λ₁", "max λ₁", "λ₁ > 0", "converged",
                  "interval within tolerance"], rows, "lrrrrrrr")


def lyapunov_texts(ds, n: int) -> list[str]:
    """λ₁ per value with its confidence interval, "−0.421 [−0.553, −0.288]"."""
    def column(name):
        return (np.asarray(ds[name].values, float) if name in ds else np.full(n, np.nan))

    lam, low, high = (column(k) for k in ("lyapunov_per_period", "lyapunov_ci_low",
                                          "lyapunov_ci_high"))
    return [num(v, 3) + (f" [{num(a, 3)}, {num(b, 3)}]" if np.isfinite(a) else "")
            for v, a, b in zip(lam, low, high)]


def examples_md(s: StudyData, data: BookData) -> str:
    """Example points (the four-panel figures): our label beside the paper's."""
    from ..plots.registry import PAPER_FIGURES

    claimed = {}
    for name, spec in PAPER_FIGURES.items():
        if spec["kind"] == "four_panel" and spec["inputs"][0][0] == s.name:
            value = spec["options"].get("value")
            cap = spec["caption"]
            claimed[float(value)] = (name, cap.split("paper: ")[-1] if "paper: " in cap else "")
    rows = []
    for w, ds in s.datasets.items():
        x = coordinate_values(ds, s.parameter)
        labels = motion_labels(ds)
        lam = lyapunov_texts(ds, x.size)
        comps = ([str(c) for c in ds["main_components"].values]
                 if "main_components" in ds else [""] * x.size)
        for i, v in enumerate(x):
            match = [cv for cv in claimed if math.isclose(cv, v, rel_tol=1e-9, abs_tol=1e-12)]
            fig, paper = claimed[match[0]] if match else ("", "")
            fig_txt = figure_ref(fig) if fig in data.figures else (f"`{fig}`" if fig else "")
            rows.append([num(w), scaled(v, scale_of(s.parameter)) + unit_note(s.parameter),
                         esc(paper) or "–", nb(labels[i]), lam[i],
                         esc(comps[i]) or "–", fig_txt])
    return table(["ω", SYMBOLS.get(s.parameter, s.parameter), "the paper says", "ours",
                  "λ₁ per period", "main components", "figure"], rows, "rrllrll")


def claims_table_md(data: BookData, section: str, variants: list[StudyData]) -> str:
    claims = [c for c in data.claims if c["section"] == section]
    if not claims:
        return "The paper makes no claims in this section.\n"
    headers = ["claim", "ω", "the paper says", "ours", "verdict"]
    headers += [f"verdict with `{v.name}`" for v in variants]
    rows = []
    for c in claims:
        r = data.verdicts[c["id"]]
        row = [claim_ref(c["id"]), num(c["omega"]) if c["omega"] is not None else "all",
               esc(claim_target(c)) if c["kind"] in ("interval", "point")
               else esc(c["quote"]), esc(result_text(r)), VERDICT_MARK[r["verdict"]]]
        for v in variants:
            row.append(VERDICT_MARK[data.variant_verdicts[v.name][c["id"]]["verdict"]])
        rows.append(row)
    counts = Counter(data.verdicts[c["id"]]["verdict"] for c in claims)
    head = (f"{len(claims)} claims in Section {section}: "
            + ", ".join(f"{counts.get(v, 0)} {v}" for v in VERDICTS) + ".\n\n")
    return head + table(headers, rows, "lrlll" + "l" * len(variants))


def _shared(x: np.ndarray, y: np.ndarray, scale: float) -> list[tuple[int, int]]:
    tol = 1e-6 * scale
    out = []
    for i, v in enumerate(x):
        j = int(np.argmin(np.abs(y - v))) if y.size else -1
        if j >= 0 and abs(y[j] - v) <= tol:
            out.append((i, j))
    return out


def variant_comparison_md(data: BookData, parameter: str) -> str:
    """Each variant study of a parameter against the primary, on the values both computed."""
    prim = data.primaries().get(parameter)
    variants = [s for s in data.variants() if s.parameter == parameter]
    if prim is None or not variants:
        return ""
    rows = []
    for v in variants:
        for w, ds in v.datasets.items():
            base = prim.datasets.get(w)
            lv = motion_labels(ds)
            if base is None:
                rows.append([f"`{v.name}`", f"`{v.profile}`", num(w), str(len(lv)), "0", "–",
                             f"no `{prim.name}` run at this ω", counts_text(Counter(lv))])
                continue
            lp = motion_labels(base)
            pairs = _shared(coordinate_values(ds, parameter), coordinate_values(base, parameter),
                            scale_of(parameter))
            same = sum(lv[i] == lp[j] for i, j in pairs)
            rows.append([f"`{v.name}`", f"`{v.profile}`", num(w), str(len(lv)), str(len(pairs)),
                         f"{same} of {len(pairs)}" if pairs else "–",
                         counts_text(Counter(lp[j] for _, j in pairs)) if pairs else "–",
                         counts_text(Counter(lv[i] for i, _ in pairs)) if pairs
                         else counts_text(Counter(lv))])
    return (f"Each variant against the `{prim.name}` study (profile `{prim.profile}`), on the "
            "grid values both computed:\n\n"
            + table(["variant", "profile", "ω", "values", "shared", "same label",
                     f"`{prim.name}` on the shared values", "variant on the shared values"],
                    rows, "llrrrrll"))


def variants_md(data: BookData, parameter: str) -> str:
    text = variant_comparison_md(data, parameter)
    if not text:
        return ""
    return ("## Profile variants\n\nThe same parameter swept under another profile or other "
            "options (what each reading of the paper changes; see {doc}`/notes`). " + text)


def data_reference_profile(data: BookData) -> str:
    return next(iter(data.params["profiles"]))


def study_chapter_md(data: BookData, parameter: str) -> str:
    """The generated part of one parameter chapter (everything after the paper summary)."""
    studies = data.groups().get(parameter, [])
    if not studies:
        return ""
    prim = data.primaries().get(parameter)
    sweeps = [s for s in studies if not s.is_example]
    examples = [s for s in studies if s.is_example]
    variants = [s for s in sweeps if prim is not None and s.name != prim.name]
    info = PAPER_STUDIES.get(parameter, {})
    out = []
    if prim is not None and prim.profile != data_reference_profile(data):
        desc = data.profile(prim.profile)["description"]
        out += ["```{note}", f"Our `{prim.name}` study runs with the profile `{prim.profile}`, "
                f"not Table 1 as printed: {esc(desc)}", "```", ""]
    out += ["## Our studies\n", study_table(studies)]
    if sweeps:
        out += ["\n## Motion types\n",
                "Motion label per swept value (classification of the Poincaré samples, with "
                "the largest Lyapunov exponent and the spectrum as evidence), counted per ω:\n",
                motion_table_md(sweeps), "", motion_sentences(sweeps),
                "\n## Largest Lyapunov exponent\n",
                "λ₁ per forcing period over the sampled periods, per ω (converged: drift of "
                "the running estimate within the tolerance of the analysis):\n",
                lyapunov_md(sweeps)]
    figs = data.figures_of_chapter(parameter)
    specs = data.figure_specs()

    def figures_of(names):
        return [n for n in figs if specs[n]["inputs"][0][0] in names]

    def figure_block(names, intro):
        if not names:
            return []
        return [intro,
                "\n".join(f"- {figure_ref(n)}: {esc(specs[n]['caption'])}" for n in names), ""] \
            + [figure_md(n, specs[n]["caption"]) for n in names]

    main_figs = figures_of({prim.name} if prim else set())
    example_figs = figures_of({s.name for s in examples})
    variant_figs = figures_of({s.name for s in variants})
    if not variant_comparison_md(data, parameter):
        variant_figs = []
    main_figs += [n for n in figs if n not in main_figs + example_figs + variant_figs]
    out.append("\n## Figures\n")
    if main_figs:
        out += figure_block(main_figs, "Drawn from our analysed datasets"
                            + (f" (study `{prim.name}`)" if prim else "")
                            + ", named after the paper's figures they redraw:\n")
    else:
        out.append("No figure of the paper's sweep could be drawn from the configured "
                   "studies.\n")
    if examples:
        out += ["\n## Example points\n",
                "The single values the paper shows in four-panel figures (waveform, spectrum, "
                "phase diagram, Poincaré map), run longer:\n"]
        out += [examples_md(s, data) for s in examples]
        out += figure_block(example_figs, "\nThe four-panel figures:\n")
    tables = data.table_files(parameter)
    if info and tables:
        n = info["table"]
        out += [f"\n## Table {n}, regenerated\n",
                f"Main frequency components per range of {info['symbol']} in our `{prim.name}` "
                "study (ranges merge neighbouring values with the same components):\n"]
        if "ours" in tables:
            out.append(strip_heading(tables["ours"].read_text(encoding="utf-8")))
        if "comparison" in tables:
            out += [f"\n### Beside the paper's Table {n}\n",
                    "Our ranges next to the paper's rows they overlap (Conf.: confidence of the "
                    "transcription of the garbled table, H/M/L):\n",
                    strip_heading(tables["comparison"].read_text(encoding="utf-8"))]
    if info:
        out += [f"\n## The paper's claims in Section {info['section']}\n",
                "Each claim judged on our "
                + (f"`{prim.name}` study" if prim else "studies")
                + " (details and the paper's full words in the "
                "{doc}`claim-by-claim comparison </claims>`):\n",
                claims_table_md(data, info["section"], variants)]
    v = variants_md(data, parameter)
    if v:
        out += ["", v]
        out += figure_block(variant_figs, "\nThe variants' figures:\n")
    return "\n".join(out) + "\n"


# --------------------------------------------------------------------------- claims chapter
def claims_summary_md(data: BookData) -> str:
    rows = []
    total = Counter()
    for sec in SECTIONS:
        cs = [c for c in data.claims if c["section"] == sec]
        if not cs:
            continue
        cnt = Counter(data.verdicts[c["id"]]["verdict"] for c in cs)
        total.update(cnt)
        rows.append([SECTION_TITLES.get(sec, sec), str(len(cs))]
                    + [str(cnt.get(v, 0)) for v in VERDICTS])
    rows.append(["**all**", f"**{sum(total.values())}**"]
                + [f"**{total.get(v, 0)}**" for v in VERDICTS])
    return table(["section", "claims"] + list(VERDICTS), rows, "lrrrrr")


def claims_chapter_md(data: BookData) -> str:
    out = []
    for sec in SECTIONS:
        cs = [c for c in data.claims if c["section"] == sec]
        if not cs:
            continue
        out.append(f"## {SECTION_TITLES.get(sec, sec)}\n")
        for c in cs:
            r = data.verdicts[c["id"]]
            om = f"ω = {num(c['omega'])}" if c["omega"] is not None else "all ω"
            target = (f" — claimed: {esc(claim_target(c))}"
                      if c["kind"] in ("interval", "point") else "")
            out.append(f"(claim-{slug(c['id'])})=")
            out.append(f"{VERDICT_MARK[r['verdict']]} **{esc(c['id'])}** · {c['kind']} · "
                       f"{om}{target}\n")
            out.append(f"> {esc(c['quote'])}\n")
            ours = result_text(r)
            out.append((f"*Ours:* {esc(_stop(ours))} " if ours != "–" else "")
                       + f"*Why:* {esc(_stop(why_text(c, r)))}"
                       + (f" *Note:* {esc(_stop(c['note']))}" if c.get("note") else "") + "\n")
            for name, vv in data.variant_verdicts.items():
                w = vv[c["id"]]
                if w["verdict"] != r["verdict"]:
                    out.append(f"*With the variant study `{name}`:* "
                               f"{VERDICT_MARK[w['verdict']]} ({esc(result_text(w))}).\n")
    return "\n".join(out) + "\n"


# --------------------------------------------------------------------------- notes
def settings_md(data: BookData) -> str:
    keys = []
    for s in data.studies.values():
        for k in s.record["settings"]:
            if k not in keys:
                keys.append(k)
    rows = [[f"`{s.name}`"] + [esc(s.record["settings"].get(k, "default")) for k in keys]
            for s in data.studies.values()]
    return table(["study"] + [k.replace("_", " ") for k in keys], rows, "l" + "r" * len(keys))


def grids_md(data: BookData) -> str:
    steps = data.params["paper"]["grid_steps"]
    rng = data.params["paper"]["sweep_ranges"]
    rows = []
    for s in data.studies.values():
        p = s.parameter
        r = s.record
        vals = r.get("values")
        step = ((r["last"] - r["first"]) / (r["n_values"] - 1)) if r["n_values"] > 1 else None
        if vals is not None and len(vals) > 2:
            d = np.diff(np.asarray(vals, dtype=float))
            if not np.allclose(d, d[0], rtol=1e-6):
                step = None
        sc = scale_of(p)
        paper_step = steps.get(p)
        paper_rng = rng.get(p)
        rows.append([f"`{s.name}`", SYMBOLS.get(p, p),
                     range_text(p, r["first"], r["last"], r["n_values"]),
                     (scaled(step, sc) + unit_note(p) if step else "listed values"),
                     scaled(paper_step, sc) + unit_note(p) if paper_step else "–",
                     paper_range(p, *paper_rng) if paper_rng else "–"])
    return table(["study", "swept", "our grid", "our step", "paper's implied step",
                  "paper's range"], rows, "llrrrr")


def profiles_md(data: BookData) -> str:
    rows = []
    for name, p in data.params["profiles"].items():
        studies = [n for n, r in data.params["studies"].items() if r["profile_name"] == name]
        rows.append([f"`{name}`", esc(p["description"]),
                     ", ".join(f"`{s}`" for s in studies) or "none (reference only)"])
    return table(["profile", "what it is", "used by"], rows)


def variant_notes_md(data: BookData) -> str:
    """Compare motion counts between the profiles the configured studies use."""
    by_profile: dict[str, Counter] = {}
    n_by_profile: Counter = Counter()
    for s in data.studies.values():
        if s.parameter == CONVERGENCE_PARAMETER:
            continue
        for ds in s.datasets.values():
            c = motion_counts(ds)
            by_profile.setdefault(s.profile, Counter()).update(c)
            n_by_profile[s.profile] += sum(c.values())
    out = []
    if by_profile:
        labels = sort_labels(l for c in by_profile.values() for l in c)
        rows = [[f"`{p}`", str(n_by_profile[p])]
                + [f"{c.get(l, 0)} ({pct(c.get(l, 0), n_by_profile[p])})" if c.get(l) else ""
                   for l in labels] for p, c in by_profile.items()]
        out += ["Motion labels of every swept value, pooled by the profile its study uses "
                "(different studies, so this shows where each profile's dynamics live, not a "
                "controlled comparison):\n",
                table(["profile", "values"] + labels, rows, "lr" + "r" * len(labels))]
    same = []
    for parameter, studies in data.groups().items():
        sweeps = [s for s in studies if not s.is_example]
        if len({s.profile for s in sweeps}) > 1:
            same.append(parameter)
    if same:
        for parameter in same:
            out += [f"\n**{SYMBOLS.get(parameter, parameter)} swept under different profiles** "
                    "-- a controlled comparison of the readings. ",
                    variant_comparison_md(data, parameter)]
    else:
        out.append("\nNo parameter is swept under two profiles in this configuration, so "
                   "there is no controlled comparison of profile variants; add a study with "
                   "another `profile` and the same `parameter` to get one (see "
                   "{doc}`rerun`).\n")
    return "\n".join(out) + "\n"


# --------------------------------------------------------------------------- intro
def findings_md(data: BookData) -> str:
    """The headline, in sentences that follow the numbers."""
    sub = substitutions(data)
    out = []
    lit = data.profile(list(data.params["profiles"])[0])["implied"]
    out.append(f"- **Table 1 does not give the swept parameters.** It implies kbN = "
               f"{num(lit['kbN'])}, μ = {num(lit['mu'])} and ω = {num(lit['omega_of_omega0'])} "
               f"({sub['t1_omega0_hz']} Hz), while the paper sweeps kbN over "
               f"{sub['paper_kbN_range']}, μ over "
               f"{sub['paper_mu_range']} and uses ω = {sub['paper_omega_range']}.")
    if sub.get("ref_omega_over_f1") not in (None, "n/a"):
        ref = data.params["reference"]
        lin = data.params["studies"][ref["study"]]["linearisation"]
        ratio = lin[len(lin) // 2]["omegas"][0]["ratios"][0]
        where = ("far below every natural frequency" if ratio < 0.5 else
                 "below every natural frequency" if ratio < 1 else "among the natural frequencies")
        out.append(f"- **Where the forcing sits.** At the reference point (study "
                   f"`{sub['ref_study']}`) every eigenvalue of the linearised system has |λ| ≥ "
                   f"{sub['ref_f1']} in τ units (the lowest oscillatory mode: "
                   f"{sub['ref_f1_osc']}), so ω = {sub['ref_omega']} sits {where}: "
                   f"ω / lowest |λ| = {sub['ref_omega_over_f1']}; over all studies the largest "
                   f"such ratio is {sub['omega_over_f1_max']} (see {{doc}}`parameters`).")
    if sub["n_points"] != "0":
        # per profile: the paper's readings and the diagnostic profile are different models
        by_profile: dict[str, Counter] = {}
        for st in data.studies.values():
            if st.parameter == CONVERGENCE_PARAMETER or st.is_example:
                continue
            for ds in st.datasets.values():
                by_profile.setdefault(st.profile, Counter()).update(motion_counts(ds))
        parts = []
        for prof, c in by_profile.items():
            n = sum(c.values())
            higher = sum(v for k, v in c.items() if k.startswith("period-")) - c.get("period-1", 0)
            parts.append(f"with profile `{prof}`, {c.get('period-1', 0)} of {n} swept values "
                         f"({pct(c.get('period-1', 0), n)}) are period-1, {higher} have a "
                         f"higher period, {c.get('quasi-periodic', 0)} are quasi-periodic, "
                         f"{c.get('chaotic', 0)} chaotic and "
                         f"{c.get('undecided', 0) + c.get('transient', 0)} undecided or "
                         "transient")
        out.append("- **Motions.** " + "; ".join(parts).capitalize()[:1] + "; ".join(parts)[1:]
                   + ".")
    out.append(f"- **The paper's claims.** Of {sub['n_claims']} claims, {sub['n_agrees']} agree "
               f"with our results, {sub['n_partly']} partly, {sub['n_disagrees']} disagree and "
               f"{sub['n_not_testable']} cannot be tested with the studies configured "
               f"(see {{doc}}`claims`).")
    return "\n".join(out) + "\n"


def chapters_md(data: BookData) -> str:
    """The list of chapters of this build, following the paper."""
    items = [("{doc}`model`", "Section 2",
              "the equations as we implement them: derivation, signs, every option"),
             ("{doc}`parameters`", "Table 1",
              "the dimensionless values Table 1 implies, the mismatch with the swept ranges, "
              "the coupled natural frequencies and where each ω sits")]
    if "convergence" in data.chapters():
        items.append(("{doc}`convergence`", "Section 3.1, Fig. 3",
                      "n = 1, 2, 3 modes as in Fig. 3, and beyond"))
    for key in data.chapters():
        if key == "convergence":
            continue
        info = PAPER_STUDIES.get(key)
        studies = ", ".join(f"`{s.name}`" for s in data.groups()[key])
        items.append((f"{{doc}}`studies/{key}`",
                      f"Section {info['section']}, Table {info['table']}" if info
                      else "not in the paper",
                      f"our bifurcation diagrams, spectra and tables (studies {studies}) next "
                      "to what the paper states"))
    items += [("{doc}`claims`", "every section",
               "each claim of the paper: its words, our result, a verdict and why"),
              ("{doc}`notes`", "–",
               "each ambiguity, the choice made, and its effect where our results measure it"),
              ("{doc}`rerun`", "–",
               "how to rerun one study, change a parameter, or run at a larger scale")]
    return table(["chapter", "paper", "what it holds"], [list(i) for i in items])


# --------------------------------------------------------------------------- substitutions
def substitutions(data: BookData) -> dict[str, str]:
    """Numbers for MyST ``{{ name }}`` substitutions; every key is always present."""
    sub: dict[str, str] = {}
    names = list(data.params["profiles"])
    lit = data.profile(names[0])
    imp = lit["implied"]
    sub["table1_profile"] = names[0]
    for k in ("Omega_rad_s", "kbL", "kbN", "mu", "mu1", "f0", "fp", "omega_of_omega0", "cb",
              "g", "force_scale_N", "mass_scale_kg"):
        sub[f"t1_{k}"] = num(imp.get(k))
    sub["t1_fp_given"] = "none" if not imp.get("fp") else num(imp["fp"])
    sub["t1_omega0_hz"] = num(lit["table1"]["load"]["omega0_hz"]["value"])
    sub["lit_fp"] = num(lit["effective"]["fp"])
    paper = data.params["paper"]
    rng = paper["sweep_ranges"]
    for k, (lo, hi) in rng.items():
        sub[f"paper_{k}_min"] = num(lo, 5)
        sub[f"paper_{k}_max"] = num(hi, 5)
        sub[f"paper_{k}_range"] = paper_range(k, lo, hi)
    pw = sorted({w for ws in paper["omegas"].values() for w in ws})
    sub["paper_omega_range"] = f"{num(pw[0])} … {num(pw[-1])}" if pw else "n/a"
    sub["paper_omega_max"] = num(pw[-1]) if pw else "n/a"
    sub["kbN_factor"] = (f"{num(rng['kbN'][0] / imp['kbN'], 2)} … "
                         f"{num(rng['kbN'][1] / imp['kbN'], 2)}") if imp.get("kbN") else "n/a"
    sub["mu_factor"] = (f"{num(imp['mu'] / rng['mu'][1], 2)} … "
                        f"{num(imp['mu'] / rng['mu'][0], 2)}") if imp.get("mu") else "n/a"
    sub["omega_factor"] = (f"{num(imp['omega_of_omega0'] / pw[-1], 3)} … "
                           f"{num(imp['omega_of_omega0'] / pw[0], 3)}") if pw else "n/a"
    sub["kbL_over_pi4"] = num(imp["kbL"] / math.pi**4, 3)
    # reference point and its linearisation
    ref = data.params.get("reference")
    sub.update({"ref_study": "n/a", "ref_f1": "n/a", "ref_fmax": "n/a",
                "ref_omega_over_f1": "n/a", "ref_omega": "n/a", "ref_profile": "n/a",
                "ref_f1_osc": "n/a", "ref_stable": "n/a", "eq4_max_real": "n/a",
                "omega_over_f1_max": "n/a"})
    if ref:
        rec = data.params["studies"][ref["study"]]
        mid = rec["linearisation"][len(rec["linearisation"]) // 2]
        f = mid["frequencies"]
        osc = [x for x, d in zip(f, mid["damped"]) if d > 0]
        w = mid["omegas"][0]
        sub.update({"ref_study": ref["study"], "ref_profile": rec["profile_name"],
                    "ref_f1": num(f[0]), "ref_fmax": num(f[-1]),
                    "ref_omega": num(w["omega"]), "ref_omega_over_f1": num(w["ratios"][0], 3),
                    "ref_f1_osc": num(min(osc)) if osc else "n/a",
                    "ref_stable": "stable" if mid["stable"] else "unstable"})
        eq4 = (data.params.get("option_effects", {}).get("interaction_sign", {})
               .get("values", {}).get("eq4", {}))
        if "max_real" in eq4:
            sub["eq4_max_real"] = num(eq4["max_real"], 3)
        ratios = [ow["ratios"][0] for r in data.params["studies"].values()
                  if r["name"] in data.studies
                  for pt in r["linearisation"] for ow in pt["omegas"]]
        if ratios:
            sub["omega_over_f1_max"] = num(max(ratios), 3)
    # motions
    counts = Counter()
    for s in data.studies.values():
        if s.parameter == CONVERGENCE_PARAMETER or s.is_example:
            continue
        for ds in s.datasets.values():
            counts.update(motion_counts(ds))
    n = sum(counts.values())
    periodic = sum(v for k, v in counts.items() if k.startswith("period-"))
    sub.update({"n_points": str(n), "n_period1": str(counts.get("period-1", 0)),
                "share_period1": pct(counts.get("period-1", 0), n),
                "n_other_periodic": str(periodic - counts.get("period-1", 0)),
                "n_quasi": str(counts.get("quasi-periodic", 0)),
                "n_chaotic": str(counts.get("chaotic", 0)),
                "n_undecided": str(counts.get("undecided", 0) + counts.get("transient", 0)),
                "n_unbounded": str(counts.get("unbounded", 0))})
    sub["n_studies"] = str(len(data.studies))
    sub["study_list"] = ", ".join(data.studies)
    # claims
    vc = Counter(r["verdict"] for r in data.verdicts.values())
    sub["n_claims"] = str(len(data.claims))
    for v in VERDICTS:
        sub[f"n_{v.replace(' ', '_')}"] = str(vc.get(v, 0))
    sub["n_tested"] = str(len(data.claims) - vc.get("not testable", 0))
    sub["agree_fraction"] = pct(AGREE_FRACTION, 1.0)
    sub["disagree_fraction"] = pct(DISAGREE_FRACTION, 1.0)
    # convergence
    conv = convergence_numbers(data)
    sub["conv_n_max"] = str(conv.get("n_max", "n/a"))
    sub["conv_n_list"] = conv.get("n_list", "n/a")
    for v in ("y2", "yb1", "yb_exciter", "yb_midspan"):
        sub[f"conv_{v}_n2"] = conv.get(f"{v}_n2_vs_max", "n/a")
    # run settings of the reference study
    refrec = data.reference_study() or {}
    st = refrec.get("settings", {})
    for k in ("transient_periods", "sampled_periods", "steps_per_period", "dense_per_period",
              "dense_periods", "lyapunov_rtol", "lyapunov_atol", "lyapunov_max_periods"):
        sub[f"set_{k}"] = str(st.get(k, "default"))
    sub["n_options"] = str(len(OPTIONS))
    from ..analysis.classify import DEFAULTS as CLASSIFY
    from ..analysis.lyapunov import CONFIDENCE as LYAPUNOV_CONFIDENCE

    sub["cls_max_period"] = str(CLASSIFY["max_period"])
    sub["cls_rtol"] = num(CLASSIFY["rtol"])
    sub["cls_lyap_chaos"] = num(CLASSIFY["lyap_chaos"])
    sub["lyap_confidence"] = num(100 * LYAPUNOV_CONFIDENCE)
    commits = {ds.attrs.get("git_commit", "") for s in data.studies.values()
               for ds in s.datasets.values()}
    sub["git_commit"] = ", ".join(sorted(c[:12] + ("-dirty" if c.endswith("-dirty") else "")
                                         for c in commits if c)) or "unknown"
    return sub
