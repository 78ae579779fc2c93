# cvbvs pipeline: every study of Zhou et al. (2016), on the paper's grids (shared/paper/sweeps.md).
#
# Fixed values the paper does not state ("other parameters remain the same") follow one rule:
# the midpoint of that parameter's swept range -- kbN 104.5475e10 = (2.945 + 206.15)/2 e10,
# mu 5.3e-2 = (1.6 + 9.0)/2 e-2, fp 3.1e-2 = (0.5 + 5.7)/2 e-2 -- with the vehicle at b = 0.25
# and the exciter at x0 = 0.5 (dx = -0.25).  No value is tuned to imitate a figure.

# How per-value jobs get the compiled kernel: "aot" builds it once ahead of time (a job then
# needs neither numba nor its cache, ~0.5 s less per job); "jit" uses numba's JIT cache.
kernel: aot

# Run only some studies: `only: [kbN, fp]` (their tables and figures follow).
# Every study below is still validated; an unknown name is an error.  Absent: all studies.
# only: [kbN]

# Run settings of every point; a study may override them.  The first four are the defaults of
# cvbvs.solve.simulate.RunSettings (their one home, with the reasons; `cvbvs point` uses
# them too), written out so that every job records them; tests/test_newcomer.py checks that
# they agree.  The diagnostic studies set their own transient.
settings:
  transient_periods: 200
  sampled_periods: 200
  steps_per_period: 512
  dense_per_period: 16
  dense_periods: 120          # a whole number of periods divisible by 2, 3, 4, 5, 6, 8, 10, 12
  lyapunov: true              # largest Lyapunov exponent from the sampled periods on
  # ... to a 95 % interval of half-width <= 5 % of |lambda| or 0.01 per period (the floor for
  # lambda ~ 0), within 16 000 periods: on the diagnostic profile's chaotic points the
  # per-period log growth has an asymptotic spread of ~1.2 (measured at kbN = 1.03075e12,
  # fp = 0.03167), so 5 % of lambda ~ 0.4 takes ~14 000 periods (~7 s of kernel at n = 2);
  # the paper's studies (period-1, lambda = -1.5 .. -4.8) meet it within 200 - 400 periods.
  lyapunov_rtol: 0.05
  lyapunov_atol: 0.01
  lyapunov_max_periods: 16000
  # Stop once the motion has settled (cvbvs.solve.settle): the stroboscopic samples on a
  # period-k cycle (k <= 12) within 1e-10 of each coordinate's range (plus a rounding floor of
  # 1e-9 of the largest range of its half of the state), attracting (lambda's interval < 0),
  # lambda within its tolerance; the record then repeats the last cycle.  transient +
  # sampled periods is the maximum; motion that does not settle uses all of it, exactly as
  # `stop: fixed` (the reference; benchmarks/pipeline.py compares the two on the paper's
  # studies).  A literal-profile paper value settles after 40 - 110 periods.
  stop: settled
  settle_rtol: 1.0e-10
  settle_min_periods: 10
  # ... and jump to the orbit (cvbvs.solve.shooting): after settle_min_periods, Newton on the
  # period-1 map with the monodromy matrix; a stable orbit the trajectory approaches is
  # accepted, one cycle integrated from it fills the record, and lambda = log |mu_1| / k from
  # its Floquet multipliers (stored) needs no interval.  Measured on the paper's values
  # (benchmarks/pipeline.py --paper-values): the same labels, 11 periods instead of 40 - 110.
  shooting: true

