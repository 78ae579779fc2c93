# Configuration, its validation, and the mapping between studies and file names.
import compileall
import json
import os
import sys
from importlib.machinery import EXTENSION_SUFFIXES
from pathlib import Path

from cvbvs.paper.vocabulary import TABLE_STUDIES, is_example, is_paper_study
from cvbvs.pipeline import paths
from cvbvs.pipeline.config import ConfigError, check_config, load_config
from cvbvs.pipeline.basins import load_basins
from cvbvs.pipeline.studies import batch_job, step_check_cache
from cvbvs.pipeline.figures import PAPER_FIGURES  # the figures and their inputs: no matplotlib
from cvbvs.solve import aot

# The one gate: cvbvs/pipeline/config.schema.yaml (its defaults filled into `config`), then
# the checks that need the model.  A bad config stops here, before any job, naming the field.
DEFAULT_CONFIG = "config/config.yaml"
try:
    _settings = workflow.config_settings
    _files = [str(p) for p in _settings.configfiles]
    if not _settings.replace_workflow_config and (Path(DEFAULT_CONFIG).is_file() or not _files):
        _files.insert(0, DEFAULT_CONFIG)
    _loaded = load_config(_files, _settings.config)
    config.clear()
    config.update(_loaded)
    with step_check_cache(".snakemake/cvbvs-step-checks.json"):  # seconds saved per start
        STUDIES = check_config(config)
    BASINS = {b.name: b for b in load_basins(config, STUDIES)}
except ConfigError as err:
    sys.exit(f"cvbvs: invalid configuration: {err}")

# Every point, keyed the way its file is named.
POINTS = {
    (name, p.omega_key, p.key): p for name, study in STUDIES.items() for p in study.points()
}
# (study, omega key) -> its points in run order; input functions run once per job, so they
# look points up here rather than rebuilding a study's points (10^4 for a map) each time.
OMEGA_POINTS = {}
for _p in POINTS.values():
    OMEGA_POINTS.setdefault((_p.study, _p.omega_key), []).append(_p)

# The science code a simulation depends on: every file of the model and solve folders, and
# the modules a job runs through (its command line, its job type, its output file).
# Snakemake does not follow imports, so naming these files as inputs is what makes an edit
# of the model or integrator rerun the sims.
# Paths relative to the working directory (the project): Snakemake records every input's
# path, so an absolute one would change when the project is copied or moved (to a cluster)
# and rerun every simulation there.
WORKFLOW_DIR = Path(os.path.relpath(workflow.basedir))
PACKAGE = WORKFLOW_DIR / "cvbvs"
# Jobs run the workflow's own package -- the files named as their inputs -- whatever is
# installed in the environment (with --use-conda the environment holds only the pinned
# dependencies: workflow/envs/cvbvs.yaml).
os.environ["PYTHONPATH"] = os.pathsep.join(
    [os.path.abspath(workflow.basedir)] + [p for p in [os.environ.get("PYTHONPATH")] if p])
# ... and import it from bytecode compiled once here, not from source in every job: where
# PYTHONDONTWRITEBYTECODE is set (as on the reference machine) each of ~2 000 per-value jobs
# compiled ~25 modules afresh, 0.1 s of its 0.3 s start-up (measured, README "Where the time
# goes").  A file already compiled is only stat'ed; a read-only checkout is left as it is.
compileall.compile_dir(str(PACKAGE), quiet=2)
CORE_SOURCES = sorted(
    str(p) for folder in ("model", "solve") for p in (PACKAGE / folder).rglob("*")
    if p.is_file() and p.suffix in (".py", ".yaml") and "__pycache__" not in p.parts
) + [str(PACKAGE / f) for f in ("cli.py", "pipeline/jobs.py", "pipeline/pointfile.py",
                                 "pipeline/paths.py", "pipeline/output.py")]
# What several starts per value run through as well: inputs of the points of studies with
# `starts` only, so that an edit of the classifier reruns those and no other simulation.
MULTISTART_SOURCES = [str(PACKAGE / f) for f in (
    "pipeline/multistart.py", "analysis/attractors.py", "analysis/classify.py",
    "analysis/spectrum.py", "analysis/lyapunov.py")]


def multistart_sources(item):
    return MULTISTART_SOURCES if item.starts else []


LAYOUT_SOURCES = [str(PACKAGE / "pipeline" / f) for f in ("dataset.py", "gather.py",
                                                          "pointfile.py", "output.py")]
# One file standing for all of CORE_SOURCES (their content hashes), so that each of ~2 000
# per-value jobs has three inputs instead of fifteen: the scheduler hashes every job's
# inputs each round, and that cost grows with jobs x inputs.
CORE_FINGERPRINT = paths.CORE_FINGERPRINT
# The software of every rule, for `snakemake --use-conda` (the same pinned requirements).
ENV = "../envs/cvbvs.yaml"

