"""The numbers the hand-written chapters quote, as MyST ``{{ name }}`` substitutions."""

from __future__ import annotations

import math
from collections import Counter

from ...paper.vocabulary import (AGREE_FRACTION, CHAOTIC, CONVERGENCE_PARAMETER,
                                 DISAGREE_FRACTION, NOT_DECIDED, PERIOD_1, QUASI_PERIODIC,
                                 UNBOUNDED, VERDICTS, is_periodic)
from ...model.profile import OPTIONS
from ..bookdata import BookData, motion_counts
from ..fmt import num, pct
from .convergence import convergence_numbers
from .prose import paper_range


def _table1_and_ranges(data: BookData, sub: dict[str, str]) -> None:
    """Table 1's implied values, and the paper's swept ranges against them."""
    names = list(data.params["profiles"])
    lit = data.profile(names[0])
    imp = lit["implied"]
    sub["table1_profile"] = names[0]
    for k in ("Omega_rad_s", "kbL", "kbN", "mu", "mu1", "f0", "fp", "omega_of_omega0", "cb",
              "g", "force_scale_N", "mass_scale_kg"):
        sub[f"t1_{k}"] = num(imp.get(k))
    sub["t1_fp_given"] = "none" if not imp.get("fp") else num(imp["fp"])
    sub["t1_omega0_hz"] = num(lit["table1"]["load"]["omega0_hz"]["value"])
    sub["lit_fp"] = num(lit["effective"]["fp"])
    paper = data.params["paper"]
    rng = paper["sweep_ranges"]
    for k, (lo, hi) in rng.items():
        sub[f"paper_{k}_min"] = num(lo, 5)
        sub[f"paper_{k}_max"] = num(hi, 5)
        sub[f"paper_{k}_range"] = paper_range(k, lo, hi)
    pw = sorted({w for ws in paper["omegas"].values() for w in ws})
    sub["paper_omega_range"] = f"{num(pw[0])} … {num(pw[-1])}" if pw else "n/a"
    sub["paper_omega_max"] = num(pw[-1]) if pw else "n/a"
    sub["kbN_factor"] = (f"{num(rng['kbN'][0] / imp['kbN'], 2)} … "
                         f"{num(rng['kbN'][1] / imp['kbN'], 2)}") if imp.get("kbN") else "n/a"
    sub["mu_factor"] = (f"{num(imp['mu'] / rng['mu'][1], 2)} … "
                        f"{num(imp['mu'] / rng['mu'][0], 2)}") if imp.get("mu") else "n/a"
    sub["omega_factor"] = (f"{num(imp['omega_of_omega0'] / pw[-1], 3)} … "
                           f"{num(imp['omega_of_omega0'] / pw[0], 3)}") if pw else "n/a"
    sub["kbL_over_pi4"] = num(imp["kbL"] / math.pi**4, 3)


