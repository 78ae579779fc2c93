"""Core performance of cvbvs: cost per step, cost of one bifurcation value against scipy, and
cost against the number of modes.

(a) Cost of one integration step at n = 2 modes (literal profile, omega = 1.95, the default
    method etdrk4 at the default steps per period; rk4 for comparison): kernel time
    (``Result.wall_time``) of runs of 5e5 steps, 9 rounds, minimum and median; a warm-up call
    excludes compilation / cache loading.  The floating-point work of one step is counted from
    the kernel's loops: the number of force evaluations and of (2m x 2m) / (2m x m)
    matrix-vector products is read from the kernel source (cvbvs.solve.kernels._etdrk4_step and _rk4_stages, the
    plain step without the optional tangent propagation), each product a x b costing 2ab + 2a
    flops as written (``acc += M[a, b] x[b]``, then ``out[a] += scale * acc``), the force
    routine 4n + 2m + 22 + q (4n + 2) flops plus one sin (q = 2n collocation points of the
    foundation's cubic, cvbvs.galerkin.cubic_collocation; the old sparse tensor cost 4 nnz).
    The machine's reference rates for such work are measured in the same rounds (interleaved
    with the kernel runs, so that the shared machine's load hits both alike) with numba loops
    written here: (R1) the ETDRK4 data flow with the same matrix shapes but a trivial force
    (plain loops, strict IEEE arithmetic like the kernel), (R1f) the same with fastmath
    (reassociation lets LLVM vectorise the dot products), and (R2) a vectorisable multiply-add
    loop on L1-resident data (near peak).  Printed: per-step time / (flop count / rate), the
    overhead factor over pure arithmetic.

(b) One bifurcation value = 500 transient + 200 sampled forcing periods, for the literal
    profile (omega = 1.95) and the diagnostic profile.  cvbvs: the steps per period are doubled
    from 128 until the Poincare samples (states at the 200 sampled period ends) change by less
    than 1e-8 relative to each displacement coordinate's oscillation range; that spp is timed
    end to end (``cvbvs.solve.simulate.run``, set-up included, minimum of 7).  scipy: every
    solve_ivp method (LSODA with the analytic Jacobian and with its internal finite-difference
    one, DOP853, RK45, BDF and Radau with the analytic Jacobian) on ``System.rhs``, rtol scanned
    by decades and half a decade (atol = rtol x each coordinate's oscillation range), a
    configuration passing when its Poincare samples agree with cvbvs's converged ones (cvbvs
    run at 4x the chosen spp) to 1e-8 on a window of periods started from cvbvs's state at
    period 500 (on the attractor); the start-up window from the static equilibrium is timed
    too.  A configuration slower than twice the best passing one is abandoned.  scipy's cost of
    the 700 periods is estimated as t(start window) + (700 - N_start) x t(attractor window) /
    N_attractor, i.e. scaled linearly by periods (said so in the output; it counts the slow
    start-up only for N_start periods, which favours scipy); for the diagnostic profile the
    best configuration is also run over the full 700 periods and checked on the 200 samples.
    Then every method's cheapest passing configuration is re-tuned and re-timed with a
    numba-compiled copy of the vector field (the strongest scipy baseline).
    speedup = scipy time / cvbvs time.

(c) Cost against the number of modes n = 1..64 (literal profile, default spp; n on a grid
    1, 2, 3, 4, 6, 8, 12, 16, 24, 32, 48, 64): microseconds per step (all configurations
    interleaved, minimum of 7 rounds) and per forcing period, flops per step, and the set-up
    (the cubic's matrices alone, and assemble + Stepper.build), for the exact quadrature (the
    code) and the old sparse modal tensor (kernel of benchmarks/_common.TENSOR_REVISION, read
    from git; its set-up visits n^4 index tuples in Python, so it is measured only up to
    n = 32, about 10 s there and 16 times that at 64).  As sanity checks: the change of the
    Poincare samples when the step is halved, and the oscillation range of y1.

(s) Shooting (cvbvs.solve.shooting): on the literal profile (omega = 1.95) and the diagnostic
    profile at n = 2, interleaved rounds of one forcing period of the plain map, of the map
    with one renormalised tangent (a settled run's Lyapunov path), and of the map with its
    whole Jacobian (2m tangent columns: the monodromy), and one Newton iteration as shoot
    makes it (the Jacobian period with its dense record for the tolerance, the linear solve,
    the eigenvalues), minimum of the rounds.  Printed: microseconds per step of each, and a
    Newton iteration in ms and in plain periods' worth.  With ``--against REV`` the tangent
    period is also timed with REV's kernel (the single-tangent path must not have slowed).

(d) Continuation of periodic orbits (cvbvs.continuation) at n = 2, literal profile: one
    continuation step in kbN at the paper's omega = 1.95 (the kbN study's fixed values) with
    its Floquet multipliers -- Newton iterations per step, map evaluations and forcing periods
    integrated per iteration, ms per iteration and per step, and the iteration's cost in
    plain forcing periods (one period of PeriodMap without the Jacobian, timed in the same
    run, as are one period with it and one map set-up); then the whole frequency-response
    curve from omega = 0.5 to 20 (goal: under a minute on one core), against the brute-force
    sweep of settled runs from rest at as many equally spaced omegas (the same run).

    python benchmarks/core.py            # full (~4-5 min on the shared 2-core machine)
    python benchmarks/core.py --quick    # smoke run (< 1 min)
    python benchmarks/core.py --only c   # one part (a, c, s or d)
    python benchmarks/core.py --only a --against REV   # step cost against REV's kernel
    python benchmarks/core.py --only s --against REV   # shooting; tangent step against REV

Last line: ``RESULT us_per_step=<x> speedup_vs_scipy=<y> ...`` with x the etdrk4 microseconds
per step at n = 2 (minimum over repeats) and y the smallest speedup over the two profiles and
the two vector fields (System.rhs, numba copy), i.e. against the strongest scipy baseline
found; part (c) adds us_per_step_n64, setup_s_n64 (quadrature) and, at the largest n the
tensor was run, the ratios tensor / quadrature of the step time and of the set-up, and the
same step ratio at n = 2 (the paper's studies); part (s) adds newton_ms_literal,
newton_periods_literal (a Newton iteration in plain periods' worth) and jacobian_over_plain
(per step), and with --against tangent_step_over_REV; part (d) adds cont_ms_per_step,
cont_iterations_per_step, cont_periods_per_iteration, cont_plain_periods_per_iteration,
frequency_response_s and frequency_response_over_brute_force.
"""

from __future__ import annotations

import argparse
import inspect
import math
import re
import statistics
import sys
import time
from pathlib import Path

import numpy as np
from numba import njit

sys.path.insert(0, str(Path(__file__).resolve().parent))

