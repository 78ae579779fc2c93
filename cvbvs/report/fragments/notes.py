"""Fragments of the notes chapter: run settings, grids, profiles and their variants."""

from __future__ import annotations

from collections import Counter

import numpy as np

from ...paper.vocabulary import CONVERGENCE_PARAMETER, sort_labels
from ..bookdata import BookData, motion_counts
from ..fmt import esc, pct, scaled, table
from .prose import SYMBOLS, paper_range, range_text, scale_of, unit_note
from .studies import variant_comparison_md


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
