# Basin-of-attraction slices (config `basins`): a grid of starts at one point, each coloured
# by the attractor it reaches (cvbvs.pipeline.basins), and its figure.


rule basin:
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
    run:
        run_command("cvbvs.cli", ["basin", "--job", params.job, "-o", output[0]], log[0],
                    kernel=input.kernel)


rule basin_figure:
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
    run:
        run_command("cvbvs.plots.__main__", ["figure", "basin", output.png[:-4], input.data],
                    log[0])
