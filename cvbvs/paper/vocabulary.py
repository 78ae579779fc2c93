"""The paper's vocabulary (minimal: only what the workflow needs so far)."""

#: Table number -> the study it is built from (Tables 2-5 of the paper).
TABLE_STUDIES = {2: "kbN", 3: "mu", 4: "fp", 5: "dx"}
