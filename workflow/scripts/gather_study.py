"""Gather one study's per-value files into its NetCDF dataset (thin: cvbvs does the work)."""
import json

from cvbvs.pipeline.dataset import write_netcdf
from cvbvs.pipeline.gather import study_dataset
from cvbvs.pipeline.output import script_log
from cvbvs.pipeline.pointfile import PointFileError

with script_log(snakemake.log[0]) as log:  # noqa: F821  (snakemake injects this object)
    try:
        ds = study_dataset(list(snakemake.params.files), snakemake.params.parameter,  # noqa: F821
                           json.loads(snakemake.params.study))  # noqa: F821
    except PointFileError as err:  # with the command that regenerates them and this dataset
        raise PointFileError(err.problems, output=snakemake.output[0]) from None  # noqa: F821
    write_netcdf(ds, snakemake.output[0], step="gathered")  # noqa: F821
    print(f"{len(snakemake.params.files)} values -> {snakemake.output[0]}", file=log)  # noqa: F821
