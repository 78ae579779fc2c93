"""The exact-quadrature cubic changes results only at rounding level: old (tensor) against new.

The foundation's cubic used to be evaluated with the sparse modal tensor (kernel of commit
``_common.TENSOR_REVISION``, read from git); it is now an exact quadrature on 2n points
(cvbvs.galerkin.cubic_collocation).  Both are the same polynomial of the modal coordinates, so
they differ by rounding only.  This script runs points of the configured studies both ways
(same set-up, same settings, Lyapunov exponent included) and compares:

* the motion label (cvbvs.analysis.classify on the Poincare samples, scaled by the dense
  record's range, with the status and the Lyapunov exponent: the pipeline's inputs except the
  dense spectrum, which only matters with fewer than 64 samples);
* the Poincare samples, max |new - old| over samples divided by the coordinate's range in the
  dense record, max over coordinates (q and q'); also relative to the coordinate's largest
  |value| (the states carry a static offset far above their oscillation, so rounding, which is
  relative to the value, shows larger against the range);
* the Lyapunov exponents;
* a noise floor: the old code against itself with the static load and kbN one unit in the
  last place larger, which shows what a rounding-size change of the force does to these samples (the
  order of the sums changes, so the force's rounding changes, at ~1 ulp of its largest term).

Sample: ``--tiny``: every point of .test/config (the end-to-end tests' configuration); default:
20 values evenly spread over each of the paper's four studies (kbN, mu, fp, dx) at omega = 1.95
and every point of the four example studies, from config/config.yaml.

    python benchmarks/cubic_equivalence.py [--tiny] [--per-study 20]

Last line: ``RESULT points=<N> labels_equal=<k>/<N> ratio_to_floor=<r> max_rel_range=<x>
floor_rel_range=<y> max_rel_block=.. floor_rel_block=.. max_lyapunov_diff=.. floor_lyapunov_diff=..``;
exit status 0 when every label agrees and no change exceeds 10 times its point's floor.
"""

from __future__ import annotations

import argparse
import sys
from dataclasses import replace
import time
from pathlib import Path

import numpy as np
import yaml

sys.path.insert(0, str(Path(__file__).resolve().parent))

from _common import tensor_path  # noqa: E402
from cvbvs.analysis.classify import classify  # noqa: E402
from cvbvs.model.dimensionless import coefficients  # noqa: E402
from cvbvs.model.system import assemble, static_equilibrium  # noqa: E402
from cvbvs.model.profile import load_profile  # noqa: E402
from cvbvs.solve.simulate import RunSettings, run, split_arguments  # noqa: E402
from cvbvs.pipeline.studies import load_studies  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
PAPER_STUDIES = ("kbN", "mu", "fp", "dx")
EXAMPLES = ("examples-kbN", "examples-mu", "examples-fp", "examples-dx")


def chosen_points(config_path: Path, tiny: bool, per_study: int, omega: float = 1.95):
    studies = load_studies(yaml.safe_load(config_path.read_text()))
    out = []
    for name, study in studies.items():
        if study.map or study.continuation:
            continue
        if tiny:
            out += study.points()
        elif name in PAPER_STUDIES:
            pts = study.points(omega)
            idx = np.unique(np.linspace(0, len(pts) - 1, per_study).round().astype(int))
            out += [pts[i] for i in idx]
        elif name in EXAMPLES:
            out += study.points()
    return out


def label_of(res) -> str:
    lam = res.lyapunov_per_period if res.settings.lyapunov else None
    c = classify(res.poincare, dense=res.dense, status=0 if res.status == "ok" else 1,
                 lyapunov=None if lam is None or not np.isfinite(lam) else lam)
    return c.motion


