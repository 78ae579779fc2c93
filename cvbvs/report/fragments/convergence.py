"""Fragments of the convergence chapter (Section 3.1, Fig. 3): amplitudes against n."""

from __future__ import annotations

from typing import Any

import numpy as np

from ...paper.vocabulary import CONVERGENCE_PARAMETER
from ..bookdata import BookData, amplitude, motion_labels
from ..fmt import num, pct, table
from .prose import fixed_text, nb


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
                    row.append(relative_text(a.get(k), a.get(nmax)) if k in a else "–")
                rel_rows.append(row)
            out.append(f"\nRelative difference from the largest n computed (n = {nmax}), "
                       "|a(n) − a(n_max)| / a(n_max):\n")
            out.append(table(["variable", "n = 1", "n = 2", "n = 3"], rel_rows, "lrrr"))
    return "\n".join(out)


def relative_text(a, b) -> str:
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
            out[f"{v}_n2_vs_max"] = relative_text(a[2], a[int(n.max())])
    return out
