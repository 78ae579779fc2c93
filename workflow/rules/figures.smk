# Stage 4: every figure of the paper (and our extensions), drawn from the analysed datasets
# only -- never re-simulating.  A change to cvbvs/plots reruns only this stage (and the book).


rule figure:
    conda:
        ENV
    input:
        data=lambda w: figure_inputs(w.name),
        code=PLOT_SOURCES,
    output:
        png="results/figures/{name}.png",
        svg="results/figures/{name}.svg",
    log:
        "logs/figures/{name}.log",
    wildcard_constraints:
        name="[A-Za-z0-9_.-]+",
    shell:
        "python -m cvbvs.plots paper {wildcards.name} results/figures/{wildcards.name} "
        "--root results/analysed > {log} 2>&1"


rule regime_map_figure:
    conda:
        ENV
    input:
        data="results/maps/{study}.nc",
        code=PLOT_SOURCES,
    output:
        png="results/figures/maps/{study}.png",
        svg="results/figures/maps/{study}.svg",
    log:
        "logs/figures/maps/{study}.log",
    wildcard_constraints:
        study="[^/]+",
    shell:
        "python -m cvbvs.plots figure regime_map results/figures/maps/{wildcards.study} "
        "{input.data} > {log} 2>&1"


rule continuation_figure:
    """The upward and downward sweeps of a ``continuation: both`` study, overlaid."""
    conda:
        ENV
    input:
        data=lambda w: continuation_inputs(w.name),
        code=PLOT_SOURCES,
    output:
        png="results/figures/continuation/{name}.png",
        svg="results/figures/continuation/{name}.svg",
    log:
        "logs/figures/continuation/{name}.log",
    wildcard_constraints:
        name="[^/]+",
    shell:
        "python -m cvbvs.plots figure continuation results/figures/continuation/{wildcards.name} "
        "{input.data} > {log} 2>&1"