from _common import (  # noqa: E402
    Timeout, analytic_jacobian, build_system, check_jacobian, kernel_chunk, kernel_info,
    kernel_from_git, kernel_swapped, numba_rhs, rel_error, samples, scipy_samples,
    static_state, tensor_path,
)
from cvbvs.solve.simulate import DEFAULT_STEPS_PER_PERIOD, RunSettings, run  # noqa: E402

TOL = 1e-8


# =========================================================================================
# (a) flop count and reference rates
# =========================================================================================


def kernel_structure() -> dict:
    """Force calls and matrix-vector products per step, read from the kernel's step functions
    (cvbvs.solve.kernels._etdrk4_step and _rk4_stages, the plain step without the tangent).

    ETDRK4's fused products: _matvec(E2 ..) one (2m x 2m); _stage one (2m x m); _stage_c one
    of each; _etd_update one (2m x 2m) and three (2m x m).
    """
    fallback = {"etdrk4": dict(force=4, nn=3, nm=6), "rk4": dict(force=4, deriv=4),
                "source": "assumed (kernel source not inspectable)"}
    try:
        from cvbvs.solve import kernels as mod
        etd = inspect.getsource(mod._etdrk4_step)
        rk = inspect.getsource(mod._rk4_stages)
        stage, stage_c, update = (etd.count(f"{f}(") for f in ("_stage", "_stage_c",
                                                                "_etd_update"))
        nn = etd.count("_matvec(") + stage_c + update
        nm = stage + stage_c + 3 * update
        force_e = etd.count("_load_and_cubic(")
        force_r = rk.count("_load_and_cubic(")
        deriv = rk.count("_linear_derivative(")
        if not (force_e and nn and nm and force_r and deriv):
            return fallback
        return {"etdrk4": dict(force=force_e, nn=nn, nm=nm),
                "rk4": dict(force=force_r, deriv=deriv),
                "source": f"read from {mod.__name__}._etdrk4_step and _rk4_stages"}
    except Exception:
        return fallback


def cubic_flops(n: int, q: int | None = None, nnz: int | None = None) -> int:
    """The foundation cubic's flops in one force call: quadrature on q points (2n madds to
    evaluate, 2 to cube, 2n to project back per point), or the old tensor (3 mul + 1 sub per
    entry) when ``nnz`` is given."""
    if nnz is not None:
        return 4 * nnz
    q = 2 * n if q is None else q
    return q * (4 * n + 2)


def force_flops(n: int, m: int, cubic: int) -> int:
    # yb, vb: 2 madds per mode; d, dd, e, de: 4; tire, susp: 7 each; omega*tau: 1;
    # loads f_static + f_dyn s: 2m; out[0], out[1] updates: 3; the cubic (cubic_flops)
    return 4 * n + 4 + 14 + 1 + 2 * m + 3 + cubic


def step_flops(method: str, n: int, cubic: int, struct: dict) -> dict:
    m = n + 2
    N = 2 * m
    F = force_flops(n, m, cubic)
    if method == "etdrk4":
        s = struct["etdrk4"]
        madds = s["nn"] * N * N + s["nm"] * N * m
        mv = s["nn"] * (2 * N * N + 2 * N) + s["nm"] * (2 * N * m + 2 * N)
        vec = 3 * m + 4
        total = s["force"] * F + mv + vec
        return dict(total=total, madds=madds, matvec=mv, force=s["force"] * F,
                    sins=s["force"], other=vec)
    s = struct["rk4"]
    mv = s["deriv"] * 6 * m * m  # Mi r - MiK z - MiC v: 3 mul + 3 add per (a, b)
    vec = 13 * N + 4  # three stage updates (2 flops/entry) and the final combination (7)
    total = s["force"] * F + mv + vec
    return dict(total=total, madds=s["deriv"] * 3 * m * m, matvec=mv, force=s["force"] * F,
                sins=s["force"], other=vec)


def _mv_add(M, x, out):
    for a in range(M.shape[0]):
        acc = 0.0
        for b in range(M.shape[1]):
            acc += M[a, b] * x[b]
        out[a] += 1.0 * acc


def _etd_like(E, E2, Q, F1, F2, F3, x, iters, mv):
    """ETDRK4's data flow (4 N x N and 6 N x m products) with a trivial 'force' r = x[:m]."""
    N = x.shape[0]
    m = Q.shape[1]
    a = np.zeros(N)
    b = np.zeros(N)
    c = np.zeros(N)
    znew = np.zeros(N)
    rt = np.zeros(m)
    for it in range(iters):
        a[:] = 0.0
        mv(E2, x, a)
        mv(Q, x[:m], a)
        b[:] = 0.0
        mv(E2, x, b)
        mv(Q, a[:m], b)
        for i in range(m):
            rt[i] = 2.0 * b[i] - x[i]
        c[:] = 0.0
        mv(E2, a, c)
        mv(Q, rt, c)
        znew[:] = 0.0
        mv(E, x, znew)
        mv(F1, x[:m], znew)
        for i in range(m):
            rt[i] = a[i] + b[i]
        mv(F2, rt, znew)
        mv(F3, c[:m], znew)
        if it % 64 == 63:  # keep the numbers O(1) (no overflow, no denormals)
            s = 0.0
            for i in range(N):
                s = max(s, abs(znew[i]))
            for i in range(N):
                znew[i] /= s
        x[:] = znew
    return x


_mv_strict = njit(cache=False)(_mv_add)
_mv_fast = njit(cache=False, fastmath=True)(_mv_add)


_etd_like_strict_nb = njit(cache=False)(_etd_like)
_etd_like_fast_nb = njit(cache=False, fastmath=True)(_etd_like)


@njit(cache=False, fastmath=True)
def _peak(x, a, b, iters):
    """x <- x a + b elementwise, ``iters`` sweeps over an L1-resident array (vectorisable)."""
    for _ in range(iters):
        for i in range(x.shape[0]):
            x[i] = x[i] * a + b
    return x


