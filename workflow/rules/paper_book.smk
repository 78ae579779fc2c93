# Results first (issue 12): the paper's chapters as a book of their own, results/book-paper,
# built from the paper's studies alone (vocabulary.is_paper_study) as soon as they, their
# tables and figures are done -- long before the extensions and the regime maps, which the
# complete book (book.smk) waits for.  Its rules run at the paper's priority (common.smk
# PRIORITY); its parameters and claims' verdicts cover the paper's studies only, so nothing
# of it waits on a map batch.  When the config has only the paper's studies (make paper), the
# complete book is this book, and it is not built twice.

PAPER_STUDIES_HERE = {name: s for name, s in STUDIES.items() if is_paper_study(name)}
PAPER_FIGURE_NAMES = [name for name in FIGURE_NAMES
                      if all(is_paper_study(s) for s, _ in PAPER_FIGURES[name]["inputs"])]


def paper_book():
    if PAPER_STUDIES_HERE and len(PAPER_STUDIES_HERE) < len(STUDIES) and BOOK_DIR.is_dir():
        return [paths.PAPER_BOOK_HTML]
    return []


use rule parameters as paper_parameters with:
    priority: PRIORITY["paper_results"]
    input:
        profiles=book_profiles(PAPER_STUDIES_HERE),
        core=CORE_SOURCES,
        code=REPORT_SOURCES,
    output:
        paths.PAPER_BOOK_PARAMETERS,
    params:
        studies=json.dumps({name: s.to_dict() for name, s in PAPER_STUDIES_HERE.items()}),
    log:
        "logs/book/paper_parameters.log",


use rule claims as paper_claims with:
    priority: PRIORITY["paper_results"]
    input:
        analysed=claims_inputs(is_paper_study),
        orbits=[],  # the paper's book judges the jump claims on its sweeps alone
        code=PAPER_SOURCES,
    output:
        paths.PAPER_CLAIMS,
    log:
        paths.log_file("paper_claims"),


use rule book as paper_book with:
    priority: PRIORITY["paper_results"]
    input:
        analysed=[f for name in PAPER_STUDIES_HERE for f in study_analysed(name)],
        tables=all_tables(),
        figures=[f"{paths.figure_stem(name)}.png" for name in PAPER_FIGURE_NAMES],
        parameters=paths.PAPER_BOOK_PARAMETERS,
        claims=paths.PAPER_CLAIMS,
        orbits=[],  # no orbits chapter: no continuation is a study of the paper
        config=str(BOOK_DIR / "_config.yml"),
        sources=BOOK_SOURCES,
        code=REPORT_SOURCES,
    output:
        paths.PAPER_BOOK_HTML,
    params:
        root=paths.PAPER_BOOK_DIR,
        kind="--paper-book",
    log:
        "logs/book/paper_book.log",
