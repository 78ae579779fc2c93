"""The replicated paper: the Jupyter Book the pipeline builds (workflow/rules/book.smk).

* ``tiny_book`` runs the whole pipeline on the tiny config (.test/config) in a temporary copy of
  the project, as tests/test_pipeline.py does, and checks the site: every page of the table of
  contents exists as HTML, every image and every internal link resolves, and a headless
  Chromium renders a study chapter with its figures (skipped when Chromium is missing).
* ``test_full_config_book`` builds the book for every study of config/config.yaml from
  synthetic analysed datasets (no simulation), so the chapters, figures and variant
  comparisons the small config lacks are built with warnings as errors too.
* Unit tests of the formatting helpers.
"""

from __future__ import annotations

import json
import re
import subprocess
import sys
from html.parser import HTMLParser
from pathlib import Path
from urllib.parse import unquote, urlparse

import numpy as np
import pytest

import yaml
from tiny_project import copy_project, run_snakemake

ROOT = Path(__file__).resolve().parents[1]
CHROMIUM = Path("/usr/bin/chromium")
JUPYTER_BOOK = Path(sys.executable).with_name("jupyter-book")


# --------------------------------------------------------------------------- site checks
class _Refs(HTMLParser):
    def __init__(self):
        super().__init__()
        self.images: list[str] = []
        self.links: list[str] = []

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "img" and a.get("src"):
            self.images.append(a["src"])
        if tag == "a" and a.get("href"):
            self.links.append(a["href"])


def page_refs(page: Path) -> _Refs:
    parser = _Refs()
    parser.feed(page.read_text(encoding="utf-8"))
    return parser


def local_target(page: Path, ref: str) -> Path | None:
    """The file a relative reference points to, or None for external / anchor-only refs."""
    url = urlparse(ref)
    if url.scheme or url.netloc or ref.startswith(("#", "mailto:", "data:", "javascript:")):
        return None
    if not url.path:
        return None
    return (page.parent / unquote(url.path)).resolve()


def toc_pages(toc: dict) -> list[str]:
    pages = [toc["root"]]

    def walk(entries):
        for e in entries:
            if "file" in e:
                pages.append(e["file"])
            walk(e.get("sections", []))

    for part in toc.get("parts", []):
        walk(part.get("chapters", []))
    walk(toc.get("chapters", []))
    return pages


def site_pages(html: Path) -> list[Path]:
    """The built pages (not the theme's templates under _static)."""
    return sorted(p for p in html.rglob("*.html") if "_static" not in p.relative_to(html).parts)


def check_site(src: Path, html: Path) -> list[str]:
    """Every toc page built; every <img src> and internal <a href> of every page resolves."""
    toc = yaml.safe_load((src / "_toc.yml").read_text(encoding="utf-8"))
    pages = toc_pages(toc)
    for name in pages:
        assert (html / f"{name}.html").is_file(), f"toc page {name} has no HTML"
    problems = []
    for page in site_pages(html):
        refs = page_refs(page)
        for src_ in refs.images:
            target = local_target(page, src_)
            if target is not None and not target.is_file():
                problems.append(f"{page.relative_to(html)}: image {src_}")
        for href in refs.links:
            target = local_target(page, href)
            if target is not None and not target.exists():
                problems.append(f"{page.relative_to(html)}: link {href}")
    assert not problems, "unresolved references:\n" + "\n".join(problems)
    return pages


def build_book(src: Path, out: Path) -> subprocess.CompletedProcess:
    exe = str(JUPYTER_BOOK) if JUPYTER_BOOK.exists() else "jupyter-book"
    proc = subprocess.run([exe, "build", str(src), "--path-output", str(out), "-W", "-n",
                           "--keep-going"], capture_output=True, text=True, timeout=900)
    assert proc.returncode == 0, f"jupyter-book failed:\n{proc.stdout[-6000:]}\n{proc.stderr}"
    return proc


# --------------------------------------------------------------------------- tiny pipeline


