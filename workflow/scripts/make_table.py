"""Regenerate one of the paper's Tables 2-5 from the analysed study datasets (thin)."""
import shutil
import tempfile
from pathlib import Path

from cvbvs.analysis.tables import write_table
from cvbvs.analysis.study import open_analysed
from cvbvs.pipeline.output import script_log

with script_log(snakemake.log[0]) as log:  # noqa: F821  (snakemake injects this object)
    table = int(snakemake.wildcards.n)  # noqa: F821
    analyses = [open_analysed(p) for p in snakemake.input.analysed]  # noqa: F821
    with tempfile.TemporaryDirectory(dir=Path(snakemake.output.csv).parent) as tmp:  # noqa: F821
        written = write_table(analyses, table, tmp)
        for kind, path in written.items():
            shutil.move(path, getattr(snakemake.output, kind))  # noqa: F821
        if "comparison" not in written:
            Path(snakemake.output.comparison).write_text(  # noqa: F821
                "The paper's rows were not found.\n")
    print(f"table {table}: {list(written)}", file=log)
