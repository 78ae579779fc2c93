"""Fragments of the chapter "Where the dynamics live": the regime maps, the continuation
sweeps, and the verdict on an alternative reading of the parameters.  Every sentence is
computed from results/maps/*.nc and the analysed continuation datasets.

A cell is *rich* when its motion is period-k with k >= 2, quasi-periodic or chaotic;
*unresolved* when it is transient or undecided (more periods would be needed to tell).  A row
(one omega) with more than :data:`UNRESOLVED_ROW` of its cells unresolved is an *unresolved
row*: its transients outlast the run, so its other labels are not trusted either; rich cells
are counted only in resolved rows, and those of unresolved rows are reported apart.

A row is also unresolved when the transient cannot have died out: when the slowest mode of
the system linearised at the static equilibrium (decay rate |max Re lambda| per unit tau, from
the book's parameters.json) decays by fewer than :data:`SETTLED_EFOLDS` e-folds over the
transient periods at that omega.  At high omega a forcing period is short beside the decay
time of the lightly damped beam modes, so a fixed number of periods settles less and less.
"""

from __future__ import annotations

import json
from collections import Counter
from pathlib import Path
from typing import Any

import numpy as np

from ..analysis.classify import MOTION_CODES
from .fmt import num, pct, table

RICH_CODES = {MOTION_CODES["quasi-periodic"], MOTION_CODES["chaotic"]}
UNRESOLVED_CODES = {MOTION_CODES["transient"], MOTION_CODES["undecided"]}
UNRESOLVED_ROW = 0.1
SETTLED_EFOLDS = 10.0
#: the paper's excitation frequencies (all its studies): 1.07 .. 3.15
PAPER_OMEGAS = (1.07, 3.15)


def load_map(path: Path):
    import xarray as xr

    with xr.open_dataset(path) as ds:
        return ds.load()


def rich_mask(codes: np.ndarray) -> np.ndarray:
    c = np.asarray(codes).astype(int)
    return ((c >= 2) & (c < 100)) | np.isin(c, list(RICH_CODES))


def label_of(code: int) -> str:
    names = {v: k for k, v in MOTION_CODES.items()}
    return f"period-{code}" if 0 < code < 100 else names.get(int(code), "undecided")


def settling_efolds(record: dict, transient_periods: float) -> dict[float, float]:
    """omega -> e-folds of decay of the slowest linear mode over the transient periods, from
    a study's parameters.json record (the least damped of its sampled values)."""
    out: dict[float, float] = {}
    for sample in record.get("linearisation", []):
        rate = -float(sample["max_real"])
        for per in sample["omegas"]:
            period_tau = 2 * np.pi / float(per["omega_tau"])
            e = rate * transient_periods * period_tau
            out[float(per["omega"])] = min(out.get(float(per["omega"]), np.inf), e)
    return out


def unresolved_rows(codes, row_efolds) -> np.ndarray:
    """Which rows of motion ``codes`` (a row per omega) are unresolved: more than
    :data:`UNRESOLVED_ROW` of their cells transient or undecided, or their slowest linear
    mode decays by fewer than :data:`SETTLED_EFOLDS` e-folds over the transient
    (``row_efolds``, one per row: :func:`settling_efolds`)."""
    unresolved = np.isin(np.atleast_2d(codes), list(UNRESOLVED_CODES))
    return (unresolved.mean(axis=1) > UNRESOLVED_ROW) | (np.asarray(row_efolds) < SETTLED_EFOLDS)


