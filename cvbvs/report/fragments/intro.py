"""The introduction's headline findings and the list of chapters of this build."""

from __future__ import annotations

from collections import Counter

from ...paper.vocabulary import (CHAOTIC, CONVERGENCE_PARAMETER, NOT_DECIDED, PAPER_STUDIES,
                                 PERIOD_1, QUASI_PERIODIC, is_periodic)
from ..bookdata import BookData, motion_counts
from ..fmt import num, pct, table
from .substitutions import substitutions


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
            higher = sum(v for k, v in c.items() if is_periodic(k)) - c.get(PERIOD_1, 0)
            parts.append(f"with profile `{prof}`, {c.get(PERIOD_1, 0)} of {n} swept values "
                         f"({pct(c.get(PERIOD_1, 0), n)}) are period-1, {higher} have a "
                         f"higher period, {c.get(QUASI_PERIODIC, 0)} are quasi-periodic, "
                         f"{c.get(CHAOTIC, 0)} chaotic and "
                         f"{sum(c.get(x, 0) for x in NOT_DECIDED)} undecided or "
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