def reference_loops(n: int, target_s: float) -> dict:
    """Callables that each run one timed chunk of a reference loop and return its GFLOP/s."""
    m = n + 2
    N = 2 * m
    rng = np.random.default_rng(1)
    E = np.linalg.qr(rng.standard_normal((N, N)))[0]
    E2 = np.linalg.qr(rng.standard_normal((N, N)))[0]
    Q, F1, F2, F3 = (0.01 * rng.standard_normal((N, m)) for _ in range(4))
    flops_it = 4 * (2 * N * N + 2 * N) + 6 * (2 * N * m + 2 * N) + 3 * m
    out = {}
    for label, fn, mv in (("R1 strict", _etd_like_strict_nb, _mv_strict),
                          ("R1f fastmath", _etd_like_fast_nb, _mv_fast)):
        x = rng.standard_normal(N)
        fn(E, E2, Q, F1, F2, F3, x, 100, mv)  # compile
        iters = 1000
        while True:  # size the chunk to ~target_s
            t = time.perf_counter()
            fn(E, E2, Q, F1, F2, F3, x, iters, mv)
            dt = time.perf_counter() - t
            if dt > target_s / 4 or iters > 10**8:
                break
            iters *= 4

        def chunk(fn=fn, mv=mv, x=x, iters=iters):
            t = time.perf_counter()
            fn(E, E2, Q, F1, F2, F3, x, iters, mv)
            return flops_it * iters / (time.perf_counter() - t) / 1e9
        out[label] = chunk
    xp = np.ones(512)
    _peak(xp, 0.5, 1.0, 10)
    iters_p = max(1, int(target_s * 2e10 / (2 * xp.size) / 4))

    def peak_chunk():
        t = time.perf_counter()
        _peak(xp, 0.5, 1.0, iters_p)
        return 2 * xp.size * iters_p / (time.perf_counter() - t) / 1e9
    out["R2 peak madd"] = peak_chunk
    return out


def _kernel_chunk_of(function, system, spp: int, method: str, steps: int):
    """kernel_chunk with ``function`` as the kernel (swapped in for each call)."""
    with kernel_swapped(function):
        chunk = kernel_chunk(system, spp, method, steps)

    def timed():
        with kernel_swapped(function):
            return chunk()
    return timed


def part_a(quick: bool, against: str | None = None) -> dict:
    """With ``against`` (a git revision), the kernel of that revision is timed in the same
    rounds: the step cost of a kernel change, measured under the same load."""
    print("\n=== (a) cost of one step at n = 2 (literal profile, omega = 1.95) ===")
    system = build_system("literal")
    n = system.n_modes
    q = system.cubic.n_points
    cubic = cubic_flops(n, q)
    spp = DEFAULT_STEPS_PER_PERIOD
    steps = 10**5 if quick else 5 * 10**5
    reps = 3 if quick else 9
    # kernel runs and reference loops interleaved, round after round (noisy shared machine)
    kernels_ = {"etdrk4": kernel_chunk(system, spp, "etdrk4", steps),
                "rk4": kernel_chunk(system, 8192, "rk4", steps)}
    if against:
        old = kernel_from_git(against)
        kernels_.update({f"etdrk4@{against}": _kernel_chunk_of(old, system, spp, "etdrk4", steps),
                         f"rk4@{against}": _kernel_chunk_of(old, system, 8192, "rk4", steps)})
    refs = reference_loops(n, target_s=0.05 if quick else 0.15)
    kt = {k: [] for k in kernels_}
    rt = {k: [] for k in refs}
    for _ in range(reps):
        for k, f in kernels_.items():
            kt[k].append(f())
        for k, f in refs.items():
            rt[k].append(f())
    e_min, e_med = min(kt["etdrk4"]), statistics.median(kt["etdrk4"])
    r_min, r_med = min(kt["rk4"]), statistics.median(kt["rk4"])
    rates = {k: max(v) for k, v in rt.items()}
    rates_med = {k: statistics.median(v) for k, v in rt.items()}

    struct = kernel_structure()
    fe = step_flops("etdrk4", n, cubic, struct)
    fr = step_flops("rk4", n, cubic, struct)
    m = n + 2
    print(f"kernel time, {reps} rounds of ~{steps:.0e} steps, interleaved with the reference "
          f"loops (min / median):")
    print(f"  etdrk4 at spp = {spp} (default): {e_min:.3f} / {e_med:.3f} us per step")
    print(f"  rk4    at spp = 8192 (stable):   {r_min:.3f} / {r_med:.3f} us per step "
          f"(rk4/etdrk4 per step = {r_min / e_min:.2f})")
    against_ratios = {}
    for method in ("etdrk4", "rk4") if against else ():
        old_t = kt[f"{method}@{against}"]
        against_ratios[method] = min(kt[method]) / min(old_t)
        print(f"  {method:6s} with the kernel of {against}: {min(old_t):.3f} / "
              f"{statistics.median(old_t):.3f} us per step (now / then, min: "
              f"{against_ratios[method]:.3f}; median: "
              f"{statistics.median(kt[method]) / statistics.median(old_t):.3f})")
    se, sr = struct["etdrk4"], struct["rk4"]
    print(f"flop count per step ({struct['source']}); n = {n}, m = {m}, 2m = {2 * m}, "
          f"cubic on q = {q} collocation points:")
    print(f"  force routine: 4n + 2m + 22 + q (4n + 2) = {force_flops(n, m, cubic)} flops + 1 sin")
    print(f"  etdrk4: {se['force']} force evaluations = {fe['force']}; {se['nn']} products "
          f"(2m x 2m) + {se['nm']} products (2m x m) = {fe['madds']} multiply-adds, "
          f"{fe['matvec']} flops with the scale/accumulate; vector ops {fe['other']}; "
          f"total {fe['total']} flops + {fe['sins']} sin")
    print(f"  rk4:    {sr['force']} force evaluations = {fr['force']}; {sr['deriv']} linear "
          f"derivatives (3 m x m products) = {fr['madds']} multiply-adds, {fr['matvec']} flops; "
          f"vector ops {fr['other']}; total {fr['total']} flops + {fr['sins']} sin")
    print("reference rates measured in the same rounds (GFLOP/s, best / median): "
          + ", ".join(f"{k} {v:.2f} / {rates_med[k]:.2f}" for k, v in rates.items()))
    print(f"  achieved by the kernel: etdrk4 {fe['total'] / e_min / 1e3:.2f} GFLOP/s, "
          f"rk4 {fr['total'] / r_min / 1e3:.2f} GFLOP/s")
    print("  ratio per-step time / (flop count / reference rate)   [goal <= 3 against R1]")
    for k, v in rates.items():
        te = fe["total"] / (v * 1e3)  # microseconds the flops need at rate v
        tr = fr["total"] / (v * 1e3)
        print(f"    vs {k:13s}: etdrk4 {e_min / te:6.2f}   rk4 {r_min / tr:6.2f}")
    return dict(us_step=e_min, us_step_med=e_med, rk4_us=r_min, flops=fe["total"],
                ratio_R1=e_min / (fe["total"] / (rates["R1 strict"] * 1e3)), struct=struct,
                against=against, against_ratios=against_ratios)


def _part_a_result(a: dict) -> str:
    out = f"us_per_step={a['us_step']:.3g}"
    for method, ratio in a["against_ratios"].items():
        out += f" {method}_step_over_{a['against']}={ratio:.3g}"
    return out


# =========================================================================================
# (b) one bifurcation value against scipy
# =========================================================================================


