"""Book fragments on the modal truncation: errors against the extrapolated limit, and the kbN
sweep at a converged n beside the paper's n = 2 (issue 13, part 1).

Self-contained (new functions only) so that it can live beside :mod:`cvbvs.report.fragments`:

* :func:`limit_md` -- per response (y2, yb1, the beam at midspan, under the vehicle, under the
  exciter): the peak-to-peak range at the largest n, its extrapolated limit and convergence
  rate p (:func:`cvbvs.analysis.truncation.extrapolate`), the error at the paper's n = 2 and at
  the largest n, the first n within 1 %, and the n that change nothing;
* :func:`converged_variant_md` -- the study ``kbN-converged`` (n from its fixed values) against
  ``kbN`` at the same omega on their common values: motion labels and main frequency
  components (what Table 2's rows are made of), and the change of the ranges.
"""

from __future__ import annotations

import json

import numpy as np

from ..analysis.truncation import changing, extrapolate, first_converged
from ..plots.convergence import CONVERGED_RTOL
from .fmt import num, pct, table
from ..paper.vocabulary import CONVERGENCE_PARAMETER
from .bookdata import BookData, amplitude, motion_labels

#: (variable, label) of the responses, as the chapter's amplitude table
RESPONSES = (("y2", "y2 (sprung mass)"), ("yb1", "yb1 (first modal coordinate)"),
             ("yb_midspan", "yb at midspan"), ("yb_vehicle", "yb under the vehicle"),
             ("yb_exciter", "yb under the exciter"))
#: the variant study and the study it repeats
VARIANT, BASE = "kbN-converged", "kbN"


def _convergence_studies(data: BookData):
    return [s for s in data.studies.values() if s.parameter == CONVERGENCE_PARAMETER]


def limit_rows(ds) -> list[dict]:
    """One dict per response: its extrapolation and the numbers the chapter states."""
    n = np.asarray(ds[CONVERGENCE_PARAMETER].values).astype(int)
    rows = []
    for var, lab in RESPONSES:
        try:
            a = amplitude(ds, var)
            ex = extrapolate(n, a)
        except (KeyError, ValueError):
            continue
        err = ex.error(a)
        at = dict(zip(n.tolist(), err.tolist()))
        flat = [int(k) for k, c in zip(n, changing(n, a)) if not c]
        rows.append(dict(variable=var, label=lab, n=n, a=a, ex=ex, err_n2=at.get(2),
                         err_max=at[int(n.max())], n_max=int(n.max()),
                         converged=first_converged(n, err, CONVERGED_RTOL), flat=flat))
    return rows


def _rate(ex) -> str:
    """The fitted p, or a note when the fit ran into its bounds (no power-law tail yet)."""
    if ex.at_bound:
        return f"{num(ex.rate, 3)} (at the fit's bound: no power-law tail)"
    return num(ex.rate, 3)


def _pct(x) -> str:
    if x is None or not np.isfinite(x):
        return "–"
    return pct(x, 1.0) if x >= 0.005 else f"{num(100 * x, 2)} %"


def limit_md(data: BookData) -> str:
    conv = _convergence_studies(data)
    if not conv:
        return "No convergence study is configured.\n"
    out = []
    for s in conv:
        for w, ds in s.datasets.items():
            rows = limit_rows(ds)
            if not rows:
                continue
            n_max = rows[0]["n_max"]
            out.append(f"**Study `{s.name}`**, ω = {num(w)}: each peak-to-peak range a(n) "
                       f"against its limit a(∞), extrapolated by fitting a(n) = a(∞) + C n^−p "
                       f"to the last changing values of n (those used are listed):\n")
            out.append(table(
                ["response", f"a({n_max})", "a(∞)", "rate p", "fit on n", "error at n = 2",
                 f"error at n = {n_max}", f"first n within {pct(CONVERGED_RTOL, 1.0)}"],
                [[r["label"], num(r["a"][int(np.argmax(r["n"]))]),
                  num(r["ex"].limit), _rate(r["ex"]),
                  ", ".join(str(k) for k in r["ex"].n_fit), _pct(r["err_n2"]),
                  _pct(r["err_max"]), str(r["converged"]) if r["converged"] else "not reached"]
                 for r in rows], "lrrrlrrr"))
            sentences = []
            for r in rows:
                if r["variable"] in ("y2", "yb_midspan", "yb_vehicle"):
                    sentences.append(
                        f"{r['label']} is within {pct(CONVERGED_RTOL, 1.0)} of its limit from "
                        f"n = {r['converged']} on" if r["converged"] else
                        f"{r['label']} does not reach {pct(CONVERGED_RTOL, 1.0)} by "
                        f"n = {n_max}")
            out.append("\n" + "; ".join(sentences) + ".")
            flat = {r["label"]: r["flat"] for r in rows if r["flat"]}
            if flat:
                out.append(" Values of n that change a response by less than one part in a "
                           "million (modes the loads at b and x0 do not excite there): "
                           + "; ".join(f"{lab}: n = {', '.join(map(str, ks))}"
                                       for lab, ks in flat.items()) + ".")
            out.append(_unloaded_modes_sentence(ds, n_max))
            mid = next((r for r in rows if r["variable"] == "yb_midspan"), None)
            if mid is not None:
                p_mid = mid["ex"].rate
                verb = "matches" if abs(p_mid - 3.0) < 0.3 else "differs from"
                out.append(f" The rate at midspan, p = {num(p_mid, 3)}, {verb} the n^−3 of the "
                           "static point-load series under its load (the exciter is at "
                           "midspan); the test `tests/test_verification_winkler.py` checks "
                           "that rate and the limit against the exact Green's function of the "
                           "Winkler beam.\n")
    return "\n".join(out) + "\n"


