# Regime maps (studies with `map: true`): each batch of cells (a row of the map, or part of
# one) is simulated, gathered and analysed in one job that keeps only what the map reads of
# a cell (cvbvs.pipeline.mapcells): no per-value file, no dense record, no gathered or
# analysed dataset of a map is stored, and no row pays a gather and an analyse job's
# start-up.  A new row runs its own batches only; an edit of the analysis reruns the cells.


rule map_cells:
    priority: PRIORITY["batches"]
    input:
        core=CORE_FINGERPRINT,
        kernel=KERNEL,
        profile=lambda w: profile_file(batch_of(w)[0]),
        starts=lambda w: multistart_sources(batch_of(w)[0]),
        layout=LAYOUT_SOURCES,
        code=ANALYSIS_SOURCES + [str(PACKAGE / "pipeline" / "mapcells.py")],
    output:
        paths.map_cells_file("{study}", "{omega}", "{batch}"),
    params:
        job=lambda w: batch_job(batch_of(w)).to_json(),
        study=lambda w: dataset_study(w),
    log:
        "logs/map-cells/{study}/omega{omega}/{batch}.log",
    wildcard_constraints:
        study=paths.STUDY_NAME,
        omega="[^/]+",
        batch="b[0-9]+",
    run:
        run_command("cvbvs.cli", ["batch", "--job", params.job, "--cells", params.study,
                                  "-o", output[0]], log[0], kernel=input.kernel)


def map_cells_files(wildcards):
    return sorted(paths.map_cells_file(s, w, b) for s, w, b in BATCHES if s == wildcards.study)


rule regime_map:
    """A study with ``map: true``: its cells (one or more batches per omega) as one 2-D map."""
    input:
        script=script_file("regime_map.py"),
        cells=map_cells_files,
        code=MAP_SOURCES,
    output:
        paths.map_file("{study}"),
    log:
        "logs/maps/{study}.log",
    wildcard_constraints:
        study=paths.STUDY_NAME,
    run:
        run_script(input, output, params, log, wildcards)
