"""Stack one study's analysed datasets (one per omega) into its regime map (thin)."""
import sys

import xarray as xr

from cvbvs.analysis.regime_map import regime_map
from cvbvs.pipeline.dataset import write_netcdf

with open(snakemake.log[0], "w") as log:  # noqa: F821  (snakemake injects this object)
    sys.stderr = log
    datasets = []
    for path in snakemake.input.analysed:  # noqa: F821
        with xr.open_dataset(path) as ds:
            datasets.append(ds.load())
    out = regime_map(datasets)
    write_netcdf(out, snakemake.output[0])  # noqa: F821
    print(f"{out.sizes} -> {snakemake.output[0]}: {out.attrs['motion_counts']}", file=log)  # noqa: F821
