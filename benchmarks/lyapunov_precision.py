"""What the adaptive Lyapunov run costs, and what it gives (issue 13, part 2).

For a sample of the paper's studies (every ``--every``-th value of kbN, mu, fp, dx at each of
their omegas, the config's settings) and for the chaotic diagnostic point (kbN = 1.03075e12,
fp = 0.03167, omega = 1.95), each value runs twice: with the tangent over the sampled periods
only (the plain path, lyapunov_max_periods = None) and with the config's tolerance and budget.
The sampled record must be identical (checked); the kernel time of the two is compared.

    PYTHONPATH=$PWD python benchmarks/lyapunov_precision.py [--every 20]

Prints ``RESULT key=value ...`` lines.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
import yaml

from cvbvs.solve.simulate import simulate
from cvbvs.pipeline.studies import load_studies

CONFIG = Path(__file__).resolve().parents[1] / "config" / "config.yaml"
PAPER = ("kbN", "mu", "fp", "dx")
#: the 7 of the paper's 1 593 values whose 200-period interval misses 5 % (measured on the
#: reference run): periodic orbits with complex multipliers, whose per-period growth oscillates
SLOW = [("kbN", 3.15, 1.1191e12), ("kbN", 3.15, 1.8848e12), ("dx", 2.98, -0.05),
        ("dx", 2.98, 0.05), ("dx", 2.98, 0.35833333333333334), ("fp", 3.15, 0.05638184),
        ("fp", 3.15, 0.0568026)]
DIAGNOSTIC = dict(kbN=1.03075e12, fp=0.03167, omega=1.95, b=0.25, x0=0.5)


def pair(profile, settings, overrides):
    """(plain, adaptive) results of one value; asserts that the record is the same."""
    plain = simulate(profile, **{**settings, "lyapunov_max_periods": None}, **overrides)
    adaptive = simulate(profile, **settings, **overrides)
    for name in ("poincare", "dense", "final_state"):
        assert np.array_equal(getattr(plain, name), getattr(adaptive, name)), name
    assert np.array_equal(plain.log_growth, adaptive.log_growth[:plain.log_growth.size])
    return plain, adaptive


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--every", type=int, default=20)
    args = ap.parse_args()
    config = yaml.safe_load(CONFIG.read_text())
    studies = load_studies(config)
    t_plain = t_adapt = 0.0
    periods, met, n = [], 0, 0
    for name in PAPER:
        study = studies[name]
        for point in study.points()[::args.every]:
            plain, adaptive = pair(study.profile, study.settings, point.overrides)
            t_plain += plain.wall_time
            t_adapt += adaptive.wall_time
            periods.append(adaptive.log_growth.size)
            met += adaptive.lyapunov_tolerance_met
            n += 1
    print(f"RESULT case=paper_sample values={n} kernel_plain_s={t_plain:.2f} "
          f"kernel_adaptive_s={t_adapt:.2f} ratio={t_adapt / t_plain:.3f} "
          f"tolerance_met={met} periods_median={int(np.median(periods))} "
          f"periods_max={max(periods)}")

    t_plain = t_adapt = 0.0
    periods = []
    for name, omega, value in SLOW:
        study = studies[name]
        point = next(p for p in study.points(omega) if np.isclose(p.value, value, rtol=1e-9))
        plain, adaptive = pair(study.profile, study.settings, point.overrides)
        t_plain += plain.wall_time
        t_adapt += adaptive.wall_time
        periods.append(adaptive.log_growth.size)
    print(f"RESULT case=paper_slow values={len(SLOW)} kernel_plain_s={t_plain:.2f} "
          f"kernel_adaptive_s={t_adapt:.2f} ratio={t_adapt / t_plain:.3f} "
          f"periods_max={max(periods)}")

    settings = {**config["settings"], **config["studies"]["diag-kbN"]["settings"]}
    plain, adaptive = pair("diagnostic", settings, DIAGNOSTIC)
    for label, r in (("plain", plain), ("adaptive", adaptive)):
        iv = r.lyapunov_interval
        print(f"RESULT case=diagnostic_chaotic run={label} periods={r.log_growth.size} "
              f"lambda={iv.estimate:.4f} ci_low={iv.low:.4f} ci_high={iv.high:.4f} "
              f"tolerance_met={r.lyapunov_tolerance_met} kernel_s={r.wall_time:.2f}")
    print(f"RESULT case=diagnostic_chaotic extra_kernel_s="
          f"{adaptive.wall_time - plain.wall_time:.2f} "
          f"ratio={adaptive.wall_time / plain.wall_time:.2f}")


if __name__ == "__main__":
    main()
