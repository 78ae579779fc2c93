# Stage 3: per-value motion type, Lyapunov diagnostics and frequency components, merged into
# each study dataset; then the paper's Tables 2-5 regenerated from them.


rule analyse_study:
    priority: priority_of("results")
    input:
        script=script_file("analyse_study.py"),
        dataset=paths.dataset_file("{study}", "{omega}"),
        code=ANALYSIS_SOURCES,
    output:
        paths.analysed_file("{study}", "{omega}"),
    log:
        "logs/analyse/{study}/omega{omega}.log",
    wildcard_constraints:
        study=paths.STUDY_NAME,
        omega="[^/]+",
    run:
        run_script(input, output, params, log, wildcards)


rule table:
    priority: PRIORITY["paper_results"]
    input:
        script=script_file("make_table.py"),
        analysed=lambda w: study_analysed(TABLE_STUDIES[int(w.n)]),
        code=ANALYSIS_SOURCES,
    output:
        csv=paths.table_file("{n}", "csv"),
        markdown=paths.table_file("{n}", "markdown"),
        comparison=paths.table_file("{n}", "comparison"),
    log:
        "logs/tables/table{n}.log",
    wildcard_constraints:
        n="[2-5]",
    run:
        run_script(input, output, params, log, wildcards)
