"""The generated part of one parameter chapter (Sections 3.2-3.5): our studies, motion
types, Lyapunov exponents, figures, example points, Tables 2-5, the section's claims, and the
profile variants."""

from __future__ import annotations

from collections import Counter
import math

import numpy as np

from ...paper.vocabulary import NOT_DECIDED, PAPER_STUDIES, VERDICTS, sort_labels
from ..bookdata import (BookData, StudyData, coordinate_values, lyapunov_stats, motion_counts,
                        motion_labels)
from ..fmt import esc, num, pct, scaled, table
from .prose import (SYMBOLS, VERDICT_MARK, claim_ref, claim_target, counts_text, figure_md,
                    figure_ref, fixed_text, nb, range_text, result_text, scale_of, strip_heading,
                    unit_note)


def study_row(s: StudyData) -> list[str]:
    r = s.record
    return [f"`{s.name}`", f"`{s.profile}`", SYMBOLS.get(s.parameter, s.parameter),
            range_text(s.parameter, r["first"], r["last"], r["n_values"]),
            ", ".join(num(w) for w in s.omegas()), fixed_text(r["fixed"])]


def study_table(studies: list[StudyData]) -> str:
    return table(["study", "profile", "swept", "grid", "ω", "fixed"],
                 [study_row(s) for s in studies])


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
            decided = total - sum(c.get(x, 0) for x in NOT_DECIDED)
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
    from ...pipeline.figures import PAPER_FIGURES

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


def shared_values(x: np.ndarray, y: np.ndarray, scale: float) -> list[tuple[int, int]]:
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
            pairs = shared_values(coordinate_values(ds, parameter), coordinate_values(base, parameter),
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
