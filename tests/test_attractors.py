"""Coexisting attractors (cvbvs.analysis.attractors) on the hardening Duffing oscillator in its
hysteresis band, checked against scipy's DOP853 at tight tolerance.

x'' + 0.1 x' + x + 0.3 x^3 = 0.5 cos(1.4 t): the frequency response of a hardening Duffing
oscillator bends to the right (backbone omega^2 = 1 + 3/4 beta A^2), so between its jump-down
and jump-up frequencies a small (non-resonant) and a large (resonant) period-1 orbit coexist
(e.g. Nayfeh & Mook, "Nonlinear Oscillations", Wiley 1979, Sec. 4.1; Jordan & Smith, Ch. 7).
At omega = 1.4 the harmonic-balance amplitudes are about 0.55 and 2.2.
"""

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from cvbvs.analysis.attractors import (cycle_distance, find_attractors, group,
                                       same_attractor, shares)

DELTA, ALPHA, BETA, GAMMA, OMEGA = 0.1, 1.0, 0.3, 0.5, 1.4
T = 2 * np.pi / OMEGA


def dop853_poincare(x0, periods=150):
    """The Poincare point after ``periods`` periods, integrated independently (DOP853)."""
    def f(t, x):
        return [x[1], -DELTA * x[1] - ALPHA * x[0] - BETA * x[0] ** 3 + GAMMA * np.cos(OMEGA * t)]

    sol = solve_ivp(f, (0, periods * T), x0, method="DOP853", rtol=1e-11, atol=1e-12,
                    t_eval=[(periods - 1) * T, periods * T])
    return sol.y.T  # two consecutive Poincare points


@pytest.fixture(scope="module")
def advance():
    from systems import duffing

    ode = duffing(DELTA, ALPHA, BETA, GAMMA, OMEGA, steps_per_period=200)

    def step(z, n):
        # samples at the start of each period; the forcing is T-periodic, so t restarts at 0
        _, after = ode.trajectory((0.0, np.asarray(z, float)), n, T)
        samples = np.vstack([z, after[:-1]])
        return samples, after[-1].copy(), 0 if np.isfinite(after).all() else 1
    return step


@pytest.fixture(scope="module")
def orbits():
    small, large = dop853_poincare([0.0, 0.0]), dop853_poincare([3.0, 0.0])
    return small, large


def test_two_starts_reach_two_orbits_independently(orbits):
    small, large = orbits
    for p in orbits:  # both settled on period-1 orbits ...
        assert np.max(np.abs(p[1] - p[0])) < 1e-8
    assert np.max(np.abs(small[1] - large[1])) > 1.0  # ... that are far apart


def test_cycle_identity_up_to_a_shift():
    rng = np.random.default_rng(0)
    cycle = rng.uniform(-1, 1, (3, 2))
    run_a = np.tile(cycle, (10, 1))
    run_b = np.roll(run_a, 1, axis=0) + 1e-5  # the same orbit entered at another phase
    scale = np.array([2.0, 2.0])
    assert cycle_distance(run_a[-3:], run_b[-3:], scale) < 1e-4
    assert same_attractor("period-3", run_a, "period-3", run_b, scale)
    assert not same_attractor("period-3", run_a, "period-3", run_a + 0.1, scale)
    assert not same_attractor("period-3", run_a, "period-1", run_b, scale)
    # non-periodic clouds: the same cloud sampled twice merges, a shifted one does not
    cloud = rng.uniform(-1, 1, (200, 2))
    other = rng.uniform(-1, 1, (200, 2))
    assert same_attractor("chaotic", cloud, "chaotic", other, scale)
    assert not same_attractor("chaotic", cloud, "chaotic", other + 1.0, scale)
    assert same_attractor("chaotic", cloud, "quasi-periodic", other, scale)  # both non-periodic
    assert not same_attractor("chaotic", cloud, "period-3", run_a, scale)
    found = group(["period-3", "period-3", "chaotic"], [run_a, run_b, cloud], scale=scale)
    assert [len(a.starts) for a in found] == [2, 1]


def test_multistart_finds_both_orbits_with_shares(advance, orbits):
    rng = np.random.default_rng(1)
    starts = [np.zeros(2)] + list(rng.uniform(-3, 3, (11, 2)))
    out = find_attractors(advance, starts, chunk=20, max_chunks=10)
    assert [a.label for a in out.attractors] == ["period-1", "period-1"]
    # each recorded orbit is one of the two DOP853 orbits (to the RK4 error, 1e-6 of range)
    for att in out.attractors:
        d = [np.max(np.abs(att.cycle()[0] - o[1])) for o in orbits]
        assert min(d) < 1e-5 * np.ptp(np.vstack(orbits), axis=0).max()
    assert out.reached[0] == 0  # rest reaches the small orbit
    s = shares(out.attractors, len(starts))
    assert s.sum() == pytest.approx(1.0) and (s > 0).all()
    assert (out.reached >= 0).all()


def test_basin_slice_shows_both_and_stops_early(advance, orbits):
    first = find_attractors(advance, [np.zeros(2), np.array([3.0, 0.0])], chunk=20,
                            max_chunks=10)
    xs = np.linspace(-3, 3, 8)
    grid = [np.array([x, v]) for v in xs for x in xs]
    out = find_attractors(advance, grid, chunk=10, max_chunks=20, known=first.attractors,
                          scale=first.scale)
    assert len(out.attractors) == 2  # nothing new on the slice
    assert set(out.reached) == {0, 1}  # both colours
    # the early stop: a start ends once its samples sit on a known orbit, far below the budget
    assert out.periods.mean() < 0.5 * 10 * 20


def test_early_stop_changes_no_assignment(advance):
    """The early stop against the plain path: every start run its whole budget in one piece,
    then grouped; the same partition of the starts."""
    first = find_attractors(advance, [np.zeros(2), np.array([3.0, 0.0])], chunk=20,
                            max_chunks=10)
    xs = np.linspace(-3, 3, 7)
    grid = [np.array([x, v]) for v in xs for x in xs]
    early = find_attractors(advance, grid, chunk=10, max_chunks=20, known=first.attractors,
                            scale=first.scale)
    plain = find_attractors(advance, grid, chunk=200, max_chunks=1, scale=first.scale)
    pairs = set(zip(early.reached.tolist(), plain.reached.tolist()))
    assert len(pairs) == len(set(early.reached)) == len(set(plain.reached)) == 2
    assert early.periods.sum() < 0.5 * plain.periods.sum()