@pytest.fixture(scope="module")
def tiny_book(tmp_path_factory) -> Path:
    work = copy_project(tmp_path_factory.mktemp("book"),
                        ("Snakefile", "workflow", "cvbvs", "book", "profiles"))
    run_snakemake(work, "-j2", "-q", "rules")
    return work


@pytest.mark.pipeline
def test_tiny_book_pages_images_and_links(tiny_book):
    html = tiny_book / "results" / "book" / "_build" / "html"
    src = tiny_book / "results" / "book" / "src"
    assert (html / "index.html").is_file()
    assert (tiny_book / "logs" / "book" / "book.log").is_file()
    assert (tiny_book / "logs" / "book" / "parameters.log").is_file()
    pages = check_site(src, html)
    # the tiny config has no mu study: its chapter is gone, the others are there
    assert "studies/mu" not in pages and not (html / "studies" / "mu.html").exists()
    for name in ("model", "parameters", "convergence", "studies/kbN", "studies/fp",
                 "studies/dx", "claims", "notes", "rerun"):
        assert name in pages
    # every figure the pipeline drew is in the book, and shown on a page
    drawn = {p.stem for p in (tiny_book / "results" / "figures").glob("*.png")}
    copied = {p.stem for p in (src / "figures").glob("*.png")}
    assert copied == drawn
    shown = set()
    for page in site_pages(html):
        shown |= {Path(s).stem for s in page_refs(page).images}
    assert drawn <= shown
    # the substitutions reached the text: no {{ name }} left, numbers filled in
    subs = yaml.safe_load((src / "_config.yml").read_text())["parse"]["myst_substitutions"]
    params = json.loads((tiny_book / "results/book/parameters.json").read_text())
    assert set(params["studies"]) == {"kbN", "fp", "dx", "convergence"}
    for page in site_pages(html):
        assert "{{" not in page.read_text(encoding="utf-8"), page
    intro = (html / "intro.html").read_text(encoding="utf-8")
    assert subs["n_claims"] in intro and subs["t1_kbN"] in intro
    # a second run does nothing
    proc = run_snakemake(tiny_book, "-n", "-q", "rules")
    jobs = re.findall(r"^(\w+)\s+(\d+)\s*$", proc.stdout + proc.stderr, flags=re.M)
    assert [rule for rule, _ in jobs if rule != "total"] == []


def _chromium(args: list[str], profile: Path) -> subprocess.CompletedProcess:
    return subprocess.run(
        [str(CHROMIUM), "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
         "--no-first-run", "--disable-background-networking", "--disable-component-update",
         "--disable-sync", f"--user-data-dir={profile}", *args],
        capture_output=True, text=True, timeout=120)


@pytest.mark.pipeline
def test_tiny_book_study_chapter_renders(tiny_book, tmp_path):
    if not CHROMIUM.exists():
        pytest.skip("chromium not installed: apt-get install chromium")
    import matplotlib.image as mpimg

    page = tiny_book / "results" / "book" / "_build" / "html" / "studies" / "kbN.html"
    png = tmp_path / "kbN.png"
    proc = _chromium([f"--screenshot={png}", "--window-size=1280,2000", page.as_uri()],
                     tmp_path / "profile")
    assert png.is_file(), proc.stderr[-2000:]
    image = mpimg.imread(png)
    assert image.shape[0] >= 1000 and image.shape[1] >= 1000
    rgb = image[..., :3].reshape(-1, 3)
    assert rgb.std(axis=0).max() > 0.05, "the screenshot is blank"
    assert len(np.unique((rgb * 255).astype(int), axis=0)) > 50
    # the DOM chromium loaded holds the chapter's figures
    dom = _chromium(["--dump-dom", page.as_uri()], tmp_path / "profile2").stdout
    srcs = re.findall(r'<img[^>]+src="([^"]+)"', dom)
    figures = [s for s in srcs if "_images/" in s]
    assert figures, "no figure in the rendered chapter"
    for s in figures:
        assert (page.parent / unquote(s)).resolve().is_file(), s


# --------------------------------------------------------------------------- synthetic full
LABELS = ["period-1", "period-2", "period-3", "quasi-periodic", "chaotic", "undecided"]