SCIPY_CONFIGS = (  # (label, method, uses the analytic Jacobian)
    ("LSODA+jac", "LSODA", True),
    ("DOP853", "DOP853", False),
    ("RK45", "RK45", False),
    ("LSODA fd-jac", "LSODA", False),
    ("BDF+jac", "BDF", True),
    ("Radau+jac", "Radau", True),
)
RTOLS = (1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11, 1e-12, 1e-13)


def part_b_profile(name: str, quick: bool) -> dict:
    system = build_system(name)
    m = system.m
    n_tr, n_s = (40, 20) if quick else (500, 200)
    total = n_tr + n_s
    sampled = slice(n_tr - 1, n_tr - 1 + n_s)  # S[k-1] = state at the end of period k
    print(f"\n--- (b) {name}: omega_tau = {system.omega_tau:.4g}, {n_tr} transient + {n_s} "
          f"sampled periods ---", flush=True)

    # ranges of the coordinates over the sampled periods (dense record)
    pre = run(system, RunSettings(transient_periods=n_tr, sampled_periods=n_s,
                                  steps_per_period=1024, dense_per_period=64))
    scale = np.ptp(pre.dense, axis=0)
    print("oscillation ranges (sampled periods): q " + " ".join(f"{x:.2e}" for x in scale[:m])
          + " | q' " + " ".join(f"{x:.2e}" for x in scale[m:]))

    spp_conv, ref = _converged_steps(system, total, sampled, scale, quick)
    t_cv = _time_cvbvs(system, n_tr, n_s, spp_conv, quick)

    # --- scipy
    jac = analytic_jacobian(system)
    print(f"  analytic Jacobian vs central differences of System.rhs: rel. diff "
          f"{check_jacobian(system, jac, ref[n_tr - 1]):.1e}")
    if quick:
        n_start, n_attr, cap = 1, 1, 8.0
        configs = [c for c in SCIPY_CONFIGS if c[0] in ("LSODA+jac", "DOP853")]
        rtols = (1e-8, 1e-10, 1e-12)
    elif name == "literal":
        n_start, n_attr, cap = 2, 2, 25.0
        configs, rtols = SCIPY_CONFIGS, RTOLS
    else:
        n_start, n_attr, cap = 10, 10, 20.0
        configs, rtols = SCIPY_CONFIGS, RTOLS
    runs = _ScipyWindows(system, jac, scale, ref, n_tr, n_start, n_attr, total, cap)
    print(f"  scipy on System.rhs; windows: {n_start} periods from the static equilibrium "
          f"(start) and {n_attr} periods from cvbvs's state at period {n_tr} (attractor);")
    print(f"  pass = attractor-window samples within {TOL:g} of cvbvs's converged ones; "
          f"est. {total} = t_start + ({total} - {n_start}) x t_attr / {n_attr}  "
          f"[scaled linearly by periods]")
    print(f"  {'config':>13} {'rtol':>7} {'err attr':>9} {'ms/period':>9} {'fev/per':>8} "
          f"{'err start':>9} {'ms/period':>9} {'est. s':>8}")

    passing = _passing_configurations(runs, configs, rtols)
    if not passing:
        print("  no scipy configuration reached the tolerance")
        return dict(name=name, spp=spp_conv, t_cvbvs=t_cv, t_scipy=float("nan"),
                    speedup=float("nan"), speedup_nb=float("nan"))
    best = min(passing, key=lambda c: c["est"])
    # re-time the best configuration's attractor window (noisy machine: min of 3)
    for _ in range(1 if quick else 2):
        r = runs.attempt(best["label"], best["method"], best["use_jac"], best["rtol"],
                         system.rhs, None)
        best["t_attr"] = min(best["t_attr"], r["t_attr"])
    best["est"] = best["t_start"] + (total - n_start) * best["t_attr"] / n_attr
    print(f"  best scipy configuration: {best['label']} rtol {best['rtol']:.1e}: est. "
          f"{best['est']:.1f} s for {total} periods (scaled from {n_start} + {n_attr} periods)")
    t_scipy, how = best["est"], "scaled"

    # --- diagnostic (full mode): the full run of the best configuration
    if name == "diagnostic" and not quick:
        full = _full_run(runs, best, system.rhs, sampled, "")
        if full is not None:
            t_scipy, how = full, "full run"
        else:
            print("  the full run did not reach the tolerance; keeping the scaled estimate "
                  "(favourable to scipy)")

    speedup = t_scipy / t_cv
    print(f"  speedup_vs_scipy ({name}, System.rhs, {how}): {t_scipy:.2f} s / "
          f"{t_cv * 1e3:.1f} ms = {speedup:.0f}")

    t_nb = _numba_baseline(runs, passing, name, quick, sampled, t_cv)
    return dict(name=name, spp=spp_conv, t_cvbvs=t_cv, t_scipy=t_scipy, how=how,
                speedup=speedup, t_nb=t_nb, speedup_nb=t_nb / t_cv, best=best)


def _converged_steps(system, total: int, sampled: slice, scale, quick: bool):
    """cvbvs: halve the step until the Poincare samples change by < TOL.  Returns (the
    chosen steps per period, the samples of the finest run: the reference)."""
    m = system.m
    grid = [128 * 2**k for k in range(8 if not quick else 6)]
    S, changes = {}, {}
    spp_conv = None
    for spp in grid:
        S[spp] = samples(system, spp, total)[0]
        prev = spp // 2
        if prev in S:
            changes[prev] = rel_error(S[prev][sampled], S[spp][sampled], scale, m)
            print(f"  spp {prev:6d} -> {spp:6d}: change of the Poincare samples "
                  f"{changes[prev]:.2e}", flush=True)
            if spp_conv is None and changes[prev] < TOL:
                spp_conv = prev
        if spp_conv is not None and spp >= 4 * spp_conv:
            break
    if spp_conv is None:
        spp_conv = grid[-2]
        print(f"  WARNING: no change below {TOL:g} on the grid; using spp {spp_conv}")
    spp_ref = max(S)
    ref = S[spp_ref]
    err_conv = rel_error(S[spp_conv][sampled], ref[sampled], scale, m)
    print(f"  chosen spp = {spp_conv} (change on halving {changes[spp_conv]:.1e}); its samples "
          f"differ from spp {spp_ref}'s by {err_conv:.1e}")
    return spp_conv, ref


def _time_cvbvs(system, n_tr: int, n_s: int, spp: int, quick: bool) -> float:
    """cvbvs run() end to end at ``spp`` (set-up included): the minimum of 7 (3 quick)."""
    st = RunSettings(transient_periods=n_tr, sampled_periods=n_s, steps_per_period=spp)
    run(system, st)
    tt, tk = [], []
    for _ in range(3 if quick else 7):
        t = time.perf_counter()
        res = run(system, st)
        tt.append(time.perf_counter() - t)
        tk.append(res.wall_time)
    t_cv = min(tt)
    print(f"  cvbvs run() end to end: {t_cv * 1e3:.1f} ms (median {statistics.median(tt) * 1e3:.1f}"
          f"), kernel {min(tk) * 1e3:.1f} ms, {res.steps} steps, "
          f"{min(tk) / res.steps * 1e6:.3f} us/step")
    return t_cv


