"""Stack one study's analysed datasets (one per omega) into its regime map (thin)."""

from cvbvs.analysis.regime_map import MAP_INPUTS, regime_map
from cvbvs.analysis.study import open_analysed
from cvbvs.pipeline.dataset import write_netcdf
from cvbvs.pipeline.output import script_log

with script_log(snakemake.log[0]) as log:  # noqa: F821  (snakemake injects this object)
    datasets = [open_analysed(p, MAP_INPUTS) for p in snakemake.input.analysed]  # noqa: F821
    out = regime_map(datasets)
    write_netcdf(out, snakemake.output[0], step="regime map")  # noqa: F821
    print(f"{out.sizes} -> {snakemake.output[0]}: {out.attrs['motion_counts']}", file=log)  # noqa: F821
