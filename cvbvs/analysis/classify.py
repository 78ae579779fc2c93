"""Motion type from stroboscopic (Poincare) samples, for any forced system.

Input: the Poincare samples x_i (one per forcing period, i = 0..N-1; one or several columns,
e.g. displacement and velocity of a few coordinates), optionally the attractor's size per
column, the integration status, the largest Lyapunov exponent per forcing period and the
spectrum of the dense record.  Output: a :class:`Classification` holding the label and the
evidence behind it.

Distances.  Each column j is divided by its scale s_j (the attractor's size: the range of the
dense record of that column when given -- ``dense`` or ``scale`` --, else the larger of the
range and the RMS value of the samples themselves), and the distance between two samples is
the largest scaled difference over the columns.  A scale is raised to at least ``scale_floor``
[1e-6] times the largest one, so that a coordinate the motion barely excites cannot turn
round-off into a "non-periodic" verdict.  Columns that are entirely NaN (the padding of a
convergence study) are dropped.

Decision, in order (thresholds are keyword arguments, defaults in brackets):

1. **unbounded**: ``status`` != 0 or any non-finite sample.
2. **period-k**: the smallest k <= ``max_period`` [12] with residual
   r_k = max_i |x_{i+k} - x_i| <= ``rtol`` [1e-3] over the *whole* window (k <= N/2, so every
   sample is compared at least once), and, for k > 1, r_k <= ``separation`` [0.1] times the
   smallest r_j, j < k.  1e-3 of the attractor's size sits well above the residual of a
   settled run (measured: 1e-13 for the Duffing oscillator, 1e-11 to 1e-5 for CVBVS runs
   after 500 transient periods, the larger values from slowly decaying transients) and well
   below the splitting a period doubling shows on a bifurcation diagram.  The separation
   test rejects near-returns that are no period: a CVBVS run still creeping towards a weakly
   stable period-1 orbit (diagnostic profile, fp = 0.049, omega = 1.95) had r_11 = 4.3e-4
   but r_j >= 1.5e-3 for every j < 11; a genuine period-k orbit has distinct points (r_j,
   j < k, of the order of the orbit's size) and r_k of the order of the settling error.
3. **transient**: not periodic over the whole window, but (a) some k <= N/4 passes the
   period test (tolerance and separation) over the second half (the period is reached
   inside the window: the first-to-second-half drift exceeds the tolerance), or (b) for
   some k <= N/4 the residual r_k falls monotonically over the four quarters of the window
   and by more than a factor ``settling_factor`` [2] (still settling; not applied when a
   Lyapunov exponent above ``lyap_chaos`` is given).  The smallest such k is reported.  On
   an invariant circle the four quarter residuals agree to ~1 % (measured on the CVBVS and
   the van der Pol torus), on a chaotic attractor they fluctuate without order; the CVBVS
   run of item 2 fell by 6x over its 200 sampled periods (and was period-1 after 3000).
4. Otherwise the motion is bounded and not periodic up to ``max_period``; two pieces of
   evidence separate quasi-periodic from chaotic motion:

   * ``poincare_broadband``: the continuous fraction of the spectrum of the Poincare
     *sequence* (the same measure as :mod:`cvbvs.analysis.spectrum`: Hann window, running
     median over 15 bins, summed over the scaled columns).  On an invariant closed curve
     x_i = g(i rho) with smooth g, the sequence has a discrete spectrum (lines at multiples of
     the rotation number rho): measured 2e-4 to 5e-4 (van der Pol torus, golden-mean circle,
     a CVBVS torus).  On a chaotic attractor the sequence decorrelates and the spectrum is
     continuous: 0.19 for the chaotic Duffing oscillator, ~0.7 for white noise.  Broadband above
     ``poincare_threshold`` [0.02].  Needs at least ``min_spectrum_samples`` [64] samples; with
     fewer, the dense record's spectrum (``spectrum.broadband``) is used instead, if it spans
     at least ``min_spectrum_periods`` [60] periods (else: **undecided**).
   * ``lyapunov`` (per forcing period, optional): chaotic when > ``lyap_chaos`` [0.05];
     "zero" when |lambda| <= ``lyap_zero`` [0.05].  On a torus a finite-time estimate decays
     only like log(t)/t (about 0.03 per period after 200 periods), hence the band.

   With a Lyapunov exponent: lambda > lyap_chaos -> **chaotic**; |lambda| <= lyap_zero and not
   broadband -> **quasi-periodic**; lambda < -lyap_zero (an attracting orbit whose period is
   above max_period, or not yet reached) or zero-but-broadband -> **undecided**.
   Without one: broadband -> **chaotic**, else -> **quasi-periodic**.

   *Precision of lambda.*  With ``lyapunov_interval`` (its confidence interval, see
   :func:`cvbvs.analysis.lyapunov.batch_means`), a verdict that rests on the *sign* of
   lambda counts only when the interval excludes zero: lambda > lyap_chaos with an interval
   reaching 0 gives **undecided** (reason: "sign of lambda not resolved"), and it does not
   stop the settling test of item 3 either.  The quasi-periodic verdict rests on lambda ~ 0,
   which an interval around 0 supports, and the "attracting" undecided stays undecided
   either way.

   *More than one forcing frequency* (``forcing_frequencies`` >= 2, samples taken at the
   period of the first).  A linear oscillator forced at two incommensurate frequencies has an
   attracting torus: its largest exponent is minus the damping rate, not zero (the second
   forcing phase is time, not a state variable, so it contributes no neutral direction).  A
   negative lambda then says nothing against quasi-periodicity, and the rule is: (i) the
   samples do not repeat at any k <= N/2 (the period test of item 2, tolerance and
   separation, extended from max_period to N/2): forcing frequencies in the ratio p/q give a
   sequence of period q, which is labelled period-q when q <= max_period and **undecided**
   ("repeats every q periods") when max_period < q <= N/2 -- never quasi-periodic; (ii) the
   Poincare-sequence spectrum is discrete (the samples lie on a smooth closed curve x_i =
   g(i rho)); (iii) lambda is not chaotic (above).  Then **quasi-periodic**, whatever the
   sign of lambda.  A ratio p/q with q > N/2 cannot be told from an irrational one in N
   samples; this is a limit of any finite record.
5. **undecided** also when fewer than 4 samples exist.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field

import numpy as np

from ..paper.vocabulary import (CHAOTIC, MAX_PERIOD, MOTION_KINDS, QUASI_PERIODIC, TRANSIENT,
                                UNBOUNDED, UNDECIDED, flag_word, period_label, period_of)
from .spectrum import amplitude_spectrum, continuous_floor

#: integer flags of the motion kinds (cvbvs.paper.vocabulary.MOTION_KINDS), for datasets
#: (flag_values / flag_meanings)
KIND_FLAGS = {k: i for i, k in enumerate(MOTION_KINDS)}

#: integer codes of the motion labels: k for period-k, fixed codes for the others
MOTION_CODES = {UNDECIDED: 0, QUASI_PERIODIC: 100, CHAOTIC: 101, TRANSIENT: 102,
                UNBOUNDED: 103}


def motion_code(motion: str) -> int:
    """"period-3" -> 3, "chaotic" -> 101, ... (see :data:`MOTION_CODES`)."""
    k = period_of(motion)
    return k if k is not None else MOTION_CODES[motion]


def motion_flags(max_period: int = MAX_PERIOD) -> tuple[list[int], str]:
    """CF ``flag_values`` and ``flag_meanings`` of the motion codes (period_1 .. period_K,
    quasi_periodic, chaotic, transient, unbounded, undecided: labels as CF words)."""
    names = [flag_word(period_label(k)) for k in range(1, max_period + 1)]
    values = list(range(1, max_period + 1))
    for name, code in MOTION_CODES.items():
        names.append(flag_word(name))
        values.append(code)
    return values, " ".join(names)

DEFAULTS = dict(max_period=MAX_PERIOD, rtol=1e-3, separation=0.1, scale_floor=1e-6,
                settling_factor=2.0,
                poincare_threshold=0.02, min_spectrum_samples=64, min_spectrum_periods=60,
                lyap_chaos=0.05, lyap_zero=0.05, floor_window=15)


@dataclass
class Classification:
    motion: str  #: "period-3", "quasi-periodic", "chaotic", "unbounded", "transient", "undecided"
    kind: str  #: one of cvbvs.paper.vocabulary.MOTION_KINDS
    period: int  #: k for periodic motion (the candidate k for a transient), else 0
    period_residual: float  #: r_k at that k (non-periodic: the smallest r_k over k)
    best_period: int  #: the k with the smallest whole-window residual
    residuals: list  #: r_1 .. r_kmax over the whole window (scaled)
    tolerance: float
    second_half_residual: float  #: r_k over the second half at the transient candidate k
    quarter_residuals: list  #: r_k over the four quarters at that k
    poincare_broadband: float  #: continuous fraction of the Poincare-sequence spectrum
    spectrum_broadband: float  #: continuous fraction of the dense spectrum (NaN: not given)
    spectrum_label: str
    lyapunov: float  #: largest exponent per forcing period (NaN: not given)
    lyapunov_interval: list  #: its confidence interval [low, high] (NaN: not given)
    n_samples: int
    reason: str
    thresholds: dict = field(default_factory=dict)

    @property
    def flag(self) -> int:
        """The kind's flag (:data:`KIND_FLAGS`)."""
        return KIND_FLAGS[self.kind]

    @property
    def code(self) -> int:
        """The motion's code (:func:`motion_code`)."""
        return motion_code(self.motion)

    def to_dict(self) -> dict:
        return asdict(self)


