"""What the book reports, read from a results folder: no simulation, no plotting, no verdicts.

:class:`BookData` gathers what the pipeline wrote -- ``results/book/parameters.json``, the
analysed datasets of the configured studies, the regime maps and continuations, the tables,
the figures, and the claims' verdicts ``results/claims.json`` (written by the ``claims`` rule,
:mod:`cvbvs.paper.claims.studies`).  Studies are grouped by their swept parameter, with a
*primary* study per parameter and *variants* beside it, as the claims are judged
(:func:`cvbvs.paper.claims.studies.primaries`).
"""

from __future__ import annotations

import json
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from ..paper.claims import load_claims
from ..paper.claims.studies import open_analysed, primaries, read_verdicts, variants
from ..paper.vocabulary import CONVERGENCE_PARAMETER, COORDINATES, PAPER_STUDIES, is_example
from ..pipeline import paths
from ..pipeline.paths import format_number


#: Variables the fragments read; the big Poincare and dense records are not loaded.
KEEP_VARIABLES = ("motion", "motion_label", "motion_kind", "lyapunov_per_period",
                  "lyapunov_converged", "lyapunov_ci_low", "lyapunov_ci_high",
                  "lyapunov_tolerance_met", "main_components", "status", "displacement_max",
                  "displacement_min", "yb_midspan", "yb_vehicle", "yb_exciter", "omega_tau",
                  "classification_reason")


def load_analysed(path: Path, extra: tuple = ()):
    return open_analysed(path, KEEP_VARIABLES + tuple(extra))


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
        return is_example(self.name)

    @property
    def profile(self) -> str:
        return self.record["profile_name"]

    def omegas(self) -> list[float]:
        return [w for w in self.record["omegas"] if w in self.datasets]


def in_results(results: str | Path, path: str) -> Path:
    """A file of :mod:`cvbvs.pipeline.paths` (which spells it under ``results/``) in the
    results folder ``results`` -- the one home of the layout, wherever the folder is."""
    return Path(results) / Path(path).relative_to(paths.RESULTS)


class BookData:
    """Everything the book reports, read from a results folder.

    ``claims``: the verdicts file (default ``RESULTS/claims.json``); its primary studies must
    be the ones this folder's studies give, else the verdicts belong to another run.
    """

    def __init__(self, results: str | Path, parameters: str | Path | None = None,
                 claims: str | Path | None = None):
        self.results = Path(results)
        ppath = Path(parameters) if parameters else self._at(paths.BOOK_PARAMETERS)
        self.params = json.loads(ppath.read_text(encoding="utf-8"))
        self.studies: dict[str, StudyData] = {}
        self.missing: list[str] = []
        #: regime maps (name -> results/maps/<name>.nc) and continuation sweeps (name ->
        #: omega -> analysed dataset): the chapter "Where the dynamics live", not the
        #: paper's chapters or claims
        self.maps: dict[str, Path] = {}
        self.continuations: dict[str, dict[float, Any]] = {}
        #: the configured continuations' folders (the orbits chapter; assemble sets them)
        self.orbits: list[Path] = []
        self._load_studies()
        self.figures = self._figures()
        #: the claims' words (quote, note, how) and their verdicts, as the claims rule wrote them
        self.claims = load_claims()
        self.claims_by_id = {c["id"]: c for c in self.claims}
        self._read_verdicts(Path(claims) if claims else self._at(paths.CLAIMS))

    def _at(self, path: str) -> Path:
        return in_results(self.results, path)

    def _analysed(self, name: str, omega: float) -> Path | None:
        path = self._at(paths.analysed_file(name, format_number(omega)))
        if path.is_file():
            return path
        self.missing.append(str(path))
        return None

    def _load_studies(self) -> None:
        for name, rec in self.params["studies"].items():
            if rec.get("map"):
                path = self._at(paths.map_file(name))
                if path.is_file():
                    self.maps[name] = path
                else:
                    self.missing.append(str(path))
                continue
            if rec.get("continuation"):
                for w in rec["omegas"]:
                    path = self._analysed(name, w)
                    if path:
                        self.continuations.setdefault(name, {})[w] = load_analysed(
                            path, extra=("poincare_displacement",))
                continue
            sd = StudyData(name, rec)
            for w in rec["omegas"]:
                path = self._analysed(name, w)
                if path:
                    sd.datasets[w] = load_analysed(path)
            if sd.datasets:
                self.studies[name] = sd

    def _read_verdicts(self, path: Path) -> None:
        judged = read_verdicts(path)
        ours = {p: s.name for p, s in self.primaries().items() if p in COORDINATES.values()}
        if judged["primaries"] != ours:
            raise ValueError(f"{path} judged the claims on the studies {judged['primaries']}, "
                             f"this results folder has {ours}: rerun the claims rule")
        missing = [c["id"] for c in self.claims if c["id"] not in judged["verdicts"]]
        if missing:
            raise ValueError(f"{path} has no verdict for the claims {missing[:5]}: rerun the "
                             "claims rule")
        self.verdicts = judged["verdicts"]
        self.variant_verdicts = judged["variant_verdicts"]
        self.fold_verdicts = judged.get("fold_verdicts", {})  # cvbvs.paper.claims.folds

    # --- grouping
    def groups(self) -> dict[str, list[StudyData]]:
        """Swept parameter -> its studies, in config order."""
        out: dict[str, list[StudyData]] = {}
        for s in self.studies.values():
            out.setdefault(s.parameter, []).append(s)
        return out

    def primaries(self) -> dict[str, StudyData]:
        return primaries(self.studies.values())

    def variants(self) -> list[StudyData]:
        return variants(self.studies.values())

    def chapter_of_study(self, name: str) -> str | None:
        s = self.studies.get(name)
        if s is None:
            return None
        return "convergence" if s.parameter == CONVERGENCE_PARAMETER else s.parameter

    # --- figures
    def _figures(self) -> list[str]:
        """Figures whose every input is a configured, analysed study and whose PNG exists."""
        try:
            from ..pipeline.figures import PAPER_FIGURES
        except ImportError:
            return []
        names = []
        for name, spec in PAPER_FIGURES.items():
            ok = all(s in self.studies and float(w) in self.studies[s].datasets
                     for s, w in spec["inputs"])
            if ok and self._at(paths.figure_stem(name) + ".png").is_file():
                names.append(name)
        return names

    def figure_specs(self) -> dict[str, dict]:
        from ..pipeline.figures import PAPER_FIGURES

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
        for kind, which in (("ours", "markdown"), ("comparison", "comparison")):
            p = self._at(paths.table_file(n, which))
            if p.is_file():
                out[kind] = p
        return out

    def profile(self, name: str) -> dict:
        return self.params["profiles"][name]

    def reference_study(self) -> dict | None:
        ref = self.params.get("reference")
        return self.params["studies"].get(ref["study"]) if ref else None


def motion_labels(ds) -> list[str]:
    return [str(s) for s in np.atleast_1d(ds["motion_label"].values)]


def motion_counts(ds) -> Counter:
    return Counter(motion_labels(ds))


def coordinate_values(ds, parameter: str) -> np.ndarray:
    return np.asarray(ds[parameter].values, dtype=float)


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
