# A tiny configuration for the end-to-end tests: a few values per study, short runs.
kernel: aot
settings:
  transient_periods: 20
  sampled_periods: 24
  steps_per_period: 128
  dense_per_period: 16
  dense_periods: 12
  lyapunov: true
  lyapunov_max_periods: 96   # exercises the adaptive Lyapunov run
  stop: settled              # the default config's path (stop: fixed is the reference)
studies:
  kbN:
    profile: literal
    parameter: kbN
    grid: {step: 1.4725e+10, first: 2, last: 4}
    omegas: [1.95]
    fixed: {mu: 5.3e-2, fp: 3.1e-2, b: 0.25, x0: 0.5}
  fp:
    profile: diagnostic
    parameter: fp
    grid: {step: 4.2076e-4, first: 60, last: 62}
    omegas: [1.15, 1.95]
    starts: {random: 1, seed: 1}   # exercises several starts per value and the basin rule
  dx:
    profile: literal
    parameter: dx
    grid: {step: 0.008333333333333333, first: -60, last: -58}
    omegas: [1.95]
    fixed: {x0: 0.5}
  convergence:
    profile: literal
    parameter: n_modes
    grid: {values: [1, 2, 3]}
    omegas: [1.95]
basins:
  - {study: fp, value: 0.0257, omega: 1.95, grid: 3, periods: 40}
