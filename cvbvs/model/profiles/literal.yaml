name: literal
description: >-
  Table 1 of Zhou et al. (2016) exactly as printed, every ambiguity at its default reading.
  Table 1 gives no excitation amplitude Fp; fp is set to 3.1e-2, the middle of the swept range
  [0.5, 5.7]e-2. With these values the beam sits on a foundation about 740 times stiffer
  than its bending stiffness (kb1 L^4/EI = 71 984) and every forcing frequency the paper uses lies
  far below the natural frequencies: expect period-1 motion almost everywhere.
beam: {L: 18.0, E: 2.0e+11, A: 7.7e-3, I: 3.5e-4, rho: 7850.0, cb: 3.0e+2, kb1: 4.8e+7, kb2: 3.0e+6}
vehicle: {m1: 364.0, m2: 1776.0, ks1: 2.8e+6, ks2: 3.0e+5, cs1: 4.0e+4, cs2: 5.0e+4,
          kt1: 3.7e+7, kt2: 4.0e+6, ct1: 2.0e+4, ct2: 1.0e+4, g: 9.81}
load: {table1_load: 5.0e+4, omega0_hz: 20.0}
geometry: {n_modes: 2, b: 0.25, x0: 0.5}
options: {}
dimensionless: {fp: 3.1e-2}
