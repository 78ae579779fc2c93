"""The book's recurring phrases: parameter ranges in the paper's units, motion counts, the
words of a claim and of our result, figure and claim references."""

from __future__ import annotations

from collections import Counter
from typing import Any, Mapping

from ...paper.vocabulary import SWEEP_RANGES, TEXT_SYMBOLS, display_scale, sort_labels
from ..fmt import esc, num, power, scaled, slug


SYMBOLS = TEXT_SYMBOLS


VERDICT_MARK = {"agrees": "{bdg-success}`agrees`", "partly": "{bdg-warning}`partly`",
                "disagrees": "{bdg-danger}`disagrees`",
                "not testable": "{bdg-muted}`not testable`"}


SECTION_TITLES = {"abstract": "Abstract", "3.1": "Section 3.1: convergence",
                  "3.2": "Section 3.2: kbN", "3.3": "Section 3.3: μ",
                  "3.4": "Section 3.4: fp", "3.5": "Section 3.5: Δx", "4": "Conclusions"}


def scale_of(parameter: str) -> float:
    return display_scale(parameter)


def unit_note(parameter: str) -> str:
    s = scale_of(parameter)
    return "" if s == 1.0 else f" (×{power(s)})"


def nb(text: str) -> str:
    """Non-breaking hyphens: a motion label stays on one line in a table."""
    return str(text).replace("-", "\u2011")


def paper_range(parameter: str, lo: float, hi: float) -> str:
    """A swept range in the paper's display unit: '[2.945, 206.15] × 10¹⁰'."""
    sc = scale_of(parameter)
    inner = f"[{scaled(lo, sc, 6)}, {scaled(hi, sc, 6)}]"
    return inner if sc == 1.0 else f"{inner} × {power(sc)}"


def counts_text(counts: Mapping[str, int]) -> str:
    return ", ".join(f"{k} ×{counts[k]}" for k in sort_labels(counts)) or "none"


def range_text(parameter: str, first: float, last: float, n: int) -> str:
    s = scale_of(parameter)
    if n == 1:
        return f"{scaled(first, s)}{unit_note(parameter)}"
    return f"{scaled(first, s)} … {scaled(last, s)}{unit_note(parameter)}, {n} values"


def fixed_text(fixed: Mapping[str, Any]) -> str:
    if not fixed:
        return "profile values"
    return ", ".join(f"{SYMBOLS.get(k, k)} = {num(v)}" for k, v in fixed.items())


def figure_md(name: str, caption: str, prefix: str = "Ours") -> str:
    return (f"```{{figure}} /figures/{name}.png\n:name: fig-{slug(name)}\n:width: 100%\n"
            f":alt: {esc(caption)}\n\n{prefix}: {esc(caption)} (`{name}`)\n```\n")


def figure_ref(name: str) -> str:
    return f"{{numref}}`fig-{slug(name)}`"


def claim_ref(cid: str) -> str:
    """A link to the claim in the claims chapter (non-breaking hyphens keep the id whole)."""
    return f"{{ref}}`{cid.replace('-', chr(0x2011))} <claim-{slug(cid)}>`"


def strip_heading(text: str) -> str:
    lines = [ln for ln in text.splitlines() if not ln.lstrip().startswith("#")]
    return "\n".join(lines).strip() + "\n"


def claim_target(c: Mapping[str, Any]) -> str:
    """What a claim asserts, in a few words: 'chaotic for 5.89 < kbN < 17.67 (×10¹⁰)'."""
    motion = c.get("motion")
    if isinstance(motion, list):
        what = " / ".join(motion)
    else:
        what = motion or ""
    study = c["study"]
    if c["kind"] in ("interval", "point") and study in SWEEP_RANGES:
        s = scale_of(study)
        sym = SYMBOLS.get(study, study)
        lo, hi = scaled(c["lower"], s), scaled(c["upper"], s)
        if c["kind"] == "point":
            where = f"{sym} = {lo}"
        else:
            b = c.get("bounds")
            end = c.get("open_end")
            left = "<" if b == "open" or (b == "half-open" and end == "lower") else "≤"
            right = "<" if b == "open" or (b == "half-open" and end == "upper") else "≤"
            where = f"{lo} {left} {sym} {right} {hi}"
        return f"{what} at {where}{unit_note(study)}"
    return what or c["kind"]


def detail_value(v: Any) -> str:
    if isinstance(v, float):
        return num(v)
    if isinstance(v, list):
        return ", ".join(x if isinstance(x, str) else num(x) for x in v[:8]) \
            + (" …" if len(v) > 8 else "") if v else "none"
    if isinstance(v, str):
        return v
    return num(v) if isinstance(v, (int, float)) else str(v)


def result_text(r: Mapping[str, Any]) -> str:
    """Our result for one claim, in words."""
    if r["kind"] in ("interval", "point"):
        if not r.get("n_values"):
            return "no grid value to compare"
        counts = Counter(r.get("labels", []))
        text = counts_text(counts)
        if r["kind"] == "point" and r.get("nearest") is not None:
            return f"nearest grid value {num(r['nearest'], 6)}: {text}"
        extra = ""
        if r.get("excluded"):
            extra = f"; {len(r['excluded'])} named exception(s) left out"
        return f"{text} over {r['n_values']} grid value(s){extra}"
    parts = []
    for key, d in (r.get("details") or {}).items():
        if isinstance(d, Mapping):
            kv = ", ".join(f"{k.replace('_', ' ')} = {detail_value(v)}" for k, v in d.items()
                           if k != "verdict")
            parts.append(f"{key}: {kv}" + (f" ({d['verdict']})" if "verdict" in d else ""))
        else:
            parts.append(f"{key}: {detail_value(d)}")
    return "; ".join(parts) if parts else "–"


def sentence(text: str) -> str:
    """A sentence with exactly one final full stop."""
    text = str(text).strip()
    return text if text.endswith((".", "?", "!")) else text + "."


def why_text(c: Mapping[str, Any], r: Mapping[str, Any]) -> str:
    bits = [str(r.get("reason") or "")]
    if c["kind"] in ("trend", "general") and c.get("how") and r["verdict"] != "not testable":
        bits.insert(0, f"test: {c['how']}")
    return "; ".join(b for b in bits if b)


def unit_text(unit: str) -> str:
    """SI units as printed: N/m^2 -> N/m², N s/m -> N·s/m, 1 -> – (dimensionless)."""
    if unit == "1":
        return "–"
    return (unit.replace("^2", "²").replace("^3", "³").replace("^4", "⁴")
            .replace(" s", "·s"))
