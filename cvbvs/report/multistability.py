"""The book's fragment on coexisting attractors (studies with ``starts``, issue 13 part 3):
per study and omega, how many values are multistable and which attractors coexist there
(label, share of the starts, lambda), how many values are not robust to the step size, and
the basin-of-attraction figures that were drawn.

A value counts as *multistable* when its starts reached two or more distinct attractors by
the identity rules of :mod:`cvbvs.analysis.attractors`.  A value whose attractors failed the
two-step-size check (``attractor_robust`` = 0) is counted apart, as *not robust*, and its
labels are listed with a mark, never silently counted as a regime.
Self-contained: reads the analysed datasets itself (the variables along ``attractor``).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..analysis.classify import MOTION_CODES
from ..paper.vocabulary import period_label
from ..pipeline import paths
from ..pipeline.paths import format_number
from .bookdata import in_results

_NAMES = {v: k for k, v in MOTION_CODES.items()}
#: values listed per study and omega at most (the counts cover them all)
MAX_ROWS = 40


def _label(code: int) -> str:
    return _NAMES.get(int(code)) or period_label(int(code))


def study_summary(ds) -> dict:
    """Counts and the coexistence rows of one analysed dataset with several starts."""
    p = ds.attrs.get("parameter") or ds["n_attractors"].dims[0]
    n = ds["n_attractors"].values
    robust = ds["attractor_robust"].transpose(p, "attractor").values
    checked = bool((robust >= 0).any())
    not_robust = (robust == 0).any(axis=1)
    rows = []
    for i in np.flatnonzero(n >= 2):
        atts = []
        for j in range(int(n[i])):
            sel = {p: i, "attractor": j}
            atts.append(
                f"{_label(ds['attractor_motion'][sel])} "
                f"({float(ds['attractor_share'][sel]):.0%}, λ = "
                f"{float(ds['attractor_lyapunov_per_period'][sel]):.3g})"
                + (" †" if robust[i, j] == 0 else ""))
        rows.append((float(ds[p].values[i]), "; ".join(atts)))
    return {"parameter": p, "values": int(n.size), "multistable": int((n >= 2).sum()),
            "checked": checked, "not_robust": int(not_robust.sum()), "rows": rows}


def has_starts(studies: dict) -> bool:
    """Whether a study of parameters.json's ``studies`` runs several starts (a basin slice
    needs one: cvbvs.pipeline.basins)."""
    return any(rec.get("starts") for rec in studies.values())


def multistability_md(results: str | Path, studies: dict) -> str:
    """The fragment: ``studies`` is parameters.json's "studies" (name -> record)."""
    results = Path(results)
    out = []
    for name, rec in studies.items():
        if not rec.get("starts"):
            continue
        for w in rec.get("omegas", []):
            path = in_results(results, paths.analysed_file(name, format_number(w)))
            if not path.is_file():
                continue
            import xarray as xr

            with xr.open_dataset(path) as ds:
                if "n_attractors" not in ds:
                    continue
                s = study_summary(ds.load())
            st = rec["starts"]
            robust = (f"; {s['not_robust']} not robust to the step size (†: a start reaches "
                      f"another attractor at twice the steps per period)" if s["checked"]
                      else "; robustness to the step size not checked")
            out.append(f"**{name}**, ω = {w:g}: {1 + st['random']} or more starts per value "
                       f"(rest, {'the continuation state, ' if rec.get('continuation') else ''}"
                       f"{st['random']} random, seed {st['seed']}); "
                       f"{s['multistable']} of {s['values']} values multistable{robust}.\n")
            if s["rows"]:
                out.append(f"| {s['parameter']} | attractors (share of starts, λ per period) |")
                out.append("|---|---|")
                out += [f"| {v:.6g} | {text} |" for v, text in s["rows"][:MAX_ROWS]]
                if len(s["rows"]) > MAX_ROWS:
                    out.append(f"| … | {len(s['rows']) - MAX_ROWS} more values |")
                out.append("")
    basins = sorted((results / "figures" / "basins").glob("*.png")) \
        if has_starts(studies) and (results / "figures" / "basins").is_dir() else []
    for png in basins:
        out.append(f"```{{figure}} /figures/basins/{png.name}\n:name: fig-basin-{png.stem}\n"
                   f":width: 80%\n:alt: basin of attraction {png.stem}\n\nBasin of attraction "
                   f"at {png.stem}: each start of the slice coloured by the attractor it "
                   f"reaches (legend: share of the point's starts and of the slice).\n```\n")
    return "\n".join(out) + "\n" if out else (
        "No study ran several starts per value (config key `starts`).\n")
