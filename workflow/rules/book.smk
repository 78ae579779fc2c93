# Stage 5: the replicated paper.  parameters.json (cheap linear algebra from the profiles) and
# then the Jupyter Book, built from the analysed datasets, tables and figures -- never
# re-simulating.  `python -m cvbvs.report` does the work; the rules only call it.


def book_profiles(studies):
    """The profiles parameters.json describes: the studies' and the literal one (Table 1)."""
    return sorted({profile_file(s) for s in studies.values()}
                  | {str(PACKAGE / "model" / "profiles" / "literal.yaml")})


rule parameters:
    """Table 1, the dimensionless values, natural frequencies and option effects, as JSON."""
    conda:
        ENV
    input:
        profiles=book_profiles(STUDIES),
        core=CORE_SOURCES,
        code=REPORT_SOURCES,
    output:
        paths.BOOK_PARAMETERS,
    params:
        studies=json.dumps({name: s.to_dict() for name, s in STUDIES.items()}),
    log:
        "logs/book/parameters.log",
    script:
        "../scripts/book_parameters.py"


rule book:
    """Assemble the book sources (results/book/src) and build the HTML; warnings are errors.

    ``--results results`` stays: the book reads the datasets, tables and figures of the
    configured studies by their place in the results tree (cvbvs.report.bookdata), the files
    listed as inputs here; parameters and claims are handed over as files."""
    conda:
        ENV
    input:
        analysed=all_analysed(),
        tables=all_tables(),
        figures=all_figures(),
        maps=all_maps(),
        orbits=all_orbits(),  # continuation.smk: the orbits chapter reads these only
        orbit_figures=all_orbit_figures(),
        parameters=paths.BOOK_PARAMETERS,
        claims=paths.CLAIMS,
        config=str(BOOK_DIR / "_config.yml"),
        sources=BOOK_SOURCES,
        code=REPORT_SOURCES,
    output:
        BOOK_HTML,
    params:
        root=paths.BOOK_DIR,
        kind="",
    log:
        "logs/book/book.log",
    shell:
        """
        (rm -rf {params.root}/_build \
         && python -m cvbvs.report assemble --results results --book $(dirname {input.config:q}) \
              --parameters {input.parameters:q} --claims {input.claims:q} \
              --orbits {input.orbits:q} \
              --out {params.root}/src {params.kind} \
         && jupyter-book build {params.root}/src --path-output {params.root} -W -n --keep-going \
        ) > {log:q} 2>&1
        """