def map_summary(m, record: dict | None = None) -> dict[str, Any]:
    """Counts, the rich cells' extent, the largest Lyapunov exponent, and rows with rich
    motion inside the paper's parameter range and omegas.  ``record``: the study's entry of
    parameters.json (for the settling of each row)."""
    p = m.attrs["parameter"]
    codes = np.asarray(m["motion"].values).astype(int)
    lam = np.asarray(m["lyapunov_per_period"].values, dtype=float)
    omegas, values = m["omega"].values, m[p].values
    try:
        transient = float(json.loads(m.attrs.get("settings", "{}"))["transient_periods"])
    except (KeyError, TypeError, ValueError):
        transient = np.inf
    unresolved = np.isin(codes, list(UNRESOLVED_CODES))
    efolds = settling_efolds(record or {}, transient)
    row_efolds = np.array([efolds.get(float(w), np.inf) for w in omegas])
    unsettled = row_efolds < SETTLED_EFOLDS
    bad_rows = unresolved_rows(codes, row_efolds)
    rich_all = rich_mask(codes)
    rich = rich_all & ~bad_rows[:, None]
    counts: dict[str, int] = {}
    for c in codes.ravel():
        counts[label_of(c)] = counts.get(label_of(c), 0) + 1
    out = {"name": json.loads(m.attrs.get("study", "{}")).get("name", ""), "parameter": p,
           "profile": json.loads(m.attrs.get("study", "{}")).get("profile", ""),
           "n": codes.size, "n_omega": omegas.size, "n_values": values.size,
           "omega_range": (float(omegas.min()), float(omegas.max())),
           "value_range": (float(values.min()), float(values.max())),
           "counts": counts, "n_rich": int(rich.sum()),
           "n_unresolved": int(unresolved.sum()),
           "n_unresolved_rows": int(bad_rows.sum()),
           "unresolved_omegas": ((float(omegas[bad_rows].min()), float(omegas[bad_rows].max()))
                                 if bad_rows.any() else None),
           "n_rich_in_unresolved_rows": int((rich_all & bad_rows[:, None]).sum()),
           "n_unbounded": int((codes == MOTION_CODES["unbounded"]).sum())}
    converged = (np.asarray(m["lyapunov_converged"].values) == 1
                 if "lyapunov_converged" in m.variables else np.isfinite(lam))
    out["n_lyap_unconverged"] = int((~converged).sum())
    resolved_lam = np.where(bad_rows[:, None], np.nan, lam)
    if np.isfinite(resolved_lam).any():
        i, j = np.unravel_index(np.nanargmax(resolved_lam), lam.shape)
        out["lyap_max"] = (float(lam[i, j]), float(omegas[i]), float(values[j]),
                           label_of(int(codes[i, j])), bool(converged[i, j]))
    out["transient_periods"] = transient
    out.update(stopping(m))
    out["n_unsettled_rows"] = int(unsettled.sum())
    if np.isfinite(m.attrs.get("kernel_seconds", np.nan)):
        out["kernel_seconds"] = float(m.attrs["kernel_seconds"])
    out["bands"] = rich_bands(omegas, values, rich)
    paper_rows = (omegas >= PAPER_OMEGAS[0]) & (omegas <= PAPER_OMEGAS[1])
    out["n_paper_rows"] = int(paper_rows.sum())
    out["n_rich_paper_omegas"] = int(rich[paper_rows].sum())
    return out


def stopping(m) -> dict[str, Any]:
    """How the map's cells stopped (``stop_reason``: the counts by reason) and the forcing
    periods they integrated, against the fixed-length budget (transient + sampled periods);
    empty for a map from before the cells kept them."""
    if "stop_reason" not in m.variables or "periods_integrated" not in m.variables:
        return {}
    meanings = str(m["stop_reason"].attrs["flag_meanings"]).split()
    codes = np.asarray(m["stop_reason"].values).astype(int).ravel()
    try:
        settings = json.loads(m.attrs.get("settings", "{}"))
        budget = float(settings["transient_periods"]) + float(settings["sampled_periods"])
    except (KeyError, TypeError, ValueError):
        budget = np.nan
    return {"stops": dict(Counter(meanings[c] for c in codes).most_common()),
            "mean_periods": float(np.mean(m["periods_integrated"].values)),
            "budget_periods": budget}


