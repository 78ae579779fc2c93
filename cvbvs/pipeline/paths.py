"""Every path of a results tree, in one place: the workflow's rules, the scripts and the book
read them from here, never spell them out.

Each function takes the names that vary (a study, an omega key, a value key) and returns the
path relative to the project directory.  Called with Snakemake wildcards as the arguments
(``sim_file("{study}", "{omega}", "{key}")``) it returns the rule's pattern, so a rule's
output and the input functions that point at it cannot drift apart.

Numbers in file names are written by :func:`format_number` (short, exact to 10 digits).
This module imports nothing but numpy's scalar types, so building the DAG stays cheap.
"""

from __future__ import annotations

import numpy as np

RESULTS = "results"
LOGS = "logs"

#: the compiled kernel and the fingerprint of the science code (see workflow/rules/simulate.smk)
KERNEL_DIR = f"{RESULTS}/kernels"
CORE_FINGERPRINT = f"{KERNEL_DIR}/core-sources.sha256"

BOOK_DIR = f"{RESULTS}/book"
BOOK_SOURCES_DIR = f"{BOOK_DIR}/src"
BOOK_BUILD = f"{BOOK_DIR}/_build"
BOOK_HTML = f"{BOOK_BUILD}/html/index.html"
BOOK_PARAMETERS = f"{BOOK_DIR}/parameters.json"
#: the verdict on every claim of the paper (rule claims); the book reads it
CLAIMS = f"{RESULTS}/claims.json"

#: The paper's book (issue 12, results first): the paper's chapters only, built from the
#: paper's studies as soon as they are done, long before the maps; its own parameters and
#: verdicts, judged on the paper's studies alone.  The complete book above supersedes it.
PAPER_BOOK_DIR = f"{RESULTS}/book-paper"
PAPER_BOOK_HTML = f"{PAPER_BOOK_DIR}/_build/html/index.html"
PAPER_BOOK_PARAMETERS = f"{PAPER_BOOK_DIR}/parameters.json"
PAPER_CLAIMS = f"{PAPER_BOOK_DIR}/claims.json"


#: What a study may be called: it is a folder name under every results stage, and a wildcard
#: of the rules.  A letter or digit first (no ".." or ".hidden", no "-option"), then letters,
#: digits, "_", "-", "+" or "." (no "/", no spaces, nothing the shell would read).
STUDY_NAME = r"[A-Za-z0-9][A-Za-z0-9_.+-]*"
#: the longest study name (a file name of its own, with "-down" and "omega<key>" added)
STUDY_NAME_MAX = 100


def study_name_problem(name) -> str | None:
    """Why ``name`` cannot be a study's name (None if it can)."""
    import re

    if not isinstance(name, str) or not re.fullmatch(STUDY_NAME, name) \
            or len(name) > STUDY_NAME_MAX:
        return (f"not a valid study name (a letter or digit, then letters, digits, "
                f"'_', '-', '+' or '.'; at most {STUDY_NAME_MAX} characters)")
    if ".." in name:
        return "not a valid study name ('..' is not allowed in a folder name)"
    return None


def format_number(value: float | int) -> str:
    """A number as the pipeline's file names write it: short, exact to 10 digits, file-safe."""
    if isinstance(value, (int, np.integer)) and not isinstance(value, bool):
        return str(int(value))
    return format(float(value), ".10g")


def omega_file(stage: str, study: str, omega_key: str, suffix: str = ".nc") -> str:
    """``results/<stage>/<study>/omega<key><suffix>``: the one file of a study and omega at
    one stage (``datasets``, ``analysed``) or its directory (``sims``, ``batches``)."""
    return f"{RESULTS}/{stage}/{study}/omega{omega_key}{suffix}"


def sim_file(study: str, omega_key: str, key: str) -> str:
    """The .npz of a point that runs as a job of its own."""
    return f"{omega_file('sims', study, omega_key, '')}/{key}.npz"


def batch_dir(study: str, omega_key: str, batch: str) -> str:
    """The directory a batch job writes its points' .npz files to."""
    return f"{omega_file('batches', study, omega_key, '')}/{batch}"


def batch_member(study: str, omega_key: str, batch: str, key: str) -> str:
    return f"{batch_dir(study, omega_key, batch)}/{key}.npz"


def dataset_file(study: str, omega_key: str) -> str:
    return omega_file("datasets", study, omega_key)


def analysed_file(study: str, omega_key: str) -> str:
    return omega_file("analysed", study, omega_key)


def map_file(study: str) -> str:
    return f"{RESULTS}/maps/{study}.nc"


def figure_stem(name: str) -> str:
    """A figure of the paper (or an extension) without its .png/.svg suffix."""
    return f"{RESULTS}/figures/{name}"


def map_cells_file(study: str, omega_key: str, batch: str) -> str:
    """What a regime map reads of one batch of its cells (cvbvs.pipeline.mapcells): the
    map's only stored record of them."""
    return f"{omega_file('map-cells', study, omega_key, '')}/{batch}.nc"


def map_figure_stem(study: str) -> str:
    return f"{RESULTS}/figures/maps/{study}"


def continuation_figure_stem(name: str) -> str:
    return f"{RESULTS}/figures/continuation/{name}"


def orbits_dir(name: str) -> str:
    """The folder of a continuation of periodic orbits (config ``continuation``): a NetCDF
    per branch and one of its bifurcation points (cvbvs.pipeline.orbits)."""
    return f"{RESULTS}/orbits/{name}"


def orbits_figure_stem(name: str) -> str:
    return f"{RESULTS}/figures/orbits/{name}"


def basin_file(name: str) -> str:
    """A basin-of-attraction slice (config ``basins``; name: :attr:`Basin.name`)."""
    return f"{RESULTS}/basins/{name}.nc"


def basin_figure_stem(name: str) -> str:
    return f"{RESULTS}/figures/basins/{name}"


def table_file(n: int | str, kind: str = "markdown") -> str:
    """Table n of the paper regenerated: ``csv``, ``markdown`` or its ``comparison``."""
    suffix = {"csv": ".csv", "markdown": ".md", "comparison": "-comparison.md"}[kind]
    return f"{RESULTS}/tables/table{n}{suffix}"


def log_file(stage: str, *parts: str) -> str:
    """``logs/<stage>/<parts...>.log``."""
    return "/".join((LOGS, stage, *parts)) + ".log"


def regenerate_command(paths: list, output: str | None = None) -> str:
    """The shell command that recomputes these results files and everything after them.

    Snakemake recreates a missing file only when something downstream must run, so the
    command also forces the job that reads them (``output``: e.g. the study dataset).  A file
    of a batch (``.../b0000/<key>.npz``) is remade by rerunning its batch: its directory goes."""
    import re
    import shlex
    from pathlib import Path

    targets = []
    for p in map(Path, paths):
        batch = p.parent if re.fullmatch(r"b\d+", p.parent.name) else None
        target = shlex.quote(str(batch if batch is not None else p))
        if target not in targets:
            targets.append(target)
    command = f"rm -rf {' '.join(targets)} && snakemake -j2"
    return f"{command} --forcerun {shlex.quote(str(output))}" if output else command