class _ScipyWindows:
    """solve_ivp on the two windows of part (b), checked against cvbvs's reference samples:
    the attractor window (``n_attr`` periods from cvbvs's state at period ``n_tr``) and the
    start window (``n_start`` periods from the static equilibrium)."""

    def __init__(self, system, jac, scale, ref, n_tr, n_start, n_attr, total, cap):
        self.system, self.jac, self.scale, self.ref = system, jac, scale, ref
        self.n_tr, self.n_start, self.n_attr, self.total, self.cap = (n_tr, n_start, n_attr,
                                                                      total, cap)
        self.z0 = static_state(system)
        self.z_attr = ref[n_tr - 1]  # state at the end of period n_tr
        self.ref_attr = ref[n_tr:n_tr + n_attr]
        self.ref_start = ref[:n_start]

    def attempt(self, label, method, use_jac, rtol, fun, deadline):
        atol = rtol * self.scale
        J = self.jac if use_jac else None
        Pa, _, ta, nfa = scipy_samples(fun, self.system, self.z_attr, self.n_tr, self.n_attr,
                                       method, rtol, atol, jac=J, deadline=deadline)
        ea = rel_error(Pa, self.ref_attr, self.scale, self.system.m)
        return dict(label=label, method=method, use_jac=use_jac, rtol=rtol, err_attr=ea,
                    t_attr=ta, nfev_attr=nfa)

    def add_start(self, r, fun):
        atol = r["rtol"] * self.scale
        Ps, _, ts, _ = scipy_samples(fun, self.system, self.z0, 0, self.n_start, r["method"],
                                     r["rtol"], atol, jac=self.jac if r["use_jac"] else None,
                                     deadline=3 * self.cap)
        r["err_start"] = rel_error(Ps, self.ref_start, self.scale, self.system.m)
        r["t_start"] = ts
        r["est"] = ts + (self.total - self.n_start) * r["t_attr"] / self.n_attr
        return r

    def show(self, r, note=""):
        n_attr, n_start = self.n_attr, self.n_start
        if "est" in r:
            print(f"  {r['label']:>13} {r['rtol']:7.0e} {r['err_attr']:9.1e} "
                  f"{r['t_attr'] / n_attr * 1e3:9.1f} {r['nfev_attr'] / n_attr:8.0f} "
                  f"{r['err_start']:9.1e} {r['t_start'] / n_start * 1e3:9.1f} "
                  f"{r['est']:8.1f} {note}", flush=True)
        else:
            print(f"  {r['label']:>13} {r['rtol']:7.0e} {r['err_attr']:9.1e} "
                  f"{r['t_attr'] / n_attr * 1e3:9.1f} {r['nfev_attr'] / n_attr:8.0f} "
                  f"{'':>9} {'':>9} {'':>8} {note}", flush=True)


def _passing_configurations(runs: _ScipyWindows, configs, rtols) -> list[dict]:
    """Each method's loosest passing rtol on System.rhs (and half a decade looser, if that
    passes too), timed on both windows; a configuration slower than twice the best passing
    attractor window is abandoned."""
    rhs, cap = runs.system.rhs, runs.cap
    passing = []
    best_ta = None
    for label, method, use_jac in configs:
        found = None
        for k, rtol in enumerate(rtols):
            deadline = cap if best_ta is None else min(cap, 2.0 * best_ta + 0.2)
            try:
                r = runs.attempt(label, method, use_jac, rtol, rhs, deadline)
            except Timeout:
                print(f"  {label:>13} {rtol:7.0e}  abandoned after {deadline:.1f} s "
                      f"(slower than 2x the best passing attractor window)", flush=True)
                break
            except RuntimeError as exc:
                print(f"  {label:>13} {rtol:7.0e}  failed: {exc}", flush=True)
                continue
            if r["err_attr"] < TOL:
                found = (k, r)
                break
            runs.show(r, "fail")
        if found is None:
            continue
        k, r = found
        candidates = [r]
        if k > 0:  # half a decade looser may pass too, and be cheaper
            try:
                r2 = runs.attempt(label, method, use_jac, rtols[k] * math.sqrt(10), rhs,
                                  min(cap, 2.0 * r["t_attr"] + 0.2))
                if r2["err_attr"] < TOL:
                    candidates.append(r2)
                else:
                    runs.show(r2, "fail")
            except (Timeout, RuntimeError):
                pass
        for c in candidates:
            try:
                runs.add_start(c, rhs)
            except (Timeout, RuntimeError):
                c["est"] = float("inf")
                c["err_start"] = float("nan")
                c["t_start"] = float("nan")
            runs.show(c, "pass")
            passing.append(c)
            best_ta = c["t_attr"] if best_ta is None else min(best_ta, c["t_attr"])
    return passing


def _full_run(runs: _ScipyWindows, best: dict, fun, sampled: slice, note: str):
    """The full run of ``best`` from the static equilibrium, rtol tightened by sqrt(10) up to
    twice until its sampled periods pass; its seconds, or None.  Sets best["rtol"]."""
    system, total, ref, scale = runs.system, runs.total, runs.ref, runs.scale
    rtol = best["rtol"]
    for _ in range(3):
        Pf, _, tf, nf = scipy_samples(fun, system, runs.z0, 0, total, best["method"], rtol,
                                      rtol * scale, jac=runs.jac if best["use_jac"] else None)
        ef = rel_error(Pf[sampled], ref[sampled], scale, system.m)
        print(f"  full {total}-period run, {best['label']} rtol {rtol:.1e}{note}: {tf:.1f} s, "
              f"{nf / total:.0f} f-evals/period, error of the {sampled.stop - sampled.start} "
              f"samples {ef:.1e}", flush=True)
        if ef < TOL:
            best["rtol"] = rtol
            return tf
        rtol /= math.sqrt(10)
    return None