def rich_bands(omegas, values, rich) -> list[dict[str, Any]]:
    """Runs of consecutive omega rows that hold rich cells, with the parameter interval of
    those cells: where the map's rich dynamics live."""
    bands, start = [], None
    rows = rich.any(axis=1)
    for i, has in enumerate(list(rows) + [False]):
        if has and start is None:
            start = i
        elif not has and start is not None:
            block = rich[start:i]
            cols = np.flatnonzero(block.any(axis=0))
            bands.append({"omega": (float(omegas[start]), float(omegas[i - 1])),
                          "value": (float(values[cols[0]]), float(values[cols[-1]])),
                          "cells": int(block.sum()), "rows": i - start})
            start = None
    return bands


def maps_table_md(summaries: list[dict[str, Any]]) -> str:
    """One row per map: what it varies, how much of it is resolved, and where its rich cells
    lie -- the maps side by side."""
    rows = []
    for s in summaries:
        p = s["parameter"]
        if s["bands"]:
            w = f"{num(s['bands'][0]['omega'][0])} … {num(s['bands'][-1]['omega'][1])}"
            lo = min(b["value"][0] for b in s["bands"])
            hi = max(b["value"][1] for b in s["bands"])
            v = f"{p} {num(lo)} … {num(hi)}"
        else:
            w = v = "–"
        resolved = s["n_omega"] - s["n_unresolved_rows"]
        rows.append([f"`{s['name']}`", f"`{s['profile']}`",
                     f"{p} {num(s['value_range'][0])} … {num(s['value_range'][1])}",
                     f"{resolved} of {s['n_omega']}", s["n_rich"], w, v])
    return table(["map", "profile", "swept", "resolved rows", "rich cells",
                  "ω of rich cells", "range of rich cells"], rows) + "\n"


#: what each stop reason (cvbvs.solve.simulate.STOP_REASONS) means for a cell
STOP_PHRASES = {"settled": "on a settled cycle", "shooting": "by shooting to a stable orbit",
                "budget": "at the end of the whole budget (motion that did not settle)",
                "fixed": "after the fixed-length budget (settings.stop: fixed)",
                "unbounded": "on unbounded motion"}


def stops_phrase(stops: dict[str, int], n: int) -> str:
    return ", ".join(f"{STOP_PHRASES.get(reason, reason)}: {count} ({pct(count, n)})"
                     for reason, count in stops.items())


