name: light-beam
description: >-
  Table 1 with the beam's cross-section A = 0.77 m^2 instead of 7.7e-3 m^2. Of the readings
  that resolve the factor-100 mismatch in the mass ratio, this is the only one the paper
  supports: it puts mu = m2/(rho A L) = 1.63e-2 at the start of the swept range
  [1.6, 9.0]e-2. It also lowers Omega tenfold, so the vehicle modes move up in tau units and
  the problem gets stiffer. Everything else as the literal profile.
beam: {L: 18.0, E: 2.0e+11, A: 0.77, I: 3.5e-4, rho: 7850.0, cb: 3.0e+2, kb1: 4.8e+7, kb2: 3.0e+6}
vehicle: {m1: 364.0, m2: 1776.0, ks1: 2.8e+6, ks2: 3.0e+5, cs1: 4.0e+4, cs2: 5.0e+4,
          kt1: 3.7e+7, kt2: 4.0e+6, ct1: 2.0e+4, ct2: 1.0e+4, g: 9.81}
load: {table1_load: 5.0e+4, omega0_hz: 20.0}
geometry: {n_modes: 2, b: 0.25, x0: 0.5}
options: {}
dimensionless: {fp: 3.1e-2}