def _unloaded_modes_sentence(ds, n_max: int) -> str:
    """Which modes the vehicle (at b) and the exciter (at x0) do not load: sin(j pi x) = 0."""
    try:
        c = json.loads(ds.attrs["coefficients_first_value"])
        b, x0 = float(c["b"]), float(c["x0"])
    except (KeyError, ValueError, TypeError):
        return ""
    j = np.arange(1, n_max + 1)
    at_b = np.abs(np.sin(j * np.pi * b)) < 1e-12
    at_x0 = np.abs(np.sin(j * np.pi * x0)) < 1e-12
    neither = j[at_b & at_x0]
    if not at_x0.any():
        return ""
    text = (f" With the vehicle at b = {num(b)} and the exciter at x0 = {num(x0)}, the modes "
            f"j = {_modes(j[at_x0])} have a node under the exciter (sin(j π x0) = 0): the "
            f"harmonic force does not load them and they add nothing to the displacement "
            f"there")
    if neither.size:
        text += (f"; j = {_modes(neither)} have a node under the vehicle too and are loaded "
                 f"only through the cubic coupling, so adding one of them barely changes any "
                 f"response (the reason two successive n could look converged)")
    return text + "."


def _modes(j) -> str:
    j = [int(k) for k in j]
    return ", ".join(map(str, j[:4])) + (", …" if len(j) > 4 else "")


def _common_values(a, b):
    va, vb = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    pairs = []
    for i, x in enumerate(va):
        j = np.flatnonzero(np.isclose(vb, x, rtol=1e-9, atol=0))
        if j.size:
            pairs.append((i, int(j[0])))
    return pairs


def _values(k: int) -> str:
    return "no value" if k == 0 else f"{k} value" + ("s" if k > 1 else "")


def converged_variant_md(data: BookData) -> str:
    var, base = data.studies.get(VARIANT), data.studies.get(BASE)
    if var is None or base is None:
        return f"The variant study `{VARIANT}` (or `{BASE}`) was not run.\n"
    n_var = var.record.get("fixed", {}).get("n_modes", "?")
    out = []
    for w, dv in var.datasets.items():
        db = base.datasets.get(w)
        if db is None:
            continue
        p = base.parameter
        pairs = _common_values(dv[p].values, db[p].values)
        lv, lb = motion_labels(dv), motion_labels(db)
        cv = [str(x) for x in np.atleast_1d(dv["main_components"].values)]
        cb = [str(x) for x in np.atleast_1d(db["main_components"].values)]
        label_diff = [(float(dv[p].values[i]), lb[j], lv[i]) for i, j in pairs if lv[i] != lb[j]]
        comp_diff = [(float(dv[p].values[i]), cb[j], cv[i]) for i, j in pairs if cv[i] != cb[j]]
        out.append(f"At ω = {num(w)}, on the {len(pairs)} kbN values both studies ran, n = "
                   f"{n_var} against the paper's n = 2: the motion label changes at "
                   f"{_values(len(label_diff))} and the main frequency components (what "
                   f"Table 2's rows are made of) at {_values(len(comp_diff))}.")
        for name, diff in (("label", label_diff), ("components", comp_diff)):
            if diff:
                out.append(table(["kbN", f"{name} at n = 2", f"{name} at n = {n_var}"],
                                 [[num(v), a, b] for v, a, b in diff], "rll"))
        changes = []
        for vname, lab in (("y2", "y2"), ("yb_midspan", "yb at midspan"),
                           ("yb_vehicle", "yb under the vehicle")):
            try:
                av, ab = amplitude(dv, vname), amplitude(db, vname)
            except (KeyError, ValueError):
                continue
            rel = np.array([av[i] / ab[j] for i, j in pairs])
            changes.append(f"{lab} {num(np.min(rel), 3)} to {num(np.max(rel), 3)}")
        if changes:
            out.append(" The peak-to-peak ranges at n = "
                       f"{n_var} are, as multiples of those at n = 2 over these values: "
                       + "; ".join(changes) + ".")
    return "\n".join(out) + "\n" if out else f"`{VARIANT}` has no ω in common with `{BASE}`.\n"