# Results first (issue 12): the paper's studies' values before any other simulation; once a
# study's values are done, its dataset, analysis, tables and figures (and for the paper's
# studies the paper's book, paper_book.smk) run before further simulations; the extensions'
# per-value simulations before the batched ones (maps, continuation chains); the complete
# book last.  The greedy scheduler (profiles/default) starts the ready jobs of highest
# priority first; a priority does not pass to a job's inputs, hence the paper's values are
# raised themselves.
PRIORITY = {"paper_results": 40, "paper_values": 30, "results": 25, "values": 20, "batches": 0}


def priority_of(stage):
    """A rule's priority for the study of its wildcards: ``stage`` is "results" or "values",
    raised to the paper's when the study is one of the paper's."""
    return lambda w: PRIORITY[f"paper_{stage}" if is_paper_study(w.study) else stage]


# Warm workers (cvbvs/pipeline/workers.py): a job that runs a command of the package hands it
# to one of `cores` worker processes that imported the package once, instead of starting
# Python afresh (~0.3 s of CPU per job against ~0.03 s of work for a settled value).  Its
# rule's `run:` block runs in a thread of this process because the profile sets
# force-use-threads; without it Snakemake spawns a process per `run:` job, which is correct
# but slow (a warning says so at the start).
def run_command(module, argv, log, kernel=None):
    """``python -m module *argv`` for a job, stdout and stderr to ``log``; ``kernel``: the
    compiled kernel the command loads (CVBVS_AOT_DIR)."""
    from cvbvs.pipeline import workers

    env = {aot.ENV_VAR: os.path.abspath(os.path.dirname(kernel))} if kernel else {}
    flat = [str(x) for a in argv for x in (a if isinstance(a, list) else [a])]  # input lists
    workers.run(module, flat, log, env, **where_jobs_run())


def where_jobs_run():
    """The pool's size (the cores; none in a job Snakemake spawned as a process of its own,
    where a pool would start for one job) and whether each job gets a process instead."""
    return {"processes": 0 if workflow.subprocess_exec else workflow.cores,
            "own_process": config["workers"] == "process"}


def script_file(name):
    """A rule's script: also an input of the rule, so that an edit of it reruns its jobs
    (what Snakemake's `script:` directive does)."""
    return str(WORKFLOW_DIR / "workflow" / "scripts" / name)


def run_script(input, output, params, log, wildcards):
    """The rule's script (``input.script``), given the object Snakemake's `script:` would
    inject, run where run_command runs commands."""
    from types import SimpleNamespace

    from cvbvs.pipeline import workers

    injected = SimpleNamespace(input=input, output=output, params=params, log=log,
                               wildcards=wildcards)
    workers.run_workflow_script(input.script, injected,
                                log[0] if log else None, **where_jobs_run())


onstart:
    # Snakemake's local job-rate limiter (default 100 jobs/s) re-arms a 1 s timer after every
    # scheduling round, so the rounds multiply with the jobs done, each over every ready job:
    # 13 401 rounds for 1 693 jobs of the paper's config, most of the main process's CPU
    # (cProfile; snakemake/snakemake#3744).  Jobs run here are bounded by -j already.
    if workflow.local_exec and getattr(workflow.scheduler, "job_rate_limiter", None):
        workflow.scheduler.job_rate_limiter = None
    # ... and each round's job selection walked every ready job several times (~2 600 at
    # once): the same choice by one sort (cvbvs/pipeline/scheduling.py).
    from cvbvs.pipeline import scheduling

    if config["job_selection"] == "priority":
        scheduling.install(workflow)
    if not workflow.use_threads:
        print("cvbvs: force-use-threads is off (is profiles/default in use?): every per-value "
              "job starts a process of its own, several times slower", file=sys.stderr)

KERNEL_DIR = paths.KERNEL_DIR
if config["kernel"] == "aot":
    KERNEL = f"{KERNEL_DIR}/{aot.module_name()}{EXTENSION_SUFFIXES[0]}"
else:
    KERNEL = f"{KERNEL_DIR}/jit-{aot.source_hash()}.done"


def profile_file(item):
    """The YAML of a point's or a study's profile (built-in or user's): an input, so that
    editing it reruns what uses it."""
    builtin = PACKAGE / "model" / "profiles" / f"{item.profile}.yaml"
    return str(builtin) if builtin.is_file() else item.profile


def sim_file(point):
    """A point's .npz: a job's output of its own, or a file inside its batch's directory."""
    if point.batch:
        return paths.batch_member(point.study, point.omega_key, point.batch, point.key)
    return paths.sim_file(point.study, point.omega_key, point.key)


def omega_points(wildcards):
    return OMEGA_POINTS[(wildcards.study, wildcards.omega)]


def study_sims(wildcards):
    """What the gathering of one study and omega waits for: its per-value files, or the
    directories of its batches."""
    points = omega_points(wildcards)
    if points and points[0].batch:
        return sorted({paths.batch_dir(p.study, p.omega_key, p.batch) for p in points})
    return [sim_file(p) for p in points]


