"""Stack one study's analysed datasets (one per omega) into its regime map (thin)."""

import xarray as xr

from cvbvs.analysis.regime_map import regime_map
from cvbvs.pipeline.dataset import write_netcdf
from cvbvs.pipeline.output import script_log

with script_log(snakemake.log[0]) as log:  # noqa: F821  (snakemake injects this object)
    datasets = []
    for path in snakemake.input.analysed:  # noqa: F821
        with xr.open_dataset(path) as ds:
            datasets.append(ds.load())
    out = regime_map(datasets)
    write_netcdf(out, snakemake.output[0], step="regime map")  # noqa: F821
    print(f"{out.sizes} -> {snakemake.output[0]}: {out.attrs['motion_counts']}", file=log)  # noqa: F821
