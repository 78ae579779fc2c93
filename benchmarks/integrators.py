"""Evidence for the integrator choice: ETDRK4 against classical RK4, accuracy per unit cost.

What is measured, per profile (literal and light-beam forced at omega = 1.95 [Omega units],
diagnostic at its own omega = 1.95 [pi^2 units]):

* Reference: scipy's DOP853 on the numpy vector field ``System.rhs`` at rtol = 1e-13 (atol =
  1e-13 x the largest oscillation range among the displacements, resp. the velocities, from a
  preliminary cvbvs run), over a few
  forcing periods, evaluated at every period end (the Poincare samples) and on a
  64-per-period grid (for the ranges).  Two windows per profile: from the static
  equilibrium (the start of every run; the RESULT line uses this one) and from a state on the
  attractor (after 501 periods of an etdrk4 run at spp 2048; where the bifurcation diagrams
  are sampled).  Nothing is cached to disk.
* For each method and steps per period (spp, doubling): the error of cvbvs's Poincare samples,
  ``max over samples and displacement coordinates q = (y1, y2, y_b1..y_bn) of |error| /
  (oscillation range of that coordinate over the window)``; the same with the velocities
  included is printed alongside.  "unstable" = the run diverged (status unbounded / NaN).
* The same error relative to the largest displacement range ("global" metric): the
  per-coordinate metric divides by the range of the barely excited second beam mode (1e-4 ..
  1e-6 of the others on the literal / light-beam attractors), where it measures round-off.
* The local convergence order log2(e(spp) / e(2 spp)) and a least-squares order over the
  points in the asymptotic range (1e-5 > e > 20 x the smallest error seen, which excludes the
  pre-asymptotic start and the round-off/reference floor).
* Kernel time: ``Result.wall_time`` of each comparison run (minimum of 3), and the cost of
  one step from runs of ~3e5 steps, the two methods interleaved, minimum of 9 rounds
  (compile/cache-load excluded by a warm-up call).
* Cost to reach a tolerance (1e-8 and 1e-6): the spp at which the error crosses the
  tolerance, interpolated in log-log between the two bracketing measured points (the error
  is ~ C spp^-p there), times the measured microseconds per step = microseconds of kernel
  time per forcing period.  The ratio cost(rk4) / cost(etdrk4) > 1 means ETDRK4 is cheaper.

The machine is shared, so every timing is a minimum over repeats and every speed statement is
a ratio of two timings taken in the same run.

    python benchmarks/integrators.py            # full (about 1 min)
    python benchmarks/integrators.py --quick    # smoke run (< 1 min)

Last line: ``RESULT etdrk4_vs_rk4_cost_ratio_literal=<x> etdrk4_vs_rk4_cost_ratio_light_beam=<z>
etdrk4_vs_rk4_cost_ratio_diagnostic=<y>`` (ratios at tolerance 1e-8).
"""

from __future__ import annotations

import argparse
import math
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

from _common import (  # noqa: E402
    Timeout, build_system, fmt_sci, kernel_info, rel_error, samples, scipy_samples, static_state,
    time_interleaved, worst_coordinate,
)
from cvbvs.solve.simulate import RunSettings, run  # noqa: E402

TOLERANCES = (1e-8, 1e-6)


def plans(quick: bool) -> dict:
    """Per profile: periods compared, and the spp grids of the two methods."""
    if quick:
        return {
            "literal": dict(periods=1, etdrk4=[256, 512, 1024, 2048],
                            rk4=[1024, 4096, 16384, 65536]),
            "light-beam": dict(periods=1, etdrk4=[256, 512, 1024, 2048],
                               rk4=[4096, 16384, 65536]),
            "diagnostic": dict(periods=2, etdrk4=[256, 512, 1024, 2048],
                               rk4=[256, 512, 1024, 2048, 4096]),
        }
    return {
        "literal": dict(periods=4, etdrk4=[64, 128, 256, 512, 1024, 2048, 4096, 8192],
                        rk4=[256, 512, 1024, 2048, 4096, 8192, 16384, 32768, 65536,
                             131072]),
        "light-beam": dict(periods=3, etdrk4=[64, 128, 256, 512, 1024, 2048, 4096, 8192],
                           rk4=[512, 1024, 2048, 4096, 8192, 16384, 32768, 65536, 131072,
                                262144]),
        "diagnostic": dict(periods=10, etdrk4=[64, 128, 256, 512, 1024, 2048, 4096, 8192],
                           rk4=[128, 256, 512, 1024, 2048, 4096, 8192, 16384]),
    }


