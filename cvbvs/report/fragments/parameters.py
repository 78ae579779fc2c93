"""Fragments of the chapter on Table 1: its values, the dimensionless values it implies, the
mismatch with the swept ranges, natural frequencies, where each omega sits, the options."""

from __future__ import annotations

import json
import math
from typing import Any, Mapping

import numpy as np

from ...paper.vocabulary import CONVERGENCE_PARAMETER, SWEEP_RANGES
from ..bookdata import BookData
from ..fmt import esc, num, table
from .prose import SYMBOLS, fixed_text, paper_range, unit_text


SI_ORDER = ("beam", "vehicle", "load", "geometry")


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


def _linearised(data: BookData):
    """(name, record, linearisation over the sweep, its middle point) of each study run."""
    for name, rec in data.params["studies"].items():
        if name in data.studies:
            lin = rec["linearisation"]
            yield name, rec, lin, lin[len(lin) // 2]


def frequencies_md(data: BookData) -> str:
    """Natural frequencies per study at the middle of its sweep, and their range over it."""
    out = []
    for name, rec, lin, mid in _linearised(data):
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
    for name, rec, lin, mid in _linearised(data):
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
