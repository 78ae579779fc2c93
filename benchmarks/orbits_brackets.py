"""Do the located points of a continuation bracket the label changes of its brute-force
diagram?  The counts of the orbits chapter's table (cvbvs.report.orbits.compare_with_sweep),
from the files of a results folder, and the continuation job's own cost.

    PYTHONPATH=$PWD snakemake -j1 results/orbits/orbits-diag-kbN   # brute force + continuation
    PYTHONPATH=$PWD python benchmarks/orbits_brackets.py [orbits folder] [analysed dataset]

Defaults: results/orbits/orbits-diag-kbN against results/analysed/diag-kbN/omega1.95.nc.
Prints one line per label change, then ``RESULT key=value ...``.
"""

import json
import sys
from pathlib import Path

from cvbvs.pipeline.orbits import read_orbits
from cvbvs.report.orbits import bracket_rows, compare_with_sweep

folder = Path(sys.argv[1] if len(sys.argv) > 1 else "results/orbits/orbits-diag-kbN")
sweep = Path(sys.argv[2] if len(sys.argv) > 2 else "results/analysed/diag-kbN/omega1.95.nc")
branches, points = read_orbits(folder)
classified, counts = compare_with_sweep(sweep, branches, points)
for row in bracket_rows(classified, 1e10):
    print(" | ".join(row))
seconds = sum(json.loads(b.attrs["stats"]).get("seconds", 0.0) for b in branches)
print("RESULT " + " ".join(f"{k.replace(', ', '_').replace(' ', '_')}={v}"
                          for k, v in counts.items())
      + f" branches={len(branches)} points={points.sizes['point']}"
      f" failures={len(json.loads(points.attrs.get('failures', '[]')))}"
      f" tracing_seconds={seconds:.1f}")
