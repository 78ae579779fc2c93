# Basin-of-attraction slices (config `basins`): a grid of starts at one point, each coloured
# by the attractor it reaches (cvbvs.pipeline.basins), and its figure.


rule basin:
    conda:
        ENV
    input:
        core=CORE_FINGERPRINT,
        kernel=KERNEL,
        starts=MULTISTART_SOURCES + [str(PACKAGE / "pipeline" / "basins.py")],
    output:
        paths.basin_file("{name}"),
    params:
        job=lambda w: BASINS[w.name].to_json(),
    log:
        "logs/basins/{name}.log",
    wildcard_constraints:
        name="[^/]+",
    shell:
        "CVBVS_AOT_DIR=$(dirname {input.kernel}) python -m cvbvs basin --job {params.job:q} "
        "-o {output} 2> {log}"


rule basin_figure:
    conda:
        ENV
    input:
        data=paths.basin_file("{name}"),
        code=PLOT_SOURCES,
    output:
        png=paths.basin_figure_stem("{name}") + ".png",
        svg=paths.basin_figure_stem("{name}") + ".svg",
    log:
        "logs/figures/basins/{name}.log",
    wildcard_constraints:
        name="[^/]+",
    shell:
        "python -m cvbvs.plots figure basin $(dirname {output.png:q})/{wildcards.name} "
        "{input.data} > {log} 2>&1"
