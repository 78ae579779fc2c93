# Stage 4: every figure of the paper (and our extensions), drawn from the analysed datasets
# only -- never re-simulating.  A change to cvbvs/plots reruns only this stage (and the book).


rule figure:
    priority: lambda w: PRIORITY["paper_results" if w.name in PAPER_FIGURE_NAMES else "results"]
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
    run:
        run_command("cvbvs.plots.__main__", ["paper", wildcards.name, output.png[:-4],
                                             "--inputs", input.data], log[0])


rule regime_map_figure:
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
    run:
        run_command("cvbvs.plots.__main__", ["figure", "regime_map", output.png[:-4],
                                             input.data], log[0])


rule continuation_figure:
    """The upward and downward sweeps of a ``continuation: both`` study, overlaid."""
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
    run:
        run_command("cvbvs.plots.__main__", ["figure", "continuation", output.png[:-4],
                                             input.data], log[0])
