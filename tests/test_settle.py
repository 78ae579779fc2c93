"""Runs that stop when the motion has settled (``stop: settled``, with and without
``shooting``) against the fixed-length reference (``stop: fixed``) on the same values: the
same motion label through the pipeline's own gather and analysis, Poincare samples within 1e-9
of each coordinate's range or within the fixed run's own period-to-period spread, and the
fixed run bit for bit where the motion does not settle.  With shooting, lambda from the
Floquet multipliers lies inside the fixed run's own confidence interval.  The benchmark
(benchmarks/pipeline.py) checks every value of the paper's studies.
"""

import numpy as np
import pytest

from cvbvs.analysis.study import analyse_study
from cvbvs.pipeline.gather import study_dataset
from cvbvs.pipeline.pointfile import write_point_npz
from cvbvs.solve.settle import SHOOT_MAX_ITER, cycle_differences, find_cycle, record_deviation
from cvbvs.solve.shooting import PeriodMap, shoot
from cvbvs.solve.simulate import RunSettings, simulate

PAPER = dict(transient_periods=200, sampled_periods=200, dense_per_period=16, dense_periods=120,
             lyapunov=True, lyapunov_max_periods=16000)
#: the diagnostic studies' settings, with a smaller Lyapunov budget (the chaotic point would
#: otherwise take ~14 000 periods)
DIAGNOSTIC = dict(PAPER, transient_periods=1500, lyapunov_max_periods=2000)
#: the diagnostic maps' settings (config/config.yaml)
MAPS = dict(PAPER, transient_periods=1000, sampled_periods=120, dense_periods=120,
            lyapunov_max_periods=1200)
LITERAL = dict(mu=5.3e-2, fp=3.1e-2, b=0.25, x0=0.5)
#: (profile, overrides, settings, what the settled run must do, ... with shooting)
POINTS = {
    "literal-paper-fixed-values": ("literal", dict(LITERAL, kbN=1.045475e12, omega=1.95), PAPER,
                                   "settled", "shooting"),
    "literal-softest-kbN": ("literal", dict(LITERAL, kbN=2.945e10, omega=1.58), PAPER, "settled",
                            "shooting"),
    "literal-low-omega": ("literal", dict(LITERAL, kbN=1.045475e12, omega=1.07), PAPER,
                          "settled", "shooting"),
    # period-1, -2 and -3 attractors coexist here (REPRODUCTION-NOTES); from rest, period-2
    # (shooting finds a stable period-1 orbit first, which the trajectory does not approach)
    "diagnostic-period-2": ("diagnostic", dict(kbN=1.55e12, fp=3.1e-2, b=0.25, x0=0.5,
                                               omega=1.95), DIAGNOSTIC, "settled", "shooting"),
    # its period-1 orbit is unstable
    "diagnostic-chaotic": ("diagnostic", dict(kbN=1.03075e12, fp=0.03167, b=0.25, x0=0.5,
                                              omega=1.95), DIAGNOSTIC, "budget", "budget"),
    # chaotic (lambda = +0.69) beside a stable period-1 orbit whose distance the trajectory,
    # far from it, once shrank three cycles running: shooting must not accept it (a cell of
    # map-diag-f0 with the maps' settings; accepted at period 298 before LINEAR_REGIME)
    "diagnostic-chaotic-beside-a-stable-orbit": (
        "diagnostic", dict(kbN=1.045475e12, fp=3.1e-2, b=0.25, x0=0.5, f0=4.498433e-4,
                           omega=0.5), MAPS, "budget", "budget"),
}
#: the runs of each point: name -> the settings that differ
MODES = {"fixed": dict(stop="fixed"), "settled": dict(stop="settled"),
         "shooting": dict(stop="settled", shooting=True)}


@pytest.fixture(scope="module")
def runs():
    return {name: {mode: simulate(profile, **kw, **settings, **extra)
                   for mode, extra in MODES.items()}
            for name, (profile, kw, settings, *_) in POINTS.items()}


def _label(result, tmp_path, name):
    """The motion label through the pipeline: point file -> study dataset -> analysis."""
    path = write_point_npz(result, tmp_path / f"{name}.npz")
    study = {"name": name, "settings": result.settings.to_dict()}
    ds = study_dataset([path], "kbN", study)
    return str(analyse_study(ds)["motion_label"].values[0]), ds


