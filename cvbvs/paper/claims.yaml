# Claims of Zhou et al. (2016), MSSP, "Nonlinear dynamic analysis for coupled vehicle-bridge
# vibration system on nonlinear foundation", claim by claim, in paper order.
#
# Read and validated by cvbvs.paper.claims.load_claims(); compared with our data by
# cvbvs.paper.claims.evaluate() (interval and point claims) and evaluate_trend() (trend, general).
#
# Fields (see cvbvs/paper/vocabulary.py for the vocabulary):
#   id        section-w<omega>-<n> for claims at one omega, section-g<n> for comparisons
#             across omegas, abstract-<n>, conclusions-<n>
#   section   abstract | 3.1 ... 3.5 | 4 (conclusions)
#   study     kbN | mu | fp | dx | convergence | general
#   omega     the rotational speed the claim is made at (null for comparisons)
#   kind      interval | point | trend | general
#   lower, upper  in the parameter's own units (kbN 2.945e+10, mu 1.6e-02, fp 0.5e-02, dx -0.5);
#             a point claim has lower == upper; trend claims may give the region they concern.
#             Exponents need a sign (2.945e+10): PyYAML reads 2.945e10 as a string.
#   bounds    closed | open | half-open as printed ("[a, b]", "a < x < b", "x > a"); half-open
#             names its open end in open_end.  One-sided claims take the sweep end as the other
#             bound (said in the note).
#   motion    period-K | periodic | quasi-periodic | chaotic | mixed, or a list of them
#             ("various types of motions including ...")
#   exceptions  values the paper names as exceptions inside an interval (each has its own point
#             claim); evaluate() leaves them out of the interval's fraction
#   variable  y2 | yb1 | both, only where the paper states it
#   quote     the paper's words (text of shared/paper/zhou2016-cvbvs.txt; " ... " marks a cut,
#             usually a figure caption or page number the PDF extraction put in the sentence)
#   note      typos and their correction, contradictions, ambiguity, how it is encoded
#   testable, how / why_not, hook   for trend and general claims; hook names a function of
#             cvbvs.paper.claims.TREND_HOOKS and its parameters.
#   folds     a jump claim judged again on the folds located by continuation of periodic
#             orbits (cvbvs.paper.claims.folds): {profile (literal), omegas (the claim's),
#             parameters (the study's), within (widens the region)}
# Tables 2-5 list main frequency components, not motion types, and are not encoded as claims;
# where they contradict a text claim the note says so (shared/paper/tables.md).

source: "Zhou, Song, Wang, Ren, Wen, Mech. Syst. Signal Process. (2016), doi:10.1016/j.ymssp.2016.10.025"
claims:

# ------------------------------------------------------------------ abstract
- id: "abstract-1"
  section: abstract
  study: general
  kind: general
  quote: "The analysis results indicate that the nonlinear dynamic characteristics are strongly attributed to the interaction of the coupled system."
  testable: false
  why_not: "Needs a comparison with an uncoupled system (beam without vehicle, or vehicle on a rigid base), which neither the paper nor the four bifurcation studies contain."
- id: "abstract-2"
  section: abstract
  study: general
  kind: general
  quote: "Nonlinear support stiffness of foundation and mass ratio can lead to complex dynamic behaviors such as jump discontinuous phenomenon, periodic, quasi-periodic and chaotic motions."
  note: "Jumps are tested separately (3.2-w1.58-4, 3.3-w1.95-3)."
  testable: true
  how: "the kbN sweeps and the mu sweeps (any omega) each contain periodic, quasi-periodic and chaotic values"
  hook: {name: types_present, studies: [kbN, mu], types: [periodic, quasi-periodic, chaotic]}
  # the jump part, on the folds located by continuation (cvbvs.paper.claims.folds)
  folds: {parameters: [kbN, mu]}
- id: "abstract-3"
  section: abstract
  study: dx
  kind: general
  quote: "Vibration amplitude increases depending on the position, where the maximum vibration displacement does not occur at the center of the bridge."
  note: "Ambiguous. Read with Sec. 3.5: over the dx sweep (dx = 0: vehicle at the exciter, at midspan when x0 = 0.5) the largest peak-to-peak amplitude of y2 and yb1 is not at dx = 0. Another reading, not encoded: along the beam at one dx the largest deflection is off midspan (testable from the modal coordinates)."
  testable: true
  how: "at each omega of the dx study the dx with the largest peak-to-peak amplitude of y2 and of yb1 is more than one grid step away from dx = 0"
  hook: {name: argmax_away, studies: [dx], value: 0.0, dofs: [y2, yb1]}
- id: "abstract-4"
  section: abstract
  study: fp
  kind: general
  quote: "The excitation amplitude has an obvious influence on the nonlinear dynamic behaviors"
  note: "Read as: the motion type changes along the fp sweep."
  testable: true
  how: "at each omega the fp sweep contains at least two different motion labels"
  hook: {name: types_present, studies: [fp], min_distinct: 2, per: dataset}
- id: "abstract-5"
  section: abstract
  study: fp
  kind: trend
  quote: "the increase of the excitation amplitude makes the vibration strengthen."
  testable: true
  how: "at each omega the peak-to-peak amplitudes of y2 and yb1 increase with fp (Spearman rho >= 0.5)"
  hook: {name: along_parameter, studies: [fp], expect: increasing, dofs: [y2, yb1]}

# ------------------------------------------------------------------ 3.1 Convergence (Fig. 3)
- id: "3.1-g1"
  section: "3.1"
  study: convergence
  kind: general
  quote: "When n is smaller, the response of the vibration system will lose the stable value."
  testable: false
  why_not: "'lose the stable value' is not defined and no figure or number supports it; Fig. 3 only compares n = 1, 2, 3."
- id: "3.1-g2"
  section: "3.1"
  study: convergence
  kind: trend
  quote: "When only the first model (n=1) of the coupled system is considered, the vibration responses of y2 and yb are smaller relatively."
  variable: both
  note: "'model' means mode. Fig. 3's omega and parameters are not stated. yb (the physical beam displacement) is read at midspan (variable yb_midspan); with n <= 2 it equals yb1."
  testable: true
  how: "in the convergence study (coordinate n_modes) the peak-to-peak amplitudes of y2 and of yb at midspan are smaller at n = 1 than at n = 2 and n = 3"
  hook: {name: convergence, check: n1_smaller, dofs: [y2, yb_midspan]}
- id: "3.1-g3"
  section: "3.1"
  study: convergence
  kind: trend
  quote: "For higher number of modes, namely, the first two models (n=2) and the first three modes (n=3), the dynamic responses of the coupled system display almost the same behavior."
  variable: both
  note: "'almost the same' is read as peak-to-peak amplitudes within CONVERGENCE_RTOL (5 %)."
  testable: true
  how: "peak-to-peak amplitudes of y2 and yb at midspan at n = 2 and n = 3 differ by less than 5 %"
  hook: {name: convergence, check: n2_n3_close, dofs: [y2, yb_midspan]}
- id: "3.1-g4"
  section: "3.1"
  study: convergence
  kind: general
  quote: "It can be seen from Fig. 3 that the first two modes (n=2) consideration can reasonably reflect the dynamic behaviors with adequate accuracy."
  note: "Tested against the largest n computed (the convergence study runs to n = 8) and at the exciter as well as at midspan: REPRODUCTION-NOTES found the beam displacement at x0 far from converged at n = 2 (4.5e-6 at n = 2, 1.2e-5 at n = 3, 1.9e-5 at n = 16) while yb1 barely moves."
  testable: true
  how: "peak-to-peak amplitudes of y2, yb at midspan and yb at the exciter at n = 2 are within 5 % of those at the largest n of the convergence study"
  hook: {name: convergence, check: n2_converged, dofs: [y2, yb_midspan, yb_exciter]}

# ------------------------------------------------------------------ 3.2 kbN, omega = 1.95 (Fig. 5, y2 and yb1)
- id: "3.2-w1.95-1"
  section: "3.2"
  study: kbN
  omega: 1.95
  kind: interval
  lower: 2.945e+10
  upper: 4.418e+10
  bounds: closed
  motion: period-5
  variable: both
  quote: "In the interval [2.945, 4.418]×1010, the coupled system presents periodic-5 motion and only five points are shown in bifurcation diagram."
  note: "The next sentence says the 3-D spectrum shows 'the frequency multiplication components (f, 2f, 3f, 4f)', and Table 2 (2.945-14.725) lists only f, 2f, 3f, 4f: a period-5 response would show f/5 sub-harmonics. Internally inconsistent."
- id: "3.2-w1.95-2"
  section: "3.2"
  study: kbN
  omega: 1.95
  kind: interval
  lower: 5.89e+10
  upper: 17.67e+10
  bounds: open
  motion: chaotic
  variable: both
  quote: "As the nonlinear support stiffness is increased further, namely 5.89×1010 < kbN < 17.67×1010, the system shows chaotic behavior."
  note: "4.418 < kbN < 5.89 (no grid value between k = 3 and k = 4) is not described. The text cites a continuous spectrum in Fig. 5(b2); Table 2 lists only f, 2f, 3f, 4f up to 14.725."
- id: "3.2-w1.95-3"
  section: "3.2"
  study: kbN
  omega: 1.95
  kind: interval
  lower: 17.67e+10
  upper: 27.978e+10
  bounds: closed
  motion: period-2
  variable: both
  quote: "Increasing the kbN, periotic-2 motion occurs in the range of [17.67, 27.978]×1010, expect a few points where the motions become quasi-periodic and periodic-8 motions."
  note: "'periotic' = periodic, 'expect' = except. The positions of the quasi-periodic and periodic-8 exceptions are not given. 27.978 < kbN < 29.45 (one grid step) not described."
- id: "3.2-w1.95-4"
  section: "3.2"
  study: kbN
  omega: 1.95
  kind: interval
  lower: 29.45e+10
  upper: 57.428e+10
  bounds: closed
  motion: [period-1, period-3, period-5, period-6, quasi-periodic]
  variable: both
  quote: "By further increasing the nonlinear support stiffness, the CVBVS exists various types of motions, including periodic-1, periodic-3, periodic-5, periodic-6 and quasi-periodic motions are displayed in the interval [29.45, 57.428]×1010."
  note: "Encoded as a list: agrees when >= 80 % of the values carry one of the listed types and at least two different types occur."
