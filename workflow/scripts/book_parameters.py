"""Write results/book/parameters.json from the configured studies (thin; see cvbvs.report)."""
import json

from cvbvs.report.parameters import write_parameters
from cvbvs.pipeline.output import script_log

with script_log(snakemake.log[0]) as log:  # noqa: F821  (snakemake injects this object)
    studies = json.loads(snakemake.params.studies)  # noqa: F821
    path = write_parameters(snakemake.output[0], studies)  # noqa: F821
    print(f"wrote {path} for studies {sorted(studies)}", file=log)