def attractor_scale(samples: np.ndarray) -> np.ndarray:
    """Per-column size used when no dense record is given: max(range, RMS), 1 if both are 0."""
    samples = np.asarray(samples, dtype=float)
    rng = np.ptp(samples, axis=0)
    rms = np.sqrt(np.mean(samples**2, axis=0))
    s = np.maximum(rng, rms)
    return np.where(s > 0, s, 1.0)


def _as_2d(a) -> np.ndarray:
    a = np.asarray(a, dtype=float)
    return a.reshape(-1, 1) if a.ndim == 1 else a


def residual(x: np.ndarray, k: int) -> float:
    """max_i max_j |x_{i+k,j} - x_{i,j}| of scaled samples (NaN if fewer than k+1 samples)."""
    if x.shape[0] <= k:
        return np.nan
    return float(np.max(np.abs(x[k:] - x[:-k])))


def sequence_broadband(x: np.ndarray, floor_window: int = 15) -> float:
    """Continuous fraction of the spectrum of a (scaled) sample sequence, columns summed."""
    n = x.shape[0] - (x.shape[0] % 2)
    power = 0.0
    for j in range(x.shape[1]):
        _, amp = amplitude_spectrum(x[-n:, j], 1, "hann")
        power = power + amp**2
    total = power[1:].sum()
    if total <= 0:
        return 0.0
    return float(continuous_floor(power, floor_window)[1:].sum() / total)