- id: "3.2-w1.95-5"
  section: "3.2"
  study: kbN
  omega: 1.95
  kind: point
  lower: 55.955e+10
  upper: 55.955e+10
  motion: quasi-periodic
  quote: "The vibration responses of the CVBVS at kbN=55.955×1010 are displayed in Fig. 6. In can be seen from figures that the coupled system is quasi-periodic motion, and the f and 2 f are the main frequency components."
  note: "Fig. 6. Also claimed: f and 2f are the main spectral components, and the Poincaré map of Fig. 6(d1) is a closed curve."
- id: "3.2-w1.95-6"
  section: "3.2"
  study: kbN
  omega: 1.95
  kind: interval
  lower: 58.9e+10
  upper: 83.933e+10
  bounds: closed
  motion: chaotic
  variable: both
  quote: "With increasing kbN from 58.90×1010 to 117.8×1010, the system motion is from chaotic in the interval [58.9, 83.933]×1010"
- id: "3.2-w1.95-7"
  section: "3.2"
  study: kbN
  omega: 1.95
  kind: interval
  lower: 83.933e+10
  upper: 89.823e+10
  bounds: closed
  motion: period-3
  variable: both
  quote: "through periodic-3 motion in the range of [83.933, 89.833]×1010"
  note: "Typo: 89.833 should read 89.823 (k = 61 on the 1.4725e10 grid; the next sentence prints 89.823). Encoded with 89.823."
- id: "3.2-w1.95-8"
  section: "3.2"
  study: kbN
  omega: 1.95
  kind: interval
  lower: 89.823e+10
  upper: 117.8e+10
  bounds: open
  motion: chaotic
  variable: both
  quote: "to return to chaotic motion at ... 89.823×1010 < kbN < 117.8×1010."
  note: "The PDF extraction puts the captions of Figs. 8 and 9 inside the sentence."
- id: "3.2-w1.95-9"
  section: "3.2"
  study: kbN
  omega: 1.95
  kind: point
  lower: 103.075e+10
  upper: 103.075e+10
  motion: chaotic
  quote: "The waveform, frequency, phase diagram and Poincaré map at kbN=103.075×1010 are illustrated in Fig. 7, where it is clear that the system shows chaotic characteristic"
  note: "Fig. 7: continuous spectrum (b1), scattered Poincaré points. REPRODUCTION-NOTES found no reading of the parameters that gives chaos here."
- id: "3.2-w1.95-10"
  section: "3.2"
  study: kbN
  omega: 1.95
  kind: interval
  lower: 117.8e+10
  upper: 170.81e+10
  bounds: closed
  motion: period-1
  exceptions: [117.8e+10, 119.273e+10]
  variable: both
  quote: "Beyond that, a dominate periodic-1 motion is observed in the range of [117.8, 170.81]×1010, expect at kbN=117.8×1010 and kbN=119.273×1010, where the coupled system displays quasi-periodic and periodic-5 characteristics."
  note: "'dominate' = dominant; the two exceptions are point claims 3.2-w1.95-11 and -12."
- id: "3.2-w1.95-11"
  section: "3.2"
  study: kbN
  omega: 1.95
  kind: point
  lower: 117.8e+10
  upper: 117.8e+10
  motion: quasi-periodic
  quote: "expect at kbN=117.8×1010 and kbN=119.273×1010, where the coupled system displays quasi-periodic and periodic-5 characteristics."
  note: "Respectively: quasi-periodic at 117.8e10 (also the open end of the chaotic interval 3.2-w1.95-8)."
- id: "3.2-w1.95-12"
  section: "3.2"
  study: kbN
  omega: 1.95
  kind: point
  lower: 119.273e+10
  upper: 119.273e+10
  motion: period-5
  quote: "expect at kbN=117.8×1010 and kbN=119.273×1010, where the coupled system displays quasi-periodic and periodic-5 characteristics."
  note: "Respectively: periodic-5 at 119.273e10."
- id: "3.2-w1.95-13"
  section: "3.2"
  study: kbN
  omega: 1.95
  kind: interval
  lower: 172.283e+10
  upper: 206.15e+10
  bounds: closed
  motion: period-2
  variable: both
  quote: "Increasing the nonlinear support stiffness even further, the typical characteristic of periodic-2 motion is shown in the range of [172.283, 206.15]×1010, expect a few points where it presents periodic-4 motion."
  note: "The positions of the periodic-4 exceptions are not given."
- id: "3.2-w1.95-14"
  section: "3.2"
  study: kbN
  omega: 1.95
  kind: point
  lower: 176.7e+10
  upper: 176.7e+10
  motion: period-2
  quote: "The related periodic-2 motion at kbN=176.7×1010 are shown in Fig. 8 by waveform, frequency, phase diagram and Poincaré map."
  note: "Fig. 8's caption prints kbN = 17.67e10 (claim 3.2-w1.95-15). The text's 176.7e10 lies in the periodic-2 interval [172.283, 206.15]e10 and is taken as the intended value."
- id: "3.2-w1.95-15"
  section: "3.2"
  study: kbN
  omega: 1.95
  kind: point
  lower: 17.67e+10
  upper: 17.67e+10
  motion: period-2
  quote: "Fig. 8. Periodic-2 motion at kbN=17.67×1010"
  note: "Typo (probably): the caption's 17.67e10 against the text's 176.7e10 (claim 3.2-w1.95-14). Kept as a claim of its own because 17.67e10 is also the lower end of the periodic-2 interval [17.67, 27.978]e10 and the open upper end of the chaotic interval (5.89, 17.67)e10, so both readings can be tested."

# ------------------------------------------------------------------ 3.2 kbN, omega = 1.58 and 3.15 (Fig. 9)
- id: "3.2-g1"
  section: "3.2"
  study: kbN
  kind: general
  quote: "noting that the coupled system presents strong nonlinear characteristics with periodic motion, quasi-periodic motion, chaotic motion and the jump discontinuous phenomenon."
  note: "About Fig. 9 (omega = 1.58 and 3.15). The jump part is tested by 3.2-w1.58-4."
  testable: true
  how: "the kbN sweeps at omega = 1.58 and at omega = 3.15 each contain periodic, quasi-periodic and chaotic values"
  hook: {name: types_present, studies: [kbN], omegas: [1.58, 3.15], types: [periodic, quasi-periodic, chaotic], per: dataset}
  folds: {omegas: [1.58, 3.15]}
- id: "3.2-w1.58-1"
  section: "3.2"
  study: kbN
  omega: 1.58
  kind: interval
  lower: 2.945e+10
  upper: 11.78e+10
  bounds: closed
  motion: chaotic
  quote: "In Fig. 9(a1) at ω=1.58, the coupled system exhibits chaotic motion in the range of [2.945, 11.78]×1010."
  note: "Variable not stated; Fig. 9 presumably shows yb1 (stated for omega = 3.15). Table 2 lists period-3-like components (f/3, 2f/3, ...) for 2.945-20.615 and no continuous spectrum."
- id: "3.2-w1.58-2"
  section: "3.2"
  study: kbN
  omega: 1.58
  kind: interval
  lower: 11.78e+10
  upper: 22.088e+10
  bounds: closed
  motion: period-3
  quote: "As the nonlinear support stiffness is increased from kbN=11.78×1010 to kbN=22.088×1010, the system displays a simple periodic-3 motion"
  note: "'from ... to' encoded as closed; 11.78e10 is also the upper end of the chaotic interval 3.2-w1.58-1."
- id: "3.2-w1.58-3"
  section: "3.2"
  study: kbN
  omega: 1.58
  kind: interval
  lower: 22.088e+10
  upper: 48.593e+10
  bounds: closed
  motion: period-1
  quote: "thereafter with a periodic-1 motion in the interval [22.088, 48.593]×1010, where system exists obviously jump discontinuous phenomenon."
- id: "3.2-w1.58-4"
  section: "3.2"
  study: kbN
  omega: 1.58
  kind: trend
  lower: 22.088e+10
  upper: 48.593e+10
  quote: "where system exists obviously jump discontinuous phenomenon."
  note: "A jump is read as a relative change >= JUMP_RELATIVE (30 %) of the peak-to-peak amplitude of yb1 between neighbouring grid values. Jumps with hysteresis show fully only with continuation up and down."
  testable: true
  how: "within [22.088, 48.593]e10 at omega = 1.58 the peak-to-peak amplitude of yb1 changes by at least 30 % between two neighbouring grid values"
  hook: {name: jump, studies: [kbN], omegas: [1.58], dof: yb1}
  folds: {}
- id: "3.2-w1.58-5"
  section: "3.2"
  study: kbN
  omega: 1.58
  kind: interval
  lower: 50.065e+10
  upper: 61.845e+10
  bounds: closed
  motion: [quasi-periodic, chaotic]
  quote: "As kbN is increased further, the quasi-periodic motion and chaotic motion are observed in the interval [50.065, 61.845]×1010."
- id: "3.2-w1.58-6"
  section: "3.2"
  study: kbN
  omega: 1.58
  kind: interval
  lower: 63.318e+10
  upper: 159.03e+10
  bounds: closed
  motion: [period-1, period-2, period-3, period-4]
  quote: "Then the coupled system presents different types of motions, such as periodic-1 motion, periodic-2 motion, periodic-3 motion and periodic-4 motion in the range of [63.318, 159.03]×1010 where the motion repeatedly jumps from one to the other."
  note: "Table 2 (67.735-197.315) lists integer harmonics only (period-1), far coarser than the text."
- id: "3.2-w1.58-7"
  section: "3.2"
  study: kbN
  omega: 1.58
  kind: interval
  lower: 160.503e+10
  upper: 164.92e+10
  bounds: closed
  motion: chaotic
  quote: "the coupled system is from chaotic motion in the interval [160.503, 164.92]×1010"
- id: "3.2-w1.58-8"
  section: "3.2"
  study: kbN
  omega: 1.58
  kind: interval
  lower: 166.393e+10
  upper: 175.228e+10
  bounds: closed
  motion: period-1
  quote: "through periodic-1 motion in the range of [166.393, 175.228]×1010"
- id: "3.2-w1.58-9"
  section: "3.2"
  study: kbN
  omega: 1.58
  kind: interval
  lower: 176.7e+10
  upper: 182.59e+10
  bounds: open
  motion: chaotic
  quote: "to return to chaotic motion at 176.7×1010 < kbN < 182.59×1010."
- id: "3.2-w1.58-10"
  section: "3.2"
  study: kbN
  omega: 1.58
  kind: interval
  lower: 184.063e+10
  upper: 206.15e+10
  bounds: closed
  motion: period-2
  quote: "Whereafter, a direct transition to periodic-2 motion in the interval [184.063, 206.15]×1010."
