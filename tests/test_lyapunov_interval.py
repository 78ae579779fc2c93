"""The Lyapunov exponent's batch-means interval and the adaptive run, against answers that do
not come from our code: Student's t (scipy), the AR(1) process's exact asymptotic variance,
Sprott's Lorenz exponent and the exact decay rate of a linear damped oscillator."""

import numpy as np
import pytest
from scipy import stats

from benettin import benettin
from cvbvs.analysis.lyapunov import (MIN_BATCHES, batch_means, extend_until_precise,
                                     t_quantile)
from systems import LORENZ_LAMBDA1, lorenz

from forced_linear import ForcedLinear


@pytest.mark.parametrize("dof", [4, 5, 9, 20, 100, 1000])
@pytest.mark.parametrize("p", [0.95, 0.975])
def test_t_quantile_matches_scipy(p, dof):
    assert t_quantile(p, dof) == pytest.approx(stats.t.ppf(p, dof), rel=4e-4)


def test_batch_rule_and_short_series():
    iv = batch_means(np.arange(200.0))
    assert (iv.batch_size, iv.batches, iv.n) == (14, 14, 200)  # floor(sqrt(200)), 200 // 14
    assert iv.estimate == pytest.approx(99.5)
    short = batch_means(np.ones(12))  # 3 per batch -> 4 batches < MIN_BATCHES
    assert short.batches < MIN_BATCHES and np.isnan(short.low) and short.estimate == 1.0
    assert np.isnan(batch_means([1.0, np.nan, 2.0]).estimate)


def test_ar1_coverage_and_standard_error():
    # x_i = phi x_{i-1} + e_i: the mean's asymptotic variance is sigma_e^2 / (1 - phi)^2 / N
    phi, n, reps = 0.6, 1600, 400
    rng = np.random.default_rng(1)
    e = rng.standard_normal((reps, n + 200))
    x = np.zeros_like(e)
    for i in range(1, e.shape[1]):
        x[:, i] = phi * x[:, i - 1] + e[:, i]
    x = x[:, 200:] + 0.3  # true mean 0.3
    ivs = [batch_means(row) for row in x]
    coverage = np.mean([iv.low <= 0.3 <= iv.high for iv in ivs])
    assert 0.90 <= coverage <= 0.99, coverage
    exact_se = 1 / (1 - phi) / np.sqrt(n)
    assert np.median([iv.stderr for iv in ivs]) == pytest.approx(exact_se, rel=0.1)


@pytest.fixture(scope="module")
def lorenz_growth():
    """Per-unit-time log growths of three Lorenz runs, 4000 time units each."""
    sys_ = lorenz(dt=0.01)
    out = []
    for x0 in ([1.0, 1.0, 1.0], [2.0, -1.0, 20.0], [-3.0, 0.0, 25.0]):
        state, _ = sys_.trajectory((0.0, np.array(x0)), 1, 50.0)
        res, _ = benettin(sys_.advance, state, renorm_interval=0.5, n_renorm=8000,
                          n_transient=20, dim=3)
        out.append(np.diff(np.r_[0.0, res.running * res.times]) / 0.5)
    return out


def test_lorenz_interval_contains_sprotts_value_and_shrinks_like_sqrt_n(lorenz_growth):
    # sigma=10, rho=28, beta=8/3: lambda_1 = 0.9056 (Sprott 2003, see tests/systems.py)
    sizes = np.array([500, 2000, 8000])
    slopes = []
    for g in lorenz_growth:
        ivs = [batch_means(g[:n]) for n in sizes]
        for iv in ivs:
            assert iv.low <= LORENZ_LAMBDA1 <= iv.high, iv
        slopes.append(np.polyfit(np.log(sizes), np.log([iv.half_width for iv in ivs]), 1)[0])
    # half-width ~ N^-1/2: the fitted exponent, averaged over three starts
    assert np.mean(slopes) == pytest.approx(-0.5, abs=0.15), slopes


def test_adaptive_lorenz_meets_its_tolerance():
    sys_ = lorenz(dt=0.01)
    state, _ = sys_.trajectory((0.0, np.array([1.0, 1.0, 1.0])), 1, 50.0)
    res, _ = benettin(sys_.advance, state, renorm_interval=0.5, n_renorm=200, n_transient=20,
                      dim=3, rtol=0.02, max_renorm=20000)
    assert 200 < res.n_renorm < 20000
    half = 0.5 * (res.ci_high - res.ci_low)
    assert half <= 0.02 * res.exponent
    assert res.ci_low <= LORENZ_LAMBDA1 <= res.ci_high


def test_damped_oscillator_interval_contains_minus_zeta_omega():
    # lambda = -zeta w0 exactly; the tangent map exp(A T) is exact (scipy.linalg.expm)
    sys_ = ForcedLinear(0.1, 2.0, (1.0,), (1.0,))
    T = sys_.period
    res, _ = benettin(sys_.advance, 0.0, renorm_interval=T, n_renorm=100,
                      tangent=np.array([1.0, 0.0]), rtol=1e-3, max_renorm=5000, period=T)
    assert res.ci_low <= sys_.lyapunov <= res.ci_high
    assert res.exponent == pytest.approx(sys_.lyapunov, rel=1e-3)


def test_absolute_floor_at_zero_exponent():
    # an undamped oscillator: lambda = 0, which no relative tolerance can meet
    sys_ = ForcedLinear(0.0, 1.0, (1.0,), ((1 + 5**0.5) / 2,))
    T = sys_.period
    g = [np.log(np.linalg.norm(sys_.tangent_map(T * (i + 1)) @ [1, 0]))
         - np.log(np.linalg.norm(sys_.tangent_map(T * i) @ [1, 0])) for i in range(3000)]
    calls = []

    def more(k):
        start = sum(calls) + 100
        calls.append(k)
        return np.array(g[start:start + k]) / T

    used, iv, met = extend_until_precise(np.array(g[:100]) / T, more, rtol=0.05, atol=1e-3,
                                         max_n=3000)
    assert met and used.size < 3000 and iv.half_width <= 1e-3
    assert iv.low <= 0.0 <= iv.high
    never, _, met = extend_until_precise(np.array(g[:100]) / T, lambda k: np.zeros(0),
                                         rtol=0.05, atol=0.0, max_n=3000)
    assert not met and never.size == 100  # the run stopped: no more values


def test_budget_ends_the_run():
    rng = np.random.default_rng(2)
    used, iv, met = extend_until_precise(rng.standard_normal(50), rng.standard_normal,
                                         rtol=0.0, atol=1e-6, max_n=400)
    assert used.size == 400 and not met and np.isfinite(iv.half_width)