def _settling(quarters, o) -> bool:
    q = np.asarray(quarters)
    return bool(np.all(np.isfinite(q)) and np.all(np.diff(q) < 0)
                and q[-1] * o["settling_factor"] < q[0])


def classify(poincare, *, scale=None, dense=None, status: int = 0, lyapunov: float | None = None,
             lyapunov_interval: tuple[float, float] | None = None, spectrum=None,
             forcing_frequencies: int = 1, **options) -> Classification:
    """Classify the motion behind ``poincare`` (N,) or (N, d); see the module docstring.

    scale: per-column attractor size (d,); else the range of ``dense`` (M, d) per column; else
        :func:`attractor_scale` of the samples.
    lyapunov: largest exponent per forcing period, if computed.
    lyapunov_interval: its confidence interval (low, high) per forcing period, if known (NaN
        bounds: not known).
    spectrum: the :class:`~cvbvs.analysis.spectrum.FrequencyComponents` of the dense record.
    forcing_frequencies: how many frequencies force the system (the samples are taken at the
        period of the first); 1 for the CVBVS.
    """
    o = _options(options, forcing_frequencies)
    x = _as_2d(poincare)
    keep = ~np.all(np.isnan(x), axis=0)
    x = x[:, keep]
    n = x.shape[0]
    lam, low, high, sign_known, positive = _lyapunov_evidence(lyapunov, lyapunov_interval, o)
    spec_bb = np.nan if spectrum is None else float(spectrum.continuous_fraction)
    spec_label = "" if spectrum is None else spectrum.label()
    base = dict(tolerance=o["rtol"], spectrum_broadband=spec_bb, spectrum_label=spec_label,
                lyapunov=lam, lyapunov_interval=[low, high], n_samples=n, thresholds=o)

    def result(motion, kind, reason, period=0, res=np.nan, best=0, residuals=(), half=np.nan,
               quarters=(), pbb=np.nan):
        return Classification(motion=motion, kind=kind, period=period, period_residual=res,
                              best_period=best, residuals=list(residuals),
                              second_half_residual=half, quarter_residuals=list(quarters),
                              poincare_broadband=pbb, reason=reason, **base)

    if status != 0:
        return result(UNBOUNDED, UNBOUNDED, f"integration status {status}")
    if n == 0 or x.shape[1] == 0 or not np.all(np.isfinite(x)):
        return result(UNBOUNDED, UNBOUNDED, "non-finite Poincare samples")
    if n < 4:
        return result(UNDECIDED, UNDECIDED, f"only {n} samples")

    xs = x / _attractor_size(x, keep, scale, dense, o["scale_floor"])

    kmax = min(o["max_period"], n // 2)
    residuals = [residual(xs, k) for k in range(1, kmax + 1)]
    best = int(np.nanargmin(residuals)) + 1
    for k, r in enumerate(residuals, start=1):
        if r <= o["rtol"] and (k == 1 or r <= o["separation"] * min(residuals[:k - 1])):
            return result(period_label(k), "periodic",
                          f"samples repeat every {k} periods within {o['rtol']:g}",
                          period=k, res=r, best=best, residuals=residuals)

    reached, settling, kh, half, quarters = _transient_evidence(xs, best, o)
    common = dict(res=residuals[best - 1], best=best, residuals=residuals, half=half,
                  quarters=quarters)
    if reached:
        return result(TRANSIENT, TRANSIENT,
                      f"period {kh} reached only in the second half (residual {half:.3g} "
                      f"there, {residuals[kh - 1]:.3g} over the window > {o['rtol']:g})",
                      period=kh, **common)
    if settling and not positive:
        return result(TRANSIENT, TRANSIENT,
                      f"residual at k={kh} still falling ({quarters[0]:.3g} -> "
                      f"{quarters[-1]:.3g} over the four quarters)", period=kh, **common)

    # bounded, not periodic: quasi-periodic or chaotic
    evidence = _broadband_evidence(xs, spectrum, spec_bb, o)
    if evidence is None:
        return result(UNDECIDED, UNDECIDED, f"not periodic up to {kmax}; {n} samples and "
                      "the dense record are too short for a spectrum", **common)
    pbb, broadband, how = evidence
    common.update(pbb=pbb)
    if np.isfinite(lam) and lam > o["lyap_chaos"] and not sign_known:
        return result(UNDECIDED, UNDECIDED, f"lambda = {lam:.3g} per period > "
                      f"{o['lyap_chaos']:g} but its interval [{low:.3g}, {high:.3g}] includes 0: "
                      f"sign of lambda not resolved; {how}", **common)
    if positive:
        return result(CHAOTIC, CHAOTIC, f"lambda = {lam:.3g} per period > "
                      f"{o['lyap_chaos']:g}; {how}", **common)
    if forcing_frequencies > 1:
        return _several_forcings(xs, lam, broadband, how, o, result, common)
    return _bounded_verdict(lam, broadband, how, kmax, o, result, common)


def _options(options: dict, forcing_frequencies) -> dict:
    """The thresholds (:data:`DEFAULTS` with ``options``), after checking the arguments."""
    unknown = set(options) - set(DEFAULTS)
    if unknown:
        raise TypeError(f"unknown options {sorted(unknown)}")
    if isinstance(forcing_frequencies, bool) or not isinstance(forcing_frequencies, int) \
            or forcing_frequencies < 1:
        raise ValueError(f"forcing_frequencies: must be an integer >= 1, got "
                         f"{forcing_frequencies!r}")
    return {**DEFAULTS, **options}


def _lyapunov_evidence(lyapunov, lyapunov_interval, o):
    """(lambda or NaN, interval low, high, is its sign known?, a chaotic lambda that counts?)"""
    lam = np.nan if lyapunov is None else float(lyapunov)
    low, high = (np.nan, np.nan) if lyapunov_interval is None else \
        (float(v) for v in lyapunov_interval)
    sign_known = not (np.isfinite(low) and np.isfinite(high)) or low > 0 or high < 0
    positive = lam > o["lyap_chaos"] and sign_known  # a chaotic exponent that counts
    return lam, low, high, sign_known, positive


def _bounded_verdict(lam, broadband: bool, how: str, kmax: int, o, result, common
                     ) -> Classification:
    """Bounded, not periodic, lambda not chaotic, one forcing: quasi-periodic, chaotic (by the
    spectrum, without lambda) or undecided."""
    if np.isfinite(lam):
        if abs(lam) <= o["lyap_zero"] and not broadband:
            return result(QUASI_PERIODIC, QUASI_PERIODIC, f"lambda = {lam:.3g} ~ 0 and "
                          f"discrete spectrum ({how})", **common)
        if lam < -o["lyap_zero"]:
            why = (f"lambda = {lam:.3g} < 0 (attracting) but no period <= {kmax} within "
                   f"{o['rtol']:g}")
        else:
            why = f"lambda = {lam:.3g} ~ 0 but broadband ({how})"
        return result(UNDECIDED, UNDECIDED, why, **common)
    if broadband:
        return result(CHAOTIC, CHAOTIC, f"not periodic up to {kmax}; broadband: {how}",
                      **common)
    return result(QUASI_PERIODIC, QUASI_PERIODIC,
                  f"not periodic up to {kmax}; discrete spectrum: {how}", **common)


def _attractor_size(x, keep, scale, dense, scale_floor: float) -> np.ndarray:
    """Per-column size that scales the samples: ``scale`` if given, else the range of the
    dense record, else :func:`attractor_scale`; floored at ``scale_floor`` x the largest."""
    if scale is None:
        if dense is not None:
            d = _as_2d(dense)[:, keep]
            scale = np.ptp(d, axis=0)
            fallback = attractor_scale(x)
            scale = np.where(scale > 0, scale, fallback)
        else:
            scale = attractor_scale(x)
    else:
        scale = np.asarray(scale, dtype=float).reshape(-1)
        if scale.size == keep.size and keep.size != x.shape[1]:
            scale = scale[keep]
        scale = np.where(scale > 0, scale, 1.0)
    return np.maximum(scale, scale_floor * np.max(scale))


def _transient_evidence(xs, best: int, o):
    """Transient: does the second half repeat, or does the residual still fall?

    Returns (periods reached in the second half, periods whose residual falls over the four
    quarters, the k reported, its second-half residual, its quarter residuals)."""
    n = xs.shape[0]
    second = xs[n // 2:]
    kmax2 = min(o["max_period"], second.shape[0] // 2)
    half_res = [residual(second, k) for k in range(1, kmax2 + 1)]
    parts = np.array_split(xs, 4)
    quarter_res = [[residual(q, k) for q in parts] for k in range(1, kmax2 + 1)]
    reached = [k for k, r in enumerate(half_res, start=1) if r <= o["rtol"]
               and (k == 1 or r <= o["separation"] * min(half_res[:k - 1]))]
    settling = [k for k, q in enumerate(quarter_res, start=1) if _settling(q, o)]
    kh = reached[0] if reached else settling[0] if settling else (
        int(np.nanargmin(half_res)) + 1 if half_res else best)
    half = half_res[kh - 1] if half_res else np.nan
    quarters = quarter_res[kh - 1] if quarter_res else []
    return reached, settling, kh, half, quarters


def _broadband_evidence(xs, spectrum, spec_bb: float, o):
    """(Poincare-sequence continuous fraction or NaN, broadband?, how it was decided) from the
    sample sequence if long enough, else from the dense spectrum; None if neither suffices."""
    if xs.shape[0] >= o["min_spectrum_samples"]:
        pbb = sequence_broadband(xs, o["floor_window"])
        return pbb, pbb > o["poincare_threshold"], \
            f"Poincare-sequence continuous fraction {pbb:.3g}"
    if spectrum is not None and spectrum.periods >= o["min_spectrum_periods"]:
        return np.nan, bool(spectrum.broadband), \
            f"dense-spectrum continuous fraction {spec_bb:.3g} (too few samples for the " \
            "Poincare-sequence spectrum)"
    return None


def _several_forcings(xs, lam, broadband, how, o, result, common) -> Classification:
    """Item 4 when more than one frequency forces the system and lambda is not chaotic
    (module docstring)."""
    residuals = [residual(xs, k) for k in range(1, xs.shape[0] // 2 + 1)]
    for k in range(o["max_period"] + 1, len(residuals) + 1):
        r = residuals[k - 1]
        if r <= o["rtol"] and r <= o["separation"] * min(residuals[:k - 1]):
            return result(UNDECIDED, UNDECIDED,
                          f"samples repeat every {k} periods (> max_period "
                          f"{o['max_period']}) within {o['rtol']:g}: a long periodic orbit "
                          f"(commensurate forcing frequencies), not a torus", **common)
    if broadband:
        if np.isfinite(lam):  # broadband, yet lambda is not positive
            return result(UNDECIDED, UNDECIDED, f"lambda = {lam:.3g} per period is not "
                          f"chaotic but the spectrum is broadband ({how})", **common)
        return result(CHAOTIC, CHAOTIC, f"several forcing frequencies, no repeat up to "
                      f"{len(residuals)} periods, broadband: {how}", **common)
    lam_text = f"lambda = {lam:.3g} per period (attracting torus allowed); " \
        if np.isfinite(lam) else ""
    return result(QUASI_PERIODIC, QUASI_PERIODIC,
                  f"several forcing frequencies; {lam_text}no repeat up to {len(residuals)} "
                  f"periods and discrete spectrum ({how})", **common)