def _numba_baseline(runs: _ScipyWindows, passing, name: str, quick: bool, sampled: slice,
                    t_cv: float) -> float:
    """The strongest baseline: every method's passing configuration again, with a
    numba-compiled copy of the vector field (re-tuned: rtol tightened by sqrt(10) steps
    until the attractor window passes again, since round-off changes LSODA's step choice).
    Returns the best estimated (or, for the diagnostic profile, full-run) seconds."""
    system, cap = runs.system, runs.cap
    fnb = numba_rhs(system)
    zt = runs.ref[runs.n_tr - 1]
    diff = np.abs(fnb(0.37, zt) - system.rhs(0.37, zt)).max() / np.abs(system.rhs(0.37, zt)).max()
    print(f"  numba-compiled rhs (rel. diff to System.rhs {diff:.0e}), each method's cheapest "
          f"passing configuration re-tuned:")
    per_method = {}
    for c in passing:
        if c["label"] not in per_method or c["est"] < per_method[c["label"]]["est"]:
            per_method[c["label"]] = c
    nb_pass = []
    best_nb_ta = None
    for c in sorted(per_method.values(), key=lambda c: c["est"]):
        rtol = c["rtol"]
        got = None
        for _ in range(3):
            deadline = cap if best_nb_ta is None else min(cap, 2.0 * best_nb_ta + 0.2)
            try:
                r = runs.attempt(c["label"], c["method"], c["use_jac"], rtol, fnb, deadline)
            except Timeout:
                print(f"  {c['label']:>13} {rtol:7.0e}  abandoned after {deadline:.1f} s")
                break
            except RuntimeError as exc:
                print(f"  {c['label']:>13} {rtol:7.0e}  failed: {exc}")
                break
            if r["err_attr"] < TOL:
                got = r
                break
            runs.show(r, "fail (numba rhs)")
            rtol /= math.sqrt(10)
        if got is None:
            continue
        for _ in range(1 if quick else 2):
            r = runs.attempt(got["label"], got["method"], got["use_jac"], got["rtol"], fnb, None)
            got["t_attr"] = min(got["t_attr"], r["t_attr"])
        try:
            runs.add_start(got, fnb)
        except (Timeout, RuntimeError):
            continue
        runs.show(got, "pass (numba rhs)")
        nb_pass.append(got)
        best_nb_ta = got["t_attr"] if best_nb_ta is None else min(best_nb_ta, got["t_attr"])
    if not nb_pass:
        print("  no configuration passed with the numba rhs")
        return float("nan")
    bnb = min(nb_pass, key=lambda c: c["est"])
    t_nb, how_nb = bnb["est"], "scaled"
    if name == "diagnostic" and not quick:
        full = _full_run(runs, dict(bnb), fnb, sampled, ", numba rhs")
        if full is not None:
            t_nb, how_nb = full, "full run"
    print(f"  best with numba rhs: {bnb['label']} rtol {bnb['rtol']:.1e}: {t_nb:.2f} s for "
          f"{runs.total} periods ({how_nb}) -> speedup {t_nb / t_cv:.0f}")
    return t_nb


# =========================================================================================
# (c) cost against the number of modes
# =========================================================================================


#: n of part (c), and the largest n at which the old tensor path is run
N_GRID = (1, 2, 3, 4, 6, 8, 12, 16, 24, 32, 48, 64)
TENSOR_MAX_N = 32


def _tensor_chunk(system, spp: int, steps: int):
    """kernel_chunk with the old tensor kernel (swapped in for each call)."""
    with tensor_path():
        chunk = kernel_chunk(system, spp, "etdrk4", steps)

    def timed():
        with tensor_path():
            return chunk()
    return timed


def _seconds(f, repeats: int) -> float:
    best = float("inf")
    for _ in range(repeats):
        t = time.perf_counter()
        f()
        best = min(best, time.perf_counter() - t)
    return best


def part_c(quick: bool, struct: dict) -> dict:
    from cvbvs.model.galerkin import cubic_collocation, cubic_tensor
    from cvbvs.solve.integrate import Stepper

    spp = DEFAULT_STEPS_PER_PERIOD
    ns = (1, 2, 4, 8, 16) if quick else N_GRID
    tensor_max = 8 if quick else TENSOR_MAX_N
    repeats = 3 if quick else 7
    print(f"\n=== (c) cost against n (literal profile, omega = 1.95, etdrk4, spp = {spp}); "
          f"quadrature (the code) and the old tensor (n <= {tensor_max}) ===")
    systems = {n: build_system("literal", n_modes=n) for n in ns}
    # about the same kernel time per chunk at every n (the linear part is ~12 (2m)^2 flops)
    steps = {n: max(500, int((2 * 10**4 if quick else 10**5) / (1 + (n / 4) ** 2)))
             for n in ns}
    chunks = {("quadrature", n): kernel_chunk(systems[n], spp, "etdrk4", steps[n]) for n in ns}
    chunks.update({("tensor", n): _tensor_chunk(systems[n], spp, steps[n])
                   for n in ns if n <= tensor_max})
    times = {k: [] for k in chunks}
    for _ in range(repeats):  # interleaved rounds: a slow spell of the machine hits all alike
        for k, chunk in chunks.items():
            times[k].append(chunk())
    us = {k: min(v) for k, v in times.items()}
    setup = {}
    for n in ns:
        c = systems[n].coeffs
        setup[("quadrature", n)] = _seconds(lambda: cubic_collocation(n), repeats)
        setup[("system", n)] = _seconds(
            lambda: Stepper.build(build_system("literal", n_modes=n), 1e-3, "etdrk4"),
            1 if n > 16 else 3)
        if n <= tensor_max:
            setup[("tensor", n)] = _seconds(lambda: cubic_tensor(n, c.cubic_projection),
                                            1 if n > 8 else 3)
    print("us/step: kernel microseconds per step, min of the rounds; setup: building the "
          "cubic's arrays (tensor: cvbvs.galerkin.cubic_tensor), system: assemble + "
          "Stepper.build (quadrature)")
    print("halving change = max over the Poincare samples of 20 periods from rest of the change "
          "of q on halving the step, relative to the largest displacement range; y1 range = "
          "oscillation range of the unsprung mass over the last 5 periods")
    print(f"{'n':>3} {'q':>4} {'nnz':>6} {'us/step':>8} {'tensor':>8} {'ratio':>6} "
          f"{'us/period':>10} {'flops/step':>10} {'tensor':>10} {'setup ms':>9} {'tensor':>9} "
          f"{'system ms':>9} {'halving':>8} {'y1 range':>9}")
    out = {}
    for n in ns:
        system = systems[n]
        q = system.cubic.n_points
        fl = step_flops("etdrk4", n, cubic_flops(n, q), struct)["total"]
        has_t = n <= tensor_max
        nnz = cubic_tensor(n).nnz if has_t else None
        fl_t = step_flops("etdrk4", n, cubic_flops(n, nnz=nnz), struct)["total"] if has_t else 0
        P = 5 if quick else 20
        a = run(system, RunSettings(transient_periods=0, sampled_periods=P,
                                    steps_per_period=spp, dense_per_period=16))
        b = run(system, RunSettings(transient_periods=0, sampled_periods=P,
                                    steps_per_period=2 * spp, dense_per_period=16))
        m = system.m
        sc = np.ptp(b.dense[:, :m], axis=0).max()
        ch = float(np.abs(a.poincare[:, :m] - b.poincare[:, :m]).max() / sc)
        y1 = float(np.ptp(b.dense[-5 * 16:, 0]))
        t_new = us[("quadrature", n)]
        t_old = us.get(("tensor", n), float("nan"))
        s_new, s_old = setup[("quadrature", n)], setup.get(("tensor", n), float("nan"))
        print(f"{n:3d} {q:4d} {nnz if has_t else '-':>6} {t_new:8.3f} {t_old:8.3f} "
              f"{t_old / t_new:6.2f} {t_new * spp:10.1f} {fl:10d} {fl_t if has_t else '-':>10} "
              f"{s_new * 1e3:9.3f} {s_old * 1e3:9.1f} {setup[('system', n)] * 1e3:9.1f} "
              f"{ch:8.1e} {y1:9.2e}", flush=True)
    top_t = max(n for n in ns if n <= tensor_max)
    out.update(us_n_max=us[("quadrature", ns[-1])], setup_n_max=setup[("system", ns[-1])],
               n_max=ns[-1], tensor_n=top_t,
               step_ratio=us[("tensor", top_t)] / us[("quadrature", top_t)],
               setup_ratio=setup[("tensor", top_t)] / setup[("quadrature", top_t)],
               step_ratio_n2=us[("tensor", 2)] / us[("quadrature", 2)])
    print(f"tensor / quadrature at n = {top_t}: step {out['step_ratio']:.2f}x, cubic set-up "
          f"{out['setup_ratio']:.0f}x; at n = 2: step {out['step_ratio_n2']:.2f}x")
    return out


