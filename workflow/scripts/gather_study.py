"""Gather one study's per-value files into its NetCDF dataset (thin: cvbvs does the work)."""
import json
import sys

from cvbvs.dataset import study_dataset, write_netcdf

with open(snakemake.log[0], "w") as log:  # noqa: F821  (snakemake injects this object)
    sys.stderr = log
    ds = study_dataset(list(snakemake.params.files), snakemake.params.parameter,  # noqa: F821
                       json.loads(snakemake.params.study))  # noqa: F821
    write_netcdf(ds, snakemake.output[0])  # noqa: F821
    print(f"{len(snakemake.params.files)} values -> {snakemake.output[0]}", file=log)  # noqa: F821