def fake_analysed(study: dict, omega: float, rng) -> "xarray.Dataset":
    """An analysed dataset with the variables the book reads, random motion labels."""
    import xarray as xr

    from cvbvs.analysis.classify import motion_flags
    from cvbvs.pipeline.dataset import dof_names

    p = study["parameter"]
    x = np.asarray(study["values"], dtype=float if p != "n_modes" else int)
    n = x.size
    n_modes = int(max(x)) if p == "n_modes" else 2
    dofs = dof_names(n_modes)
    flag_values, flag_meanings = motion_flags()
    code = dict(zip(flag_meanings.split(), flag_values))
    labels = rng.choice(LABELS, n)
    motion = np.array([code[s.replace("-", "_")] for s in labels], dtype=np.int16)
    amp = rng.random((n, len(dofs))) * 1e-6
    series = rng.normal(size=(n, 32)) * 1e-6
    ds = xr.Dataset(
        {"motion": ((p,), motion, {"flag_values": np.array(flag_values, dtype=np.int16),
                                   "flag_meanings": flag_meanings}),
         "motion_label": ((p,), labels.astype(str)),
         "lyapunov_per_period": ((p,), rng.normal(0, 0.1, n)),
         "lyapunov_converged": ((p,), np.ones(n, dtype=np.int8)),
         "main_components": ((p,), np.array(["f, 2f", "f/2, f"])[rng.integers(0, 2, n)]),
         "status": ((p,), np.zeros(n, dtype=np.int8)),
         "displacement_max": ((p, "dof"), amp), "displacement_min": ((p, "dof"), -amp),
         "yb_midspan": ((p, "sample"), series), "yb_vehicle": ((p, "sample"), series),
         "yb_exciter": ((p, "sample"), series),
         "poincare_displacement": ((p, "period", "dof"),
                                   rng.normal(size=(n, 8, len(dofs))) * 1e-6)},
        coords={p: x, "dof": dofs},
        attrs={"omega": float(omega), "parameter": p, "git_commit": "synthetic",
               "study": json.dumps(study)})
    return ds


def fake_orbits(results: Path, name: str, entry: dict, rng) -> Path:
    """A continuation's folder with one hand-made period-1 branch over the entry's range
    (a fold and a period doubling on it) and a figure: test data for the chapter's layout."""
    import matplotlib.image as mpimg

    from cvbvs.continuation import BifurcationPoint, Branch
    from cvbvs.pipeline.orbits import Continuation, OrbitJob, write_orbits
    from cvbvs.pipeline.paths import orbits_figure_stem

    n, dim = 30, 8
    values = np.linspace(entry["start"], entry["stop"], n)
    mult = rng.normal(size=(n, dim)) + 1j * rng.normal(size=(n, dim))
    points = [BifurcationPoint(kind=k, parameter=float(values[i]), state=rng.normal(size=dim),
                               multipliers=mult[i], amplitude=rng.random(3), index=i,
                               test_value=0.0) for k, i in (("fold", 7), ("period-doubling", 20))]
    branch = Branch(parameter=entry["parameter"], values=values, states=rng.normal(size=(n, dim)),
                    periods=1, multipliers=mult, stable=rng.random(n) < 0.5,
                    amplitude=rng.random((n, 3)), amplitude_names=("y1", "y2", "midspan"),
                    arclength=np.arange(n, dtype=float), points=points, stop_reason="bound")
    job = OrbitJob(entry["profile"], entry["parameter"], entry["start"], entry["stop"],
                   fixed=entry["fixed"])
    folder = results / "orbits" / name
    write_orbits(Continuation(name, job), [(branch, None)], folder)
    figure = results / (orbits_figure_stem(name).removeprefix("results/") + ".png")
    figure.parent.mkdir(parents=True, exist_ok=True)
    mpimg.imsave(figure, rng.random((40, 60, 3)))
    return folder