# =========================================================================================
# (s) shooting: a Newton iteration on the period-1 map, with the monodromy matrix
# =========================================================================================


def part_s(quick: bool, against: str | None = None) -> dict:
    import numpy.linalg as la

    from cvbvs.solve.integrate import Record, Tangent, advance
    from cvbvs.solve.shooting import RANGE_SAMPLES_PER_PERIOD, PeriodMap, floquet_multipliers
    from cvbvs.solve.simulate import simulate

    print("\n=== (s) shooting: one Newton iteration on the period-1 map (n = 2) ===")
    reps = 3 if quick else 9
    periods = 20 if quick else 100
    out = {"against": against}
    old = kernel_from_git(against) if against else None
    for name, kw in (("literal", {"omega": 1.95}), ("diagnostic", {})):
        start = simulate(name, transient_periods=20, sampled_periods=1, **kw)
        pm = PeriodMap(start.system)
        z0, spp, dim = start.final_state, pm.steps_per_period, pm.dim

        def plain():
            t = time.perf_counter()
            pm(z0, periods)
            return (time.perf_counter() - t) / (periods * spp) * 1e6

        def jacobian():
            t = time.perf_counter()
            pm(z0, periods, jacobian=True)
            return (time.perf_counter() - t) / (periods * spp) * 1e6

        def tangent(kernel=None):
            def timed():
                z = z0.copy()
                tg = Tangent(np.ones(dim) / np.sqrt(dim), 0, spp, np.zeros(periods))
                info = np.zeros(2, dtype=np.int64)
                t = time.perf_counter()
                advance(z, 0, periods * spp, pm.stepper, pm.tau0, pm.system.omega_tau,
                        pm.arrays, Record.nothing(dim), tg, pm.bound, info)
                return (time.perf_counter() - t) / (periods * spp) * 1e6
            if kernel is None:
                return timed
            return lambda: _swapped_call(kernel, timed)

        def newton():
            t = time.perf_counter()
            v = pm(z0, 1, jacobian=True, dense_per_period=RANGE_SAMPLES_PER_PERIOD)
            la.solve(v.jacobian - np.eye(dim), z0 - v.state)
            floquet_multipliers(v.jacobian)
            return (time.perf_counter() - t) * 1e3

        runs = {"plain": plain, "tangent": tangent(), "jacobian": jacobian, "newton": newton}
        if old is not None:
            runs[f"tangent@{against}"] = tangent(old)
        for f in runs.values():
            f()  # warm-up: compilation / cache loading
        times = {k: [] for k in runs}
        for _ in range(reps):
            for k, f in runs.items():
                times[k].append(f())
        best = {k: min(v) for k, v in times.items()}
        period_ms = best["plain"] * spp / 1e3
        print(f"{name:>10}: us per step (min of {reps}): plain {best['plain']:.3f}, one tangent "
              f"{best['tangent']:.3f}, Jacobian ({dim} columns) {best['jacobian']:.3f} "
              f"({best['jacobian'] / best['plain']:.1f}x plain); Newton iteration "
              f"{best['newton']:.2f} ms = {best['newton'] / period_ms:.1f} plain periods")
        if old is not None:
            ratio = best["tangent"] / best[f"tangent@{against}"]
            print(f"{'':>10}  one tangent with the kernel of {against}: "
                  f"{best[f'tangent@{against}']:.3f} us per step (now / then {ratio:.3f})")
            out[f"tangent_ratio_{name}"] = ratio
        out[name] = dict(best, newton_periods=best["newton"] / period_ms)
    return out


def _swapped_call(kernel, timed):
    with kernel_swapped(kernel):
        return timed()


def _part_s_result(s: dict) -> str:
    lit = s["literal"]
    out = (f"newton_ms_literal={lit['newton']:.3g} "
           f"newton_periods_literal={lit['newton_periods']:.3g} "
           f"jacobian_over_plain={lit['jacobian'] / lit['plain']:.3g}")
    if s["against"]:
        worst = max(s["tangent_ratio_literal"], s["tangent_ratio_diagnostic"])
        out += f" tangent_step_over_{s['against']}={worst:.3g}"
    return out


# =========================================================================================
# (d) continuation of periodic orbits
# =========================================================================================


