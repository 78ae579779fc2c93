"""Part 4 of issue 13: a linear oscillator forced at two frequencies, exact answers.

Incommensurate frequencies: the attractor is a torus (quasi-periodic) although the largest
exponent is exactly -zeta w0 < 0.  Commensurate ones p/q: the motion is periodic with period q
forcing periods and must never be called quasi-periodic.
"""

import numpy as np
import pytest

from cvbvs.analysis.classify import classify
from benettin import benettin
from cvbvs.analysis.spectrum import frequency_components

from forced_linear import ForcedLinear

GOLDEN = (1 + 5**0.5) / 2
N, S, P = 200, 16, 120  # Poincare samples, dense samples per period, dense periods


def evidence(system: ForcedLinear, lyapunov_periods: int = 400):
    """Samples, dense record, spectrum and a Benettin estimate (with interval) per period."""
    T = system.period
    res, _ = benettin(system.advance, 0.0, renorm_interval=T, n_renorm=lyapunov_periods,
                      tangent=np.array([1.0, 0.3]), period=T)
    dense = system.dense(P, S)
    return dict(poincare=system.poincare(N), dense=dense,
                spectrum=frequency_components(dense[:, 0], S),
                lyapunov=res.per_period, lyapunov_interval=(res.ci_low * T, res.ci_high * T))


def test_the_estimate_of_the_damped_rate_is_exact():
    sys = ForcedLinear(0.05, 1.0, (1.0, 0.7), (1.3, 1.3 * GOLDEN))
    ev = evidence(sys)
    exact = sys.lyapunov * sys.period
    assert ev["lyapunov"] == pytest.approx(exact, rel=2e-3)
    low, high = ev["lyapunov_interval"]
    assert low <= exact <= high and high < 0


def test_incommensurate_two_frequency_torus_is_quasi_periodic():
    sys = ForcedLinear(0.05, 1.0, (1.0, 0.7), (1.3, 1.3 * GOLDEN))
    ev = evidence(sys)
    assert ev["lyapunov"] < -0.05  # the single-frequency rule would say "undecided"
    single = classify(**ev)
    assert single.motion == "undecided" and "attracting" in single.reason
    c = classify(**ev, forcing_frequencies=2)
    assert c.motion == "quasi-periodic", c.reason
    assert c.poincare_broadband < 0.02
    # the spectrum shows the second, incommensurate line
    assert any(abs(p.ratio - GOLDEN) < 0.01 for p in ev["spectrum"].irrational)
    # and without a Lyapunov exponent too
    assert classify(ev["poincare"], dense=ev["dense"], forcing_frequencies=2).motion \
        == "quasi-periodic"


@pytest.mark.parametrize("p,q", [(3, 5), (5, 7), (13, 17), (21, 34)])
def test_commensurate_frequencies_are_never_quasi_periodic(p, q):
    # W2 / W1 = 1 + p / q: the samples repeat every q forcing periods exactly
    sys = ForcedLinear(0.05, 1.0, (1.0, 0.7), (1.3, 1.3 * (1 + p / q)))
    ev = evidence(sys)
    c = classify(**ev, forcing_frequencies=2)
    assert c.motion != "quasi-periodic", c.reason
    if q <= 12:
        assert c.motion == f"period-{q}"
    else:
        assert c.motion == "undecided" and f"repeat every {q} periods" in c.reason


def test_a_positive_exponent_whose_interval_includes_zero_decides_nothing():
    cloud = np.random.default_rng(4).standard_normal((N, 2))
    assert classify(cloud, lyapunov=0.3, lyapunov_interval=(0.2, 0.4)).motion == "chaotic"
    c = classify(cloud, lyapunov=0.3, lyapunov_interval=(-0.1, 0.7))
    assert c.motion == "undecided" and "not resolved" in c.reason
    # NaN bounds: no interval known, the estimate alone decides as before
    assert classify(cloud, lyapunov=0.3,
                    lyapunov_interval=(np.nan, np.nan)).motion == "chaotic"


def test_forcing_frequencies_must_be_a_count():
    with pytest.raises(ValueError, match="forcing_frequencies: must be an integer >= 1"):
        classify(np.zeros((N, 2)), forcing_frequencies=0)


def test_several_forcings_chaos_and_contradictions():
    cloud = np.random.default_rng(4).standard_normal((N, 2))
    assert classify(cloud, lyapunov=0.5, forcing_frequencies=2).motion == "chaotic"
    assert classify(cloud, forcing_frequencies=2).motion == "chaotic"  # broadband, no lambda
    c = classify(cloud, lyapunov=-0.5, forcing_frequencies=2)  # attracting yet broadband
    assert c.motion == "undecided" and "broadband" in c.reason
