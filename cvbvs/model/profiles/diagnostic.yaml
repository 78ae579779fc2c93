name: diagnostic
description: >-
  NOT a reading of the paper: a diagnostic of where this model's rich dynamics live. The
  light-beam profile (A = 0.77 m^2) with no linear foundation (kb1 = 0), no static loads
  (gravity off, F0 = 0) and kbN = 1e11, fp = 3.1e-2 inside the paper's swept ranges, forced at
  omega = 1.95 relative to the bare beam's first frequency pi^2. Removing the static loads under
  a cubic foundation is not physically faithful; the profile exists so that the integrator,
  the classifier and the book are exercised on strongly nonlinear, chaotic motion.
beam: {L: 18.0, E: 2.0e+11, A: 0.77, I: 3.5e-4, rho: 7850.0, cb: 3.0e+2, kb1: 0.0, kb2: 3.0e+6}
vehicle: {m1: 364.0, m2: 1776.0, ks1: 2.8e+6, ks2: 3.0e+5, cs1: 4.0e+4, cs2: 5.0e+4,
          kt1: 3.7e+7, kt2: 4.0e+6, ct1: 2.0e+4, ct2: 1.0e+4, g: 9.81}
load: {table1_load: 0.0, omega0_hz: 20.0}
geometry: {n_modes: 2, b: 0.25, x0: 0.5}
options: {gravity: "off", omega_unit: pi_squared}
dimensionless: {kbN: 1.0e+11, fp: 3.1e-2, omega: 1.95}
