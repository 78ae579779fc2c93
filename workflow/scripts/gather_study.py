"""Gather one study's per-value files into its NetCDF dataset (thin: cvbvs does the work)."""
import json
import sys

from cvbvs.pipeline.dataset import write_netcdf
from cvbvs.pipeline.gather import study_dataset
from cvbvs.pipeline.pointfile import PointFileError

with open(snakemake.log[0], "w") as log:  # noqa: F821  (snakemake injects this object)
    sys.stderr = log
    try:
        ds = study_dataset(list(snakemake.params.files), snakemake.params.parameter,  # noqa: F821
                           json.loads(snakemake.params.study))  # noqa: F821
    except PointFileError as err:  # name the bad files where the user sees them, not only in the log
        message = f"cvbvs: {PointFileError(err.problems, output=snakemake.output[0])}"  # noqa: F821
        print(message, file=log)
        print(message, file=sys.__stderr__)
        raise SystemExit(1)
    write_netcdf(ds, snakemake.output[0])  # noqa: F821
    print(f"{len(snakemake.params.files)} values -> {snakemake.output[0]}", file=log)  # noqa: F821
