"""The claim-by-claim chapter: a summary per section, then every claim with its verdict."""

from __future__ import annotations

from collections import Counter

from ...paper.vocabulary import SECTIONS, VERDICTS
from ..bookdata import BookData
from ..fmt import esc, num, slug, table
from .prose import SECTION_TITLES, VERDICT_MARK, claim_target, result_text, sentence, why_text


def claims_summary_md(data: BookData) -> str:
    rows = []
    total = Counter()
    for sec in SECTIONS:
        cs = [c for c in data.claims if c["section"] == sec]
        if not cs:
            continue
        cnt = Counter(data.verdicts[c["id"]]["verdict"] for c in cs)
        total.update(cnt)
        rows.append([SECTION_TITLES.get(sec, sec), str(len(cs))]
                    + [str(cnt.get(v, 0)) for v in VERDICTS])
    rows.append(["**all**", f"**{sum(total.values())}**"]
                + [f"**{total.get(v, 0)}**" for v in VERDICTS])
    return table(["section", "claims"] + list(VERDICTS), rows, "lrrrrr")


def claims_chapter_md(data: BookData) -> str:
    out = []
    for sec in SECTIONS:
        cs = [c for c in data.claims if c["section"] == sec]
        if not cs:
            continue
        out.append(f"## {SECTION_TITLES.get(sec, sec)}\n")
        for c in cs:
            r = data.verdicts[c["id"]]
            om = f"ω = {num(c['omega'])}" if c["omega"] is not None else "all ω"
            target = (f" — claimed: {esc(claim_target(c))}"
                      if c["kind"] in ("interval", "point") else "")
            out.append(f"(claim-{slug(c['id'])})=")
            out.append(f"{VERDICT_MARK[r['verdict']]} **{esc(c['id'])}** · {c['kind']} · "
                       f"{om}{target}\n")
            out.append(f"> {esc(c['quote'])}\n")
            ours = result_text(r)
            out.append((f"*Ours:* {esc(sentence(ours))} " if ours != "–" else "")
                       + f"*Why:* {esc(sentence(why_text(c, r)))}"
                       + (f" *Note:* {esc(sentence(c['note']))}" if c.get("note") else "") + "\n")
            for name, vv in data.variant_verdicts.items():
                w = vv[c["id"]]
                if w["verdict"] != r["verdict"]:
                    out.append(f"*With the variant study `{name}`:* "
                               f"{VERDICT_MARK[w['verdict']]} ({esc(result_text(w))}).\n")
    return "\n".join(out) + "\n"