def map_md(s: dict[str, Any], figure: str | None) -> str:
    p = s["parameter"]
    lines = [f"### Map `{s['name']}`: ω × {p}, profile `{s['profile']}`", ""]
    lines.append(f"{s['n_omega']} × {s['n_values']} = {s['n']} values: ω from "
                 f"{num(s['omega_range'][0])} to {num(s['omega_range'][1])}, {p} from "
                 f"{num(s['value_range'][0])} to {num(s['value_range'][1])}.")
    if "kernel_seconds" in s:
        lines.append(f"Integration took {num(s['kernel_seconds'], 3)} s of kernel time, "
                     f"{num(1e3 * s['kernel_seconds'] / s['n'], 3)} ms per value.")
    if "stops" in s:
        lines.append(f"Its cells stopped {stops_phrase(s['stops'], s['n'])}; they integrated "
                     f"{num(s['mean_periods'], 3)} forcing periods on average, against a "
                     f"fixed-length budget of {num(s['budget_periods'])} (transient and "
                     f"sampled; the Lyapunov estimate may extend a run beyond it).")
    lines.append("")
    order = sorted(s["counts"], key=lambda k: (not k.startswith("period-"),
                                               int(k.split("-")[1]) if k.startswith("period-")
                                               else 0, k))
    lines.append(table(["motion", "cells", "share"],
                       [[k, s["counts"][k], pct(s["counts"][k], s["n"])] for k in order]))
    lines.append("")
    if s["n_unresolved_rows"]:
        lo, hi = s["unresolved_omegas"]
        lines.append(f"**{s['n_unresolved_rows']} of {s['n_omega']} rows are unresolved** (more "
                     f"than {pct(UNRESOLVED_ROW, 1)} of their cells transient or undecided, or the "
                     f"slowest linear mode decayed by fewer than {num(SETTLED_EFOLDS)} e-folds "
                     f"over the {num(s['transient_periods'])} transient periods), at ω "
                     f"from {num(lo)} to {num(hi)}: there the transient outlasts the run, and "
                     f"their {s['n_rich_in_unresolved_rows']} cells labelled rich are not "
                     f"counted below.")
        lines.append("")
    if s["n_rich"] == 0:
        lines.append(f"**No cell of a resolved row shows rich motion** (period ≥ 2, "
                     f"quasi-periodic or chaotic); {s['n_unresolved']} cells in all are "
                     f"unresolved.")
    else:
        lines.append(f"**{s['n_rich']} of {s['n']} cells ({pct(s['n_rich'], s['n'])}) in "
                     f"resolved rows show rich motion**; {s['n_unresolved']} cells in all are "
                     f"transient or undecided. Where they lie (runs of ω rows with rich cells):")
        lines.append("")
        lines.append(table(["ω from", "ω to", "rows", f"{p} from", f"{p} to", "rich cells"],
                           [[num(b["omega"][0]), num(b["omega"][1]), b["rows"],
                             num(b["value"][0]), num(b["value"][1]), b["cells"]]
                            for b in s["bands"]]))
    if "lyap_max" in s:
        lam, w, v, label, converged = s["lyap_max"]
        lines.append("")
        lines.append(f"Largest Lyapunov exponent in the resolved rows: {num(lam, 3)} per "
                     f"forcing period, at ω = {num(w)}, {p} = {num(v)} ({label}; the estimate "
                     f"{'converged' if converged else 'did not converge'}).")
    if s["n_lyap_unconverged"]:
        lines.append("")
        lines.append(f"{s['n_lyap_unconverged']} of {s['n']} Lyapunov estimates did not settle "
                     f"over the sampled periods (drift over the last half above 0.01 + 0.05 |λ| "
                     f"per period). A period-k label rests on the Poincaré samples alone "
                     f"(`cvbvs.analysis.classify`), so a positive estimate at a period-1 cell "
                     f"is such a finite-time effect; for the other motions the estimate decides "
                     f"between chaotic and quasi-periodic.")
    lines.append("")
    lines.append(f"At the paper's excitation frequencies (ω in [{PAPER_OMEGAS[0]}, "
                 f"{PAPER_OMEGAS[1]}], {s['n_paper_rows']} rows): {s['n_rich_paper_omegas']} "
                 f"rich cells.")
    if figure:
        lines += ["", f"```{{figure}} /figures/maps/{figure}.png", f":name: map-{figure}",
                  f":width: 100%", "",
                  f"Regime map `{s['name']}`: (a) motion type, (b) largest Lyapunov exponent "
                  f"per forcing period.", "```"]
    return "\n".join(lines) + "\n"


def hysteresis(up, down, dof: str = "yb1", rtol: float = 1e-2) -> np.ndarray:
    """Per value: True where the upward and downward sweeps reached different attractors --
    a different motion label, or periodic motions of the same period whose Poincare points
    differ by more than ``rtol`` of the attractor's size."""
    p = up.attrs["parameter"]
    if not np.array_equal(up[p].values, down[p].values):
        raise ValueError("the two sweeps have different values")
    lab_u = up["motion_label"].values.astype(str)
    lab_d = down["motion_label"].values.astype(str)
    pu = up["poincare_displacement"].sel(dof=dof).values
    pd = down["poincare_displacement"].sel(dof=dof).values
    out = lab_u != lab_d
    for i in np.flatnonzero(~out):
        if not lab_u[i].startswith("period-"):
            continue
        k = int(lab_u[i].split("-")[1])
        a, b = np.sort(pu[i, -k:]), np.sort(pd[i, -k:])
        scale = max(np.nanmax(pu[i]) - np.nanmin(pu[i]), np.nanmax(np.abs(pu[i])), 1e-300)
        out[i] = bool(np.nanmax(np.abs(a - b)) > rtol * scale)
    return out