- id: "3.2-g2"
  section: "3.2"
  study: kbN
  kind: trend
  quote: "It is found that, compared to the previous conditions, the appearance of chaotic motion lags"
  note: "About omega = 3.15 against 'the previous conditions', read as omega = 1.58 and 1.95. 'Lags' is read as: the first chaotic value along the kbN sweep comes at a larger kbN. In the paper's own description the first chaos is at 2.945 (1.58), 5.89 (1.95) and inside [8.835, 48.593] (3.15)."
  testable: true
  how: "the smallest kbN labelled chaotic is larger at omega = 3.15 than at omega = 1.58 and 1.95"
  hook: {name: across_omega, studies: [kbN], omegas: [1.58, 1.95, 3.15], metric: first_chaotic, expect: max_at, at: 3.15}
- id: "3.2-g3"
  section: "3.2"
  study: kbN
  kind: trend
  quote: "the chaotic region relative to the whole range of nonlinear support stiffness decreases"
  note: "omega = 3.15 against omega = 1.58 and 1.95."
  testable: true
  how: "the fraction of the kbN sweep labelled chaotic is smaller at omega = 3.15 than at omega = 1.58 and 1.95"
  hook: {name: across_omega, studies: [kbN], omegas: [1.58, 1.95, 3.15], metric: chaotic_fraction, expect: min_at, at: 3.15}
- id: "3.2-g4"
  section: "3.2"
  study: kbN
  kind: trend
  quote: "and the extent of the chaotic motion weaken."
  note: "'Extent' is read as the amplitude of the chaotic motion: the mean peak-to-peak amplitude of yb1 over the chaotic values (another reading: the spread of the Poincaré points)."
  testable: true
  how: "the mean peak-to-peak amplitude of yb1 over the chaotic kbN values is smaller at omega = 3.15 than at omega = 1.58 and 1.95"
  hook: {name: across_omega, studies: [kbN], omegas: [1.58, 1.95, 3.15], metric: chaotic_amplitude, expect: min_at, at: 3.15, dof: yb1}
- id: "3.2-w3.15-1"
  section: "3.2"
  study: kbN
  omega: 3.15
  kind: interval
  lower: 2.945e+10
  upper: 7.363e+10
  bounds: closed
  motion: quasi-periodic
  exceptions: [7.363e+10]
  variable: yb1
  quote: "In the interval [2.945, 7.363]×1010, quasi-periodic motion is observed followed by a periodic-5 motion at kbN=7.363×1010."
  note: "Contradiction: 7.363e10 closes the quasi-periodic interval and is also called periodic-5 (claim 3.2-w3.15-2); it is left out of this interval as an exception. Table 2 gives one row (f, 2f, 3f, i.e. period-1) for the whole sweep at omega = 3.15."
- id: "3.2-w3.15-2"
  section: "3.2"
  study: kbN
  omega: 3.15
  kind: point
  lower: 7.363e+10
  upper: 7.363e+10
  motion: period-5
  variable: yb1
  quote: "followed by a periodic-5 motion at kbN=7.363×1010."
  note: "Contradiction: 7.363e10 is also the closed upper end of the quasi-periodic interval [2.945, 7.363]e10."
- id: "3.2-w3.15-3"
  section: "3.2"
  study: kbN
  omega: 3.15
  kind: interval
  lower: 8.835e+10
  upper: 48.593e+10
  bounds: closed
  motion: [period-1, chaotic]
  variable: yb1
  quote: "As the nonlinear support stiffness is increase further, the coupled system presents periodic-1 motion and chaotic motion in the range of [8.835, 48.593]×1010 where the motion exchanges alternately from one to the other."
- id: "3.2-w3.15-4"
  section: "3.2"
  study: kbN
  omega: 3.15
  kind: interval
  lower: 50.065e+10
  upper: 133.998e+10
  bounds: closed
  motion: period-1
  variable: yb1
  quote: "After a range of periodic-1 motion in the interval [50.065, 133.998]×1010"
- id: "3.2-w3.15-5"
  section: "3.2"
  study: kbN
  omega: 3.15
  kind: interval
  lower: 136.943e+10
  upper: 159.03e+10
  bounds: closed
  motion: period-4
  variable: yb1
  quote: "the system shows periodic-4 motion dominantly in the range of [136.943, 159.03]×1010, and the motion frequently changes from one to the other."
  note: "'dominantly' period-4 although 'the motion frequently changes': encoded as period-4 (>= 80 % to agree)."
- id: "3.2-w3.15-6"
  section: "3.2"
  study: kbN
  omega: 3.15
  kind: interval
  lower: 159.03e+10
  upper: 206.15e+10
  bounds: half-open
  open_end: lower
  motion: quasi-periodic
  variable: yb1
  quote: "When kbN > 159.03×1010, typical characteristic of quasi-periodic motion is presented."
  note: "One-sided; the upper bound 206.15e10 is the end of the sweep."
- id: "3.2-g5"
  section: "3.2"
  study: kbN
  kind: trend
  quote: "Comparing the dynamic responses of the CVBVS with varying rotational speed, under the low value of kbN, the higher order bifurcations increase"
  note: "'Higher order bifurcations increase' is read as: more values that are not period-1 in the lower half of the kbN sweep than in the upper half, at each omega."
  testable: true
  how: "at each omega the fraction of non-period-1 values is larger in the lower half of the kbN sweep than in the upper half"
  hook: {name: halves, studies: [kbN], metric: complex_fraction, expect: lower_higher}
- id: "3.2-g6"
  section: "3.2"
  study: kbN
  kind: trend
  quote: "and the jump discontinuous phenomenon, periodic, quasi-periodic and chaotic motions frequently exchange."
  note: "At low kbN. Read as: the motion label changes between neighbouring grid values more often in the lower half of the sweep."
  testable: true
  how: "at each omega the share of neighbouring grid values with different motion labels is larger in the lower half of the kbN sweep than in the upper half"
  hook: {name: halves, studies: [kbN], metric: switch_rate, expect: lower_higher}
- id: "3.2-g7"
  section: "3.2"
  study: kbN
  kind: trend
  quote: "With the increasing of kbN, the vibration amplitude decreases"
  note: "Amplitude = peak-to-peak displacement over the dense record (displacement_max - displacement_min); a monotone trend = Spearman rho <= -0.5."
  testable: true
  how: "at each omega the peak-to-peak amplitudes of y2 and yb1 decrease with kbN (Spearman rank correlation <= -0.5)"
  hook: {name: along_parameter, studies: [kbN], expect: decreasing, dofs: [y2, yb1]}
- id: "3.2-g8"
  section: "3.2"
  study: kbN
  kind: trend
  quote: "and the complex dynamic characteristics vanish gradually."
  note: "Same test as 3.2-g5 (fewer non-period-1 values at high kbN)."
  testable: true
  how: "at each omega the fraction of non-period-1 values is smaller in the upper half of the kbN sweep than in the lower half"
  hook: {name: halves, studies: [kbN], metric: complex_fraction, expect: lower_higher}
- id: "3.2-g9"
  section: "3.2"
  study: kbN
  kind: trend
  quote: "In addition, the chaotic behavior lags, and the jump discontinuity phenomenon weakens with increasing rotational speed."
  note: "This claim: the chaotic behaviour lags (the first chaotic kbN grows with omega); the jump part is 3.2-g10."
  testable: true
  how: "the smallest kbN labelled chaotic increases from omega = 1.58 through 1.95 to 3.15"
  hook: {name: across_omega, studies: [kbN], omegas: [1.58, 1.95, 3.15], metric: first_chaotic, expect: increasing}
- id: "3.2-g10"
  section: "3.2"
  study: kbN
  kind: trend
  quote: "the jump discontinuity phenomenon weakens with increasing rotational speed."
  note: "Read as: the largest relative change of the yb1 amplitude between neighbouring grid values shrinks with omega."
  testable: true
  how: "the largest relative amplitude jump of yb1 between neighbouring kbN values decreases from omega = 1.58 through 1.95 to 3.15"
  hook: {name: across_omega, studies: [kbN], omegas: [1.58, 1.95, 3.15], metric: max_jump, expect: decreasing, dof: yb1}

# ------------------------------------------------------------------ 3.3 mu, omega = 1.95 (Fig. 10)
- id: "3.3-w1.95-1"
  section: "3.3"
  study: mu
  omega: 1.95
  kind: interval
  lower: 1.6e-02
  upper: 1.858e-02
  bounds: closed
  motion: chaotic
  quote: "With the increasing of the mass ratio from 1.6×10−2 to 1.858×10−2, the coupled system displays a large amplitude chaotic motion."
  note: "1.6e-2 is the sweep's start label and lies off the 0.05308e-2 grid (1.592e-2 = 30 steps is the nearest grid value, just outside this interval). Also claimed: large amplitude. Variable not stated for Fig. 10."
- id: "3.3-w1.95-2"
  section: "3.3"
  study: mu
  omega: 1.95
  kind: interval
  lower: 1.858e-02
  upper: 3.397e-02
  bounds: closed
  motion: period-1
  exceptions: [1.911e-02, 1.964e-02]
  quote: "As the mass ratio is increased, the motion of the coupled system becomes dominantly periodic-1 with an obvious jump discontinuity at μ=2.123×10−2 in the range of [1.858, 3.397]×10−2, expects a few points, namely, μ=1.911×10−2 and μ=1.964×10−2, where the motions become periodic-8 and periodic-5."
  note: "'expects' = except. 1.858e-2 also closes the chaotic interval 3.3-w1.95-1."
- id: "3.3-w1.95-3"
  section: "3.3"
  study: mu
  omega: 1.95
  kind: trend
  lower: 2.123e-02
  upper: 2.123e-02
  quote: "with an obvious jump discontinuity at μ=2.123×10−2"
  note: "Read as a relative change >= 30 % of the yb1 amplitude between 2.123e-2 and one of its grid neighbours."
  testable: true
  how: "at omega = 1.95 the peak-to-peak amplitude of yb1 changes by at least 30 % between mu = 2.123e-2 and a neighbouring grid value"
  hook: {name: jump, studies: [mu], omegas: [1.95], at: 2.123e-02, dof: yb1}
  folds: {within: 5.308e-4}   # the mu grid's step: a fold between 2.123e-2 and a neighbour
- id: "3.3-w1.95-4"
  section: "3.3"
  study: mu
  omega: 1.95
  kind: point
  lower: 1.911e-02
  upper: 1.911e-02
  motion: period-8
  quote: "namely, μ=1.911×10−2 and μ=1.964×10−2, where the motions become periodic-8 and periodic-5."
  note: "Respectively: periodic-8 at 1.911e-2."
