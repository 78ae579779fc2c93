# Stage 2: the per-value files of one study and omega -> one NetCDF dataset.


rule gather_study:
    priority: priority_of("results")
    input:
        script=script_file("gather_study.py"),
        sims=study_sims,
        layout=LAYOUT_SOURCES,
    output:
        paths.dataset_file("{study}", "{omega}"),
    params:
        files=study_point_files,
        study=lambda w: dataset_study(w),
        parameter=lambda w: STUDIES[w.study].parameter,
    log:
        "logs/gather/{study}/omega{omega}.log",
    wildcard_constraints:
        study=paths.STUDY_NAME,
        omega="[^/]+",
    run:
        run_script(input, output, params, log, wildcards)
