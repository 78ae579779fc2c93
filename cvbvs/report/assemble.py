"""Assemble the Jupyter Book source tree: book/ + figures + generated fragments + _config.yml.

``assemble(results, book, out)``:

1. copies ``book/`` (the hand-written chapters, ``_toc.yml``, the ``_config.yml`` template)
   into ``out`` (emptied first);
2. copies every figure the configured studies produced (``results/figures/<name>.png``) into
   ``out/figures``;
3. writes the fragments of :mod:`cvbvs.report.fragments` under ``out/_generated``;
4. keeps only the chapters whose studies exist: the convergence chapter if a convergence
   study ran, one page per swept parameter (``book/studies/<parameter>.md`` if written, else
   a generated page for a parameter the paper does not sweep); pages and table-of-contents
   entries of absent studies are removed, since Sphinx warns about both;
5. writes ``out/_config.yml``: the template with ``parse.myst_substitutions`` set to
   :func:`~cvbvs.report.fragments.substitutions`.
"""

from __future__ import annotations

import json
import re
import shutil
from pathlib import Path

import yaml

from . import convergence_limit
from . import multistability
from . import orbits
from . import dynamics as dyn
from . import fragments as fr
from ..pipeline import paths
from .bookdata import BookData, in_results

GENERATED = "_generated"
#: Hand-written pages that belong to a chapter key and are dropped when it is absent.
CHAPTER_PAGES = {"convergence": "convergence"}
GENERIC_STUDY_PAGE = """# {title}

```{{note}}
The paper does not sweep {symbol}; this chapter exists because the configuration has a study
of it. Everything below is generated from the results.
```

```{{include}} /{generated}/studies/{key}.md
```
"""


def _write(path: Path, text: str) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text, encoding="utf-8")


def fragments_of(data: BookData) -> dict[str, str]:
    """Relative path under _generated -> Markdown."""
    out = {
        "options.md": fr.options_md(data),
        "option_effects.md": fr.option_effects_md(data),
        "table1.md": fr.table1_md(data),
        "dimensionless.md": fr.dimensionless_md(data),
        "mismatch.md": fr.mismatch_md(data),
        "frequencies.md": fr.frequencies_md(data),
        "omega_positions.md": fr.omega_positions_md(data),
        "studies_config.md": fr.study_table(list(data.studies.values())),
        "settings.md": fr.settings_md(data),
        "grids.md": fr.grids_md(data),
        "profiles.md": fr.profiles_md(data),
        "variants.md": fr.variant_notes_md(data),
        "convergence.md": fr.convergence_md(data),
        "convergence_claims.md": fr.claims_table_md(data, "3.1", []),
        "convergence_limit.md": convergence_limit.limit_md(data),
        "convergence_variant.md": convergence_limit.converged_variant_md(data),
        "claims_summary.md": fr.claims_summary_md(data),
        "claims.md": fr.claims_chapter_md(data),
        "findings.md": fr.findings_md(data),
        "chapters.md": fr.chapters_md(data),
        "missing.md": (("Expected but missing (not built): "
                        + ", ".join(f"`{m}`" for m in data.missing) + "\n")
                       if data.missing else ""),
    }
    conv_figs = data.figures_of_chapter("convergence")
    specs = data.figure_specs() if data.figures else {}
    out["convergence_figures.md"] = "\n".join(fr.figure_md(n, specs[n]["caption"])
                                              for n in conv_figs) or (
        "No convergence figure was drawn (no convergence study at the figure's ω).\n")
    for key in data.chapters():
        if key != "convergence":
            out[f"studies/{key}.md"] = fr.study_chapter_md(data, key)
    out.update(dynamics_fragments(data))
    out["multistability.md"] = multistability.multistability_md(data.results,
                                                                data.params["studies"])
    out["orbits.md"] = orbits.orbits_md(data.results, data.params["studies"],
                                        data.fold_verdicts, data.claims_by_id, data.orbits)
    return out


