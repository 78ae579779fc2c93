"""Classify every value of one study dataset and merge the analysis into it (thin)."""

from cvbvs.analysis.study import analyse_study
from cvbvs.pipeline.dataset import open_dataset, write_netcdf
from cvbvs.pipeline.output import script_log

with script_log(snakemake.log[0]) as log:  # noqa: F821  (snakemake injects this object)
    ds = open_dataset(snakemake.input.dataset)  # noqa: F821
    analysis = analyse_study(ds)
    write_netcdf(ds.merge(analysis, combine_attrs="override"), snakemake.output[0],  # noqa: F821
                 step="analysed")
    counts = analysis["motion_label"].to_series().value_counts().to_dict()
    print(f"motion types: {counts}", file=log)
