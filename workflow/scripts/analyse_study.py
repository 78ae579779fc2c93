"""Classify every value of one study dataset; the analysed file holds the analysis only and
points to the gathered one (cvbvs.analysis.study.open_analysed merges them) (thin)."""
import os

from cvbvs.analysis.study import analyse_study, analysed_file_content
from cvbvs.pipeline.dataset import open_dataset, write_netcdf
from cvbvs.pipeline.output import script_log

with script_log(snakemake.log[0]) as log:  # noqa: F821  (snakemake injects this object)
    ds = open_dataset(snakemake.input.dataset)  # noqa: F821
    analysis = analyse_study(ds)
    out = snakemake.output[0]  # noqa: F821
    gathered = os.path.relpath(snakemake.input.dataset, os.path.dirname(out))  # noqa: F821
    write_netcdf(analysed_file_content(ds, analysis, gathered), out, step="analysed")
    counts = analysis["motion_label"].to_series().value_counts().to_dict()
    print(f"motion types: {counts}", file=log)