def compare(point) -> dict:
    profile = load_profile(point.profile)
    if point.options:
        profile = profile.replace(options=point.options)
    overrides, setting_kwargs = split_arguments({**point.overrides, **point.settings})
    settings = RunSettings(**setting_kwargs)
    system = assemble(coefficients(profile, **overrides))
    z0 = np.zeros(2 * system.m)
    if settings.initial == "static":
        z0[:system.m] = static_equilibrium(system)
    # the floor: the old code with the static load and kbN one unit in the last place larger,
    # a change of the force of the size that rounding in its sums makes
    bumped_system = replace(system, f_static=np.nextafter(system.f_static, np.inf),
                            cubic=system.cubic.scaled(1.0 + 2.0**-52))
    bumped_coeffs = replace(system.coeffs, kbN=np.nextafter(system.coeffs.kbN, np.inf))
    bumped_system = replace(bumped_system, coeffs=bumped_coeffs)
    new = run(system, settings, z0=z0)
    with tensor_path():
        old = run(system, settings, z0=z0)
        bumped = run(bumped_system, settings, z0=z0)
    m = system.m
    rng = np.ptp(old.dense, axis=0)
    # the largest range of the same block (displacements q, velocities q')
    block = np.concatenate([np.full(m, rng[:m].max()), np.full(m, rng[m:].max())])

    def worst(a, b):
        d = np.abs(a.poincare - b.poincare).max(axis=0)
        # as the classifier: a range below 1e-6 of its block's is round-off, not motion
        return float((d / np.maximum(rng, 1e-6 * block)).max()), float((d / block).max())

    by_range, by_block = worst(new, old)
    floor_range, floor_block = worst(bumped, old)
    return dict(point=point, label_new=label_of(new), label_old=label_of(old),
                rel_range=by_range, rel_block=by_block, floor_range=floor_range,
                floor_block=floor_block, lyap_new=new.lyapunov_per_period,
                lyap_old=old.lyapunov_per_period, lyap_bumped=bumped.lyapunov_per_period,
                status=(new.status, old.status))


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--tiny", action="store_true", help="every point of .test/config")
    ap.add_argument("--per-study", type=int, default=20)
    args = ap.parse_args(argv)
    config = ROOT / (".test/config/config.yaml" if args.tiny else "config/config.yaml")
    points = chosen_points(config, args.tiny, args.per_study)
    print(f"{len(points)} points from {config.relative_to(ROOT)}")
    print("d/range: max |new - old| of a Poincare sample / its coordinate's range (at least 1e-6 "
          "of its block's, as the classifier); d/block: "
          "the same / the largest range of its block (q or q'); floor: old with the static "
          "load and kbN one ulp larger against old")
    print(f"{'study':>14} {'omega':>6} {'value':>12} {'label new':>11} {'label old':>11} "
          f"{'d/range':>8} {'floor':>8} {'d/block':>8} {'floor':>8} {'d lambda':>8} "
          f"{'floor':>8}")
    t0 = time.perf_counter()
    rows = []
    for p in points:
        r = compare(p)
        rows.append(r)
        r["dlam"] = abs(r["lyap_new"] - r["lyap_old"])
        r["dlam_floor"] = abs(r["lyap_bumped"] - r["lyap_old"])
        print(f"{p.study:>14} {p.omega:6.3g} {p.value:12.6g} {r['label_new']:>11} "
              f"{r['label_old']:>11} {r['rel_range']:8.1e} {r['floor_range']:8.1e} "
              f"{r['rel_block']:8.1e} {r['floor_block']:8.1e} {r['dlam']:8.1e} "
              f"{r['dlam_floor']:8.1e}", flush=True)
    equal = sum(r["label_new"] == r["label_old"] for r in rows)

    def top(key):
        return max(r[key] for r in rows)

    print(f"{time.perf_counter() - t0:.0f} s; labels equal at {equal} of {len(rows)} points; "
          f"largest change of a Poincare sample: {top('rel_range'):.1e} of its coordinate's "
          f"range (floor {top('floor_range'):.1e}), {top('rel_block'):.1e} of its block's "
          f"largest range (floor {top('floor_block'):.1e}); Lyapunov exponents change by up "
          f"to {top('dlam'):.1e} per period (floor {top('dlam_floor'):.1e})")
    # the change against the floor, point by point (a floor below 1e-15 counts as 1e-15)
    ratio = max(r["rel_block"] / max(r["floor_block"], 1e-15) for r in rows)
    print(f"largest ratio of the change to its point's floor (block measure): {ratio:.2f}")
    print(f"RESULT points={len(rows)} labels_equal={equal}/{len(rows)} ratio_to_floor={ratio:.3g} "
          f"max_rel_range={top('rel_range'):.2e} floor_rel_range={top('floor_range'):.2e} "
          f"max_rel_block={top('rel_block'):.2e} floor_rel_block={top('floor_block'):.2e} "
          f"max_lyapunov_diff={top('dlam'):.2e} floor_lyapunov_diff={top('dlam_floor'):.2e}")
    return 0 if equal == len(rows) and ratio < 10 else 1


if __name__ == "__main__":
    sys.exit(main())
