# Stage 4: every figure of the paper (and our extensions), drawn from the analysed datasets
# only -- never re-simulating.  A change to cvbvs/plots reruns only this stage (and the book).


rule figure:
    priority: lambda w: PRIORITY["paper_results" if w.name in PAPER_FIGURE_NAMES else "results"]
    conda:
        ENV
    input:
        data=lambda w: figure_inputs(w.name),
        code=PLOT_SOURCES,
    output:
        png=paths.figure_stem("{name}") + ".png",
        svg=paths.figure_stem("{name}") + ".svg",
    log:
        "logs/figures/{name}.log",
    wildcard_constraints:
        name="[A-Za-z0-9_.-]+",
    shell:
        "python -m cvbvs.plots paper {wildcards.name} $(dirname {output.png:q})/{wildcards.name} "
        "--inputs {input.data:q} > {log:q} 2>&1"


rule regime_map_figure:
    conda:
        ENV
    input:
        data=paths.map_file("{study}"),
        code=PLOT_SOURCES,
    output:
        png=paths.map_figure_stem("{study}") + ".png",
        svg=paths.map_figure_stem("{study}") + ".svg",
    log:
        "logs/figures/maps/{study}.log",
    wildcard_constraints:
        study=paths.STUDY_NAME,
    shell:
        "python -m cvbvs.plots figure regime_map $(dirname {output.png:q})/{wildcards.study} "
        "{input.data:q} > {log:q} 2>&1"


rule continuation_figure:
    """The upward and downward sweeps of a ``continuation: both`` study, overlaid."""
    conda:
        ENV
    input:
        data=lambda w: continuation_inputs(w.name),
        code=PLOT_SOURCES,
    output:
        png=paths.continuation_figure_stem("{name}") + ".png",
        svg=paths.continuation_figure_stem("{name}") + ".svg",
    log:
        "logs/figures/continuation/{name}.log",
    wildcard_constraints:
        name="[^/]+",
    shell:
        "python -m cvbvs.plots figure continuation $(dirname {output.png:q})/{wildcards.name} "
        "{input.data:q} > {log:q} 2>&1"