- id: "3.3-w1.95-5"
  section: "3.3"
  study: mu
  omega: 1.95
  kind: point
  lower: 1.964e-02
  upper: 1.964e-02
  motion: period-5
  quote: "namely, μ=1.911×10−2 and μ=1.964×10−2, where the motions become periodic-8 and periodic-5."
  note: "Respectively: periodic-5 at 1.964e-2."
- id: "3.3-w1.95-6"
  section: "3.3"
  study: mu
  omega: 1.95
  kind: interval
  lower: 3.45e-02
  upper: 3.822e-02
  bounds: closed
  motion: [quasi-periodic, chaotic]
  quote: "For the mass ratio in the range of [3.45, 4.352]×10−2, the system shows quasiperiodic and chaotic motion in the interval [3.45, 3.822]×10−2"
  note: "The framing range [3.45, 4.352] is split into the three sub-claims 3.3-w1.95-6, -7, -8. 3.397 < mu < 3.45 (one grid step) not described."
- id: "3.3-w1.95-7"
  section: "3.3"
  study: mu
  omega: 1.95
  kind: interval
  lower: 3.822e-02
  upper: 3.981e-02
  bounds: open
  motion: periodic
  quote: "and it is replaced by periodic motion at 3.822×10−2 < μ < 3.981×10−2"
  note: "Period not stated: any period-k matches. Open bounds leave two grid values (3.875e-2, 3.928e-2)."
- id: "3.3-w1.95-8"
  section: "3.3"
  study: mu
  omega: 1.95
  kind: interval
  lower: 3.981e-02
  upper: 4.352e-02
  bounds: closed
  motion: chaotic
  quote: "finally, the chaotic motion in the range of [3.981, 4.352]×10−2 appears."
- id: "3.3-w1.95-9"
  section: "3.3"
  study: mu
  omega: 1.95
  kind: point
  lower: 3.45e-02
  upper: 3.45e-02
  motion: quasi-periodic
  quote: "The corresponding dynamic responses of the CVBVS are illustrated in Fig. 11 at μ=3.45×10−2 by waveform, frequency, phase diagram and Poincaré map, which indicates that the CVBVS displays a quasi-periodic motion."
  note: "Fig. 11."
- id: "3.3-w1.95-10"
  section: "3.3"
  study: mu
  omega: 1.95
  kind: interval
  lower: 4.406e-02
  upper: 4.883e-02
  bounds: closed
  motion: period-1
  quote: "Increasing the mass ratio causes the motion of the coupled system to become simple periodic-1 in the range of [4.406, 4.883]×10−2"
- id: "3.3-w1.95-11"
  section: "3.3"
  study: mu
  omega: 1.95
  kind: interval
  lower: 4.883e-02
  upper: 5.149e-02
  bounds: open
  motion: quasi-periodic
  quote: "and quasi-periodic at 4.883×10−2 < μ < 5.149×10−2."
- id: "3.3-w1.95-12"
  section: "3.3"
  study: mu
  omega: 1.95
  kind: interval
  lower: 5.149e-02
  upper: 6.741e-02
  bounds: closed
  motion: period-3
  exceptions: [5.945e-02, 6.211e-02, 6.317e-02]
  quote: "Increasing the mass ratio further causes the motion to be dominate periodic-3 in the interval [5.149, 6.741]×10−2, expect for a few points where the system displays quasi-periodic motion at μ=5.945×10−2, μ=6.211×10−2 and μ=6.317×10−2."
  note: "REPRODUCTION-NOTES found no reading of the parameters that gives period-3 at 5.573e-2 (claim 3.3-w1.95-16)."
- id: "3.3-w1.95-13"
  section: "3.3"
  study: mu
  omega: 1.95
  kind: point
  lower: 5.945e-02
  upper: 5.945e-02
  motion: quasi-periodic
  quote: "expect for a few points where the system displays quasi-periodic motion at μ=5.945×10−2, μ=6.211×10−2 and μ=6.317×10−2."
- id: "3.3-w1.95-14"
  section: "3.3"
  study: mu
  omega: 1.95
  kind: point
  lower: 6.211e-02
  upper: 6.211e-02
  motion: quasi-periodic
  quote: "expect for a few points where the system displays quasi-periodic motion at μ=5.945×10−2, μ=6.211×10−2 and μ=6.317×10−2."
- id: "3.3-w1.95-15"
  section: "3.3"
  study: mu
  omega: 1.95
  kind: point
  lower: 6.317e-02
  upper: 6.317e-02
  motion: quasi-periodic
  quote: "expect for a few points where the system displays quasi-periodic motion at μ=5.945×10−2, μ=6.211×10−2 and μ=6.317×10−2."
- id: "3.3-w1.95-16"
  section: "3.3"
  study: mu
  omega: 1.95
  kind: point
  lower: 5.573e-02
  upper: 5.573e-02
  motion: period-3
  quote: "The related vibration responses of the CVBVS at μ=5.573×10−2 are shown in Fig. 12. It can be seen from figures that the system presents typical periodic-3 motion."
  note: "Fig. 12."
- id: "3.3-w1.95-17"
  section: "3.3"
  study: mu
  omega: 1.95
  kind: interval
  lower: 6.794e-02
  upper: 7.059e-02
  bounds: closed
  motion: chaotic
  exceptions: [7.006e-02]
  quote: "The motion is dominantly chaotic characteristics in the ... range of [6.794, 7.059]×10−2, expect a periodic-1 motion at μ=7.006×10−2."
  note: "The PDF extraction puts a page number and the captions of Figs. 13 and 14 inside the sentence."
- id: "3.3-w1.95-18"
  section: "3.3"
  study: mu
  omega: 1.95
  kind: point
  lower: 7.006e-02
  upper: 7.006e-02
  motion: period-1
  quote: "expect a periodic-1 motion at μ=7.006×10−2."
- id: "3.3-w1.95-19"
  section: "3.3"
  study: mu
  omega: 1.95
  kind: point
  lower: 7.113e-02
  upper: 7.113e-02
  motion: period-4
  quote: "And then the system shows different types of motion including periodic-4 at μ=7.113×10−2 and μ=7.166×10−2"
- id: "3.3-w1.95-20"
  section: "3.3"
  study: mu
  omega: 1.95
  kind: point
  lower: 7.166e-02
  upper: 7.166e-02
  motion: period-4
  quote: "And then the system shows different types of motion including periodic-4 at μ=7.113×10−2 and μ=7.166×10−2"
- id: "3.3-w1.95-21"
  section: "3.3"
  study: mu
  omega: 1.95
  kind: interval
  lower: 7.219e-02
  upper: 9.0e-02
  bounds: closed
  motion: period-1
  exceptions: [8.758e-02]
  quote: "periodic-1 in the range of [7.219, 9.0]×10−2 and periodic-9 at μ=8.758×10−2, where the periodic-1 motion is the predominant response."
  note: "9.0e-2 is the sweep's end label, off the grid (8.971e-2 is the last grid value of the pipeline)."
- id: "3.3-w1.95-22"
  section: "3.3"
  study: mu
  omega: 1.95
  kind: point
  lower: 8.758e-02
  upper: 8.758e-02
  motion: period-9
  quote: "and periodic-9 at μ=8.758×10−2"
- id: "3.3-w1.95-23"
  section: "3.3"
  study: mu
  omega: 1.95
  kind: point
  lower: 6.847e-02
  upper: 6.847e-02
  motion: chaotic
  quote: "Fig. 13 shows the dynamic responses of the coupled system at μ=6.847×10−2. From figures, it indicates that the CVBVS is chaotic motion."
  note: "Fig. 13."

# ------------------------------------------------------------------ 3.3 mu, omega = 1.15 and 3.15 (Fig. 14, yb1)
- id: "3.3-w1.15-1"
  section: "3.3"
  study: mu
  omega: 1.15
  kind: interval
  lower: 2.07e-02
  upper: 2.442e-02
  bounds: closed
  motion: chaotic
  variable: yb1
  quote: "In Fig. 14(a1), the system presents markedly chaotic characteristic in the intervals [2.07, 2.442]×10−2, [2.972, 3.503]×10−2 and [6.423, 7.431]×10−2 at ω=1.15."
  note: "First of three intervals. The motion outside them is not described."
- id: "3.3-w1.15-2"
  section: "3.3"
  study: mu
  omega: 1.15
  kind: interval
  lower: 2.972e-02
  upper: 3.503e-02
  bounds: closed
  motion: chaotic
  variable: yb1
  quote: "In Fig. 14(a1), the system presents markedly chaotic characteristic in the intervals [2.07, 2.442]×10−2, [2.972, 3.503]×10−2 and [6.423, 7.431]×10−2 at ω=1.15."
  note: "Second of three intervals."
- id: "3.3-w1.15-3"
  section: "3.3"
  study: mu
  omega: 1.15
  kind: interval
  lower: 6.423e-02
  upper: 7.431e-02
  bounds: closed
  motion: chaotic
  variable: yb1
  quote: "In Fig. 14(a1), the system presents markedly chaotic characteristic in the intervals [2.07, 2.442]×10−2, [2.972, 3.503]×10−2 and [6.423, 7.431]×10−2 at ω=1.15."
  note: "Third of three intervals. Table 3 (6.193-7.962 at omega = 1.15) lists period-3 components, not a continuous spectrum."
- id: "3.3-g1"
  section: "3.3"
  study: mu
  kind: trend
  quote: "With the increasing of the rotational speed, the chaotic region narrows down"
  note: "Fig. 14: omega = 1.15 against 3.15."
  testable: true
  how: "the fraction of the mu sweep labelled chaotic is smaller at omega = 3.15 than at omega = 1.15"
  hook: {name: across_omega, studies: [mu], omegas: [1.15, 3.15], metric: chaotic_fraction, expect: decreasing}
- id: "3.3-g2"
  section: "3.3"
  study: mu
  kind: trend
  quote: "the chaotic region narrows down and the periodic motion increases."
  note: "This claim: the periodic part grows from omega = 1.15 to 3.15."
  testable: true
  how: "the fraction of the mu sweep labelled period-k (any k) is larger at omega = 3.15 than at omega = 1.15"
  hook: {name: across_omega, studies: [mu], omegas: [1.15, 3.15], metric: periodic_fraction, expect: increasing}
- id: "3.3-w3.15-1"
  section: "3.3"
  study: mu
  omega: 3.15
  kind: interval
  lower: 1.964e-02
  upper: 2.123e-02
  bounds: closed
  motion: chaotic
  variable: yb1
  quote: "Namely, the chaotic motion exists in the intervals [1.964, 2.123]×10−2, [3.822, 4.087]×10−2 and [6.688, 6.741]×10−2 at ω=3.15."
  note: "First of three intervals."