def _reference_point(data: BookData, sub: dict[str, str]) -> None:
    """The reference point's linearisation: frequencies, where omega sits."""
    ref = data.params.get("reference")
    sub.update({"ref_study": "n/a", "ref_f1": "n/a", "ref_fmax": "n/a",
                "ref_omega_over_f1": "n/a", "ref_omega": "n/a", "ref_profile": "n/a",
                "ref_f1_osc": "n/a", "ref_stable": "n/a", "eq4_max_real": "n/a",
                "omega_over_f1_max": "n/a"})
    if ref:
        rec = data.params["studies"][ref["study"]]
        mid = rec["linearisation"][len(rec["linearisation"]) // 2]
        f = mid["frequencies"]
        osc = [x for x, d in zip(f, mid["damped"]) if d > 0]
        w = mid["omegas"][0]
        sub.update({"ref_study": ref["study"], "ref_profile": rec["profile_name"],
                    "ref_f1": num(f[0]), "ref_fmax": num(f[-1]),
                    "ref_omega": num(w["omega"]), "ref_omega_over_f1": num(w["ratios"][0], 3),
                    "ref_f1_osc": num(min(osc)) if osc else "n/a",
                    "ref_stable": "stable" if mid["stable"] else "unstable"})
        eq4 = (data.params.get("option_effects", {}).get("interaction_sign", {})
               .get("values", {}).get("eq4", {}))
        if "max_real" in eq4:
            sub["eq4_max_real"] = num(eq4["max_real"], 3)
        ratios = [ow["ratios"][0] for r in data.params["studies"].values()
                  if r["name"] in data.studies
                  for pt in r["linearisation"] for ow in pt["omegas"]]
        if ratios:
            sub["omega_over_f1_max"] = num(max(ratios), 3)


def _motions(data: BookData, sub: dict[str, str]) -> None:
    """How many swept values have each motion (sweeps only, no examples)."""
    counts = Counter()
    for s in data.studies.values():
        if s.parameter == CONVERGENCE_PARAMETER or s.is_example:
            continue
        for ds in s.datasets.values():
            counts.update(motion_counts(ds))
    n = sum(counts.values())
    periodic = sum(v for k, v in counts.items() if is_periodic(k))
    sub.update({"n_points": str(n), "n_period1": str(counts.get(PERIOD_1, 0)),
                "share_period1": pct(counts.get(PERIOD_1, 0), n),
                "n_other_periodic": str(periodic - counts.get(PERIOD_1, 0)),
                "n_quasi": str(counts.get(QUASI_PERIODIC, 0)),
                "n_chaotic": str(counts.get(CHAOTIC, 0)),
                "n_undecided": str(sum(counts.get(x, 0) for x in NOT_DECIDED)),
                "n_unbounded": str(counts.get(UNBOUNDED, 0))})
    sub["n_studies"] = str(len(data.studies))
    sub["study_list"] = ", ".join(data.studies)


def _claims(data: BookData, sub: dict[str, str]) -> None:
    """How many claims agree, partly, disagree, cannot be tested."""
    vc = Counter(r["verdict"] for r in data.verdicts.values())
    sub["n_claims"] = str(len(data.claims))
    for v in VERDICTS:
        sub[f"n_{v.replace(' ', '_')}"] = str(vc.get(v, 0))
    sub["n_tested"] = str(len(data.claims) - vc.get("not testable", 0))
    sub["agree_fraction"] = pct(AGREE_FRACTION, 1.0)
    sub["disagree_fraction"] = pct(DISAGREE_FRACTION, 1.0)


def _convergence(data: BookData, sub: dict[str, str]) -> None:
    """Section 3.1: the amplitude at n = 2 against the largest n."""
    conv = convergence_numbers(data)
    sub["conv_n_max"] = str(conv.get("n_max", "n/a"))
    sub["conv_n_list"] = conv.get("n_list", "n/a")
    for v in ("y2", "yb1", "yb_exciter", "yb_midspan"):
        sub[f"conv_{v}_n2"] = conv.get(f"{v}_n2_vs_max", "n/a")


def _run_settings(data: BookData, sub: dict[str, str]) -> None:
    """Run settings of the reference study, the classifier's thresholds, commits."""
    refrec = data.reference_study() or {}
    st = refrec.get("settings", {})
    for k in ("transient_periods", "sampled_periods", "steps_per_period", "dense_per_period",
              "dense_periods", "lyapunov_rtol", "lyapunov_atol", "lyapunov_max_periods"):
        sub[f"set_{k}"] = str(st.get(k, "default"))
    sub["n_options"] = str(len(OPTIONS))
    from ...analysis.classify import DEFAULTS as CLASSIFY
    from ...analysis.lyapunov import CONFIDENCE as LYAPUNOV_CONFIDENCE

    sub["cls_max_period"] = str(CLASSIFY["max_period"])
    sub["cls_rtol"] = num(CLASSIFY["rtol"])
    sub["cls_lyap_chaos"] = num(CLASSIFY["lyap_chaos"])
    sub["lyap_confidence"] = num(100 * LYAPUNOV_CONFIDENCE)
    commits = {ds.attrs.get("git_commit", "") for s in data.studies.values()
               for ds in s.datasets.values()}
    sub["git_commit"] = ", ".join(sorted(c[:12] + ("-dirty" if c.endswith("-dirty") else "")
                                         for c in commits if c)) or "unknown"


STEPS = (_table1_and_ranges, _reference_point, _motions, _claims, _convergence, _run_settings)


def substitutions(data: BookData) -> dict[str, str]:
    """Numbers for MyST ``{{ name }}`` substitutions; every key is always present."""
    sub: dict[str, str] = {}
    for step in STEPS:
        step(data, sub)
    return sub
