"""Which studies the claims are judged on, and the verdicts file ``results/claims.json``.

Studies are grouped by their swept parameter.  In a group, the *primary* study is the one
named like the parameter (``kbN``) or else the first that is not an ``examples-`` study; the
paper's claims are judged on the primary studies.  Other non-example studies of the same
parameter are *variants* (another profile, say): every claim is judged again with the variant
in place of its parameter's primary.  The book shows both; it reads them from the file this
module writes (:func:`write_verdicts`) and computes none.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Iterable

from ..vocabulary import COORDINATES, is_example
from .load import load_claims
from .verdicts import evaluate_all

#: The variables a claim reads (labels, amplitudes of dofs and of the beam's time series).
CLAIM_VARIABLES = ("motion", "displacement_max", "displacement_min", "yb_midspan",
                   "yb_vehicle", "yb_exciter")


def open_analysed(path: str | Path, variables: Iterable[str]):
    """The listed variables (those present) of an analysed dataset and the gathered one it
    analyses, loaded, with their attrs."""
    from ...analysis.study import open_analysed as merged

    return merged(path, list(variables))


@dataclass
class Sweep:
    """One study as the claims see it: its name, swept parameter and datasets (by omega)."""
    name: str
    parameter: str
    datasets: dict = field(default_factory=dict)

    @property
    def is_example(self) -> bool:
        return is_example(self.name)


def primaries(studies: Iterable) -> dict[str, Any]:
    """Swept parameter -> its primary study (objects with ``name`` and ``parameter``)."""
    groups: dict[str, list] = {}
    for s in studies:
        groups.setdefault(s.parameter, []).append(s)
    out = {}
    for parameter, group in groups.items():
        named = [s for s in group if s.name == parameter]
        rest = [s for s in group if not is_example(s.name)]
        if named or rest:
            out[parameter] = (named or rest)[0]
    return out


def variants(studies: Iterable) -> list:
    studies = list(studies)
    prim = {s.name for s in primaries(studies).values()}
    return [s for s in studies if not is_example(s.name) and s.name not in prim]


def judge_studies(studies: Iterable, claims: list | None = None) -> dict[str, Any]:
    """Every claim on the primary studies, and again with each variant in its primary's place.

    ``studies``: objects with ``name``, ``parameter`` and ``datasets`` (omega -> dataset), in
    the config's order.  Returns ``primaries`` (parameter -> study name), ``verdicts`` (claim
    id -> result) and ``variant_verdicts`` (variant name -> claim id -> result).
    """
    studies = list(studies)
    claims = load_claims() if claims is None else claims
    prim = primaries(studies)
    judged = [p for p in prim if p in COORDINATES.values()]
    on_primaries = [ds for p in judged for ds in prim[p].datasets.values()]
    out = {"primaries": {p: prim[p].name for p in judged},
           "verdicts": {r["id"]: r for r in evaluate_all(on_primaries, claims)},
           "variant_verdicts": {}}
    for v in variants(studies):
        if v.parameter not in COORDINATES.values():
            continue
        datasets = [ds for p in judged if p != v.parameter for ds in prim[p].datasets.values()]
        datasets += list(v.datasets.values())
        out["variant_verdicts"][v.name] = {r["id"]: r for r in evaluate_all(datasets, claims)}
    return out


def sweeps_of(paths: Iterable[str | Path]) -> list[Sweep]:
    """Analysed datasets, in the order given, as studies (study name from the ``study``
    attribute, omega from ``omega``)."""
    out: dict[str, Sweep] = {}
    for path in paths:
        ds = open_analysed(path, CLAIM_VARIABLES)
        info = json.loads(ds.attrs["study"])
        s = out.setdefault(info["name"], Sweep(info["name"], info["parameter"]))
        s.datasets[float(ds.attrs["omega"])] = ds
    return list(out.values())


def write_verdicts(paths: Iterable[str | Path], out: str | Path,
                   orbits: Iterable[str | Path] = ()) -> Path:
    """Judge every claim on the analysed datasets ``paths`` (config order) into ``out``; the
    jump claims again on the folds of the continuation folders ``orbits``
    (``fold_verdicts``, :mod:`.folds`)."""
    from .folds import fold_verdicts

    result = judge_studies(sweeps_of(paths))
    result["fold_verdicts"] = fold_verdicts(load_claims(), orbits)
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(result, indent=1, ensure_ascii=False) + "\n", encoding="utf-8")
    return out


def read_verdicts(path: str | Path) -> dict[str, Any]:
    return json.loads(Path(path).read_text(encoding="utf-8"))