@pytest.mark.parametrize("mode", ["settled", "shooting"])
@pytest.mark.parametrize("name", list(POINTS))
def test_settled_run_gives_the_fixed_runs_label_and_samples(runs, name, mode, tmp_path):
    fixed, settled = runs[name]["fixed"], runs[name][mode]
    expected_stop = POINTS[name][3 if mode == "settled" else 4]
    assert settled.stop_reason == expected_stop
    label_fixed, _ = _label(fixed, tmp_path, f"{name}-fixed")
    label_settled, ds = _label(settled, tmp_path, f"{name}-settled")
    assert label_settled == label_fixed
    dev = record_deviation(fixed.poincare, settled.poincare, fixed.dense,
                           max(settled.cycle_period, 1))
    assert np.all((dev["range"] <= 1e-9) | (dev["own"] <= 1.0)), dev
    # what the value records: the periods used and why it stopped
    assert int(ds["periods_integrated"].values[0]) == settled.periods_integrated
    assert ds["stop_reason"].attrs["flag_meanings"].split()[int(ds["stop_reason"].values[0])] \
        == expected_stop
    if expected_stop in ("settled", "shooting"):
        assert settled.periods_integrated < fixed.periods_integrated
        assert label_fixed == f"period-{settled.cycle_period}"
    if expected_stop == "shooting":  # lambda exact, inside the fixed run's own interval
        interval = fixed.lyapunov_interval
        assert interval.low <= settled.lyapunov_per_period <= interval.high
        assert float(ds["lyapunov_per_period"].values[0]) == settled.lyapunov_per_period
        assert float(ds["lyapunov_ci_low"].values[0]) == settled.lyapunov_per_period
        modulus = ds["floquet_multiplier_modulus"].values[0]
        assert modulus[0] == pytest.approx(np.exp(settled.lyapunov_per_period
                                                  * settled.cycle_period), rel=1e-12)
        assert np.all(modulus[:settled.floquet_multipliers.size] < 1)
    else:
        assert np.all(np.isnan(ds["floquet_multiplier_modulus"].values))


@pytest.mark.parametrize("mode", ["settled", "shooting"])
@pytest.mark.parametrize("name", ["diagnostic-chaotic", "diagnostic-chaotic-beside-a-stable-orbit"])
def test_a_run_that_does_not_settle_is_the_fixed_run_bit_for_bit(runs, name, mode):
    fixed, settled = runs[name]["fixed"], runs[name][mode]
    for name in ("poincare", "dense", "final_state", "log_growth", "poincare_time", "dense_time"):
        np.testing.assert_array_equal(getattr(settled, name), getattr(fixed, name), err_msg=name)
    assert settled.periods_integrated == fixed.periods_integrated
    assert settled.floquet_multipliers.size == 0


def test_the_tangent_of_a_settled_run_starts_at_the_first_cycle_found(runs):
    # lambda is of no use to the test before a cycle is found, so the tangent starts there
    # (or at the end of the transient), not after settle_min_periods: fewer log growths than
    # periods after the first test, and lambda within its tolerance.  (Over ~100 periods the
    # estimate of the period-2 point, -0.019, is not its Floquet value, -0.045: the same
    # with the tangent started earlier, and why shooting is the default.)
    for name in ("literal-paper-fixed-values", "literal-low-omega", "diagnostic-period-2"):
        settled = runs[name]["settled"]
        assert settled.stop_reason == "settled"
        first_test = settled.settings.settle_min_periods + 12
        assert 12 <= settled.log_growth.size <= settled.periods_integrated - first_test
        assert settled.lyapunov_tolerance_met


def test_the_unstable_orbit_shooting_finds_is_not_accepted(runs):
    # what the settled run's first attempt sees: the state after settle_min_periods
    profile, kw, settings, *_ = POINTS["diagnostic-chaotic"]
    shot = runs["diagnostic-chaotic"]["shooting"]
    start = simulate(profile, **kw, **dict(settings, transient_periods=0, dense_periods=None,
                                           lyapunov_max_periods=None,
                                           sampled_periods=shot.settings.settle_min_periods))
    orbit = shoot(PeriodMap(start.system), start.final_state, 1, max_iter=SHOOT_MAX_ITER)
    assert orbit.converged and not orbit.stable
    assert shot.stop_reason == "budget" and shot.cycle_period == 0


def test_the_settled_record_repeats_whole_cycles_in_phase_with_the_fixed_periods(runs):
    fixed, settled = runs["diagnostic-period-2"]["fixed"], runs["diagnostic-period-2"]["settled"]
    k = settled.cycle_period
    assert k == 2
    np.testing.assert_array_equal(settled.poincare[k:], settled.poincare[:-k])
    per_cycle = k * settled.settings.dense_per_period
    np.testing.assert_array_equal(settled.dense[per_cycle:], settled.dense[:-per_cycle])
    # in phase: the samples alternate as the fixed run's do (the two branches of the cycle
    # are far apart compared with the deviation)
    scale = np.ptp(fixed.dense, axis=0)
    assert np.max(np.abs(settled.poincare[0] - fixed.poincare[0]) / scale) < 1e-6
    assert np.max(np.abs(settled.poincare[1] - fixed.poincare[0]) / scale) > 1e-2