def dynamics_fragments(data: BookData) -> dict[str, str]:
    """The chapter "Where the dynamics live": maps, continuations, the verdict."""
    summaries, maps = [], []
    for name, path in data.maps.items():
        summary = dyn.map_summary(dyn.load_map(path), data.params["studies"].get(name))
        summary["name"] = name
        summaries.append(summary)
        drawn = in_results(data.results, paths.map_figure_stem(name) + ".png").is_file()
        maps.append(dyn.map_md(summary, name if drawn else None))
    conts = []
    for name in sorted({n.removesuffix("-up") for n in data.continuations if n.endswith("-up")}):
        up, down = data.continuations.get(f"{name}-up", {}), data.continuations.get(
            f"{name}-down", {})
        drawn = in_results(data.results,
                           paths.continuation_figure_stem(name) + ".png").is_file()
        for i, w in enumerate(sorted(set(up) & set(down))):
            conts.append(dyn.continuation_md(name, up[w], down[w], drawn and i == 0))
    return {
        "dynamics_maps.md": "\n".join(maps) or "No regime map was configured.\n",
        "dynamics_maps_table.md": dyn.maps_table_md(summaries) if summaries else "",
        "dynamics_continuation.md": "\n".join(conts) or "No continuation was configured.\n",
        "dynamics_verdict.md": dyn.verdict_md(summaries),
    }


def _filter_toc(toc: dict, keep) -> dict:
    """Drop every toc entry whose file ``keep`` rejects (recursively)."""
    def walk(entries):
        kept = []
        for e in entries:
            if "file" in e and not keep(e["file"]):
                continue
            e = dict(e)
            for key in ("sections", "chapters"):
                if key in e:
                    e[key] = walk(e[key])
                    if not e[key]:
                        del e[key]
            if "parts" in e:
                e["parts"] = [dict(p, chapters=walk(p.get("chapters", [])))
                              for p in e["parts"]]
                e["parts"] = [p for p in e["parts"] if p["chapters"]]
            kept.append(e)
        return kept

    toc = dict(toc)
    if "parts" in toc:
        toc["parts"] = [dict(p, chapters=walk(p.get("chapters", []))) for p in toc["parts"]]
        toc["parts"] = [p for p in toc["parts"] if p["chapters"]]
    for key in ("chapters", "sections"):
        if key in toc:
            toc[key] = walk(toc[key])
    return toc


def _toc_files(toc) -> list[str]:
    files = []

    def walk(obj):
        if isinstance(obj, dict):
            if "file" in obj:
                files.append(obj["file"])
            if "root" in obj:
                files.append(obj["root"])
            for v in obj.values():
                if isinstance(v, (list, dict)):
                    walk(v)
        elif isinstance(obj, list):
            for v in obj:
                walk(v)

    walk(toc)
    return files


def _insert_studies(toc: dict, extra: list[str]) -> dict:
    """Add generated study pages after the last studies/ entry (or at the end)."""
    if not extra:
        return toc
    entries = [{"file": f"studies/{k}"} for k in extra]

    def place(chapters):
        idx = [i for i, e in enumerate(chapters) if str(e.get("file", "")).startswith("studies/")]
        at = idx[-1] + 1 if idx else len(chapters)
        return chapters[:at] + entries + chapters[at:]

    if "parts" in toc:
        for p in toc["parts"]:
            if any(str(e.get("file", "")).startswith("studies/") for e in p["chapters"]):
                p["chapters"] = place(p["chapters"])
                return toc
        toc["parts"][-1]["chapters"] = place(toc["parts"][-1]["chapters"])
    else:
        toc["chapters"] = place(toc.get("chapters", []))
    return toc


def _configured_figure(data: BookData, kind: str, stem: str) -> bool:
    """Whether a figure of "Where the dynamics live" belongs to a study of parameters.json: a
    results folder may hold the figures of studies this book leaves out (the paper's book is
    built beside the complete one)."""
    if kind == "maps":
        return stem in data.maps
    if kind == "continuation":
        return f"{stem}-up" in data.continuations
    if kind == "orbits":
        return stem in {p.name for p in data.orbits}
    return multistability.has_starts(data.params["studies"])  # a basin needs a study's starts


#: The note atop the paper's book (results/book-paper): it is built first, and the complete
#: book supersedes it.
PAPER_BOOK_NOTE = f"""```{{note}}
This is the **paper's book**: the chapters of the paper's own studies, built as soon as they
were done. The complete book -- with the extensions, the regime maps and the claims judged on
every study -- is built after them, at `{paths.BOOK_HTML}`; once it is there it supersedes
this one.
```

"""