studies:
  kbN:
    description: Sec. 3.2, Figs 5 and 9, Table 2
    profile: literal
    parameter: kbN
    grid: {step: 1.4725e+10, first: 2, last: 140}        # 2.945e10 .. 206.15e10, 139 values
    omegas: [1.58, 1.95, 3.15]
    fixed: {mu: 5.3e-2, fp: 3.1e-2, b: 0.25, x0: 0.5}
  mu:
    description: Sec. 3.3, Figs 10 and 14, Table 3
    profile: literal
    parameter: mu
    grid: {step: 5.308e-4, first: 30, last: 169}         # 1.592e-2 .. 8.971e-2, 140 values
    omegas: [1.15, 1.95, 3.15]
    fixed: {kbN: 1.045475e+12, fp: 3.1e-2, b: 0.25, x0: 0.5}
  fp:
    description: Sec. 3.4, Figs 15 and 19, Table 4
    profile: literal
    parameter: fp
    grid: {step: 4.2076e-4, first: 12, last: 135}        # 0.505e-2 .. 5.680e-2, 124 values
    omegas: [1.15, 1.95, 3.15]
    fixed: {kbN: 1.045475e+12, mu: 5.3e-2, b: 0.25, x0: 0.5}
  dx:
    description: Sec. 3.5, Figs 20 and 24, Table 5 (option dx_moves decides what moves)
    profile: literal
    parameter: dx
    grid: {step: 0.008333333333333333, first: -60, last: 60}   # j/120 on [-0.5, 0.5], 121 values
    omegas: [1.07, 1.95, 2.98]
    fixed: {kbN: 1.045475e+12, mu: 5.3e-2, fp: 3.1e-2, x0: 0.5}
  convergence:
    # Out to 1 % convergence of every reported displacement against the extrapolated limit
    # (reached by n = 25, see the book), with an odd tail 17, 25, 33, 49 for the power-law
    # fit: the exciter at midspan loads odd modes only, so an even n adds nothing there.
    # n = 49 costs ~40 s of kernel time (the linear part of a step is O(n^2)).
    description: Sec. 3.1, Fig. 3 (n = 1, 2, 3) and its extension to n = 49
    profile: literal
    parameter: n_modes
    grid: {values: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 17, 25, 33, 49]}
    omegas: [1.95]
    fixed: {kbN: 1.045475e+12, mu: 5.3e-2, fp: 3.1e-2, b: 0.25, x0: 0.5}
  examples-kbN:
    description: Figs 6, 7, 8 (kbN = 55.955e10, 103.075e10, 176.7e10; 17.67e10 as Fig. 8's caption)
    profile: literal
    parameter: kbN
    grid: {values: [1.767e+11, 5.5955e+11, 1.03075e+12, 1.767e+12]}
    omegas: [1.95]
    fixed: {mu: 5.3e-2, fp: 3.1e-2, b: 0.25, x0: 0.5}
    settings: {sampled_periods: 1000, dense_periods: 240, dense_per_period: 64}
  examples-mu:
    description: Figs 11, 12, 13
    profile: literal
    parameter: mu
    grid: {values: [3.45e-2, 5.573e-2, 6.847e-2]}
    omegas: [1.95]
    fixed: {kbN: 1.045475e+12, fp: 3.1e-2, b: 0.25, x0: 0.5}
    settings: {sampled_periods: 1000, dense_periods: 240, dense_per_period: 64}
  examples-fp:
    description: Figs 16, 17, 18
    profile: literal
    parameter: fp
    grid: {values: [0.926e-2, 1.388e-2, 2.609e-2]}
    omegas: [1.95]
    fixed: {kbN: 1.045475e+12, mu: 5.3e-2, b: 0.25, x0: 0.5}
    settings: {sampled_periods: 1000, dense_periods: 240, dense_per_period: 64}
  examples-dx:
    description: Figs 21, 22, 23
    profile: literal
    parameter: dx
    grid: {values: [-0.367, -0.117, -0.083]}
    omegas: [1.95]
    fixed: {kbN: 1.045475e+12, mu: 5.3e-2, fp: 3.1e-2, x0: 0.5}
    settings: {sampled_periods: 1000, dense_periods: 240, dense_per_period: 64}

  # --- Extensions: where this model's rich dynamics live, and what each reading changes ---
  diag-kbN:
    description: >-
      Diagnostic profile (no linear foundation, no static loads; not a reading of the paper) on
      the paper's kbN grid at omega = 1.95 pi^2: where the model's rich dynamics live
    profile: diagnostic
    parameter: kbN
    grid: {step: 1.4725e+10, first: 2, last: 140}
    omegas: [1.95]
    fixed: {fp: 3.1e-2, b: 0.25, x0: 0.5}
    settings: {transient_periods: 1500}     # its damping is weak: the transient lasts longer
    # Several starts per value (issue 13): rest + 4 seeded random starts, every distinct
    # attractor recorded.  Measured (benchmarks/multistart.py): 1.5 - 2 times the one-start
    # run's kernel time per value (starts stop early once on a known attractor; a chaotic
    # value's starts run their whole budget but share one lambda rerun).
    starts: {random: 4, seed: 1}
  diag-kbN-robust:
    description: >-
      The diagnostic kbN sweep around kbN = 1.55e12 (where period-1, -2 and -3 coexist, issue
      13) with several starts, each also run at twice the steps per period: are the labels
      robust to the step size?
    profile: diagnostic
    parameter: kbN
    grid: {step: 1.4725e+10, first: 100, last: 111}
    omegas: [1.95]
    fixed: {fp: 3.1e-2, b: 0.25, x0: 0.5}
    settings: {transient_periods: 1500}
    starts: {random: 4, seed: 1, robustness: true}
  diag-fp:
    description: Diagnostic profile on the paper's fp grid at omega = 1.95 pi^2
    profile: diagnostic
    parameter: fp
    grid: {step: 4.2076e-4, first: 12, last: 135}
    omegas: [1.95]
    fixed: {kbN: 1.045475e+12, b: 0.25, x0: 0.5}
    settings: {transient_periods: 1500}
  kbN-eq7:
    description: The kbN sweep at omega = 1.95 with the cubic term as Eq. 7 prints it
    profile: literal
    options: {cubic_projection: eq7_printed}
    parameter: kbN
    grid: {step: 2.945e+10, first: 1, last: 70}          # every other value of the paper's grid
    omegas: [1.95]
    fixed: {mu: 5.3e-2, fp: 3.1e-2, b: 0.25, x0: 0.5}
  kbN-converged:
    description: >-
      The kbN sweep at omega = 1.95 with n = 25 modes instead of the paper's 2 (every
      displacement within 1 % of its extrapolated limit, see the convergence chapter)
    profile: literal
    parameter: kbN
    grid: {step: 2.945e+10, first: 1, last: 70}          # every other value of the paper's grid
    omegas: [1.95]
    fixed: {mu: 5.3e-2, fp: 3.1e-2, b: 0.25, x0: 0.5, n_modes: 25}
    # A value at n = 25 costs ~15 times one at n = 2 (O(n^2) per step): half the periods of the
    # other studies, still 100 transient periods of at least e^-1.5 decay each (see settings).
    settings: {transient_periods: 100, sampled_periods: 100, dense_periods: 100}
  kbN-gravity-full:
    description: The kbN sweep at omega = 1.95 with gravity also acting on the vehicle masses
    profile: literal
    options: {gravity: full}
    parameter: kbN
    grid: {step: 2.945e+10, first: 1, last: 70}
    omegas: [1.95]
    fixed: {mu: 5.3e-2, fp: 3.1e-2, b: 0.25, x0: 0.5}
  kbN-light-beam:
    description: The kbN sweep at omega = 1.95 with A = 0.77 m^2 (mu = 1.63e-2 from Table 1)
    profile: light-beam
    parameter: kbN
    grid: {step: 2.945e+10, first: 1, last: 70}
    omegas: [1.95]
    fixed: {fp: 3.1e-2, b: 0.25, x0: 0.5}

  # --- Regime maps (omega x one parameter) and continuation sweeps (issue 7) ---------------
  # A map is a study over a grid of omegas with `map: true`; each omega's row of values runs
  # as one batch job (`batch`), which saves a job's start-up per value.  Map settings: 200
  # transient + 120 sampled periods (the literal profile's transients decay by e^-1.5 per
  # period or faster); the diagnostic profile's weak damping needs 1000.  Their Lyapunov
  # budget is 1200 periods (10x the sampled ones: about 20 % precision on a chaotic value
  # with lambda ~ 0.4; values that do not meet 5 % are flagged lyapunov_tolerance_met = 0).
  map-literal-fp:
    description: >-
      Literal profile, omega x fp (10^4 values): omega over three decades around every
      natural frequency (11.2, 89.9, 269, 288), fp from a thirtieth to thirty times the
      paper's fixed value
    profile: literal
    parameter: fp
    grid: {from: 1.0e-3, to: 1.0, num: 100, spacing: log}
    omegas: {from: 0.5, to: 600.0, num: 100, spacing: log}
    fixed: {kbN: 1.045475e+12, mu: 5.3e-2, b: 0.25, x0: 0.5}
    settings: {sampled_periods: 120, dense_periods: 120,
               lyapunov_max_periods: 1200}
    batch: 100
    map: true
  map-literal-kbN:
    description: Literal profile, omega x kbN, kbN from 1e9 to 1e14 (the paper's range is
      2.9e10 .. 2.1e12)
    profile: literal
    parameter: kbN
    grid: {from: 1.0e+9, to: 1.0e+14, num: 60, spacing: log}
    omegas: {from: 0.5, to: 600.0, num: 50, spacing: log}
    fixed: {mu: 5.3e-2, fp: 3.1e-2, b: 0.25, x0: 0.5}
    settings: {sampled_periods: 120, dense_periods: 120,
               lyapunov_max_periods: 1200}
    batch: 60
    map: true
  map-literal-kbL:
    description: >-
      Literal profile, omega x kbL (the linear foundation stiffness; Table 1 gives 71 984),
      from 1 to 1e5, with the static loads as printed: condition (1) of REPRODUCTION-NOTES
      alone
    profile: literal
    parameter: kbL
    grid: {from: 1.0, to: 1.0e+5, num: 60, spacing: log}
    omegas: {from: 0.5, to: 600.0, num: 50, spacing: log}
    fixed: {kbN: 1.045475e+12, mu: 5.3e-2, fp: 3.1e-2, b: 0.25, x0: 0.5}
    # A soft linear foundation lets the static load push the beam far into the cubic
    # foundation, whose tangent stiffness ETDRK4 treats explicitly: at omega = 0.5 and
    # kbL = 1 the step-stability check (cvbvs.solve.stability) asks for 998 steps per period.
    settings: {sampled_periods: 120, dense_periods: 120,
               lyapunov_max_periods: 1200, steps_per_period: 1024}
    batch: 60
    map: true
  map-light-beam-fp:
    description: >-
      Light-beam profile (A = 0.77 m^2: a light vehicle, condition (3)), omega x fp; its
      natural frequencies are 112, 269, 271 and 958
    profile: light-beam
    parameter: fp
    grid: {from: 1.0e-3, to: 1.0, num: 60, spacing: log}
    omegas: {from: 0.5, to: 1200.0, num: 50, spacing: log}
    fixed: {kbN: 1.045475e+12, b: 0.25, x0: 0.5}
    settings: {sampled_periods: 120, dense_periods: 120,
               lyapunov_max_periods: 1200}
    batch: 60
    map: true
  # Above omega ~ 100 the maps above are not resolved: a forcing period is short beside the
  # decay time of the lightly damped first beam mode (damping ratio 0.0029 at 269 in the
  # literal profile, 0.0026 at 269 in light-beam), so 200 transient periods leave e^-1.6 of a
  # transient at omega = 600.  These two maps cover that band with transients long enough for
  # e^-15 at its top (literal: 0.0082 e-folds per period at omega = 600; light-beam: 0.0037
  # at 1200).
  map-literal-fp-high:
    description: Literal profile, omega x fp on the band omega = 100 .. 600 with 2000 transient periods
    profile: literal
    parameter: fp
    grid: {from: 1.0e-3, to: 1.0, num: 50, spacing: log}
    omegas: {from: 100.0, to: 600.0, num: 30, spacing: log}
    fixed: {kbN: 1.045475e+12, mu: 5.3e-2, b: 0.25, x0: 0.5}
    settings: {transient_periods: 2000, sampled_periods: 120, dense_periods: 120,
               lyapunov_max_periods: 1200}
    batch: 50
    map: true
  map-light-beam-fp-high:
    description: Light-beam profile, omega x fp on the band omega = 50 .. 1200 with 4000 transient periods
    profile: light-beam
    parameter: fp
    grid: {from: 1.0e-3, to: 1.0, num: 30, spacing: log}
    omegas: {from: 50.0, to: 1200.0, num: 25, spacing: log}
    fixed: {kbN: 1.045475e+12, b: 0.25, x0: 0.5}
    settings: {transient_periods: 4000, sampled_periods: 120, dense_periods: 120,
               lyapunov_max_periods: 1200}
    batch: 30
    map: true
  map-diag-fp:
    description: Diagnostic profile, omega x fp (natural frequencies 9.8, 38.7, 115, 958)
    profile: diagnostic
    parameter: fp
    grid: {from: 1.0e-3, to: 0.3, num: 50, spacing: log}
    omegas: {from: 0.5, to: 200.0, num: 40, spacing: log}
    fixed: {kbN: 1.045475e+12, b: 0.25, x0: 0.5}
    settings: {transient_periods: 1000, sampled_periods: 120, dense_periods: 120,
               lyapunov_max_periods: 1200}
    batch: 50
    map: true
  map-diag-f0:
    description: >-
      Diagnostic profile with a static load put back, omega x f0 (F0 / force scale; the
      literal reading has 0.23): condition (2) of REPRODUCTION-NOTES
    profile: diagnostic
    parameter: f0
    grid: {from: 1.0e-4, to: 1.0, num: 50, spacing: log}
    omegas: {from: 0.5, to: 200.0, num: 40, spacing: log}
    fixed: {kbN: 1.045475e+12, fp: 3.1e-2, b: 0.25, x0: 0.5}
    settings: {transient_periods: 1000, sampled_periods: 120, dense_periods: 120,
               lyapunov_max_periods: 1200}
    batch: 50
    map: true
  # The third condition, and the first two together: the vehicle's mass with no linear
  # foundation and no static loads; a soft linear foundation under a light vehicle with the
  # static loads as printed.
  map-diag-mu:
    description: >-
      Diagnostic profile, omega x mu (the vehicle's mass: 1.6e-2 is the light-beam reading,
      1.6 Table 1's), on the band omega <= 5 that 1000 transient periods resolve
    profile: diagnostic
    parameter: mu
    grid: {from: 1.6e-2, to: 1.6, num: 40, spacing: log}
    omegas: {from: 0.5, to: 5.0, num: 25, spacing: log}
    fixed: {kbN: 1.045475e+12, fp: 3.1e-2, b: 0.25, x0: 0.5}
    settings: {transient_periods: 1000, sampled_periods: 120, dense_periods: 120,
               lyapunov_max_periods: 1200}
    batch: 40
    map: true
  map-light-beam-kbL:
    description: >-
      Light-beam profile, omega x kbL from 1 to 1e5 with the static loads as printed:
      conditions (1) and (3) without (2)
    profile: light-beam
    parameter: kbL
    grid: {from: 1.0, to: 1.0e+5, num: 40, spacing: log}
    # from omega = 1: at 0.5 and kbL = 1 the stability check asks for 1652 steps per period
    omegas: {from: 1.0, to: 50.0, num: 25, spacing: log}
    fixed: {kbN: 1.045475e+12, fp: 3.1e-2, b: 0.25, x0: 0.5}
    settings: {sampled_periods: 120, dense_periods: 120,
               lyapunov_max_periods: 1200, steps_per_period: 1024}
    batch: 40
    map: true
  cont-kbN:
    description: The paper's kbN sweep at omega = 1.95, literal profile, by continuation up and down
    profile: literal
    parameter: kbN
    grid: {step: 1.4725e+10, first: 2, last: 140}
    omegas: [1.95]
    fixed: {mu: 5.3e-2, fp: 3.1e-2, b: 0.25, x0: 0.5}
    settings: {transient_periods: 100}
    continuation: both
  cont-diag-kbN:
    description: Diagnostic profile, the paper's kbN grid at omega = 1.95, by continuation up and down
    profile: diagnostic
    parameter: kbN
    grid: {step: 1.4725e+10, first: 2, last: 140}
    omegas: [1.95]
    fixed: {fp: 3.1e-2, b: 0.25, x0: 0.5}
    settings: {transient_periods: 500}
    continuation: both
  cont-diag-fp:
    description: Diagnostic profile, the paper's fp grid at omega = 1.95, by continuation up and down
    profile: diagnostic
    parameter: fp
    grid: {step: 4.2076e-4, first: 12, last: 135}
    omegas: [1.95]
    fixed: {kbN: 1.045475e+12, b: 0.25, x0: 0.5}
    settings: {transient_periods: 500}
    continuation: both
  # Brute-force frequency responses (issue 14): omega swept up and down at the paper's fixed
  # values, each omega starting from the state the last one ended in; the continuations
  # fr-literal and fr-diag below draw their branches over them.
  sweep-omega-literal:
    description: Literal profile, omega swept up and down over its first resonance (11.2)
    profile: literal
    parameter: omega
    grid: {from: 0.5, to: 20.0, num: 79}
    fixed: {kbN: 1.045475e+12, mu: 5.3e-2, fp: 3.1e-2, b: 0.25, x0: 0.5}
    settings: {lyapunov: false}
    continuation: both
  sweep-omega-diag:
    description: Diagnostic profile, omega swept up and down over its first resonance (9.8)
    profile: diagnostic
    parameter: omega
    grid: {from: 0.5, to: 20.0, num: 79}
    fixed: {kbN: 1.045475e+12, fp: 3.1e-2, b: 0.25, x0: 0.5}
    settings: {transient_periods: 1500, lyapunov: false}
    continuation: both

# Continuation of periodic orbits (issue 14, cvbvs.pipeline.orbits): branches with their
# Floquet multipliers and located folds, period doublings and Neimark-Sacker points, a NetCDF
# per branch in results/orbits/<name>.  `sweep` names the brute-force study drawn beneath.
# Settings: cvbvs.continuation.ContinuationSettings (defaults there, with the reasons).
# `seeds: sweep` starts the branches from the attractors of the `sweep` study instead of from
# rest at `start` (cvbvs.continuation.seeds).
continuation:
  fr-literal:
    description: Frequency response of the literal profile at the paper's fixed values
    profile: literal
    parameter: omega
    start: 0.5
    stop: 20.0
    fixed: {kbN: 1.045475e+12, mu: 5.3e-2, fp: 3.1e-2, b: 0.25, x0: 0.5}
    sweep: sweep-omega-literal
  fr-diag:
    description: Frequency response of the diagnostic profile at the paper's fixed values
    profile: diagnostic
    parameter: omega
    start: 0.5
    stop: 20.0
    fixed: {kbN: 1.045475e+12, fp: 3.1e-2, b: 0.25, x0: 0.5}
    sweep: sweep-omega-diag
    settings: {transient_periods: 1500}
  fr-diag-down:
    # the same curve traced from its other end: from 0.5 the branch turns back at the fold
    # near 0.511 and returns to 0.5 (its stop_reason "bound"), so the band above it is
    # reached from 20 downwards
    description: Frequency response of the diagnostic profile, traced from omega = 20 down
    profile: diagnostic
    parameter: omega
    start: 20.0
    stop: 0.5
    fixed: {kbN: 1.045475e+12, fp: 3.1e-2, b: 0.25, x0: 0.5}
    sweep: sweep-omega-diag
    settings: {transient_periods: 1500}
  # Along the paper's sweeps, over their whole grids, at the paper's omegas (the kbN sweep at
  # each of its three: the jump claims of Sec. 3.2 are at 1.58 and 3.15)
  orbits-kbN-w1.58:
    profile: literal
    parameter: kbN
    start: 2.945e+10
    stop: 2.0615e+12
    fixed: {mu: 5.3e-2, fp: 3.1e-2, b: 0.25, x0: 0.5, omega: 1.58}
    sweep: kbN
  orbits-kbN-w1.95:
    profile: literal
    parameter: kbN
    start: 2.945e+10
    stop: 2.0615e+12
    fixed: {mu: 5.3e-2, fp: 3.1e-2, b: 0.25, x0: 0.5, omega: 1.95}
    sweep: kbN
  orbits-kbN-w3.15:
    profile: literal
    parameter: kbN
    start: 2.945e+10
    stop: 2.0615e+12
    fixed: {mu: 5.3e-2, fp: 3.1e-2, b: 0.25, x0: 0.5, omega: 3.15}
    sweep: kbN
  orbits-mu-w1.95:
    profile: literal
    parameter: mu
    start: 1.592e-2
    stop: 8.971e-2
    fixed: {kbN: 1.045475e+12, fp: 3.1e-2, b: 0.25, x0: 0.5, omega: 1.95}
    sweep: mu
  orbits-fp-w1.95:
    profile: literal
    parameter: fp
    start: 0.505e-2
    stop: 5.680e-2
    fixed: {kbN: 1.045475e+12, mu: 5.3e-2, b: 0.25, x0: 0.5, omega: 1.95}
    sweep: fp
  orbits-dx-w1.95:
    profile: literal
    parameter: dx
    start: -0.5
    stop: 0.5
    fixed: {kbN: 1.045475e+12, mu: 5.3e-2, fp: 3.1e-2, x0: 0.5, omega: 1.95}
    sweep: dx
  orbits-mu-w1.15:
    profile: literal
    parameter: mu
    start: 1.592e-2
    stop: 8.971e-2
    fixed: {kbN: 1.045475e+12, fp: 3.1e-2, b: 0.25, x0: 0.5, omega: 1.15}
    sweep: mu
  orbits-mu-w3.15:
    profile: literal
    parameter: mu
    start: 1.592e-2
    stop: 8.971e-2
    fixed: {kbN: 1.045475e+12, fp: 3.1e-2, b: 0.25, x0: 0.5, omega: 3.15}
    sweep: mu
  orbits-fp-w1.15:
    profile: literal
    parameter: fp
    start: 0.505e-2
    stop: 5.680e-2
    fixed: {kbN: 1.045475e+12, mu: 5.3e-2, b: 0.25, x0: 0.5, omega: 1.15}
    sweep: fp
  orbits-fp-w3.15:
    profile: literal
    parameter: fp
    start: 0.505e-2
    stop: 5.680e-2
    fixed: {kbN: 1.045475e+12, mu: 5.3e-2, b: 0.25, x0: 0.5, omega: 3.15}
    sweep: fp
  orbits-dx-w1.07:
    profile: literal
    parameter: dx
    start: -0.5
    stop: 0.5
    fixed: {kbN: 1.045475e+12, mu: 5.3e-2, fp: 3.1e-2, x0: 0.5, omega: 1.07}
    sweep: dx
  orbits-dx-w2.98:
    profile: literal
    parameter: dx
    start: -0.5
    stop: 0.5
    fixed: {kbN: 1.045475e+12, mu: 5.3e-2, fp: 3.1e-2, x0: 0.5, omega: 2.98}
    sweep: dx
  # the diagnostic profile along the paper's mu and dx grids too (no brute-force study of
  # its own to overlay: the chapter shows the branches and their points)
  orbits-diag-mu:
    # traced downwards: from rest at mu = 1.592e-2 the motion is unbounded (no orbit to start)
    profile: diagnostic
    parameter: mu
    start: 8.971e-2
    stop: 1.592e-2
    fixed: {kbN: 1.045475e+12, fp: 3.1e-2, b: 0.25, x0: 0.5, omega: 1.95}
    settings: {transient_periods: 1500}
  orbits-diag-dx:
    profile: diagnostic
    parameter: dx
    start: -0.5
    stop: 0.5
    fixed: {kbN: 1.045475e+12, fp: 3.1e-2, x0: 0.5, omega: 1.95}
    settings: {transient_periods: 1500}
  orbits-diag-kbN:
    # from rest at 2.945e10 the period-1 orbit loses stability near 1.009e11 and never meets
    # the attractors of the brute-force diagram: the branches start from those (seeds)
    description: >-
      The diagnostic kbN sweep at omega = 1.95, seeded from the attractors of the brute-force
      diagram (diag-kbN): its located points against that diagram's label changes, in the book
    profile: diagnostic
    parameter: kbN
    start: 2.945e+10
    stop: 2.0615e+12
    fixed: {fp: 3.1e-2, b: 0.25, x0: 0.5, omega: 1.95}
    sweep: diag-kbN
    seeds: sweep
    settings: {max_unstable: 3}
  orbits-diag-fp:
    profile: diagnostic
    parameter: fp
    start: 0.505e-2
    stop: 5.680e-2
    fixed: {kbN: 1.045475e+12, b: 0.25, x0: 0.5, omega: 1.95}
    sweep: diag-fp
    settings: {transient_periods: 1500}

# Basin-of-attraction slices (issue 13): a grid of starts over two state coordinates (y2 and
# its velocity here; the rest at the static equilibrium at rest), +- span linearised response
# amplitudes, each start stopped once it reaches an attractor of the point's several starts
# (at most `periods` forcing periods).  30 x 30 at the issue's point costs ~2-3 min of kernel.
basins:
  - {study: diag-kbN, value: 1.55e+12, omega: 1.95, axes: [y2, dy2], grid: 30, span: 3.0,
     periods: 600}