def _approach(k, rate, n, rng):
    """A period-k cycle approached geometrically: P[n] = c[n mod k] + rate^n d."""
    cycle = rng.standard_normal((k, 4))
    d = rng.standard_normal(4)
    return np.array([cycle[i % k] + rate**i * d for i in range(n)]), d


def test_find_cycle_sees_a_contracting_period_3_cycle_and_not_a_random_sequence():
    rng = np.random.default_rng(1)
    tol = np.full(4, 1e-6)
    samples, _ = _approach(3, 0.3, 24, rng)  # the last difference ~ 0.3^20: 1e-5 tolerances
    first_seen = {}
    assert find_cycle(samples[:12], tol, first_seen)[0] == 0  # an early test: not settled
    k, contracted = find_cycle(samples, tol, first_seen)
    assert (k, contracted) == (3, True)
    e = cycle_differences(samples, tol, 3)
    assert e[0] < e[1] < e[2]
    assert find_cycle(rng.standard_normal((60, 4)), tol, {})[0] == 0
    # slow contraction known from lambda: not settled while e_0 r / (1 - r) exceeds the tolerance
    # (the last difference is 0.1 x 0.9^198 |d|: e_0 = 1 / c and the distance 9 / c)
    slow, d = _approach(1, 0.9, 200, rng)
    last = 0.1 * 0.9**198 * np.abs(d).max()
    assert find_cycle(slow, np.full(4, 2 * last), {}, rate=0.9)[0] == 0
    assert find_cycle(slow, np.full(4, 20 * last), {}, rate=0.9)[0] == 1


def test_settled_is_an_explicit_setting_and_fixed_the_default():
    assert RunSettings().stop == "fixed"
    with pytest.raises(ValueError, match=r"^settings\.shooting: must be true or false"):
        RunSettings(shooting="yes")
    with pytest.raises(ValueError, match=r"^settings\.stop: must be one of"):
        RunSettings(stop="sometimes")
    with pytest.raises(ValueError, match=r"^settings\.settle_rtol"):
        RunSettings(settle_rtol=0)


def test_a_slowly_decaying_cell_is_shot_from_far_and_its_orbit_is_the_long_runs():
    # a literal-profile map cell above the highest natural frequency: its transient decays by
    # ~1 % per period, so the maps' fixed-length budget leaves it transient; the trajectory
    # follows the orbit's linearisation from 2e-2 of its range on, and the orbit shooting
    # accepts there is the one a fixed-length run 4 000 periods long reaches (no shooting)
    kw = dict(LITERAL, fp=3.1e-2, omega=314.9384)
    maps = dict(PAPER, sampled_periods=120, dense_periods=120, lyapunov_max_periods=1200)
    shot = simulate("literal", **kw, **maps, stop="settled", shooting=True)
    assert shot.stop_reason == "shooting" and shot.periods_integrated < 50
    long = simulate("literal", **kw, **dict(maps, transient_periods=4000, lyapunov=False))
    span = np.ptp(long.dense, axis=0)
    assert np.max(np.abs(long.poincare[-1] - shot.poincare[-1]) / span) < 1e-9
    assert np.abs(shot.floquet_multipliers[0]) < 1


def test_following_the_linearisation_is_told_from_chance_contraction():
    from cvbvs.solve.settle import follows_linearisation

    rng = np.random.default_rng(1)
    mu = np.array([0.99 * np.exp(0.3j), 0.99 * np.exp(-0.3j), 0.5, 0.2])
    offsets = [rng.normal(size=4) + 1j * rng.normal(size=4)]
    for _ in range(3):
        offsets.append(mu * offsets[-1])
    linear = np.array(offsets[::-1]).T  # latest first
    assert follows_linearisation(linear, mu).all()
    # a remainder of half the linear contraction (0.005 of the distance) is the limit
    nudged = linear.copy()
    nudged[:, 0] += 0.004 * np.linalg.norm(linear[:, 1]) * np.array([1, 0, 0, 0])
    assert follows_linearisation(nudged, mu).all()
    nudged[:, 0] += 0.002 * np.linalg.norm(linear[:, 1]) * np.array([1, 0, 0, 0])
    assert not follows_linearisation(nudged, mu)[0] and follows_linearisation(nudged, mu)[1:].all()
    # offsets that shrink by 10 % a cycle, each in a random direction: no linear motion
    shrinking = np.array([0.9 ** -c * rng.normal(size=4) for c in range(4)]).T
    assert not follows_linearisation(shrinking.astype(complex), mu).any()