- id: "3.3-w3.15-2"
  section: "3.3"
  study: mu
  omega: 3.15
  kind: interval
  lower: 3.822e-02
  upper: 4.087e-02
  bounds: closed
  motion: chaotic
  variable: yb1
  quote: "Namely, the chaotic motion exists in the intervals [1.964, 2.123]×10−2, [3.822, 4.087]×10−2 and [6.688, 6.741]×10−2 at ω=3.15."
  note: "Second of three intervals."
- id: "3.3-w3.15-3"
  section: "3.3"
  study: mu
  omega: 3.15
  kind: interval
  lower: 6.688e-02
  upper: 6.741e-02
  bounds: closed
  motion: chaotic
  variable: yb1
  quote: "Namely, the chaotic motion exists in the intervals [1.964, 2.123]×10−2, [3.822, 4.087]×10−2 and [6.688, 6.741]×10−2 at ω=3.15."
  note: "Third of three intervals: two neighbouring grid values only. Table 3 (4.07-8.67 at omega = 3.15) lists f, 2f, 3f only."
- id: "3.3-g3"
  section: "3.3"
  study: mu
  kind: trend
  quote: "In addition, it is observed that the exchange frequency of periodic, quasi-periodic and chaotic motions decreases."
  note: "Contradiction: the summary of the same section says the exchange frequency strengthens with omega (claim 3.3-g7)."
  testable: true
  how: "the share of neighbouring mu values with different motion labels is smaller at omega = 3.15 than at omega = 1.15"
  hook: {name: across_omega, studies: [mu], omegas: [1.15, 3.15], metric: switch_rate, expect: decreasing}
- id: "3.3-g4"
  section: "3.3"
  study: mu
  kind: trend
  quote: "Under the condition of higher mass ration, the system appears periodic motion earlier with the ... increasing rotational speed."
  note: "Ambiguous; read as: the final periodic stretch that runs to the end of the mu sweep starts at a smaller mu as omega increases. 'ration' = ratio."
  testable: true
  how: "the mu at which the last run of periodic values (up to the end of the sweep) begins decreases from omega = 1.15 through 1.95 to 3.15"
  hook: {name: across_omega, studies: [mu], omegas: [1.15, 1.95, 3.15], metric: periodic_onset_end, expect: decreasing}
- id: "3.3-g5"
  section: "3.3"
  study: mu
  kind: trend
  quote: "Comparing the 3-D frequency spectrums in Figs. 14 and 10, the frequency components have obvious changes, and the amplitude increases with the increasing rotational speed."
  note: "Spectral amplitude read as the mean peak-to-peak amplitude of yb1 over the sweep."
  testable: true
  how: "the mean peak-to-peak amplitude of yb1 over the mu sweep increases from omega = 1.15 through 1.95 to 3.15"
  hook: {name: across_omega, studies: [mu], omegas: [1.15, 1.95, 3.15], metric: amplitude, expect: increasing, dof: yb1}
- id: "3.3-g6"
  section: "3.3"
  study: mu
  kind: trend
  quote: "the region of the chaotic motion relative to the whole mass ratio diminishes"
  note: "With increasing omega (the sentence ends 'with the increase of the rotational speed')."
  testable: true
  how: "the chaotic fraction of the mu sweep decreases from omega = 1.15 through 1.95 to 3.15"
  hook: {name: across_omega, studies: [mu], omegas: [1.15, 1.95, 3.15], metric: chaotic_fraction, expect: decreasing}
- id: "3.3-g7"
  section: "3.3"
  study: mu
  kind: trend
  quote: "but the exchange frequency of the motions strengthen with the increase of the rotational speed."
  note: "Contradicts 3.3-g3 (exchange frequency decreases). Both are encoded; at most one can agree."
  testable: true
  how: "the share of neighbouring mu values with different motion labels increases from omega = 1.15 through 1.95 to 3.15"
  hook: {name: across_omega, studies: [mu], omegas: [1.15, 1.95, 3.15], metric: switch_rate, expect: increasing}
- id: "3.3-g8"
  section: "3.3"
  study: mu
  kind: trend
  quote: "At low value of μ, the rotational speed has an important effect on the dynamic response."
  note: "Read as: motion labels differ between the three omegas more often in the lower half of the mu sweep than in the upper half (grids aligned by nearest value)."
  testable: true
  how: "the fraction of mu grid values whose labels differ between omega = 1.15, 1.95 and 3.15 is larger in the lower half of the sweep than in the upper half"
  hook: {name: omega_sensitivity, studies: [mu], omegas: [1.15, 1.95, 3.15], expect: lower_higher}
- id: "3.3-g9"
  section: "3.3"
  study: mu
  kind: trend
  lower: 7.484e-02
  upper: 9.0e-02
  quote: "By further increase in mass ratio no significant changes occur, and the simple periodic-1 motion of the beam."
  note: "The region is not printed. Read as the top of the sweep above every chaotic interval the paper names at any omega (chaos to 7.431e-2 at omega = 1.15): from 7.484e-2 (the next grid value, 141 steps) to the end. At omega = 1.95 the text itself has periodic-9 at 8.758e-2 there."
  testable: true
  how: "at every omega at least 80 % of the mu values in [7.484, 9.0]e-2 are period-1"
  hook: {name: region_motion, studies: [mu], motion: period-1}

# ------------------------------------------------------------------ 3.4 fp, omega = 1.95 (Fig. 15, y2 and yb1)
- id: "3.4-w1.95-1"
  section: "3.4"
  study: fp
  omega: 1.95
  kind: interval
  lower: 0.5e-02
  upper: 0.926e-02
  bounds: closed
  motion: period-1
  exceptions: [0.5e-02, 0.547e-02, 0.757e-02]
  variable: both
  quote: "In the interval [0.5, 0.926]×10−2, the coupled system displays periodic-1 motion, expect for a few points where the periodic-8 motion at fp=0.5×10−2 and quasi-periotic motion at fp=0.547×10−2 and fp=0.757×10−2 are presented."
  note: "0.5e-2 is the sweep's start label, off the 0.042076e-2 grid (0.505e-2 = 12 steps). Without the three named exceptions the paper's own description would give 8 of 11 grid values period-1 (73 %), so they are left out."
- id: "3.4-w1.95-2"
  section: "3.4"
  study: fp
  omega: 1.95
  kind: point
  lower: 0.5e-02
  upper: 0.5e-02
  motion: period-8
  variable: both
  quote: "the periodic-8 motion at fp=0.5×10−2"
  note: "0.5e-2 is off the grid: compared with the first grid value (0.505e-2)."
- id: "3.4-w1.95-3"
  section: "3.4"
  study: fp
  omega: 1.95
  kind: point
  lower: 0.547e-02
  upper: 0.547e-02
  motion: quasi-periodic
  variable: both
  quote: "quasi-periotic motion at fp=0.547×10−2 and fp=0.757×10−2"
- id: "3.4-w1.95-4"
  section: "3.4"
  study: fp
  omega: 1.95
  kind: point
  lower: 0.757e-02
  upper: 0.757e-02
  motion: quasi-periodic
  variable: both
  quote: "quasi-periotic motion at fp=0.547×10−2 and fp=0.757×10−2"
- id: "3.4-w1.95-5"
  section: "3.4"
  study: fp
  omega: 1.95
  kind: point
  lower: 0.926e-02
  upper: 0.926e-02
  motion: period-1
  quote: "The related dynamic responses of the coupled system at fp=0.926×102 are illustrated in Fig. 16, which demonstrates that the coupled system is in a periodic-1 motion at this excitation amplitude."
  note: "Typo: 'fp=0.926×10²' should read ×10⁻² (Fig. 16's caption prints 0.926×10−2). The caption says only 'Period motion'."
- id: "3.4-w1.95-6"
  section: "3.4"
  study: fp
  omega: 1.95
  kind: interval
  lower: 0.968e-02
  upper: 1.136e-02
  bounds: closed
  motion: period-3
  variable: both
  quote: "As the excitation amplitude is increased, the motion of the coupled system is the periodic-3 in the range of [0.968, ... 1.136]×10−2."
  note: "Table 4 (0.673-1.431 at omega = 1.95) lists f, 2f, 3f only, no f/3."
- id: "3.4-w1.95-7"
  section: "3.4"
  study: fp
  omega: 1.95
  kind: interval
  lower: 1.136e-02
  upper: 1.557e-02
  bounds: open
  motion: [period-6, quasi-periodic]
  variable: both
  quote: "Further increase of the excitation amplitude results in different types motion including periodic-6, quasi-periodic, and the responses repeatedly jump from one to the other at 1.136×10−2 < fp < 1.557×10−2."
- id: "3.4-w1.95-8"
  section: "3.4"
  study: fp
  omega: 1.95
  kind: point
  lower: 1.388e-02
  upper: 1.388e-02
  motion: quasi-periodic
  quote: "The waveform, frequency, phase diagram and Poincaré map of the CVBVS at fp=1.388×10−2 are displayed in Fig. 17, which demonstrates the coupled system undergoes quasiperiodic motion."
  note: "Fig. 17."
- id: "3.4-w1.95-9"
  section: "3.4"
  study: fp
  omega: 1.95
  kind: interval
  lower: 1.599e-02
  upper: 1.683e-02
  bounds: closed
  motion: chaotic
  variable: both
  quote: "Increasing the excitation amplitude even further, the motion of the CVBVS shows chaotic characteristic in the interval [1.599, 1.683]×10−2"
  note: "1.557 <= fp < 1.599 (one grid step) not described."
- id: "3.4-w1.95-10"
  section: "3.4"
  study: fp
  omega: 1.95
  kind: interval
  lower: 1.725e-02
  upper: 1.809e-02
  bounds: closed
  motion: periodic
  variable: both
  quote: "after a narrow periodic motion in the range of [1.725, 1.809]×10−2"
  note: "Period not stated: any period-k matches."
- id: "3.4-w1.95-11"
  section: "3.4"
  study: fp
  omega: 1.95
  kind: interval
  lower: 1.809e-02
  upper: 2.062e-02
  bounds: open
  motion: chaotic
  variable: both
  quote: "the motion of the CVBVS returns ... to chaotic response."
  note: "Bounds not printed: implied by the neighbouring intervals (after [1.725, 1.809], before [2.062, 2.482]); encoded as open. The caption of Fig. 19 and Table 4 sit inside the sentence in the extraction."