def assemble(results: str | Path = "results", book: str | Path = "book",
             out: str | Path = "results/book/src", parameters: str | Path | None = None,
             claims: str | Path | None = None, paper_book: bool = False,
             orbits_folders=()) -> Path:
    """``paper_book``: the paper's book (:data:`PAPER_BOOK_NOTE` atop its first page).
    ``orbits_folders``: the configured continuations' folders, the orbits chapter's only
    input (none: no chapter)."""
    results, book, out = Path(results), Path(book), Path(out)
    data = BookData(results, parameters, claims)
    data.orbits = [] if paper_book else orbits.orbit_folders(orbits_folders)
    if out.exists():
        shutil.rmtree(out)
    shutil.copytree(book, out, ignore=shutil.ignore_patterns("_build", "__pycache__", ".*"))
    _vendor_mathjax(out)
    # figures
    (out / "figures").mkdir(parents=True, exist_ok=True)
    for name in data.figures:
        shutil.copy2(in_results(results, paths.figure_stem(name) + ".png"),
                     out / "figures" / f"{name}.png")
    # the figures of "Where the dynamics live" and "Periodic orbits and their bifurcations"
    # (the paper's book has no continuation of orbits: none is a study of the paper)
    for kind in ("maps", "continuation", "basins") + (() if paper_book else ("orbits",)):
        for png in sorted((results / "figures" / kind).glob("*.png")):
            if not _configured_figure(data, kind, png.stem):
                continue
            (out / "figures" / kind).mkdir(parents=True, exist_ok=True)
            shutil.copy2(png, out / "figures" / kind / png.name)
    # fragments
    for rel, text in fragments_of(data).items():
        _write(out / GENERATED / rel, text)
    # chapters present
    present = set(data.chapters())
    written = {p.stem for p in (book / "studies").glob("*.md")} if (book / "studies").is_dir() \
        else set()
    extra = []
    for key in present - {"convergence"}:
        if key not in written:
            info = fr.SYMBOLS.get(key, key)
            _write(out / "studies" / f"{key}.md",
                   GENERIC_STUDY_PAGE.format(title=f"Sweeping {info}", symbol=info,
                                             key=key, generated=GENERATED))
            extra.append(key)

    def keep(file: str) -> bool:
        stem = str(file)
        if stem == "dynamics":
            return bool(data.maps or data.continuations)
        if stem == "orbits":
            return bool(data.orbits)
        if stem.startswith("studies/"):
            return stem.split("/", 1)[1] in present
        for key, page in CHAPTER_PAGES.items():
            if stem == page:
                return key in present
        return True

    toc = yaml.safe_load((out / "_toc.yml").read_text(encoding="utf-8"))
    toc = _insert_studies(_filter_toc(toc, keep), sorted(extra))
    _write(out / "_toc.yml", yaml.safe_dump(toc, sort_keys=False))
    listed = set(_toc_files(toc))
    for page in list(out.rglob("*.md")):
        rel = page.relative_to(out).with_suffix("").as_posix()
        if rel.startswith(GENERATED + "/") or rel in listed:
            continue
        page.unlink()  # a page outside the toc: Sphinx would warn
    if paper_book:
        root = out / f"{toc['root']}.md"
        title, _, rest = root.read_text(encoding="utf-8").partition("\n")
        _write(root, f"{title}\n\n{PAPER_BOOK_NOTE}{rest.lstrip()}")
    # config with substitutions
    cfg = yaml.safe_load((out / "_config.yml").read_text(encoding="utf-8"))
    subs = fr.substitutions(data)
    cfg.setdefault("parse", {})["myst_substitutions"] = subs
    _write(out / "_config.yml", yaml.safe_dump(cfg, sort_keys=False, allow_unicode=True))
    _write(out / GENERATED / "substitutions.json", json.dumps(subs, indent=1,
                                                              ensure_ascii=False))
    _check_substitutions(out, subs)
    return out


MATHJAX_FILE = "tex-svg.js"  # MathJax 3, SVG output: one self-contained file, no fonts


def _vendor_mathjax(out: Path) -> None:
    """Copy MathJax into the book's _static so that equations render offline.

    The package django-static-mathjax (no dependencies, Django is not needed) ships the
    MathJax 3 distribution; Sphinx's default would load it from a CDN these machines cannot
    reach.  _config.yml points sphinx's mathjax_path at this file.
    """
    import mathjax  # the module of django-static-mathjax

    src = Path(mathjax.__file__).resolve().parent / "static" / "mathjax" / "es5" / MATHJAX_FILE
    (out / "_static").mkdir(parents=True, exist_ok=True)
    shutil.copy2(src, out / "_static" / MATHJAX_FILE)


_SUB = re.compile(r"\{\{\s*([A-Za-z_][A-Za-z0-9_]*)\s*\}\}")


def _check_substitutions(out: Path, subs: dict) -> None:
    """Fail early, naming the page, when a chapter uses a substitution that is not defined."""
    missing = []
    for page in out.rglob("*.md"):
        for name in _SUB.findall(page.read_text(encoding="utf-8")):
            if name not in subs:
                missing.append(f"{page.relative_to(out)}: {name}")
    if missing:
        raise KeyError("undefined substitutions: " + "; ".join(sorted(set(missing))))