def part_d(quick: bool) -> dict:
    from cvbvs.continuation import ContinuationSettings, continue_orbits
    from cvbvs.continuation.orbits import OrbitFamily

    print("\n=== (d) continuation of periodic orbits (literal, n = 2) ===")
    fixed = {"mu": 5.3e-2, "fp": 3.1e-2, "b": 0.25, "x0": 0.5}
    settings = ContinuationSettings()
    family = OrbitFamily("literal", {**fixed, "omega": 1.95}, "kbN", settings)
    system = family.system_at(1.045475e12)
    pmap = family.period_map(1.045475e12)
    z = pmap(static_state(system), 100).state
    repeats = 20 if quick else 200
    t_plain = _seconds(lambda: pmap(z, 1), repeats)
    t_jac = _seconds(lambda: pmap(z, 1, jacobian=True, dense_per_period=64), repeats)
    def fresh_map():  # what continuation pays per map: coefficients, assembly, stepper, check
        family._maps.clear()
        family.period_map(1.045475e12)

    t_setup = _seconds(fresh_map, max(5, repeats // 10))
    print(f"one forcing period: {t_plain * 1e3:.3f} ms plain, {t_jac * 1e3:.3f} ms with the "
          f"8 x 8 monodromy ({t_jac / t_plain:.1f}x); map set-up {t_setup * 1e3:.2f} ms")
    continue_orbits("literal", {**fixed, "omega": 1.95}, "kbN", 40 * 1.4725e10,
                    41 * 1.4725e10, settings=settings)  # warm-up (compilation)
    best = None
    for _ in range(2 if quick else 5):
        br = continue_orbits("literal", {**fixed, "omega": 1.95}, "kbN", 2 * 1.4725e10,
                             140 * 1.4725e10, settings=settings)
        if best is None or br.stats["seconds"] < best.stats["seconds"]:
            best = br
    st = best.stats
    steps = len(best) - 1
    evaluations = st["jacobian_maps"] + st["plain_maps"]
    iterations = st["jacobian_maps"]  # one evaluation with the monodromy per iteration
    out = dict(
        ms_per_step=st["seconds"] / steps * 1e3,
        iterations_per_step=iterations / steps,
        periods_per_iteration=st["periods"] / iterations,
        ms_per_iteration=st["seconds"] / iterations * 1e3,
        plain_per_iteration=st["seconds"] / iterations / t_plain,
    )
    print(f"kbN 2.945e10 .. 2.0615e12 at omega = 1.95: {len(best)} points, "
          f"{out['ms_per_step']:.1f} ms per step, {out['iterations_per_step']:.2f} Newton "
          f"evaluations per step (the last at the converged orbit, which gives the "
          f"multipliers), {evaluations / iterations:.0f} maps and "
          f"{out['periods_per_iteration']:.0f} forcing periods per iteration (one with the "
          f"monodromy, two for dG/dp), {out['ms_per_iteration']:.2f} ms per iteration = "
          f"{out['plain_per_iteration']:.1f} plain forcing periods' worth (integration "
          f"{(t_jac + 2 * t_plain) / t_plain:.1f}, set-up of three maps "
          f"{3 * t_setup / t_plain:.1f})")

    t0 = time.perf_counter()
    fr = continue_orbits("literal", {}, "omega", 0.5, 20.0, settings=settings)
    out["fr_s"] = time.perf_counter() - t0
    omegas = np.linspace(0.5, 20.0, len(fr) if not quick else 40)
    t0 = time.perf_counter()
    for omega in omegas:
        run(build_system("literal", omega=float(omega)),
            RunSettings(stop="settled", transient_periods=200, sampled_periods=200))
    t_brute = time.perf_counter() - t0
    if quick:
        t_brute *= len(fr) / omegas.size
    out["fr_over_brute"] = out["fr_s"] / t_brute
    print(f"frequency response omega 0.5 .. 20: {len(fr)} points, {fr.stop_reason}, "
          f"{len(fr.points)} bifurcation points, {out['fr_s']:.2f} s; brute-force sweep of "
          f"settled runs from rest at {len(fr)} omegas{' (scaled from 40)' if quick else ''} "
          f"{t_brute:.2f} s (stable orbits only) -> ratio {out['fr_over_brute']:.2f}")
    return out


def _part_d_result(d: dict) -> str:
    return (f"cont_ms_per_step={d['ms_per_step']:.3g} "
            f"cont_iterations_per_step={d['iterations_per_step']:.3g} "
            f"cont_periods_per_iteration={d['periods_per_iteration']:.3g} "
            f"cont_plain_periods_per_iteration={d['plain_per_iteration']:.3g} "
            f"frequency_response_s={d['fr_s']:.3g} "
            f"frequency_response_over_brute_force={d['fr_over_brute']:.3g}")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true", help="smoke run (< 1 min)")
    ap.add_argument("--only", choices=("a", "c", "s", "d"), help="run one part")
    ap.add_argument("--against", metavar="REV",
                    help="part (a) also times the kernel of git revision REV, interleaved")
    args = ap.parse_args(argv)
    t0 = time.perf_counter()
    print(f"cvbvs core benchmark{' (--quick)' if args.quick else ''}; {kernel_info()}")
    if args.only == "c":
        c = part_c(args.quick, kernel_structure())
        print(f"RESULT {_part_c_result(c)}")
        return 0
    if args.only == "s":
        print(f"RESULT {_part_s_result(part_s(args.quick, args.against))}")
        return 0
    if args.only == "d":
        print(f"RESULT {_part_d_result(part_d(args.quick))}")
        return 0
    a = part_a(args.quick, args.against)
    if args.only == "a":
        print(f"RESULT {_part_a_result(a)}")
        return 0
    print("\n=== (b) one bifurcation value: cvbvs against scipy.integrate at the same accuracy "
          "===")
    b = [part_b_profile(name, args.quick) for name in ("literal", "diagnostic")]
    c = part_c(args.quick, a["struct"])
    sh = part_s(args.quick)
    d = part_d(args.quick)

    print("\n=== summary ===")
    print(f"etdrk4 step at n = 2: {a['us_step']:.3f} us (median {a['us_step_med']:.3f}); "
          f"{a['flops']} flops; {a['ratio_R1']:.2f}x the time at the R1 reference rate")
    for r in b:
        print(f"{r['name']:>10}: spp {r['spp']}, cvbvs {r['t_cvbvs'] * 1e3:.0f} ms; best scipy "
              f"(System.rhs) {r['t_scipy']:.1f} s ({r.get('how', '-')}) -> speedup "
              f"{r['speedup']:.0f}; with numba rhs {r.get('t_nb', float('nan')):.1f} s -> "
              f"{r['speedup_nb']:.0f}")
    honest = min(min(r["speedup"], r["speedup_nb"]) for r in b)
    print("speedup_vs_scipy below = the smallest of these (profile and vector field)")
    print(f"total benchmark time {time.perf_counter() - t0:.0f} s")
    print(f"RESULT {_part_a_result(a)} speedup_vs_scipy={honest:.3g} "
          f"{_part_c_result(c)} {_part_s_result(sh)} {_part_d_result(d)}")
    return 0


def _part_c_result(c: dict) -> str:
    return (f"us_per_step_n{c['n_max']}={c['us_n_max']:.3g} "
            f"setup_s_n{c['n_max']}={c['setup_n_max']:.3g} "
            f"tensor_over_quadrature_step_n{c['tensor_n']}={c['step_ratio']:.3g} "
            f"tensor_over_quadrature_setup_n{c['tensor_n']}={c['setup_ratio']:.3g} "
            f"tensor_over_quadrature_step_n2={c['step_ratio_n2']:.3g}")


if __name__ == "__main__":
    sys.exit(main())