- id: "3.4-w1.95-12"
  section: "3.4"
  study: fp
  omega: 1.95
  kind: interval
  lower: 2.062e-02
  upper: 2.482e-02
  bounds: closed
  motion: period-1
  exceptions: [2.146e-02]
  variable: both
  quote: "In the interval [2.062, 2.482]×10−2, the periodic-1 motion is observed, expect a point where it is periodic-4 motion at fp=2.146×10−2."
- id: "3.4-w1.95-13"
  section: "3.4"
  study: fp
  omega: 1.95
  kind: point
  lower: 2.146e-02
  upper: 2.146e-02
  motion: period-4
  variable: both
  quote: "expect a point where it is periodic-4 motion at fp=2.146×10−2."
- id: "3.4-w1.95-14"
  section: "3.4"
  study: fp
  omega: 1.95
  kind: trend
  lower: 2.062e-02
  upper: 3.366e-02
  quote: "By further increasing the excitation amplitude, the response amplitude increases and the system displays chaotic characteristic"
  note: "The region is read as the period-1 interval [2.062, 2.482] and the chaotic interval [2.525, 3.366] that follows."
  testable: true
  how: "at omega = 1.95 the peak-to-peak amplitudes of y2 and yb1 increase with fp over [2.062, 3.366]e-2 (Spearman rho >= 0.5)"
  hook: {name: along_parameter, studies: [fp], omegas: [1.95], expect: increasing, dofs: [y2, yb1]}
- id: "3.4-w1.95-15"
  section: "3.4"
  study: fp
  omega: 1.95
  kind: interval
  lower: 2.525e-02
  upper: 3.366e-02
  bounds: closed
  motion: chaotic
  exceptions: [2.945e-02]
  variable: both
  quote: "the system displays chaotic characteristic in the range of [2.525, 3.366]×10−2, expect a point where the system becomes periodic motion at fp=2.945×10−2."
  note: "Table 4 (2.525-3.45 at omega = 1.95) lists period-2 components (f/2, 3f/2, ...), no continuous spectrum."
- id: "3.4-w1.95-16"
  section: "3.4"
  study: fp
  omega: 1.95
  kind: point
  lower: 2.945e-02
  upper: 2.945e-02
  motion: periodic
  variable: both
  quote: "expect a point where the system becomes periodic motion at fp=2.945×10−2."
  note: "Period not stated: any period-k matches."
- id: "3.4-w1.95-17"
  section: "3.4"
  study: fp
  omega: 1.95
  kind: interval
  lower: 3.366e-02
  upper: 4.081e-02
  bounds: half-open
  open_end: lower
  motion: period-1
  variable: both
  quote: "Beyond that, the motion of the coupled system returns to periodic-1 and maintains that until fp=4.081×10−2."
  note: "Lower bound implied: after the chaotic interval ending at 3.366e-2."
- id: "3.4-w1.95-18"
  section: "3.4"
  study: fp
  omega: 1.95
  kind: point
  lower: 2.609e-02
  upper: 2.609e-02
  motion: chaotic
  quote: "The related dynamic responses of the CVBVS at fp=2.609×10−2 are shown in Fig. 18. From the figures, it is found that the system presents chaotic motion."
  note: "Fig. 18."
- id: "3.4-w1.95-19"
  section: "3.4"
  study: fp
  omega: 1.95
  kind: interval
  lower: 4.123e-02
  upper: 5.386e-02
  bounds: closed
  motion: quasi-periodic
  variable: both
  quote: "In the interval [4.123, 5.386]×10−2, the quasi-periodic motion is the predominate response."
  note: "'predominate' = predominant; period-2 and period-3 also occur there (claim 3.4-w1.95-20)."
- id: "3.4-w1.95-20"
  section: "3.4"
  study: fp
  omega: 1.95
  kind: interval
  lower: 4.123e-02
  upper: 5.386e-02
  bounds: closed
  motion: [quasi-periodic, period-2, period-3]
  variable: both
  quote: "In addition, periodic-2 motion and periodic-3 motion are observed, and the motions frequency change from one to the other."
  note: "Same interval as 3.4-w1.95-19, encoded as a list (quasi-periodic with period-2 and period-3)."
- id: "3.4-w1.95-21"
  section: "3.4"
  study: fp
  omega: 1.95
  kind: interval
  lower: 5.386e-02
  upper: 5.7e-02
  bounds: half-open
  open_end: lower
  motion: period-1
  variable: both
  quote: "Further increase of the excitation amplitude, the system returns to periodic-1 motion."
  note: "One-sided and unprinted: after 5.386e-2 up to the sweep's end label 5.7e-2 (off the grid; the pipeline's last value is 5.680e-2)."

# ------------------------------------------------------------------ 3.4 fp, omega = 1.15 and 3.15 (Fig. 19)
- id: "3.4-g1"
  section: "3.4"
  study: fp
  kind: trend
  quote: "At the first glance, it is seen that the coupled system presents a simple dynamic characteristics at ω=1.15 and ω=3.15."
  note: "Simple compared with omega = 1.95 (Fig. 15), read as fewer changes of motion along the sweep. The detailed description that follows (chaos over [2.945, 4.208] at 1.15) is hardly 'simple'."
  testable: true
  how: "the share of neighbouring fp values with different motion labels is larger at omega = 1.95 than at omega = 1.15 and 3.15"
  hook: {name: across_omega, studies: [fp], omegas: [1.15, 1.95, 3.15], metric: switch_rate, expect: max_at, at: 1.95}
- id: "3.4-g2"
  section: "3.4"
  study: general
  kind: general
  quote: "when the rotational speed is low the second order resonance frequency (about ω=1.95)"
  testable: false
  why_not: "A statement about the linearised model's natural frequencies, not about bifurcation data. With Table 1 the natural frequencies in tau units are about 11.2, 89.9, 269 and 288 (REPRODUCTION-NOTES), nowhere near 1.95; to be reported from the model, not judged here."
- id: "3.4-w1.15-1"
  section: "3.4"
  study: fp
  omega: 1.15
  kind: interval
  lower: 0.5e-02
  upper: 2.483e-02
  bounds: closed
  motion: period-1
  quote: "In Fig. 19 (a1), when the rotational speed is low the second order resonance frequency (about ω=1.95), the coupled system shows periodic-1 motion in the interval [0.5, 2.483]×10−2."
  note: "2.483 and 2.482 (Sec. 3.4 at omega = 1.95) are the same grid value (59 steps). Variable not stated for Fig. 19 (probably yb1)."
- id: "3.4-w1.15-2"
  section: "3.4"
  study: fp
  omega: 1.15
  kind: interval
  lower: 2.525e-02
  upper: 2.945e-02
  bounds: open
  motion: [periodic, quasi-periodic, chaotic]
  quote: "it can be clearly found that the periodic motion, quasi-periodic motion and chaotic motion exist, and the motions frequently change from one to the other at 2.525×10−2 < fp < 2.945×10−2."
- id: "3.4-w1.15-3"
  section: "3.4"
  study: fp
  omega: 1.15
  kind: interval
  lower: 2.945e-02
  upper: 4.208e-02
  bounds: closed
  motion: chaotic
  quote: "Beyond that, the system turns into chaotic motion in the range of [2.945, 4.208]×10−2."
- id: "3.4-w1.15-4"
  section: "3.4"
  study: fp
  omega: 1.15
  kind: interval
  lower: 4.25e-02
  upper: 4.418e-02
  bounds: closed
  motion: quasi-periodic
  quote: "after a narrow interval [4.25, 4.418]×10−2 where the coupled system displays predominantly quasi-periodic motion"
  note: "4.418e-2 also opens the period-1 interval 3.4-w1.15-5."
- id: "3.4-w1.15-5"
  section: "3.4"
  study: fp
  omega: 1.15
  kind: interval
  lower: 4.418e-02
  upper: 4.965e-02
  bounds: closed
  motion: period-1
  quote: "the motion of the CVBVS becomes periodic-1 motion in the range of [4.418, 4.965]×10−2."
- id: "3.4-w1.15-6"
  section: "3.4"
  study: fp
  omega: 1.15
  kind: interval
  lower: 4.965e-02
  upper: 5.7e-02
  bounds: half-open
  open_end: lower
  motion: [chaotic, quasi-periodic, period-1, period-3]
  quote: "When fp > 4.965×10−2, the system exhibits different types of motions, such as chaotic motion, quasi-periodic motion, periodic-1 motion and periodic-3 motion."
  note: "One-sided; the upper bound is the sweep's end label 5.7e-2."
- id: "3.4-w3.15-1"
  section: "3.4"
  study: fp
  omega: 3.15
  kind: interval
  lower: 0.5e-02
  upper: 1.893e-02
  bounds: closed
  motion: period-1
  exceptions: [0.968e-02, 1.01e-02]
  quote: "In Fig. 19 (a2), in the range of [0.5, 1.893]×10−2, the coupled system shows a simple periodic-1 motion followed by a periodic-3 motion at fp=0.968×10−2 and quasi-periodic motion at fp=1.01×10−2."
  note: "'followed by' although both points lie inside the interval: read as period-1 with two exceptions (point claims 3.4-w3.15-2 and -3)."
- id: "3.4-w3.15-2"
  section: "3.4"
  study: fp
  omega: 3.15
  kind: point
  lower: 0.968e-02
  upper: 0.968e-02
  motion: period-3
  quote: "followed by a periodic-3 motion at fp=0.968×10−2 and quasi-periodic motion at fp=1.01×10−2."
- id: "3.4-w3.15-3"
  section: "3.4"
  study: fp
  omega: 3.15
  kind: point
  lower: 1.01e-02
  upper: 1.01e-02
  motion: quasi-periodic
  quote: "followed by a periodic-3 motion at fp=0.968×10−2 and quasi-periodic motion at fp=1.01×10−2."
- id: "3.4-w3.15-4"
  section: "3.4"
  study: fp
  omega: 3.15
  kind: interval
  lower: 1.935e-02
  upper: 3.029e-02
  bounds: closed
  motion: [period-1, quasi-periodic]
  quote: "As the excitation amplitude is increased further, the coupled system follows the periodic-1 motion route to quasi-periodic motion in the internal [1.935, 3.029]×10−2"
  note: "'internal' = interval. 'Route' read as period-1 giving way to quasi-periodic: encoded as a list. The exception the sentence names, fp = 4.754e-2, lies outside this interval (claim 3.4-w3.15-5). 3.029 < fp <= 3.715 not described."
