"""Cost of several starts per value (cvbvs.pipeline.multistart) on the diagnostic kbN study.

For a few values of the diag-kbN study (config/config.yaml: transient 1500 + sampled 200
periods, 512 steps per period, Lyapunov to 5 %) at omega = 1.95: the one-start run
(``simulate``, kernel seconds) and the several starts of the study's ``starts`` (rest + 4
random; every distinct attractor rerun over the sampled periods with lambda), kernel seconds
per value and per start, and the early stop's saving (periods integrated / budget).

    PYTHONPATH=$PWD python benchmarks/multistart.py [kbN ...]
Prints ``RESULT key=value ...``.
"""

import sys
import time

import numpy as np

from cvbvs import simulate
from cvbvs.pipeline.multistart import multistart

VALUES = [float(v) for v in sys.argv[1:]] or [5.5955e11, 1.03075e12, 1.55e12, 1.767e12]
FIXED = {"omega": 1.95, "fp": 3.1e-2, "b": 0.25, "x0": 0.5}
SETTINGS = dict(transient_periods=1500, sampled_periods=200, steps_per_period=512,
                dense_per_period=16, dense_periods=120, lyapunov=True,
                lyapunov_max_periods=16000)

simulate("diagnostic", kbN=VALUES[0], **FIXED, transient_periods=1, sampled_periods=1)  # warm
for kbN in VALUES:
    one = simulate("diagnostic", kbN=kbN, **FIXED, **SETTINGS)
    t = time.perf_counter()
    found = multistart(one.system, one.settings, random=4, seed=1)
    wall = time.perf_counter() - t
    n = len(found.names)
    budget = n * (SETTINGS["transient_periods"] + SETTINGS["sampled_periods"])
    print(f"RESULT kbN={kbN:g} one_start_kernel_s={one.wall_time:.3f} "
          f"several_starts_s={wall:.3f} starts={n} per_start_s={wall / n:.3f} "
          f"ratio_to_one_start={wall / one.wall_time:.2f} attractors={len(found.records)} "
          f"labels={'/'.join(r['label'] for r in found.records)} "
          f"periods_over_budget={found.outcome.periods.sum() / budget:.2f}")