@pytest.fixture(scope="module")
def full_book(tmp_path_factory) -> Path:
    import matplotlib.image as mpimg

    from cvbvs.analysis.tables import write_table
    from cvbvs.pipeline.dataset import format_number
    from cvbvs.plots.registry import PAPER_FIGURES
    from cvbvs.report import assemble
    from cvbvs.report.parameters import write_parameters
    from cvbvs.pipeline.studies import load_studies

    work = tmp_path_factory.mktemp("fullbook")
    results = work / "results"
    config = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    studies = {name: s.to_dict() for name, s in load_studies(config).items()}
    write_parameters(results / "book" / "parameters.json", studies)
    rng = np.random.default_rng(0)
    analysed = {}
    for name, s in studies.items():
        for w in s["omegas"]:
            ds = fake_analysed(s, w, rng)
            path = results / "analysed" / name / f"omega{format_number(w)}.nc"
            path.parent.mkdir(parents=True, exist_ok=True)
            ds.to_netcdf(path)
            analysed[(name, float(w))] = ds
    from cvbvs.analysis.regime_map import regime_map

    for name, s in studies.items():
        if s["map"]:
            rows = [ds.assign_attrs(kernel_seconds=np.full(len(s["values"]), 0.1))
                    for (n, _), ds in analysed.items() if n == name]
            path = results / "maps" / f"{name}.nc"
            path.parent.mkdir(parents=True, exist_ok=True)
            regime_map(rows).to_netcdf(path)
    for n, study in {2: "kbN", 3: "mu", 4: "fp", 5: "dx"}.items():
        if study in studies:
            write_table([ds for (s, _), ds in analysed.items() if s == study], n,
                        results / "tables")
    (results / "figures").mkdir(parents=True)
    for fig, spec in PAPER_FIGURES.items():
        if all((s, float(w)) in analysed for s, w in spec["inputs"]):
            mpimg.imsave(results / "figures" / f"{fig}.png", rng.random((40, 60, 3)))
    # the claims rule's job (workflow/rules/claims.smk): the sweeps' datasets in config order
    from cvbvs.paper.claims.studies import write_verdicts
    from cvbvs.paper.vocabulary import is_example

    orbits = [fake_orbits(results, name, entry, rng)
              for name, entry in config["continuation"].items()]
    write_verdicts([results / "analysed" / name / f"omega{format_number(w)}.nc"
                    for name, s in studies.items()
                    if not (s["map"] or s["continuation"] or is_example(name))
                    for w in s["omegas"]], results / "claims.json", orbits)
    src = assemble(results, ROOT / "book", results / "book" / "src", orbits_folders=orbits)
    build_book(src, results / "book")
    return results


def test_full_config_book(full_book):
    src, html = full_book / "book" / "src", full_book / "book" / "_build" / "html"
    pages = check_site(src, html)
    for name in ("convergence", "studies/kbN", "studies/mu", "studies/fp", "studies/dx",
                 "dynamics"):
        assert name in pages
    dynamics = (html / "dynamics.html").read_text(encoding="utf-8")
    for name in ("map-literal-fp", "map-diag-f0", "cont-diag-kbN"):
        assert name in dynamics
    kbn = (html / "studies" / "kbN.html").read_text(encoding="utf-8")
    assert "Profile variants" in kbn and "kbN-light-beam" in kbn  # variants are compared
    claims = (html / "claims.html").read_text(encoding="utf-8")
    from cvbvs.paper.claims import load_claims

    for c in load_claims():
        assert c["id"] in claims
    orbits = (html / "orbits.html").read_text(encoding="utf-8")
    for text in ("fr-literal", "orbits-diag-kbN", "Against the brute-force study", "diag-kbN",
                 "period-doubling", "3.2‑w1.58‑4"):
        assert text in orbits, text
    assert "orbits-kbN-w1.58.png" in orbits  # its figure


# --------------------------------------------------------------------------- units
def test_number_formatting():
    from cvbvs.report.fmt import num, table

    assert num(1457666.74) == "1.458 × 10⁶"
    assert num(2.0615e12, 5) == "2.0615 × 10¹²"
    assert num(-0.782) == "−0.782"
    assert num(float("nan")) == "–"
    assert num(1e10) == "10¹⁰"
    assert "\\|λ\\|" in table(["|λ|"], [["x"]])