- id: "3.4-w3.15-5"
  section: "3.4"
  study: fp
  omega: 3.15
  kind: point
  lower: 4.754e-02
  upper: 4.754e-02
  motion: period-5
  quote: "expect a point where the motion is periodic-5 at fp=4.754×10−2."
  note: "Typo or misplaced: named as the exception inside [1.935, 3.029]e-2, which does not contain it; 4.754e-2 (113 steps) is on the grid but lies where the text says the system 'only exhibits periodic-1 motion' (after 4.46e-2). No on-grid value inside [1.935, 3.029] reads like it. Encoded as printed."
- id: "3.4-w3.15-6"
  section: "3.4"
  study: fp
  omega: 3.15
  kind: interval
  lower: 3.715e-02
  upper: 4.46e-02
  bounds: open
  motion: chaotic
  quote: "Increasing the excitation amplitude causes the system to display predominantly chaotic behavior at 3.715×10−2 < fp < 4.46×10−2."
  note: "3.715e-2 is off the fp grid (88.29 steps; maybe 3.703 or 3.745, or copied from Table 3 where 3.715 is a mu boundary). Table 4 (3.0-4.544 at omega = 3.15) agrees: continuous frequency."
- id: "3.4-w3.15-7"
  section: "3.4"
  study: fp
  omega: 3.15
  kind: interval
  lower: 4.46e-02
  upper: 5.7e-02
  bounds: half-open
  open_end: lower
  motion: period-1
  quote: "The coupled system only exhibits periodic-1 motion, and the system experiences different jump discontinuous phenomena."
  note: "Interval not printed: read as after the chaotic interval (3.715, 4.46) to the sweep's end label 5.7e-2 (Table 4: 4.544-5.7, f, 2f, 3f). Contradicts the periodic-5 point at 4.754e-2 (claim 3.4-w3.15-5)."
- id: "3.4-w3.15-8"
  section: "3.4"
  study: fp
  omega: 3.15
  kind: trend
  lower: 4.46e-02
  upper: 5.7e-02
  quote: "the system experiences different jump discontinuous phenomena."
  note: "Region as 3.4-w3.15-7; a jump = relative change >= 30 % of the yb1 amplitude between neighbouring grid values."
  testable: true
  how: "at omega = 3.15 the peak-to-peak amplitude of yb1 changes by at least 30 % between two neighbouring fp values in [4.46, 5.7]e-2"
  hook: {name: jump, studies: [fp], omegas: [3.15], dof: yb1}
- id: "3.4-g3"
  section: "3.4"
  study: fp
  kind: general
  quote: "depending on the system parameters, the CVBVS displays different types of motions with fp as control parameter."
  testable: true
  how: "at each omega the fp sweep contains at least three different motion labels"
  hook: {name: types_present, studies: [fp], min_distinct: 3, per: dataset}
- id: "3.4-g4"
  section: "3.4"
  study: fp
  kind: trend
  quote: "The chaotic region relative to the whole range of excitation amplitude decreases"
  note: "With increasing omega (the sentence ends 'with the increasing rotational speed')."
  testable: true
  how: "the chaotic fraction of the fp sweep decreases from omega = 1.15 through 1.95 to 3.15"
  hook: {name: across_omega, studies: [fp], omegas: [1.15, 1.95, 3.15], metric: chaotic_fraction, expect: decreasing}
- id: "3.4-g5"
  section: "3.4"
  study: fp
  kind: trend
  quote: "but the extent of the chaotic motion strength with the increasing rotational speed."
  note: "'strength' = strengthens; 'extent' read as the mean peak-to-peak amplitude of yb1 over the chaotic values."
  testable: true
  how: "the mean peak-to-peak amplitude of yb1 over the chaotic fp values increases from omega = 1.15 through 1.95 to 3.15"
  hook: {name: across_omega, studies: [fp], omegas: [1.15, 1.95, 3.15], metric: chaotic_amplitude, expect: increasing, dof: yb1}
- id: "3.4-g6"
  section: "3.4"
  study: fp
  kind: trend
  quote: "Moreover, as the rotational speed closes to second order natural frequency, the dynamic behaviors of coupled system becomes more complex, and the periodic motion, quasi-periodic motion and chaotic motion more frequently exchange (Table 5)."
  note: "'Second order natural frequency' read as omega = 1.95 (Sec. 3.4's 'second order resonance frequency (about ω=1.95)'). '(Table 5)' belongs to Sec. 3.5."
  testable: true
  how: "the share of neighbouring fp values with different motion labels is largest at omega = 1.95 of the three speeds"
  hook: {name: across_omega, studies: [fp], omegas: [1.15, 1.95, 3.15], metric: switch_rate, expect: max_at, at: 1.95}

# ------------------------------------------------------------------ 3.5 dx, omega = 1.95 (Fig. 20)
- id: "3.5-g1"
  section: "3.5"
  study: dx
  kind: trend
  quote: "It can be observed that the figures are symmetric base on the center of ... bridge."
  note: "Holds by construction if the exciter sits at midspan and only the vehicle moves (option dx_moves): then dx and -dx are mirror images of one system. Only [-0.5, 0] is discussed."
  testable: true
  how: "at each omega at least 80 % of the pairs (dx, -dx) on the grid carry the same motion label"
  hook: {name: symmetry, studies: [dx]}
- id: "3.5-w1.95-1"
  section: "3.5"
  study: dx
  omega: 1.95
  kind: interval
  lower: -0.5
  upper: -0.375
  bounds: closed
  motion: period-1
  quote: "For away from the center of beam, it can be seen that the coupled system presents periodic-1 motion in the interval [−0.5, −0.375], and only one point is shown in the bifurcation diagram for every position."
  note: "Variable not stated for Fig. 20. Table 5 puts the boundary at -0.383 (f, 2f, 3f, 4f below it)."
- id: "3.5-w1.95-2"
  section: "3.5"
  study: dx
  omega: 1.95
  kind: interval
  lower: -0.367
  upper: -0.258
  bounds: closed
  motion: [quasi-periodic, chaotic]
  quote: "As the distance is decreased between the vehicle and excitation, the quasiperiodic and chaotic responses are observed in the interval [−0.367, −0.258]."
- id: "3.5-w1.95-3"
  section: "3.5"
  study: dx
  omega: 1.95
  kind: point
  lower: -0.367
  upper: -0.367
  motion: quasi-periodic
  quote: "Fig. 21 presents the quasi-periodic motion at Δx=−0.367 via waveform, frequency, phase diagram and Poincaré map."
  note: "Fig. 21."
- id: "3.5-w1.95-4"
  section: "3.5"
  study: dx
  omega: 1.95
  kind: interval
  lower: -0.25
  upper: -0.183
  bounds: open
  motion: [period-3, period-7, quasi-periodic]
  quote: "Decreasing the distance sequentially, the coupled system shows different types dynamic responses, namely periodic-3 motion, periodic-7 motion and quasi-periodic motion, which frequently change from one to the other at −0.25 < Δx < −0.183."
- id: "3.5-w1.95-5"
  section: "3.5"
  study: dx
  omega: 1.95
  kind: interval
  lower: -0.183
  upper: -0.133
  bounds: closed
  motion: chaotic
  quote: "And then the motion of the system is replaced by chaotic with large amplitude in a narrow range of [−0.183, −0.133]."
  note: "Also claimed: large amplitude (not encoded)."
- id: "3.5-w1.95-6"
  section: "3.5"
  study: dx
  omega: 1.95
  kind: interval
  lower: -0.125
  upper: -0.1
  bounds: closed
  motion: period-3
  quote: "As the distance is decreased further, the motion becomes periodic-3 in the interval [−0.125, −0.1]."
- id: "3.5-w1.95-7"
  section: "3.5"
  study: dx
  omega: 1.95
  kind: point
  lower: -0.117
  upper: -0.117
  motion: period-3
  quote: "A simple periodic-3 motion is observed at Δx=−0.117 in Fig. 22."
  note: "Fig. 22."
- id: "3.5-w1.95-8"
  section: "3.5"
  study: dx
  omega: 1.95
  kind: interval
  lower: -0.092
  upper: -0.033
  bounds: open
  motion: [quasi-periodic, chaotic]
  quote: "Beyond that, the coupled system follows the quasi-periodic motion route to chaotic motion at −0.092 < Δx < −0.033."
  note: "'Route' (quasi-periodic, then chaotic) encoded as a list; the order is not checked."
- id: "3.5-w1.95-9"
  section: "3.5"
  study: dx
  omega: 1.95
  kind: interval
  lower: -0.025
  upper: 0.0
  bounds: closed
  motion: periodic
  quote: "Furthermore, the CVBVS exhibits a dominated periodic motion in the interval [−0.025, 0] followed by a quasi-periodic motion at Δx=0."
  note: "Contradiction: dx = 0 closes this periodic interval and is also called quasi-periodic (claim 3.5-w1.95-10). Period not stated: any period-k matches. Four grid values (-3/120 ... 0)."
- id: "3.5-w1.95-10"
  section: "3.5"
  study: dx
  omega: 1.95
  kind: point
  lower: 0.0
  upper: 0.0
  motion: quasi-periodic
  quote: "followed by a quasi-periodic motion at Δx=0."
  note: "Contradiction: dx = 0 is also the closed end of the periodic interval [-0.025, 0] (claim 3.5-w1.95-9)."
- id: "3.5-w1.95-11"
  section: "3.5"
  study: dx
  omega: 1.95
  kind: point
  lower: -0.083
  upper: -0.083
  motion: chaotic
  quote: "In Fig. 23, the related dynamic responses of the CVBVS at Δx=−0.083 are demonstrated. It can be found that the coupled system presents typical chaotic motion."
  note: "Fig. 23 (inside the quasi-periodic-to-chaotic interval (-0.092, -0.033))."

# ------------------------------------------------------------------ 3.5 dx, omega = 1.07 and 2.98 (Fig. 24)
- id: "3.5-g2"
  section: "3.5"
  study: dx
  kind: trend
  lower: -0.5
  upper: 0.0
  quote: "The amplitudes jump discontinuity and the alternation among periodic motion, quasi-periodic motion and chaotic motion are more frequent."
  note: "Ambiguous: 'more frequent' than at omega = 1.95, or than in the previous studies ('By comparing the previous analysis result'). Read, like the rest of the paragraph, as increasing with omega (1.07, 1.95, 2.98). This claim: the alternation of motions; the jumps are 3.5-g3."
  testable: true
  how: "on [-0.5, 0] the share of neighbouring dx values with different motion labels increases from omega = 1.07 through 1.95 to 2.98"
  hook: {name: across_omega, studies: [dx], omegas: [1.07, 1.95, 2.98], metric: switch_rate, expect: increasing}
