"""Stack one study's map cells (cvbvs.pipeline.mapcells; one or more batches per omega) into
its regime map (thin)."""

from cvbvs.analysis.regime_map import regime_map, map_rows
from cvbvs.pipeline.dataset import open_dataset, write_netcdf
from cvbvs.pipeline.output import script_log

with script_log(snakemake.log[0]) as log:  # noqa: F821  (snakemake injects this object)
    out = regime_map(map_rows([open_dataset(p) for p in snakemake.input.cells]))  # noqa: F821
    write_netcdf(out, snakemake.output[0], step="regime map")  # noqa: F821
    print(f"{out.sizes} -> {snakemake.output[0]}: {out.attrs['motion_counts']}", file=log)  # noqa: F821