def continuation_md(name: str, up, down, figure: bool) -> str:
    p = up.attrs["parameter"]
    x = up[p].values
    diff = hysteresis(up, down)
    omega = float(up.attrs["omega"])
    lines = [f"### Continuation `{name}`: {p} up and down at ω = {num(omega)}", ""]
    lu = up["motion_label"].values.astype(str)
    ld = down["motion_label"].values.astype(str)
    if not diff.any():
        lines.append(f"The upward and the downward sweep reach the same attractor at every "
                     f"one of the {x.size} values: no hysteresis, no coexisting attractors.")
    else:
        idx = np.flatnonzero(diff)
        lines.append(f"At {idx.size} of {x.size} values the two sweeps end on different "
                     f"attractors (coexisting attractors, hysteresis), {p} from "
                     f"{num(x[idx[0]])} to {num(x[idx[-1]])}:")
        lines.append("")
        shown = idx if idx.size <= 12 else np.concatenate([idx[:6], idx[-6:]])
        pu = up["poincare_displacement"].sel(dof="yb1").values
        pd = down["poincare_displacement"].sel(dof="yb1").values

        def last(a, i):  # the last Poincare sample: which branch a periodic motion is on
            return num(float(a[i, -1]), 3)

        lines.append(table([p, "up", "down", "yb1 (up, last sample)", "yb1 (down, last sample)"],
                           [[num(x[i]), lu[i], ld[i], last(pu, i), last(pd, i)]
                            for i in shown]))
        if idx.size > 12:
            lines.append(f"\n({idx.size - 12} more values between these.)")
    if figure:
        lines += ["", f"```{{figure}} /figures/continuation/{name}.png",
                  f":name: continuation-{name}", ":width: 100%", "",
                  f"Continuation `{name}`: the upward sweep (blue dots) and the downward sweep "
                  f"(red crosses) overlaid; bottom: their largest Lyapunov exponents.", "```"]
    return "\n".join(lines) + "\n"


def verdict_md(summaries: list[dict[str, Any]]) -> str:
    """Is there one documented reading of the parameters under which the paper's sweeps mix
    motions?  Judged on the maps of the paper's readings (profiles other than diagnostic)."""
    readings = [s for s in summaries if s["profile"] != "diagnostic"]
    if not readings:
        return "No regime map of a reading of the paper's parameters was run.\n"
    rich_at_paper = [s for s in readings if s["n_rich_paper_omegas"] > 0]
    total = sum(s["n"] for s in readings)
    rich = sum(s["n_rich"] for s in readings)
    names = ", ".join(f"`{s['name']}`" for s in readings)
    lines = []
    if not rich_at_paper:
        lines.append(
            f"**No alternative profile.** On the maps of the paper's readings "
            f"({names}; {total} values in all) no "
            f"cell at the paper's excitation frequencies (ω in [{PAPER_OMEGAS[0]}, "
            f"{PAPER_OMEGAS[1]}]) shows rich motion, over parameter ranges far wider than the "
            f"paper's. We found no single documented change to the printed parameters that "
            f"makes the paper's sweeps show a mix of motions, so no alternative profile is "
            f"added; the maps are the evidence.")
    else:
        lines.append(
            "**Rich motion at the paper's frequencies under a reading of the paper:** "
            + "; ".join(f"`{s['name']}` ({s['n_rich_paper_omegas']} cells)"
                        for s in rich_at_paper) + ".")
    lines.append("")
    lines.append(f"Over all their cells, {rich} of {total} ({pct(rich, total)}) show rich "
                 f"motion" + (": " + "; ".join(
                     f"`{s['name']}` at ω from {num(s['bands'][0]['omega'][0])} to "
                     f"{num(s['bands'][-1]['omega'][1])}"
                     for s in readings if s["bands"]) if rich else "") + ".")
    return "\n".join(lines) + "\n"