- id: "3.5-g3"
  section: "3.5"
  study: dx
  kind: trend
  lower: -0.5
  upper: 0.0
  quote: "The amplitudes jump discontinuity and the alternation among periodic motion, quasi-periodic motion and chaotic motion are more frequent."
  note: "The jump part of the sentence: the share of neighbouring dx values whose yb1 amplitudes differ by >= 30 %, read as increasing with omega (see 3.5-g2)."
  testable: true
  how: "on [-0.5, 0] the share of neighbouring dx values with a relative yb1 amplitude jump >= 30 % increases from omega = 1.07 through 1.95 to 2.98"
  hook: {name: across_omega, studies: [dx], omegas: [1.07, 1.95, 2.98], metric: jump_rate, expect: increasing, dof: yb1}
- id: "3.5-g4"
  section: "3.5"
  study: dx
  kind: trend
  lower: -0.5
  upper: 0.0
  quote: "And the appearance of the chaotic characteristic occurs earlier"
  note: "'Earlier' along the discussed direction, from dx = -0.5 towards 0 (decreasing distance): the first chaotic dx is more negative at higher omega. Table 5 lists no broadband components at omega = 2.98 at all."
  testable: true
  how: "on [-0.5, 0] the first dx labelled chaotic moves towards -0.5 from omega = 1.07 through 1.95 to 2.98"
  hook: {name: across_omega, studies: [dx], omegas: [1.07, 1.95, 2.98], metric: first_chaotic, expect: decreasing}
- id: "3.5-g5"
  section: "3.5"
  study: dx
  kind: trend
  lower: -0.5
  upper: 0.0
  quote: "the chaotic region relative to the whole range of Δx increases"
  note: "With increasing omega. Table 5 lists no broadband components at omega = 2.98 (internal inconsistency)."
  testable: true
  how: "on [-0.5, 0] the chaotic fraction increases from omega = 1.07 through 1.95 to 2.98"
  hook: {name: across_omega, studies: [dx], omegas: [1.07, 1.95, 2.98], metric: chaotic_fraction, expect: increasing}
- id: "3.5-g6"
  section: "3.5"
  study: dx
  kind: trend
  lower: -0.5
  upper: 0.0
  quote: "and the ... amplitude of chaotic motion strengthens with the increasing rotational speed."
  note: "The caption of Fig. 23 and Fig. 24 sit inside the sentence. Amplitude = mean peak-to-peak of yb1 over the chaotic values."
  testable: true
  how: "on [-0.5, 0] the mean peak-to-peak amplitude of yb1 over the chaotic dx values increases from omega = 1.07 through 1.95 to 2.98"
  hook: {name: across_omega, studies: [dx], omegas: [1.07, 1.95, 2.98], metric: chaotic_amplitude, expect: increasing, dof: yb1}

# ------------------------------------------------------------------ 4 Conclusions
- id: "conclusions-1"
  section: "4"
  study: general
  kind: general
  quote: "For the coupled system, the jump discontinuous phenomenon, periodic motion, quasi-periodic motion and chaotic behavior are exhibited"
  testable: true
  how: "each of the four studies (any omega) contains periodic, quasi-periodic and chaotic values"
  hook: {name: types_present, studies: [kbN, mu, fp, dx], types: [periodic, quasi-periodic, chaotic]}
- id: "conclusions-2"
  section: "4"
  study: general
  kind: general
  quote: "and the complex vibration and periodic vibration exchange alternately."
  testable: true
  how: "in each study some sweep changes at least twice between periodic and non-periodic labels"
  hook: {name: alternation, studies: [kbN, mu, fp, dx], min_changes: 2}
- id: "conclusions-3"
  section: "4"
  study: general
  kind: trend
  quote: "Furthermore, it can be concluded that when the system is near the two times the critical speed, the bifurcation diagrams and 3-D frequency spectrums show more complex dynamic behaviors involving wide variety of motions."
  note: "'Two times the critical speed' is not defined; read as omega = 1.95, which every study uses and Sec. 3.4 calls the second order resonance."
  testable: true
  how: "in each study the number of different motion labels is largest at omega = 1.95"
  hook: {name: across_omega, studies: [kbN, mu, fp, dx], metric: n_types, expect: max_at, at: 1.95}
- id: "conclusions-4"
  section: "4"
  study: general
  kind: general
  quote: "In addition, the path to periodic motion through quasi-periodic motion or chaotic motion is observed."
  testable: true
  how: "some sweep passes directly from a quasi-periodic or chaotic value to a periodic one"
  hook: {name: transition, studies: [kbN, mu, fp, dx], from_types: [quasi-periodic, chaotic], to_types: [periodic]}
- id: "conclusions-5"
  section: "4"
  study: general
  kind: trend
  quote: "Under the low value of nonlinear support stiffness and mass ratio, the higher order bifurcations increase"
  note: "As 3.2-g5, for kbN and mu."
  testable: true
  how: "for kbN and mu at each omega the fraction of non-period-1 values is larger in the lower half of the sweep"
  hook: {name: halves, studies: [kbN, mu], metric: complex_fraction, expect: lower_higher}
- id: "conclusions-6"
  section: "4"
  study: general
  kind: trend
  quote: "the jump discontinuous phenomenon, periodic, quasi-periodic and chaotic motions frequently exchange."
  note: "At low kbN and mu (as 3.2-g6)."
  testable: true
  how: "for kbN and mu at each omega the share of neighbouring values with different labels is larger in the lower half of the sweep"
  hook: {name: halves, studies: [kbN, mu], metric: switch_rate, expect: lower_higher}
- id: "conclusions-7"
  section: "4"
  study: general
  kind: trend
  quote: "With the increasing of control parameters (kbN and μ), the vibration amplitudes decrease"
  testable: true
  how: "for kbN and mu at each omega the peak-to-peak amplitudes of y2 and yb1 decrease with the parameter (Spearman rho <= -0.5)"
  hook: {name: along_parameter, studies: [kbN, mu], expect: decreasing, dofs: [y2, yb1]}
- id: "conclusions-8"
  section: "4"
  study: general
  kind: trend
  quote: "and the complex dynamic characteristics vanish gradually."
  note: "Same test as conclusions-5."
  testable: true
  how: "for kbN and mu at each omega the fraction of non-period-1 values is smaller in the upper half of the sweep"
  hook: {name: halves, studies: [kbN, mu], metric: complex_fraction, expect: lower_higher}
- id: "conclusions-9"
  section: "4"
  study: general
  kind: trend
  quote: "In addition, the chaotic behavior lags, and the jump discontinuity weakens with increasing rotational speed."
  note: "This claim: the lag of chaos, for kbN and mu; the jump part is conclusions-10."
  testable: true
  how: "for kbN and mu the smallest parameter value labelled chaotic increases with omega"
  hook: {name: across_omega, studies: [kbN, mu], metric: first_chaotic, expect: increasing}
- id: "conclusions-10"
  section: "4"
  study: general
  kind: trend
  quote: "the jump discontinuity weakens with increasing rotational speed."
  testable: true
  how: "for kbN and mu the largest relative yb1 amplitude jump between neighbouring values decreases with omega"
  hook: {name: across_omega, studies: [kbN, mu], metric: max_jump, expect: decreasing, dof: yb1}
- id: "conclusions-11"
  section: "4"
  study: general
  kind: trend
  quote: "The region of the chaotic motion relative to the whole control parameters diminishes"
  note: "For kbN and mu, with increasing omega."
  testable: true
  how: "for kbN and mu the chaotic fraction of the sweep decreases with omega"
  hook: {name: across_omega, studies: [kbN, mu], metric: chaotic_fraction, expect: decreasing}
- id: "conclusions-12"
  section: "4"
  study: general
  kind: trend
  quote: "but the exchange frequency of the motions strengthens with the increasing of the rotational speed."
  note: "For kbN and mu. Sec. 3.3 also says the opposite (3.3-g3)."
  testable: true
  how: "for kbN and mu the share of neighbouring values with different labels increases with omega"
  hook: {name: across_omega, studies: [kbN, mu], metric: switch_rate, expect: increasing}
- id: "conclusions-13"
  section: "4"
  study: fp
  kind: trend
  quote: "As mentioned above, with increasing excitation amplitude and decreasing distance, the CVBVS is prone to involve periodic motion, quasi-periodic response and chaotic behavior"
  note: "The excitation-amplitude half of the sentence; the distance half is conclusions-14."
  testable: true
  how: "at each omega the fraction of non-period-1 values is larger in the upper half of the fp sweep"
  hook: {name: halves, studies: [fp], metric: complex_fraction, expect: upper_higher}
- id: "conclusions-14"
  section: "4"
  study: dx
  kind: trend
  lower: -0.5
  upper: 0.0
  quote: "As mentioned above, with increasing excitation amplitude and decreasing distance, the CVBVS is prone to involve periodic motion, quasi-periodic response and chaotic behavior"
  note: "The distance half: on [-0.5, 0] decreasing distance |dx| is the upper half (dx near 0)."
  testable: true
  how: "at each omega the fraction of non-period-1 values is larger on [-0.25, 0] than on [-0.5, -0.25]"
  hook: {name: halves, studies: [dx], metric: complex_fraction, expect: upper_higher}
- id: "conclusions-15"
  section: "4"
  study: general
  kind: trend
  quote: "and the extent of chaotic motion strengths with the increase rotational speed."
  note: "For fp and dx (Secs. 3.4 and 3.5); 'strengths' = strengthens. dx on [-0.5, 0] would need a region; the whole sweep is used here (symmetric)."
  testable: true
  how: "for fp and dx the mean peak-to-peak amplitude of yb1 over the chaotic values increases with omega"
  hook: {name: across_omega, studies: [fp, dx], metric: chaotic_amplitude, expect: increasing, dof: yb1}
- id: "conclusions-16"
  section: "4"
  study: fp
  kind: trend
  quote: "In addition, the chaotic region relative to the whole range of excitation amplitude decreases"
  note: "With increasing omega (as 3.4-g4)."
  testable: true
  how: "the chaotic fraction of the fp sweep decreases with omega"
  hook: {name: across_omega, studies: [fp], metric: chaotic_fraction, expect: decreasing}
- id: "conclusions-17"
  section: "4"
  study: dx
  kind: trend
  lower: -0.5
  upper: 0.0
  quote: "but the decreasing distance has a contrary effect of the excitation amplitude for the chaotic region."
  note: "Read with Sec. 3.5 (3.5-g5): for dx the chaotic fraction increases with omega, contrary to fp."
  testable: true
  how: "on [-0.5, 0] the chaotic fraction of the dx sweep increases with omega"
  hook: {name: across_omega, studies: [dx], metric: chaotic_fraction, expect: increasing}
