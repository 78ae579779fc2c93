"""Motion classification on synthetic samples and on systems with published answers."""

import json

import numpy as np
import pytest

from cvbvs.analysis.classify import KIND_FLAGS, classify
from cvbvs.analysis.spectrum import frequency_components

GOLDEN = (1 + 5**0.5) / 2
N = 200  # Poincare samples, as in the real config


def periodic_orbit(k, n=N, noise=1e-5, seed=0):
    """k distinct points repeated, plus Gaussian noise (relative to a unit-sized attractor)."""
    rng = np.random.default_rng(seed)
    base = rng.uniform(-1, 1, (k, 2))
    x = np.tile(base, (n // k + 1, 1))[:n]
    return x + noise * rng.standard_normal(x.shape)


@pytest.mark.parametrize("k", [1, 2, 3, 7, 12])
def test_synthetic_period_k_with_noise(k):
    c = classify(periodic_orbit(k), scale=[2.0, 2.0])
    assert c.motion == f"period-{k}" and c.kind == "periodic" and c.period == k
    assert c.period_residual < c.tolerance
    assert c.flag == KIND_FLAGS["periodic"]


def test_noise_above_the_tolerance_is_not_periodic():
    c = classify(periodic_orbit(3, noise=1e-2), scale=[2.0, 2.0])
    assert c.kind != "periodic"


def test_golden_mean_circle_is_quasi_periodic():
    n = np.arange(N)
    th = 2 * np.pi * GOLDEN * n
    # stroboscopic samples of a two-frequency signal
    x = np.c_[1 + 0.5 * np.cos(th), -0.5 * np.sin(th)]
    c = classify(x)
    assert c.motion == "quasi-periodic", c.reason
    assert c.poincare_broadband < 0.01
    # with a Lyapunov exponent ~0 as well
    assert classify(x, lyapunov=0.01).motion == "quasi-periodic"
    # and a clearly positive one overrides the discrete spectrum
    assert classify(x, lyapunov=0.3).motion == "chaotic"


def test_two_frequency_signal_dense_and_poincare():
    # x(t) = cos(2 pi t) + 0.5 cos(2 pi phi t), t in forcing periods: both views agree
    s = 16
    t = np.arange(120 * s) / s
    x = np.cos(2 * np.pi * t) + 0.5 * np.cos(2 * np.pi * GOLDEN * t + 0.4)
    v = np.gradient(x, t)
    dense = np.c_[x, v]
    spec = frequency_components(x, s)
    c = classify(dense[::s], dense=dense, spectrum=spec)
    assert c.motion == "quasi-periodic"
    assert spec.names() == ["f"] and len(spec.irrational) == 1


def test_random_cloud_is_chaotic_without_a_lyapunov_exponent():
    x = np.random.default_rng(3).standard_normal((N, 2))
    c = classify(x)
    assert c.motion == "chaotic" and c.poincare_broadband > 0.3


def test_unbounded():
    assert classify(periodic_orbit(1), status=1).motion == "unbounded"
    x = periodic_orbit(1)
    x[50:] = np.nan
    c = classify(x)
    assert c.motion == "unbounded" and c.flag == KIND_FLAGS["unbounded"]


def test_nan_padded_columns_are_dropped():
    x = np.c_[periodic_orbit(2), np.full(N, np.nan)]
    assert classify(x).motion == "period-2"


def test_transient_that_reaches_its_period_in_the_second_half():
    x = periodic_orbit(2, noise=0.0)
    decay = np.exp(-np.arange(N) / 8.0)[:, None]  # 0.1 of the attractor after 18 periods
    c = classify(x + 0.3 * decay, scale=[2.0, 2.0])
    assert c.motion == "transient" and c.period == 2, c.reason
    assert c.second_half_residual <= c.tolerance < c.period_residual


def test_slowly_settling_spiral_is_transient():
    n = np.arange(N)
    z = (0.97 * np.exp(0.7j)) ** n  # focus, multiplier 0.97 per period
    c = classify(np.c_[1 + z.real, z.imag], scale=[2.0, 2.0])
    assert c.motion == "transient" and c.period == 1, c.reason
    q = c.quarter_residuals
    assert all(a > b for a, b in zip(q, q[1:]))


def test_small_circle_around_a_fixed_point_is_not_a_long_period():
    # rotation number 1/11 + 1e-3: x_{i+11} returns within 7e-4 of x_i (under the 1e-3
    # tolerance) but the samples are no period-11 orbit: r_11 is not far below r_1
    n = np.arange(N)
    th = 2 * np.pi * (1 / 11 + 1e-3) * n
    x = np.c_[1 + 0.01 * np.cos(th), 0.01 * np.sin(th)]
    c = classify(x, scale=[1.0, 1.0])
    assert c.residuals[10] < c.tolerance
    assert c.kind != "periodic" and c.motion == "quasi-periodic", c.reason


def test_lyapunov_branches():
    n = np.arange(N)
    th = 2 * np.pi * GOLDEN * n
    circle = np.c_[np.cos(th), np.sin(th)]
    cloud = np.random.default_rng(4).standard_normal((N, 2))
    assert classify(cloud, lyapunov=0.5).motion == "chaotic"
    assert classify(cloud, lyapunov=0.0).motion == "undecided"  # zero but broadband
    c = classify(circle, lyapunov=-0.5)  # attracting, yet no period <= 12
    assert c.motion == "undecided" and "attracting" in c.reason


def test_too_few_samples_is_undecided():
    x = np.random.default_rng(5).standard_normal((24, 2))
    assert classify(x).motion == "undecided"
    assert classify(x[:3]).motion == "undecided"


def test_evidence_is_serialisable():
    c = classify(periodic_orbit(3), lyapunov=-0.2)
    d = c.to_dict()
    json.dumps(d)
    assert d["motion"] == "period-3" and d["lyapunov"] == -0.2
    assert d["thresholds"]["rtol"] == 1e-3 and len(d["residuals"]) == 12
    with pytest.raises(TypeError):
        classify(periodic_orbit(3), tol=1)


# --- the forced Duffing oscillator ------------------------------------------------------------
# x'' + 0.3 x' - x + x^3 = gamma cos(1.2 t): gamma = 0.20 period-1, 0.28 period-2, 0.29
# period-4, 0.37 period-5, 0.50 chaos, 0.65 period-2 (Jordan & Smith, "Nonlinear Ordinary
# Differential Equations", 4th ed. 2007, Ch. 13; the figures of the Wikipedia article "Duffing
# equation").  Verified with our own integration before asserting (tests/systems.py).

DUFFING = [(0.20, "period-1"), (0.28, "period-2"), (0.29, "period-4"), (0.37, "period-5"),
           (0.50, "chaotic"), (0.65, "period-2")]


@pytest.fixture(scope="module")
def duffing_runs():
    from systems import duffing, forced_run

    return {g: forced_run(duffing(0.3, -1.0, 1.0, g, 1.2, 192), [1.0, 0.0],
                          transient_periods=300, sampled_periods=N, dense_periods=120,
                          dense_per_period=16, lyapunov_periods=600) for g, _ in DUFFING}


@pytest.mark.parametrize("gamma,expected", DUFFING)
def test_duffing_sequence(duffing_runs, gamma, expected):
    run = duffing_runs[gamma]
    spec = frequency_components(run.dense[:, 0], 16)
    lam = run.lyapunov.per_period
    with_lyap = classify(run.poincare, dense=run.dense, lyapunov=lam, spectrum=spec)
    without = classify(run.poincare, dense=run.dense, spectrum=spec)
    T = run.lyapunov.period
    interval = (run.lyapunov.ci_low * T, run.lyapunov.ci_high * T)
    with_interval = classify(run.poincare, dense=run.dense, lyapunov=lam,
                             lyapunov_interval=interval, spectrum=spec)
    assert with_interval.motion == expected, with_interval.reason
    assert interval[0] > 0 or interval[1] < 0  # 600 periods resolve the sign
    assert with_lyap.motion == expected, with_lyap.reason
    assert without.motion == expected, without.reason
    if expected == "chaotic":
        assert lam > 0.3 and spec.broadband and with_lyap.poincare_broadband > 0.1
    else:
        assert lam < -0.1
        k = int(expected.split("-")[1])
        assert all(k % p.denominator == 0 for p in spec.peaks)


def test_duffing_short_transient_is_flagged():
    from systems import duffing, forced_run

    run = forced_run(duffing(0.3, -1.0, 1.0, 0.28, 1.2, 192), [0.0, 0.0], transient_periods=3,
                     sampled_periods=N, dense_periods=120, dense_per_period=16)
    c = classify(run.poincare, dense=run.dense)
    assert c.motion == "transient" and c.period == 2, c.reason