def fitted_order(spps, errs):
    """Least-squares slope of -log(e) against log(spp) over the asymptotic points."""
    finite = [e for e in errs if np.isfinite(e)]
    if not finite:
        return float("nan")
    floor = min(finite)
    pts = [(s, e) for s, e in zip(spps, errs) if np.isfinite(e) and 1e-5 > e > 20 * floor]
    if len(pts) < 2:
        return float("nan")
    x = np.log([p[0] for p in pts])
    y = np.log([p[1] for p in pts])
    return float(-np.polyfit(x, y, 1)[0])


def spp_for_tolerance(spps, errs, tol):
    """(spp needed, kind): kind 'interp', 'le' (already met at the coarsest stable spp) or
    'gt' (not met on the grid; spp is then the finest tried)."""
    prev = None
    for s, e in zip(spps, errs):
        if not np.isfinite(e):
            prev = None
            continue
        if e <= tol:
            if prev is None:
                return float(s), "le"
            s0, e0 = prev
            p = math.log(e0 / e) / math.log(s / s0)
            return float(s0 * (e0 / tol) ** (1.0 / p)), "interp"
        prev = (s, e)
    return float(spps[-1]), "gt"


def measure_profile(name: str, plan: dict, quick: bool, window: str,
                    us_step: dict | None = None) -> dict:
    """One window: 'static' (from the static equilibrium) or 'attractor' (from a state on
    the attractor, the end of the transient of a long run)."""
    system = build_system(name)
    m = system.m
    P = plan["periods"]
    if window == "static":
        z0 = static_state(system)
        where = "from the static equilibrium"
    else:
        n_tr = 50 if quick else 500
        z0 = run(system, RunSettings(transient_periods=n_tr, sampled_periods=1,
                                     steps_per_period=2048, dense_per_period=1,
                                     dense_periods=0)).final_state.copy()
        where = f"from the state after {n_tr + 1} periods (on the attractor)"
    print(f"\n=== profile {name}: omega_tau = {system.omega_tau:.4g}, period T = "
          f"{system.period:.4g}, m = {m}, {P} periods {where} ===", flush=True)

    # scale for the reference's atol, from a cheap cvbvs run with a dense record
    pre = run(system, RunSettings(transient_periods=0, sampled_periods=P, steps_per_period=1024,
                                  dense_per_period=64), z0=z0)
    pre_scale = np.ptp(np.vstack([pre.dense, pre.final_state[None, :]]), axis=0)
    # atol: 1e-13 x the largest range of the coordinate's group (displacements, velocities).
    # A per-coordinate atol would ask for ~1e-23 on the barely excited mode 2 on the
    # attractor, below the round-off of its increments, and DOP853 then stalls.
    group = np.concatenate([np.full(m, pre_scale[:m].max()), np.full(m, pre_scale[m:].max())])
    try:
        ref, dense, t_ref, nfev = scipy_samples(system.rhs, system, z0, 0, P, "DOP853", 1e-13,
                                                1e-13 * group, per_period=64,
                                                deadline=60 if quick else 150)
    except Timeout:
        print("reference DOP853 did not finish in time; window skipped")
        return None
    scale = np.ptp(dense, axis=0)
    print(f"reference DOP853 rtol=1e-13: {t_ref:.1f} s, {nfev / P:.0f} f-evals per period")
    print("oscillation ranges of q over the window: "
          + " ".join(f"{x:.2e}" for x in scale[:m]))

    out = {"name": name}
    for method in ("etdrk4", "rk4"):
        spps = plan[method]
        errs, errs_all, errs_g, tkern, worst = [], [], [], [], []
        gscale = np.full(2 * m, scale[:m].max())
        for spp in spps:
            best = float("inf")
            P_run = None
            for _ in range(1 if quick else 3):
                P_run, status, wall = samples(system, spp, P, method, z0=z0)
                best = min(best, wall)
                if status != "ok":
                    break
            if status != "ok" or not np.all(np.isfinite(P_run)):
                errs.append(float("inf"))
                errs_all.append(float("inf"))
                errs_g.append(float("inf"))
                worst.append(-1)
            else:
                errs.append(rel_error(P_run, ref, scale, m))
                errs_all.append(rel_error(P_run, ref, scale, m, displacements_only=False))
                errs_g.append(rel_error(P_run, ref, gscale, m))
                worst.append(worst_coordinate(P_run, ref, scale, m))
            tkern.append(best)
        out[method] = dict(spps=spps, errs=errs, errs_all=errs_all, errs_g=errs_g,
                           tkern=tkern, worst=worst, order=fitted_order(spps, errs),
                           order_g=fitted_order(spps, errs_g))
    if us_step is None:
        # The work per step does not depend on spp: time each method at the finest (stable)
        # spp of its grid, the two interleaved (so that load spikes hit both alike).
        (e_min, e_med), (r_min, r_med) = time_interleaved(
            [(system, plan["etdrk4"][-1], "etdrk4"), (system, plan["rk4"][-1], "rk4")],
            steps=5 * 10**4 if quick else 10**5, repeats=3 if quick else 15)
        us_step = {"etdrk4": (e_min, e_med), "rk4": (r_min, r_med)}
    for method in ("etdrk4", "rk4"):
        out[method].update(us_step=us_step[method][0], us_step_med=us_step[method][1])
    out["us_step"] = us_step
    coord_names = ["y1", "y2"] + [f"yb{r + 1}" for r in range(m - 2)]
    for method in ("etdrk4", "rk4"):
        r = out[method]
        print(f"\n  {method}: {r['us_step']:.3f} us/step (median {r['us_step_med']:.3f}); "
              f"fitted order {r['order']:.2f} (global metric {r['order_g']:.2f})")
        print(f"  {'spp':>7} {'error(q)':>9} {'worst':>5} {'local p':>7} {'err(q,dq)':>9} "
              f"{'global':>8} {'kernel ms':>9} {'us/period':>10}")
        prev = None
        for spp, e, ea, eg, tk, w in zip(r["spps"], r["errs"], r["errs_all"], r["errs_g"],
                                         r["tkern"], r["worst"]):
            if np.isfinite(e):
                lp = (f"{math.log(prev[1] / e) / math.log(spp / prev[0]):7.2f}"
                      if prev is not None and np.isfinite(prev[1]) and e > 0 else "       ")
                print(f"  {spp:7d} {fmt_sci(e):>9} {coord_names[w]:>5} {lp} {fmt_sci(ea):>9} "
                      f"{fmt_sci(eg):>8} {tk * 1e3:9.2f} {tk / P * 1e6:10.1f}")
            else:
                print(f"  {spp:7d}  unstable")
            prev = (spp, e)

    out["cost"], out["cost_g"] = {}, {}
    for key, metric in (("cost", "errs"), ("cost_g", "errs_g")):
        print(f"\n  cost to reach a tolerance, {'per-coordinate' if key == 'cost' else 'global'}"
              f" metric (us of kernel time per forcing period = spp x us/step):")
        for tol in TOLERANCES:
            row = {}
            for method in ("etdrk4", "rk4"):
                r = out[method]
                spp, kind = spp_for_tolerance(r["spps"], r[metric], tol)
                row[method] = (spp, kind, spp * r["us_step"])
            ratio = row["rk4"][2] / row["etdrk4"][2]
            bound = ""
            if row["rk4"][1] == "gt" or row["etdrk4"][1] == "le":
                bound = " (lower bound)"
            if row["rk4"][1] == "le" or row["etdrk4"][1] == "gt":
                bound = " (upper bound)" if not bound else " (both outside the grid)"
            out[key][tol] = (row, ratio, bound)
            desc = {"interp": "", "le": "<=", "gt": ">"}
            print(f"    tol {tol:.0e}: etdrk4 spp {desc[row['etdrk4'][1]]}{row['etdrk4'][0]:.0f}"
                  f" -> {row['etdrk4'][2]:.0f} us;  rk4 spp {desc[row['rk4'][1]]}"
                  f"{row['rk4'][0]:.0f} -> {row['rk4'][2]:.0f} us;  rk4/etdrk4 = "
                  f"{ratio:.2f}{bound}")
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true", help="smoke run (< 1 min)")
    args = ap.parse_args(argv)
    t0 = time.perf_counter()
    print(f"cvbvs integrator benchmark{' (--quick)' if args.quick else ''}; {kernel_info()}")
    print("error = max over Poincare samples and displacement coordinates of |error| / "
          "oscillation range;\n'worst' = coordinate attaining it; err(q,dq) includes the "
          "velocities; 'kernel ms' = kernel time of the run (min of repeats)")
    results, attractor = {}, {}
    for name, plan in plans(args.quick).items():
        results[name] = measure_profile(name, plan, args.quick, "static")
        attractor[name] = measure_profile(name, plan, args.quick, "attractor",
                                          us_step=results[name]["us_step"])

    print("\n=== summary: kernel cost per forcing period to reach a tolerance; "
          "rk4/etdrk4 > 1 means ETDRK4 is cheaper ===")
    print(f"{'profile':>11} {'window':>9} {'tol':>6} {'etdrk4 spp':>10} {'etdrk4 us':>9} "
          f"{'rk4 spp':>9} {'rk4 us':>9} {'rk4/etdrk4':>10} {'(global metric)':>15}")
    for name in results:
        for window, r in (("static", results[name]), ("attractor", attractor[name])):
            if r is None:
                continue
            for tol in TOLERANCES:
                row, ratio, bound = r["cost"][tol]
                rowg, ratiog, boundg = r["cost_g"][tol]
                print(f"{name:>11} {window:>9} {tol:6.0e} {row['etdrk4'][0]:10.0f} "
                      f"{row['etdrk4'][2]:9.0f} {row['rk4'][0]:9.0f} {row['rk4'][2]:9.0f} "
                      f"{ratio:10.2f}{bound[:3] + ')' if bound else ''} {ratiog:10.2f}"
                      f"{boundg[:3] + ')' if boundg else ''}")
    print("(l) / (u): the tolerance lies outside one method's spp grid (met already at its "
          "coarsest stable spp, or not met at its finest), so the ratio is a lower / upper "
          "bound; (b): outside both grids, no bound")
    print(f"(per-step cost rk4/etdrk4: "
          + ", ".join(f"{n} {r['rk4']['us_step'] / r['etdrk4']['us_step']:.2f}"
                      for n, r in results.items()) + ")")
    print("RESULT below: tolerance 1e-8, window from the static equilibrium")
    print(f"total benchmark time {time.perf_counter() - t0:.0f} s")
    key = {"literal": "literal", "light-beam": "light_beam", "diagnostic": "diagnostic"}
    print("RESULT " + " ".join(f"etdrk4_vs_rk4_cost_ratio_{key[n]}={r['cost'][1e-8][1]:.3g}"
                               for n, r in results.items()))
    return 0


if __name__ == "__main__":
    sys.exit(main())
