# Stage 3: per-value motion type, Lyapunov diagnostics and frequency components, merged into
# each study dataset; then the paper's Tables 2-5 regenerated from them.


rule analyse_study:
    priority: priority_of("results")
    conda:
        ENV
    input:
        dataset=paths.dataset_file("{study}", "{omega}"),
        code=ANALYSIS_SOURCES,
    output:
        paths.analysed_file("{study}", "{omega}"),
    log:
        "logs/analyse/{study}/omega{omega}.log",
    wildcard_constraints:
        study=paths.STUDY_NAME,
        omega="[^/]+",
    script:
        "../scripts/analyse_study.py"


rule table:
    priority: PRIORITY["paper_results"]
    conda:
        ENV
    input:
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
    script:
        "../scripts/make_table.py"