def dataset_study(wildcards):
    return STUDIES[wildcards.study].omega_record(omega_points(wildcards)[0].omega)


def study_point_files(wildcards):
    return [sim_file(p) for p in omega_points(wildcards)]


# Every batch, keyed the way its directory is named: its points in run order (POINTS keeps
# study.points()'s order; built from it, not by building every batched point again).
BATCHES = {}
for _p in POINTS.values():
    if _p.batch:
        BATCHES.setdefault((_p.study, _p.omega_key, _p.batch), []).append(_p)


def batch_of(wildcards):
    return BATCHES[(wildcards.study, wildcards.omega, wildcards.batch)]


def all_datasets():
    return sorted({paths.dataset_file(p.study, p.omega_key) for p in POINTS.values()})


def point_of(wildcards):
    return POINTS[(wildcards.study, wildcards.omega, wildcards.key)]


# --- analysis and tables -------------------------------------------------------------------
# (regime_map.py stacks analysed datasets and is the map rule's code only)
MAP_SOURCES = [str(PACKAGE / "analysis" / "regime_map.py")]
ANALYSIS_SOURCES = sorted(str(p) for p in (PACKAGE / "analysis").glob("*.py")
                          if str(p) not in MAP_SOURCES) + [
    str(PACKAGE / "paper" / "paper_tables.md"), str(PACKAGE / "paper" / "vocabulary.py")
]
# TABLE_STUDIES (table number -> the study it is built from) is the paper's fact, imported.

def study_analysed(study):
    return sorted(paths.analysed_file(study, w) for s, w in OMEGA_POINTS if s == study)


def all_analysed():
    """The analysed datasets: of every study but the maps (maps.smk stores their cells)."""
    return sorted({paths.analysed_file(p.study, p.omega_key) for p in POINTS.values()
                   if not STUDIES[p.study].map})


def all_tables():
    return [paths.table_file(n) for n, s in TABLE_STUDIES.items() if s in STUDIES]


# --- figures -------------------------------------------------------------------------------

PLOT_SOURCES = sorted(str(p) for p in (PACKAGE / "plots").glob("*.py")) + [
    str(PACKAGE / "paper" / "vocabulary.py")
]
_CONFIGURED = {(p.study, p.omega_key) for p in POINTS.values()}


def figure_inputs(name):
    return [paths.analysed_file(s, paths.format_number(w))
            for s, w in PAPER_FIGURES[name]["inputs"]]


# The figures whose datasets this config produces (the tiny test config has only some).
FIGURE_NAMES = sorted(
    name for name, figure in PAPER_FIGURES.items()
    if all((s, paths.format_number(w)) in _CONFIGURED for s, w in figure["inputs"])
)


# Studies drawn as 2-D regime maps, and continuation pairs (name -> its -up and -down).
MAP_STUDIES = sorted(name for name, s in STUDIES.items() if s.map)
CONTINUATIONS = sorted({name.removesuffix("-up") for name, s in STUDIES.items()
                        if s.continuation == "up" and f"{name.removesuffix('-up')}-down"
                        in STUDIES})


def continuation_inputs(name):
    return study_analysed(f"{name}-up") + study_analysed(f"{name}-down")


def all_figures():
    return ([f"{paths.figure_stem(name)}.png" for name in FIGURE_NAMES]
            + [f"{paths.map_figure_stem(name)}.png" for name in MAP_STUDIES]
            + [f"{paths.continuation_figure_stem(name)}.png" for name in CONTINUATIONS]
            + [f"{paths.basin_figure_stem(name)}.png" for name in BASINS])


def all_maps():
    return [paths.map_file(name) for name in MAP_STUDIES]


# --- the book ------------------------------------------------------------------------------
BOOK_DIR = WORKFLOW_DIR / "book"
BOOK_SOURCES = sorted(str(p) for p in BOOK_DIR.rglob("*") if p.is_file()
                      and "_build" not in p.parts and "__pycache__" not in p.parts)
# The paper's facts: the vocabulary, the claims (their words and how they are judged).
PAPER_SOURCES = sorted(str(p) for p in (PACKAGE / "paper").rglob("*")
                       if p.suffix in (".py", ".yaml", ".md") and "__pycache__" not in p.parts)
REPORT_SOURCES = sorted(str(p) for p in (PACKAGE / "report").rglob("*.py")) + PAPER_SOURCES
BOOK_HTML = paths.BOOK_HTML


def all_book():
    """The book, when its sources are there.  A partial copy of the workflow without book/
    (tests/test_pipeline.py copies only Snakefile, workflow and cvbvs) stops at the figures."""
    if BOOK_DIR.is_dir():
        return [BOOK_HTML]
    print(f"cvbvs: no book sources at {BOOK_DIR}: the book is not built", file=sys.stderr)
    return []

